"""FE stage speed and mesh convergence (issue 4, "Speed"; docs/fe.md, "Measured").

Usage::

    python benchmarks/bench_fe.py                 # default transient at ≈20k 10-node tets + cost at 10k/50k/200k
    python benchmarks/bench_fe.py --sizes 20000   # only some sizes
    python benchmarks/bench_fe.py --convergence   # Table 3 figures on three meshes of the same tube
    python benchmarks/bench_fe.py --direct-steps 40  # also time direct Newmark steps
    python benchmarks/bench_fe.py --element-order 4 --sizes 200000  # 4-node tets

Each size runs in a fresh interpreter so that its peak memory (max RSS) is its own.
The load is a fall-like GRF (sine², 2400 N, peak at 73 ms, window 0.145 s as for
scenario v1.5_phi15) sampled at the default Δt; geometry is a hollow bowed tube of
radius size with E 600–12000 MPa per element (random) for the cost runs and
varying smoothly along the axis for the convergence run.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time

import numpy as np

from pipeline.config import validate_config
from pipeline.fe import case, dynamics, geometry, loads
from pipeline.fe import model as fe_model

FE_SCHEMA = "config/schemas/fe.schema.yaml"
#: gmsh size (mm) that gives about this many tets on the default tube
SIZE_FOR_TETS = {10_000: 3.55, 20_000: 2.8, 50_000: 2.07, 200_000: 1.3}


def fall_like_grf(dt_s: float) -> loads.LoadHistory:
    t_s = np.arange(0.0, 0.3, 1e-4)
    force_N = 2400.0 * np.sin(np.pi * np.clip(t_s / 0.146, 0.0, 1.0)) ** 2
    return loads.load_history(t_s, force_N, dt_s, 0.2)


def tube(size_mm: float, phi_arm_deg: float, settings: dict, smooth: bool = False) -> fe_model.FEModel:
    """The default bowed tube; E random per element (cost runs) or smooth along the axis (convergence)."""
    points, tets, axes = geometry.curved_tube(size_mm=size_mm)
    rng = np.random.default_rng(0)
    n = len(tets)
    E_MPa = geometry.axial_modulus_MPa(points, tets, axes["length_mm"]) if smooth else rng.uniform(600.0, 12000.0, n)
    return fe_model.build_model(
        points,
        tets,
        E_MPa,
        np.full(n, 0.3),
        rng.uniform(1000.0, 1900.0, n),
        axes,
        element_order=settings["element_order"],
        fixed_length_mm=settings["fixed_length_mm"],
        load_length_mm=settings["load_length_mm"],
        phi_arm_deg=phi_arm_deg,
    )


def one_size(n_tets: int, direct_steps: int, element_order: int) -> dict:
    settings = validate_config({"element_order": element_order}, FE_SCHEMA)
    history = fall_like_grf(settings["dt_s"])
    start = time.perf_counter()
    model = tube(SIZE_FOR_TETS[n_tets], 30.0, settings)
    built = time.perf_counter()
    u_unit, response, frequencies = dynamics.solve(model, history.t_s, history.force_N, settings)
    solved = time.perf_counter()
    summary, _, _ = case.evaluate(model, u_unit, response, history, settings)
    evaluated = time.perf_counter()
    out = {
        "tets": int(model.E_MPa.size),
        "dofs": int(model.basis.N),
        "steps": int(history.t_s.size - 1),
        "assembly_s": built - start,
        "modal_transient_s": solved - built,
        "postprocess_s": evaluated - solved,
        "total_s": evaluated - start,
        "per_step_ms": 1e3 * (evaluated - built) / (history.t_s.size - 1),
        "first_frequency_Hz": float(frequencies[0]),
        "robust_von_mises_MPa": summary["von_mises"]["robust_value"],
    }
    if direct_steps:
        t0 = time.perf_counter()
        dynamics.transient_direct(model, history.t_s[: direct_steps + 1], history.force_N[: direct_steps + 1], 0.0, 0.0)
        out["direct_per_step_ms"] = 1e3 * (time.perf_counter() - t0) / direct_steps
    out["peak_rss_MB"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    return out


def convergence(sizes_mm=(4.0, 3.0, 2.2)) -> None:
    """Table 3's robust figures (φ 0/15/30) on three meshes; change between the two finest in %."""
    settings = validate_config({}, FE_SCHEMA)
    history = fall_like_grf(settings["dt_s"])
    rows = {}
    for size in sizes_mm:
        for phi in (0.0, 15.0, 30.0):
            model = tube(size, phi, settings, smooth=True)
            u_unit, response, _ = dynamics.solve(model, history.t_s, history.force_N, settings)
            summary, _, _ = case.evaluate(model, u_unit, response, history, settings)
            rows[size, phi] = (
                model.E_MPa.size,
                summary["von_mises"]["robust_value"],
                summary["equiv_strain"]["robust_value"],
                summary["von_mises"]["value"],
            )
            print(
                f"size {size} mm  phi {phi:>4g}  tets {rows[size, phi][0]:>7d}  "
                f"robust σvM {rows[size, phi][1]:8.2f} MPa"
                f"  robust ε {rows[size, phi][2]:.5f}  raw σvM {rows[size, phi][3]:8.2f} MPa",
                flush=True,
            )
    fine, finer = sizes_mm[-2:]
    for phi in (0.0, 15.0, 30.0):
        dv = 100 * (rows[finer, phi][1] / rows[fine, phi][1] - 1)
        de = 100 * (rows[finer, phi][2] / rows[fine, phi][2] - 1)
        print(f"phi {phi:g}: change between the two finest meshes: σvM {dv:+.2f} %, ε {de:+.2f} %")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="*", default=[20_000, 10_000, 50_000, 200_000])
    parser.add_argument("--direct-steps", type=int, default=0)
    parser.add_argument("--convergence", action="store_true")
    parser.add_argument("--element-order", type=int, choices=(4, 10), default=10)
    parser.add_argument("--one", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(one_size(args.one, args.direct_steps, args.element_order)))
        return
    if args.convergence:
        convergence()
        return
    for n in args.sizes:
        proc = subprocess.run(
            [
                sys.executable,
                __file__,
                "--one",
                str(n),
                "--direct-steps",
                str(args.direct_steps),
                "--element-order",
                str(args.element_order),
            ],
            capture_output=True,
            text=True,
            check=True,
        )
        r = json.loads(proc.stdout.strip().splitlines()[-1])
        line = (
            f"≈{n:>7d} tets ({args.element_order}-node): {r['tets']} tets, {r['dofs']} DOFs, {r['steps']} steps | "
            f"assembly {r['assembly_s']:.1f} s, "
            f"modal transient {r['modal_transient_s']:.1f} s, post-processing {r['postprocess_s']:.1f} s, "
            f"total {r['total_s']:.1f} s ({r['per_step_ms']:.1f} ms/step after assembly) | "
            f"peak RSS {r['peak_rss_MB']:.0f} MB"
            f" | f1 {r['first_frequency_Hz']:.1f} Hz"
        )
        if "direct_per_step_ms" in r:
            line += f" | direct Newmark {r['direct_per_step_ms']:.1f} ms/step"
        print(line, flush=True)


if __name__ == "__main__":
    main()
