from pipeline.logs import run_logged
from pipeline.provenance import write_provenance

run_logged(
    snakemake,
    write_provenance,
    output=snakemake.output[0],
    config_sha256=snakemake.params.config_sha256,
    ct_metadata_files=dict(zip(snakemake.params.datasets, snakemake.input.ct_metadata)),
    repo_dir=snakemake.params.repo_dir,
)
