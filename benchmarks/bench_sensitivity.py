"""Cost of the whole sensitivity study (issue 13; goal ≤ 5 min on 2 cores for 1024 base samples, FE included).

Usage::

    python benchmarks/bench_sensitivity.py                      # N = 1024 and 2048 on the phantom's radius
    python benchmarks/bench_sensitivity.py --base-samples 1024  # one size
    python benchmarks/bench_sensitivity.py --mesh my/radius.vtu --axes my/bone_axes.json   # another mesh

Runs the two steps of ``snakemake sensitivity_all`` (:func:`pipeline.sensitivity.study.run_fall_study` on
two processes, then :func:`~pipeline.sensitivity.study.run_fe_study`) with the default config and prints wall
and CPU time of each, the falls per second and the indices. The mesh defaults to the default dataset's
``radius.vtu``; run ``snakemake -j2 results/phantom/mesh/radius.vtu`` first. CPU seconds are the ones to compare
on a machine shared with other jobs: wall time on 2 idle cores is about CPU time / 2 for the falls.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from pipeline.config import validate_config  # noqa: E402
from pipeline.sensitivity.study import run_fall_study, run_fe_study  # noqa: E402

TARGET_S = 300.0


def cpu_s() -> float:
    """CPU time of this process and its finished children [s]."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def run(base_samples: int, mesh: str, axes: str, processes: int) -> dict:
    config = yaml.safe_load(Path("config/config.yaml").read_text())
    config["sensitivity"] = {**(config.get("sensitivity") or {}), "base_samples": base_samples}
    config = validate_config(config)
    settings = config["sensitivity"]
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        wall, cpu = time.perf_counter(), cpu_s()
        run_fall_study(config["fall"], settings, out / "d.csv", out / "m.csv", out / "g.csv", processes=processes)
        fall_wall, fall_cpu = time.perf_counter() - wall, cpu_s() - cpu
        wall, cpu = time.perf_counter(), cpu_s()
        summary = run_fe_study(
            out / "d.csv",
            out / "m.csv",
            out / "g.csv",
            mesh,
            axes,
            config["fe"],
            settings,
            out / "i.csv",
            out / "c.csv",
            out / "s.csv",
            out / "p.json",
            out / "f.png",
        )
        fe_wall, fe_cpu = time.perf_counter() - wall, cpu_s() - cpu
        table = pd.read_csv(out / "i.csv")
        convergence = pd.read_csv(out / "c.csv")
    falls = base_samples * (len(table["input"].unique()) + 1) + settings["probability_samples"]
    total = fall_wall + fe_wall
    return {
        "base_samples": base_samples,
        "falls": falls,
        "falls_wall_s": fall_wall,
        "falls_cpu_s": fall_cpu,
        "cpu_ms_per_fall": 1e3 * fall_cpu / falls,
        "fe_wall_s": fe_wall,
        "fe_cpu_s": fe_cpu,
        "fe_cost_s": {protocol: result["cost_s"] for protocol, result in summary["protocols"].items()},
        "total_wall_s": total,
        "within_goal": total <= TARGET_S,
        "probability": {
            protocol: result["strain_criterion_probability"] for protocol, result in summary["protocols"].items()
        },
        "indices": table[table["base_samples"] == base_samples].round(4).to_dict("records"),
        "convergence": convergence.round(4).to_dict("records"),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--base-samples", type=int, nargs="+", default=[1024, 2048])
    parser.add_argument("--mesh", default="results/phantom/mesh/radius.vtu")
    parser.add_argument("--axes", default="results/phantom/mesh/bone_axes.json")
    parser.add_argument("--processes", type=int, default=2)
    args = parser.parse_args()
    for n in args.base_samples:
        result = run(n, args.mesh, args.axes, args.processes)
        print(json.dumps(result, indent=1))
        print(
            f"N = {n}: {result['falls']} falls in {result['falls_wall_s']:.0f} s wall ({result['falls_cpu_s']:.0f} s "
            f"CPU, {result['cpu_ms_per_fall']:.1f} ms per fall), FE {result['fe_wall_s']:.0f} s; total "
            f"{result['total_wall_s']:.0f} s ({'within' if result['within_goal'] else 'OVER'} the "
            f"{TARGET_S:g} s goal)"
        )


if __name__ == "__main__":
    main()
