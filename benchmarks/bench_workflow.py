"""Whole-workflow benchmark: cold run, no-op re-run and a per-rule breakdown.

Runs the default config (the built-in phantom, 42 fall scenarios, three FE cases)
in a fresh temporary copy of the workflow with 2 cores, then runs it again (nothing
to do), and collects every rule's Snakemake ``benchmark:`` file into one CSV.

Usage: python benchmarks/bench_workflow.py [--out benchmarks/out/workflow_rules.csv] [--keep DIR]
Goals (issue 5): cold run <= 3 min, no-op re-run <= 10 s on 2 cores.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))
from workflow_utils import make_workdir, run_snakemake  # noqa: E402


def collect_rule_benchmarks(work: Path) -> pd.DataFrame:
    """One row per job: rule/job name, wall seconds, peak RSS (MB), CPU seconds."""
    rows = []
    for tsv in sorted((work / "results" / "benchmarks").rglob("*.tsv")):
        record = pd.read_csv(tsv, sep="\t").iloc[0]
        rows.append(
            {
                "job": str(tsv.relative_to(work / "results" / "benchmarks").with_suffix("")),
                "wall_s": float(record["s"]),
                "max_rss_MB": float(record["max_rss"]) if record["max_rss"] != "-" else float("nan"),
                "cpu_time_s": float(record["cpu_time"]) if "cpu_time" in record else float("nan"),
            }
        )
    return pd.DataFrame(rows).sort_values("wall_s", ascending=False, kind="stable")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "benchmarks" / "out" / "workflow_rules.csv")
    parser.add_argument("--keep", type=Path, default=None, help="run in this folder and keep it")
    args = parser.parse_args()

    base = args.keep or Path(tempfile.mkdtemp(prefix="bench_workflow_"))
    work = make_workdir(base)
    start = time.perf_counter()
    run_snakemake(work, timeout=3600)
    cold_s = time.perf_counter() - start
    start = time.perf_counter()
    proc = run_snakemake(work)
    noop_s = time.perf_counter() - start
    assert "Nothing to be done" in proc.stdout + proc.stderr

    table = collect_rule_benchmarks(work)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(args.out, index=False, float_format="%.3f")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    print(f"\ncold run: {cold_s:.1f} s (goal <= 180 s); no-op re-run: {noop_s:.1f} s (goal <= 10 s)")
    print(f"sum of job wall times: {table['wall_s'].sum():.1f} s; per-rule CSV: {args.out}")


if __name__ == "__main__":
    main()
