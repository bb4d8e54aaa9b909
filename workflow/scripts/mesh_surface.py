import json

from pipeline.logs import run_logged
from pipeline.mesh.surface import run_surface

run_logged(
    snakemake,
    run_surface,
    mask=snakemake.input.mask,
    stl_out=snakemake.output.stl,
    report_out=snakemake.output.report,
    settings=json.loads(snakemake.params.settings),
)
