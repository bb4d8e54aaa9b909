from pipeline.fall.simulation import write_summary
from pipeline.logs import run_logged

run_logged(
    snakemake,
    write_summary,
    peaks_path=snakemake.input.peaks,
    fracture_threshold_per_hand_N=snakemake.params.threshold_N,
    output=snakemake.output[0],
)
