# Beyond the paper (docs/sensitivity.md): Sobol' indices of the peak GRF and of the radius' strain factor of
# risk over seven inputs, and the probability of meeting the strain criterion. Not part of `rule all`
# (about 2 min on 2 idle cores): `snakemake -j2 sensitivity_all`. Settings: the `sensitivity` config block.


rule sensitivity_falls:
    output:
        design="results/sensitivity/design.csv",
        monte_carlo="results/sensitivity/monte_carlo.csv",
        indices="results/sensitivity/grf_indices.csv",
    log:
        "logs/sensitivity/falls.log",
    benchmark:
        "results/benchmarks/sensitivity/falls.tsv"
    conda:
        "../envs/pipeline.yaml"
    # one fall process per thread
    threads: 2
    resources:
        mem_mb=2000,
        runtime=60,
    params:
        fall=fall_config_json(
            ["formulation", "subject", "solver", "t_max_s", "window_after_contact_s"]
        ),
        settings=json.dumps(config["sensitivity"], sort_keys=True),
        code=script_code("sensitivity_falls.py"),
    script:
        "../scripts/sensitivity_falls.py"


rule sensitivity_strain:
    input:
        design=rules.sensitivity_falls.output.design,
        monte_carlo=rules.sensitivity_falls.output.monte_carlo,
        grf_indices=rules.sensitivity_falls.output.indices,
        mesh=rules.mesh_materials.output.vtu,
        axes=rules.mesh_volume.output.axes,
    output:
        indices=report(
            "results/{dataset}/sensitivity/sobol_indices.csv",
            caption="../report/sensitivity_indices.rst",
            category="Sensitivity and fracture probability (beyond the paper)",
            subcategory="{dataset}",
        ),
        convergence="results/{dataset}/sensitivity/convergence.csv",
        samples="results/{dataset}/sensitivity/monte_carlo.csv",
        probability=report(
            "results/{dataset}/sensitivity/fracture_probability.json",
            caption="../report/sensitivity_probability.rst",
            category="Sensitivity and fracture probability (beyond the paper)",
            subcategory="{dataset}",
        ),
        figure=report(
            "results/{dataset}/sensitivity/figures/sobol_indices.png",
            caption="../report/sensitivity_figure.rst",
            category="Sensitivity and fracture probability (beyond the paper)",
            subcategory="{dataset}",
        ),
    log:
        "logs/{dataset}/sensitivity_strain.log",
    benchmark:
        "results/benchmarks/{dataset}/sensitivity_strain.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=lambda w: fe_case_mem_mb(),
        runtime=30,
    params:
        fe=json.dumps(config["fe"], sort_keys=True),
        settings=json.dumps(config["sensitivity"], sort_keys=True),
        code=script_code("sensitivity_strain.py"),
    script:
        "../scripts/sensitivity_strain.py"


rule sensitivity_all:
    input:
        [expand(path, dataset=DATASETS) for path in rules.sensitivity_strain.output],
