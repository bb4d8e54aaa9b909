# Mesh stage (issue 3 second half, docs/mesh.md): radius segmentation -> surface -> tetrahedra + bone
# axes -> per-element materials (paper §6.1, eq. 6.1).
# Path helpers and settings of this stage are in common.smk.


rule mesh_segment:
    input:
        volume=rules.ct_ingest.output.volume,
        truth=truth_labels,
    output:
        mask="results/{dataset}/segmentation/radius_mask.nrrd",
        report=report(
            "results/{dataset}/segmentation/report.json",
            caption="../report/segmentation.rst",
            category="CT model (paper §6.1)",
            subcategory="{dataset}",
        ),
    log:
        "logs/{dataset}/mesh_segment.log",
    benchmark:
        "results/benchmarks/{dataset}/mesh_segment.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=3000,
        runtime=10,
    params:
        settings=lambda w: segmentation_settings_json(w.dataset),
        seed_file=lambda w: user_file_fingerprint(w.dataset, "seed_file"),
        mask_file=lambda w: user_file_fingerprint(w.dataset, "mask"),
        label=lambda w: config["datasets"][w.dataset].get("label") or 0,
        code=script_code("mesh_segment.py"),
    script:
        "../scripts/mesh_segment.py"


rule mesh_surface:
    input:
        mask=rules.mesh_segment.output.mask,
    output:
        stl="results/{dataset}/mesh/radius_surface.stl",
        report="results/{dataset}/mesh/surface_report.json",
    log:
        "logs/{dataset}/mesh_surface.log",
    benchmark:
        "results/benchmarks/{dataset}/mesh_surface.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        settings=json.dumps(config["surface"], sort_keys=True),
        code=script_code("mesh_surface.py"),
    script:
        "../scripts/mesh_surface.py"


rule mesh_segment_qc:
    input:
        volume=rules.ct_ingest.output.volume,
        mask=rules.mesh_segment.output.mask,
        report=rules.mesh_segment.output.report,
        surface=rules.mesh_surface.output.stl,
    output:
        figure=report(
            "results/{dataset}/segmentation/qc.png",
            caption="../report/segmentation_qc.rst",
            category="CT model (paper §6.1)",
            subcategory="{dataset}",
        ),
    log:
        "logs/{dataset}/mesh_segment_qc.log",
    benchmark:
        "results/benchmarks/{dataset}/mesh_segment_qc.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    params:
        code=script_code("mesh_segment_qc.py"),
    script:
        "../scripts/mesh_segment_qc.py"


rule mesh_volume:
    input:
        surface=rules.mesh_surface.output.stl,
        volume=rules.ct_ingest.output.volume,
        segmentation=rules.mesh_segment.output.report,
    output:
        tet4="results/{dataset}/mesh/geometry_tet4.vtu",
        tet10="results/{dataset}/mesh/geometry_tet10.vtu",
        quality=report(
            "results/{dataset}/mesh/mesh_quality.json",
            caption="../report/mesh_quality.rst",
            category="CT model (paper §6.1)",
            subcategory="{dataset}",
        ),
        axes="results/{dataset}/mesh/bone_axes.json",
    log:
        "logs/{dataset}/mesh_volume.log",
    benchmark:
        "results/benchmarks/{dataset}/mesh_volume.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        settings=json.dumps(config["mesh"], sort_keys=True),
        distal_end=lambda w: segmentation_settings(w.dataset)["distal_end"],
        code=script_code("mesh_volume.py"),
    script:
        "../scripts/mesh_volume.py"


rule mesh_materials:
    input:
        tet4=rules.mesh_volume.output.tet4,
        tet10=rules.mesh_volume.output.tet10,
        volume=rules.ct_ingest.output.volume,
        axes=rules.mesh_volume.output.axes,
    output:
        vtu="results/{dataset}/mesh/radius.vtu",
        vtu10="results/{dataset}/mesh/radius_tet10.vtu",
        inp="results/{dataset}/mesh/radius.inp",
        summary="results/{dataset}/mesh/materials.json",
        figure=report(
            "results/{dataset}/mesh/figures/materials.png",
            caption="../report/materials.rst",
            category="CT model (paper §6.1)",
            subcategory="{dataset}",
        ),
    log:
        "logs/{dataset}/mesh_materials.log",
    benchmark:
        "results/benchmarks/{dataset}/mesh_materials.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    params:
        settings=json.dumps(config["materials"], sort_keys=True),
        code=script_code("mesh_materials.py"),
    script:
        "../scripts/mesh_materials.py"
