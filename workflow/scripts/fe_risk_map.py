import json

from pipeline.fe.risk_map import run_risk_map
from pipeline.logs import run_logged

run_logged(
    snakemake,
    run_risk_map,
    solved_npzs=list(snakemake.input.solved),
    load_protocols=list(snakemake.params.load_protocols),
    bone_axes_json=snakemake.input.axes,
    scenarios=snakemake.params.scenarios,
    grf_csvs=list(snakemake.input.grf),
    settings=json.loads(snakemake.params.settings),
    threshold_N=float(snakemake.params.threshold_N),
    csv=snakemake.output.csv,
    figure_png=snakemake.output.figure,
)
