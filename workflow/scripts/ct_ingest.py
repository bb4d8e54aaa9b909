import json

from pipeline.ct.dicom_io import ingest_ct
from pipeline.logs import run_logged

dataset = snakemake.wildcards.dataset
# a phantom's series is the rule's input; a user dataset's folder comes from the config (see rule ct_ingest)
dicom_dir = snakemake.input.dicom or snakemake.config["datasets"][dataset]["dicom_dir"]

run_logged(
    snakemake,
    ingest_ct,
    private_paths={f"datasets.{dataset}.dicom_dir": dicom_dir},
    dicom_dir=dicom_dir,
    volume_path=snakemake.output.volume,
    metadata_path=snakemake.output.metadata,
    series_uid=snakemake.params.series_uid or None,
    dataset=dataset,
    **json.loads(snakemake.params.ct),
)
