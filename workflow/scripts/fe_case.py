import json

from pipeline.fe.case import run_case
from pipeline.logs import run_logged

run_logged(
    snakemake,
    run_case,
    mesh_vtu=snakemake.input.mesh,
    bone_axes_json=snakemake.input.axes,
    grf_csv=snakemake.input.grf,
    settings=json.loads(snakemake.params.settings),
    phi_arm_deg=float(snakemake.params.phi_arm_deg),
    load_protocol=snakemake.params.load_protocol,
    scenario=snakemake.params.scenario,
    summary_json=snakemake.output.summary,
    history_csv=snakemake.output.history,
    static_vtu=snakemake.output.static,
    peaks_vtu=snakemake.output.peaks,
    series_pvd=snakemake.output.series,
    frames_dir=snakemake.output.frames,
    model_inp=snakemake.output.inp,
)
