import json

from pipeline.logs import run_logged
from pipeline.sensitivity.study import run_fall_study

run_logged(
    snakemake,
    run_fall_study,
    fall=json.loads(snakemake.params.fall),
    settings=json.loads(snakemake.params.settings),
    design_csv=snakemake.output.design,
    monte_carlo_csv=snakemake.output.monte_carlo,
    indices_csv=snakemake.output.indices,
    processes=snakemake.threads,
)
