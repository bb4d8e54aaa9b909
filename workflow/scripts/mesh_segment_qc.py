from pipeline.logs import run_logged
from pipeline.mesh.segmentation_qc import run_segmentation_qc

run_logged(
    snakemake,
    run_segmentation_qc,
    volume=snakemake.input.volume,
    mask=snakemake.input.mask,
    report=snakemake.input.report,
    figure_out=snakemake.output.figure,
    surface=snakemake.input.surface,
)
