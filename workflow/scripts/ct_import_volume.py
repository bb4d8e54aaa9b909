from pipeline.ct.volume_io import import_volume
from pipeline.logs import run_logged

dataset = snakemake.wildcards.dataset
# the volume's path comes from the config (see rule ct_import_volume); it is redacted in the log
path = snakemake.config["datasets"][dataset]["volume"]

run_logged(
    snakemake,
    import_volume,
    private_paths={f"datasets.{dataset}.volume": path},
    path=path,
    volume_path=snakemake.output.volume,
    metadata_path=snakemake.output.metadata,
    dataset=dataset,
)
