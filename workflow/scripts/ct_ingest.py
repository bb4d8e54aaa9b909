import json

from pipeline.ct.dicom_io import ingest_ct
from pipeline.logs import run_logged

run_logged(
    snakemake,
    ingest_ct,
    dicom_dir=snakemake.input.dicom,
    volume_path=snakemake.output.volume,
    metadata_path=snakemake.output.metadata,
    series_uid=snakemake.params.series_uid or None,
    dataset=snakemake.wildcards.dataset,
    **json.loads(snakemake.params.ct),
)
