# FE stage (paper §6.2–6.3, docs/fe.md): per dataset and case, static + transient linear-elastic analysis of
# the radius under a GRF history; Table 3 and Fig 12/13-like figures per dataset.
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
        code=script_code("fe_case.py"),
    script:
        "../scripts/fe_case.py"


rule fe_table3:
    input:
        summaries=lambda w: expand(
            rules.fe_case.output.summary, dataset=w.dataset, case=list(FE_CASES)
        ),
        peaks=lambda w: expand(
            rules.fe_case.output.peaks, dataset=w.dataset, case=list(FE_CASES)
        ),
        axes=rules.mesh_volume.output.axes,
    output:
        csv=report(
            "results/{dataset}/tables/table3.csv",
            caption="../report/table3.rst",
            category="FE analysis (paper §6.2–6.3)",
            subcategory="{dataset}",
        ),
        md="results/{dataset}/tables/table3.md",
        fig_von_mises=report(
            "results/{dataset}/fe/figures/fig12_von_mises.png",
            caption="../report/fig12.rst",
            category="FE analysis (paper §6.2–6.3)",
            subcategory="{dataset}",
        ),
        fig_strain=report(
            "results/{dataset}/fe/figures/fig13_equiv_strain.png",
            caption="../report/fig13.rst",
            category="FE analysis (paper §6.2–6.3)",
            subcategory="{dataset}",
        ),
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
        code=script_code("fe_table3.py"),
    script:
        "../scripts/fe_table3.py"
