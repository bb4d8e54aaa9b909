import json

from pipeline.clean import remove_stale
from pipeline.logs import run_logged

run_logged(snakemake, remove_stale, root=".", **json.loads(snakemake.params.current))
