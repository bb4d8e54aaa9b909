import json

from pipeline.logs import run_logged
from pipeline.sensitivity.study import run_fe_study

run_logged(
    snakemake,
    run_fe_study,
    design_csv=snakemake.input.design,
    monte_carlo_csv=snakemake.input.monte_carlo,
    grf_indices_csv=snakemake.input.grf_indices,
    mesh_vtu=snakemake.input.mesh,
    bone_axes_json=snakemake.input.axes,
    fe=json.loads(snakemake.params.fe),
    settings=json.loads(snakemake.params.settings),
    indices_csv=snakemake.output.indices,
    convergence_csv=snakemake.output.convergence,
    samples_csv=snakemake.output.samples,
    probability_json=snakemake.output.probability,
    figure_png=snakemake.output.figure,
)
