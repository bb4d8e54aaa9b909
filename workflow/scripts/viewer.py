import json

from pipeline.logs import run_logged
from pipeline.viewer.page import write_viewer

cases = {
    name: {"summary": summary, "history": history, "series": series, "peaks": peaks}
    for name, summary, history, series, peaks in zip(
        snakemake.params.cases,
        snakemake.input.summaries,
        snakemake.input.histories,
        snakemake.input.series,
        snakemake.input.peaks,
    )
}
run_logged(
    snakemake,
    write_viewer,
    html=snakemake.output.html,
    dataset=snakemake.wildcards.dataset,
    bone_axes_json=snakemake.input.axes,
    volume_nrrd=snakemake.input.volume,
    mask_nrrd=snakemake.input.mask,
    cases=cases,
    grf_csvs=dict(zip(snakemake.params.scenarios, snakemake.input.grf)),
    subject=json.loads(snakemake.params.subject),
    fracture_threshold_N=snakemake.params.threshold_N,
    fe_settings=json.loads(snakemake.params.fe),
    bundle_js=snakemake.input.bundle,
)
