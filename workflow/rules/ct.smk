# CT stage, first half (issue 3, docs/ct.md): the built-in forearm phantom as a DICOM series
# (phantom datasets only) and DICOM ingest of every dataset into an HU volume + metadata.
# Path helpers and settings of this stage are in common.smk.


rule ct_phantom:
    output:
        dicom=directory("resources/phantom/{dataset}/dicom"),
        truth="resources/phantom/{dataset}/radius_truth.nrrd",
    log:
        "logs/{dataset}/ct_phantom.log",
    benchmark:
        "results/benchmarks/{dataset}/ct_phantom.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(PHANTOM_DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=5,
    params:
        phantom=lambda w: json.dumps(
            config["datasets"][w.dataset]["phantom"], sort_keys=True
        ),
        code=script_code("ct_phantom.py"),
    script:
        "../scripts/ct_phantom.py"


rule ct_ingest:
    input:
        # phantoms: the generated series; a user dataset's dicom_dir is read from the config by the script and
        # enters as a fingerprint param, so Snakemake never stores or prints its (patient-named) path
        dicom=generated_dicom,
    output:
        volume="results/{dataset}/ct/volume.nrrd",
        metadata="results/{dataset}/ct/metadata.json",
    log:
        "logs/{dataset}/ct_ingest.log",
    benchmark:
        "results/benchmarks/{dataset}/ct_ingest.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(DICOM_DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    # a 512 x 512 x 1000 clinical series: 1 GB of float32 HU plus one copy while writing
    resources:
        mem_mb=4000,
        runtime=20,
    params:
        dicom_files=dicom_fingerprint,
        series_uid=lambda w: config["datasets"][w.dataset].get("series_uid") or "",
        ct=json.dumps(config["ct"], sort_keys=True),
        code=script_code("ct_ingest.py"),
    script:
        "../scripts/ct_ingest.py"


rule ct_import_volume:
    # a dataset given as `volume:` (NIfTI or NRRD in HU, e.g. a 3D Slicer export): read by the script from the
    # config (its path is private, like a dicom_dir) and written in the same form as ct_ingest's outputs
    output:
        volume="results/{dataset}/ct/volume.nrrd",
        metadata="results/{dataset}/ct/metadata.json",
    log:
        "logs/{dataset}/ct_import_volume.log",
    benchmark:
        "results/benchmarks/{dataset}/ct_import_volume.tsv"
    wildcard_constraints:
        dataset=_dataset_pattern(VOLUME_DATASETS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=4000,
        runtime=10,
    params:
        volume_file=lambda w: user_file_fingerprint(w.dataset, "volume"),
        code=script_code("ct_import_volume.py"),
    script:
        "../scripts/ct_import_volume.py"
