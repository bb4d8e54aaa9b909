import json

from pipeline.fe.table3 import write_table3
from pipeline.logs import run_logged

run_logged(
    snakemake,
    write_table3,
    summary_jsons=list(snakemake.input.summaries),
    peaks_vtus=list(snakemake.input.peaks),
    bone_axes_json=snakemake.input.axes,
    settings=json.loads(snakemake.params.settings),
    force_threshold_N=float(snakemake.params.threshold_N),
    table_csvs=list(snakemake.output.csvs),
    table_md=snakemake.output.md,
    fig_von_mises_pngs=list(snakemake.output.fig_von_mises),
    fig_strain_pngs=list(snakemake.output.fig_strain),
    sensitivity_csv=snakemake.input.sensitivity or None,
)
