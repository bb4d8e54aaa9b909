# FE stage (paper §6.2–6.3, docs/fe.md): per dataset, load protocol and φ_arm, static + transient linear-elastic
# analysis of the radius under a GRF history; the radial-neck band sensitivity; Table 3 per load protocol
# side by side and Fig 12/13-like figures per dataset.
# Path helpers and settings of this stage are in common.smk.


rule fe_case:
    input:
        mesh=rules.mesh_materials.output.vtu,
        axes=rules.mesh_volume.output.axes,
        grf=lambda w: grf_csv(FE_CASES[w.case][0]),
    output:
        summary="results/{dataset}/fe/{case}/summary.json",
        history="results/{dataset}/fe/{case}/history.csv",
        static="results/{dataset}/fe/{case}/static.vtu",
        peaks="results/{dataset}/fe/{case}/peaks.vtu",
        series="results/{dataset}/fe/{case}/series.pvd",
        frames=directory("results/{dataset}/fe/{case}/frames"),
        inp="results/{dataset}/fe/{case}/model.inp",
    log:
        "logs/{dataset}/fe_case_{case}.log",
    benchmark:
        "results/benchmarks/{dataset}/fe_case_{case}.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
        case=_dataset_pattern(list(FE_CASES)),
    conda:
        "../envs/pipeline.yaml"
    # single-threaded by design (pipeline.fe pins BLAS to one thread): cases run side by side
    threads: 1
    resources:
        mem_mb=lambda w: fe_case_mem_mb(),
        runtime=30,
    params:
        settings=json.dumps(config["fe"], sort_keys=True),
        phi_arm_deg=lambda w: FE_CASES[w.case][1],
        load_protocol=lambda w: FE_CASES[w.case][2],
        scenario=lambda w: FE_CASES[w.case][0],
        code=script_code("fe_case.py"),
    script:
        "../scripts/fe_case.py"


rule fe_sensitivity:
    input:
        mesh=rules.mesh_materials.output.vtu,
        axes=rules.mesh_volume.output.axes,
        grf=[grf_csv(FE_CASES[case][0]) for case in fe_sensitivity_cases()],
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
        phi_arm_deg=[FE_CASES[case][1] for case in fe_sensitivity_cases()],
        code=script_code("fe_sensitivity.py"),
    script:
        "../scripts/fe_sensitivity.py"


rule fe_table3:
    input:
        summaries=lambda w: expand(
            rules.fe_case.output.summary, dataset=w.dataset, case=list(FE_CASES)
        ),
        peaks=lambda w: expand(
            rules.fe_case.output.peaks, dataset=w.dataset, case=list(FE_CASES)
        ),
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
