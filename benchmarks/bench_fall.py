"""Time the fall stage on the default 42-scenario grid (target: ≤ 2 s of compute on one core).

Run: ``python benchmarks/bench_fall.py``. Prints the compile time of the
sympy-derived equations, the simulation time of the grid per formulation and
the peak GRF difference between the two formulations.
"""

import os
import tempfile
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("OMP_NUM_THREADS", "1")

from pipeline.fall.model import compiled  # noqa: E402
from pipeline.fall.scenarios import fall_config, scenarios_from_config  # noqa: E402
from pipeline.fall.simulation import run_scenario, simulate_scenarios  # noqa: E402

TARGET_S = 2.0


def main():
    fall = fall_config()
    fall["custom_scenarios"] = {}
    peaks = {}
    for formulation in ("paper", "consistent"):
        fall["formulation"] = formulation
        start = time.process_time()
        compiled(formulation)
        compile_s = time.process_time() - start
        scenarios = scenarios_from_config(fall)
        start = time.process_time()
        rows = [run_scenario(s, fall)[1] for s in scenarios]
        simulate_s = time.process_time() - start
        peaks[formulation] = np.array([r["grf_peak_per_hand_N"] for r in rows])
        total = compile_s + simulate_s
        print(
            f"{formulation:>10}: {len(scenarios)} scenarios, derive+compile {compile_s:.3f} s, "
            f"simulate+sample {simulate_s:.3f} s ({1e3 * simulate_s / len(scenarios):.1f} ms each), "
            f"total {total:.3f} s CPU ({'within' if total <= TARGET_S else 'OVER'} the {TARGET_S:g} s target)"
        )
    with tempfile.TemporaryDirectory() as tmp:
        paths = {s.name: str(Path(tmp) / s.name / "grf.csv") for s in scenarios}
        start = time.perf_counter()
        simulate_scenarios(fall, paths, Path(tmp) / "peaks.csv")
        print(f"simulate_scenarios with all 42 grf.csv written: {time.perf_counter() - start:.3f} s wall")
    diff = peaks["consistent"] / peaks["paper"] - 1.0
    print(
        f"consistent vs paper peak GRF per hand: max |difference| {100 * np.abs(diff).max():.3f} %, "
        f"mean {100 * diff.mean():+.3f} %, max {np.abs(peaks['consistent'] - peaks['paper']).max():.2f} N"
    )


if __name__ == "__main__":
    main()
