import json

from pipeline.logs import run_logged
from pipeline.mesh.segmentation import run_segmentation

dataset = snakemake.wildcards.dataset
entry = snakemake.config["datasets"][dataset]
settings = json.loads(snakemake.params.settings)
# private paths (a seed point list, a user label map) come from the config, not from the params
private = {}
if settings.get("seed_file"):
    key = settings["seed_key"]
    settings["seed_file"] = entry.get("seed_file") or snakemake.config["segmentation"]["seed_file"]
    private[key] = settings["seed_file"]
if entry.get("mask"):
    private[f"datasets.{dataset}.mask"] = entry["mask"]

run_logged(
    snakemake,
    run_segmentation,
    private_paths=private,
    volume=snakemake.input.volume,
    mask_out=snakemake.output.mask,
    report_out=snakemake.output.report,
    settings=settings,
    truth=snakemake.input.truth or None,
    user_mask=entry.get("mask"),
    user_label=entry.get("label"),
    mask_key=f"datasets.{dataset}.mask",
)
