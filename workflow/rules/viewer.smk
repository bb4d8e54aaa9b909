# Viewer (issue 14, docs/viewer.md): one self-contained HTML page per dataset with the bone coloured by E,
# σ_vM or ε_eq over the transient, the CT with the segmentation in three planes, and the fall (Fig 7).
# The page inlines the committed three.js bundle (workflow/viewer/dist/viewer.js). Helpers are in common.smk.


rule viewer:
    input:
        axes=rules.mesh_volume.output.axes,
        volume=rules.ct_ingest.output.volume,
        mask=rules.mesh_segment.output.mask,
        summaries=lambda w: fe_case_outputs("summary", w.dataset),
        histories=lambda w: fe_case_outputs("history", w.dataset),
        series=lambda w: fe_case_outputs("series", w.dataset),
        frames=lambda w: fe_case_outputs("frames", w.dataset),
        peaks=lambda w: fe_case_outputs("peaks", w.dataset),
        grf=rules.fall_simulate.output.grf,
        bundle=VIEWER_BUNDLE,
    output:
        html=report(
            "results/{dataset}/viewer.html",
            caption="../report/viewer.rst",
            category="Viewer",
            subcategory="{dataset}",
        ),
    log:
        "logs/{dataset}/viewer.log",
    benchmark:
        "results/benchmarks/{dataset}/viewer.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        cases=list(FE_CASES),
        scenarios=FALL_SCENARIOS,
        subject=json.dumps(config["fall"]["subject"], sort_keys=True),
        threshold_N=config["fall"]["fracture_threshold_per_hand_N"],
        fe=json.dumps(config["fe"], sort_keys=True),
        code=script_code("viewer.py"),
    script:
        "../scripts/viewer.py"
