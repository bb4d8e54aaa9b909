import json

from pipeline.logs import run_logged
from pipeline.mesh.segmentation import run_segmentation

run_logged(
    snakemake,
    run_segmentation,
    volume=snakemake.input.volume,
    mask_out=snakemake.output.mask,
    report_out=snakemake.output.report,
    settings=json.loads(snakemake.params.settings),
    truth=snakemake.input.truth or None,
)
