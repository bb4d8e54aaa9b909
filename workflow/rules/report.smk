# Provenance of a run: code commit, package versions, config and pixel-data checksums.


rule provenance:
    input:
        ct_metadata=expand(rules.ct_ingest.output.metadata, dataset=DATASETS),
        tables=lambda wildcards: fall_targets() + mesh_targets() + fe_targets(),
    output:
        "results/provenance.json",
    log:
        "logs/provenance.log",
    benchmark:
        "results/benchmarks/provenance.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        config_sha256=config_checksum(config),
        datasets=DATASETS,
        code=script_code("provenance.py"),
        repo_dir=workflow.basedir,
    script:
        "../scripts/provenance.py"
