import json

from pipeline.fe.sensitivity import write_sensitivity
from pipeline.logs import run_logged

run_logged(
    snakemake,
    write_sensitivity,
    mesh_vtu=snakemake.input.mesh,
    bone_axes_json=snakemake.input.axes,
    grf_csvs=list(snakemake.input.grf),
    phi_arm_deg=[float(phi) for phi in snakemake.params.phi_arm_deg],
    settings=json.loads(snakemake.params.settings),
    table_csv=snakemake.output.csv,
)
