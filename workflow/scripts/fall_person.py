import json

from pipeline.fall.simulation import simulate_person
from pipeline.logs import run_logged

run_logged(
    snakemake,
    simulate_person,
    fall=json.loads(snakemake.params.fall),
    person=json.loads(snakemake.params.person),
    grf_paths=dict(zip(snakemake.params.scenarios, snakemake.output.grf)),
    peaks_path=snakemake.output.peaks,
    summary_path=snakemake.output.summary,
    fracture_threshold_per_hand_N=snakemake.params.threshold_N,
)
