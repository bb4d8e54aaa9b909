# Fall stage (paper §3-5): ground-reaction force histories of the broomstick fall model.
# One job simulates every scenario (≈1 s for the 42-scenario grid: per-scenario jobs would
# spend far longer in Snakemake and interpreter start-up than in simulation).
# Path helpers and settings of this stage are in common.smk.


rule fall_simulate:
    output:
        grf=[grf_csv(name) for name in FALL_SCENARIOS],
        peaks="results/fall/peaks.csv",
    log:
        "logs/fall/simulate.log",
    benchmark:
        "results/benchmarks/fall/simulate.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        fall=fall_config_json(FALL_SIMULATION_KEYS),
        scenarios=FALL_SCENARIOS,
        code=script_code("fall_simulate.py"),
    script:
        "../scripts/fall_simulate.py"


rule fall_summary:
    input:
        peaks=rules.fall_simulate.output.peaks,
    output:
        report(
            "results/fall/summary.csv",
            caption="../report/fall_summary.rst",
            category="Fall model (paper §3–5)",
        ),
    log:
        "logs/fall/summary.log",
    benchmark:
        "results/benchmarks/fall/summary.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    params:
        threshold_N=config["fall"]["fracture_threshold_per_hand_N"],
        code=script_code("fall_summary.py"),
    script:
        "../scripts/fall_summary.py"


rule fall_table2:
    output:
        report(
            "results/fall/table2.csv",
            caption="../report/table2.rst",
            category="Fall model (paper §3–5)",
        ),
    log:
        "logs/fall/table2.log",
    benchmark:
        "results/benchmarks/fall/table2.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        fall=fall_config_json(
            FALL_TABLE2_KEYS,
            grid={"phi_arm_deg": config["fall"]["grid"]["phi_arm_deg"]},
        ),
        code=script_code("fall_table2.py"),
    script:
        "../scripts/fall_table2.py"


rule fall_figures:
    input:
        summary=rules.fall_summary.output[0],
        grf=rules.fall_simulate.output.grf,
    output:
        [
            report(
                f"results/fall/figures/{file}",
                caption=f"../report/{key}.rst",
                category="Fall model (paper §3–5)",
            )
            for key, file in FIGURE_FILES.items()
        ],
    log:
        "logs/fall/figures.log",
    benchmark:
        "results/benchmarks/fall/figures.tsv"
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        scenarios=FALL_SCENARIOS,
        subject=json.dumps(config["fall"]["subject"], sort_keys=True),
        threshold_N=config["fall"]["fracture_threshold_per_hand_N"],
        code=script_code("fall_figures.py"),
    script:
        "../scripts/fall_figures.py"


rule fall_person:
    output:
        grf=[f"results/subjects/{{subject}}/{name}/grf.csv" for name in FALL_SCENARIOS],
        peaks="results/subjects/{subject}/peaks.csv",
        summary=report(
            "results/subjects/{subject}/summary.csv",
            caption="../report/subject_summary.rst",
            category="Fall model (paper §3–5)",
            subcategory="subject {subject}",
        ),
    log:
        "logs/subjects/{subject}.log",
    benchmark:
        "results/benchmarks/subjects/{subject}.tsv"
    wildcard_constraints:
        subject=_dataset_pattern(PERSONS),
    conda:
        "../envs/pipeline.yaml"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    params:
        fall=fall_config_json(FALL_SIMULATION_KEYS),
        person=lambda w: json.dumps(config["subjects"][PERSONS.index(w.subject)]),
        scenarios=FALL_SCENARIOS,
        threshold_N=config["fall"]["fracture_threshold_per_hand_N"],
        code=script_code("fall_person.py"),
    script:
        "../scripts/fall_person.py"


rule fall_all:
    input:
        fall_targets(),
