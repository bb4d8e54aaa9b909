import json

from pipeline.fall.simulation import write_table2
from pipeline.logs import run_logged

run_logged(snakemake, write_table2, fall=json.loads(snakemake.params.fall), output=snakemake.output[0])
