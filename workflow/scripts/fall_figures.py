import json
from pathlib import Path

from pipeline.fall.figures import make_figures
from pipeline.logs import run_logged

run_logged(
    snakemake,
    make_figures,
    summary_csv=snakemake.input.summary,
    grf_csvs=dict(zip(snakemake.params.scenarios, snakemake.input.grf)),
    subject=json.loads(snakemake.params.subject),
    fracture_threshold_per_hand_N=snakemake.params.threshold_N,
    out_dir=Path(snakemake.output[0]).parent,
)
