import json

from pipeline.fall.simulation import simulate_scenarios
from pipeline.logs import run_logged

run_logged(
    snakemake,
    simulate_scenarios,
    fall=json.loads(snakemake.params.fall),
    grf_paths=dict(zip(snakemake.params.scenarios, snakemake.output.grf)),
    peaks_path=snakemake.output.peaks,
)
