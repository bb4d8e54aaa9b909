import json

from pipeline.fe.case import CASE_OUTPUTS, run_protocol
from pipeline.logs import run_logged

run_logged(
    snakemake,
    run_protocol,
    mesh_vtu=snakemake.input.mesh,
    bone_axes_json=snakemake.input.axes,
    settings=json.loads(snakemake.params.settings),
    load_protocol=snakemake.wildcards.protocol,
    cases=snakemake.params.cases,
    grf_csvs=list(snakemake.input.grf),
    case_outputs={key: list(snakemake.output[key]) for key in CASE_OUTPUTS},
    solved_npz=snakemake.output.solved,
)
