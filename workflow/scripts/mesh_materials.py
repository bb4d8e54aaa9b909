import json

from pipeline.logs import run_logged
from pipeline.mesh.materials import run_materials

run_logged(
    snakemake,
    run_materials,
    tet4=snakemake.input.tet4,
    tet10=snakemake.input.tet10,
    volume=snakemake.input.volume,
    axes=snakemake.input.axes,
    settings=json.loads(snakemake.params.settings),
    vtu_out=snakemake.output.vtu,
    vtu10_out=snakemake.output.vtu10,
    inp_out=snakemake.output.inp,
    summary_out=snakemake.output.summary,
    figure_out=snakemake.output.figure,
)
