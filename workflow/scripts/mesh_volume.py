import json

from pipeline.logs import run_logged
from pipeline.mesh.tetmesh import run_volume_mesh

run_logged(
    snakemake,
    run_volume_mesh,
    surface=snakemake.input.surface,
    volume=snakemake.input.volume,
    segmentation_report=snakemake.input.segmentation,
    tet4_out=snakemake.output.tet4,
    tet10_out=snakemake.output.tet10,
    quality_out=snakemake.output.quality,
    axes_out=snakemake.output.axes,
    settings=json.loads(snakemake.params.settings),
    distal_end=snakemake.params.distal_end,
)
