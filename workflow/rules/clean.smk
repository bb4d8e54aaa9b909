# `snakemake clean_stale`: remove what a previous config left in results/ (scenarios, FE cases, datasets no
# longer configured; pipeline.clean). No output: it runs whenever it is asked for, never as part of `all`.
# No benchmark: a benchmark file would be an output, and the rule would then run only once.
# Its settings are in common.smk.


rule clean_stale:
    log:
        "logs/clean_stale.log",
    localrule: True
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        current=current_outputs_json(),
        code=script_code("clean_stale.py"),
    script:
        "../scripts/clean_stale.py"
