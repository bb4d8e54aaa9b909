# FE stage (paper §6.2–6.3, docs/fe.md): per dataset and load protocol, one model solved once and every φ_arm
# case of Table 3 from it by superposition (static + transient, linear elastic); the fracture-risk map over the
# whole fall grid from the same solved models; the radial-neck band sensitivity; Table 3 per load protocol side
# by side and Fig 12/13-like figures per dataset.
# Path helpers and settings of this stage are in common.smk.


rule fe_protocol:
    input:
        mesh=rules.mesh_materials.output.vtu,
        axes=rules.mesh_volume.output.axes,
        grf=lambda w: [
            grf_csv(case["scenario"]) for case in protocol_cases(FE_CASES, w.protocol)
        ],
    output:
        summary=fe_case_paths("summary.json"),
        history=fe_case_paths("history.csv"),
        static=fe_case_paths("static.vtu"),
        peaks=fe_case_paths("peaks.vtu"),
        series=fe_case_paths("series.pvd"),
        frames=[directory(path) for path in fe_case_paths("frames")],
        inp=fe_case_paths("model.inp"),
        solved="results/{dataset}/fe/solved/{protocol}.npz",
    log:
        "logs/{dataset}/fe_protocol_{protocol}.log",
    benchmark:
        "results/benchmarks/{dataset}/fe_protocol_{protocol}.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
        protocol=_dataset_pattern(FE_LOAD_PROTOCOLS),
    conda:
        "../envs/pipeline.yaml"
    # single-threaded by design (pipeline.fe pins BLAS to one thread): protocols run side by side
    threads: 1
    resources:
        mem_mb=lambda w: fe_case_mem_mb(),
        runtime=30,
    params:
        settings=json.dumps(config["fe"], sort_keys=True),
        cases=lambda w: protocol_cases(FE_CASES, w.protocol),
        code=script_code("fe_protocol.py"),
    script:
        "../scripts/fe_protocol.py"


rule fe_risk_map:
    input:
        solved=expand(
            rules.fe_protocol.output.solved,
            protocol=FE_LOAD_PROTOCOLS,
            allow_missing=True,
        ),
        axes=rules.mesh_volume.output.axes,
        grf=[grf_csv(scenario["name"]) for scenario in FE_RISK_MAP_SCENARIOS],
    output:
        csv=report(
            "results/{dataset}/tables/risk_map.csv",
            caption="../report/risk_map.rst",
            category="FE analysis (paper §6.2–6.3)",
            subcategory="{dataset}",
        ),
        figure=report(
            "results/{dataset}/fe/figures/risk_map.png",
            caption="../report/risk_map.rst",
            category="FE analysis (paper §6.2–6.3)",
            subcategory="{dataset}",
        ),
    log:
        "logs/{dataset}/fe_risk_map.log",
    benchmark:
        "results/benchmarks/{dataset}/fe_risk_map.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=lambda w: fe_case_mem_mb(),
        runtime=30,
    params:
        settings=json.dumps(config["fe"], sort_keys=True),
        load_protocols=FE_LOAD_PROTOCOLS,
        scenarios=FE_RISK_MAP_SCENARIOS,
        threshold_N=config["fall"]["fracture_threshold_per_hand_N"],
        code=script_code("fe_risk_map.py"),
    script:
        "../scripts/fe_risk_map.py"


rule fe_sensitivity:
    input:
        mesh=rules.mesh_materials.output.vtu,
        axes=rules.mesh_volume.output.axes,
        grf=[grf_csv(case["scenario"]) for case in fe_sensitivity_cases()],
    output:
        csv="results/{dataset}/tables/radial_neck_sensitivity.csv",
    log:
        "logs/{dataset}/fe_sensitivity.log",
    benchmark:
        "results/benchmarks/{dataset}/fe_sensitivity.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=lambda w: fe_case_mem_mb(),
        runtime=30,
    params:
        settings=json.dumps(config["fe"], sort_keys=True),
        phi_arm_deg=[case["phi_arm_deg"] for case in fe_sensitivity_cases()],
        code=script_code("fe_sensitivity.py"),
    script:
        "../scripts/fe_sensitivity.py"


rule fe_table3:
    input:
        summaries=lambda w: fe_case_outputs("summary", w.dataset),
        peaks=lambda w: fe_case_outputs("peaks", w.dataset),
        axes=rules.mesh_volume.output.axes,
        sensitivity=fe_sensitivity_csv(),
    output:
        csvs=[
            report(
                path,
                caption="../report/table3.rst",
                category="FE analysis (paper §6.2–6.3)",
                subcategory="{dataset}",
            )
            for path in fe_protocol_files("results/{dataset}/tables/{name}.csv")
        ],
        md="results/{dataset}/tables/table3.md",
        fig_von_mises=[
            report(
                path,
                caption="../report/fig12.rst",
                category="FE analysis (paper §6.2–6.3)",
                subcategory="{dataset}",
            )
            for path in fe_protocol_files(
                "results/{dataset}/fe/figures/fig12_von_mises{suffix}.png"
            )
        ],
        fig_strain=[
            report(
                path,
                caption="../report/fig13.rst",
                category="FE analysis (paper §6.2–6.3)",
                subcategory="{dataset}",
            )
            for path in fe_protocol_files(
                "results/{dataset}/fe/figures/fig13_equiv_strain{suffix}.png"
            )
        ],
    log:
        "logs/{dataset}/fe_table3.log",
    benchmark:
        "results/benchmarks/{dataset}/fe_table3.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        settings=json.dumps(config["fe"], sort_keys=True),
        threshold_N=config["fall"]["fracture_threshold_per_hand_N"],
        code=script_code("fe_table3.py"),
    script:
        "../scripts/fe_table3.py"
