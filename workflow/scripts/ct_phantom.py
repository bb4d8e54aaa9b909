import json

from pipeline.ct.phantom import write_phantom_dataset
from pipeline.logs import run_logged

run_logged(
    snakemake,
    write_phantom_dataset,
    dicom_dir=snakemake.output.dicom,
    truth_path=snakemake.output.truth,
    **json.loads(snakemake.params.phantom),
)
