"""FE stage cost against mesh size, and mesh convergence (issue 4 "Speed", issue 12 item 3; docs/fe.md "Measured").

Usage::

    python benchmarks/bench_fe.py                     # one case at ≈15k / 50k / 200k 10-node tets + growth exponent
    python benchmarks/bench_fe.py --sizes 15000       # only some sizes
    python benchmarks/bench_fe.py --method direct     # force CHOLMOD (default: by size, dynamics.DIRECT_MAX_FREE_DOFS)
    python benchmarks/bench_fe.py --no-outputs        # without writing the case's VTU frames and .inp deck
    python benchmarks/bench_fe.py --convergence       # Table 3 figures on three meshes of the same tube
    python benchmarks/bench_fe.py --element-order 4 --sizes 200000  # 4-node tets

One case = one φ_arm alone: build the model, static solution, modes, modal transient, stresses and strains of
every element at every step with the Table 3 statistics (``case.evaluate``), and, unless ``--no-outputs``, the
files the workflow writes per case (``case.write_case_files``: static.vtu, peaks.vtu, a VTU frame every
``export_every_n_steps``, series.pvd, model.inp) into a temporary directory, written beside the evaluation
(``case.evaluate_and_write``, as the workflow does), so the two are timed together. Each size runs in a fresh
interpreter so that its peak memory (max RSS) is its own. The load is a fall-like GRF (sine², 2400 N,
peak at 73 ms, window 0.145 s as for scenario v1.5_phi15) at the default Δt; the geometry is a hollow bowed
tube of radius size with E 600–12000 MPa per element (random) for the cost runs and varying smoothly along
the axis for the convergence run. The mesh (gmsh) is not timed, and is kept in ``benchmarks/out/mesh_cache``
for later runs (:data:`MESH_CACHE`).

The growth exponent b of time ≈ a·n^b and of peak RSS is a least-squares fit over the sizes run.
Timings taken while other jobs use the two cores are pessimistic; the CPU time (of both threads) printed beside
the total shows how much of a slow run was waiting.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from pipeline.config import validate_config
from pipeline.fe import case, dynamics, geometry, loads, solver
from pipeline.fe import model as fe_model

FE_SCHEMA = "config/schemas/fe.schema.yaml"
#: the files of one case (:func:`pipeline.fe.case.write_case_files`), in a temporary folder
CASE_FILES = {
    "static": "static.vtu",
    "peaks": "peaks.vtu",
    "series": "series.pvd",
    "frames": "frames",
    "inp": "model.inp",
}
#: gmsh size (mm) that gives about this many tets on the default tube (15.7k, 52k, 206k measured)
SIZE_FOR_TETS = {15_000: 3.25, 20_000: 2.8, 50_000: 2.16, 200_000: 1.3}
#: meshes of earlier runs (not timed either way); ``FE_BENCH_MESH_CACHE`` overrides the folder
MESH_CACHE = Path(os.environ.get("FE_BENCH_MESH_CACHE", Path(__file__).parent / "out" / "mesh_cache"))


def fall_like_grf(dt_s: float) -> loads.LoadHistory:
    t_s = np.arange(0.0, 0.3, 1e-4)
    force_N = 2400.0 * np.sin(np.pi * np.clip(t_s / 0.146, 0.0, 1.0)) ** 2
    return loads.load_history(t_s, force_N, dt_s, 0.2)


def cached_tube(size_mm: float) -> tuple[np.ndarray, np.ndarray, dict]:
    """:func:`pipeline.fe.geometry.curved_tube` at ``size_mm``, kept in :data:`MESH_CACHE` (gmsh: minutes at 1.3 mm).

    The mesh is a function of the size alone (gmsh's seed and one thread are fixed), so a cached copy is the
    mesh gmsh would make; delete the folder to remesh.
    """
    path = MESH_CACHE / f"curved_tube_{size_mm:g}mm.npz"
    if path.exists():
        with np.load(path) as stored:
            return stored["points"], stored["tets"], json.loads(str(stored["axes"]))
    points, tets, axes = geometry.curved_tube(size_mm=size_mm)
    MESH_CACHE.mkdir(parents=True, exist_ok=True)
    np.savez(path.with_suffix(".tmp.npz"), points=points, tets=tets, axes=json.dumps(axes))
    path.with_suffix(".tmp.npz").replace(path)
    return points, tets, axes


def tube_arrays(size_mm: float, smooth: bool = False) -> dict:
    """Arrays of :func:`pipeline.fe.model.build_model` for the default bowed tube (E random or smooth)."""
    points, tets, axes = cached_tube(size_mm)
    rng = np.random.default_rng(0)
    n = len(tets)
    E_MPa = geometry.axial_modulus_MPa(points, tets, axes["length_mm"]) if smooth else rng.uniform(600.0, 12000.0, n)
    return {
        "points_mm": points,
        "tets": tets,
        "E_MPa": E_MPa,
        "nu": np.full(n, 0.3),
        "density_kg_m3": rng.uniform(1000.0, 1900.0, n),
        "axes": axes,
    }


def tube(size_mm: float, phi_arm_deg: float, settings: dict, smooth: bool = False) -> fe_model.FEModel:
    """The default bowed tube, fixed over 10 mm proximally, loaded on the distal 5 mm."""
    return fe_model.build_model(
        **tube_arrays(size_mm, smooth),
        element_order=settings["element_order"],
        fixed_length_mm=settings["fixed_length_mm"],
        load_length_mm=settings["load_length_mm"],
        phi_arm_deg=phi_arm_deg,
    )


def one_size(n_tets: int, element_order: int, method: str, outputs: bool) -> dict:
    settings = validate_config({"element_order": element_order}, FE_SCHEMA)
    history = fall_like_grf(settings["dt_s"])
    arrays = tube_arrays(SIZE_FOR_TETS[n_tets])
    if method != "auto":
        dynamics.DIRECT_MAX_FREE_DOFS = 0 if method == "iterative" else 10**12
    start, cpu_start = time.perf_counter(), time.process_time()
    # the whole case under the FE memory policy, as the workflow's job (case.run_protocol) has it
    with solver.large_array_memory():
        model = fe_model.build_model(
            **arrays,
            element_order=element_order,
            fixed_length_mm=settings["fixed_length_mm"],
            load_length_mm=settings["load_length_mm"],
            phi_arm_deg=30.0,
        )
        built = time.perf_counter()
        u_unit, response, frequencies = dynamics.solve(model, history.t_s, history.force_N, settings)
        solved = time.perf_counter()
        if outputs:  # the files written beside the evaluation, as the workflow does (case.evaluate_and_write)
            with tempfile.TemporaryDirectory() as work:
                files = {key: Path(work) / name for key, name in CASE_FILES.items()}
                summary, _ = case.evaluate_and_write(model, u_unit, response, history, settings, files)
        else:
            summary, _, _ = case.evaluate(model, u_unit, response, history, settings)
    written = time.perf_counter()
    phases = getattr(dynamics, "PHASE_TIMES", {})
    return {
        "tets": int(model.E_MPa.size),
        "dofs": int(model.basis.N),
        "steps": int(history.t_s.size - 1),
        "solver": "two-level PCG" if model.free.size > getattr(dynamics, "DIRECT_MAX_FREE_DOFS", 10**12) else "CHOLMOD",
        "assembly_s": built - start,
        "solve_s": solved - built,
        **{k if k.endswith("iterations") else f"{k}_s": v for k, v in phases.items()},
        "postprocess_and_outputs_s": written - solved,
        "total_s": written - start,
        "cpu_s": time.process_time() - cpu_start,
        "first_frequency_Hz": float(frequencies[0]),
        "robust_von_mises_MPa": summary["von_mises"]["robust_value"],
        "max_von_mises_MPa": summary["von_mises"]["value"],
        "peak_rss_MB": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }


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


def growth_exponent(sizes: list[float], values: list[float]) -> float:
    """b of values ≈ a · sizes^b (least squares in log–log)."""
    return float(np.polyfit(np.log(sizes), np.log(values), 1)[0])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="*", default=[15_000, 50_000, 200_000])
    parser.add_argument("--convergence", action="store_true")
    parser.add_argument("--element-order", type=int, choices=(4, 10), default=10)
    parser.add_argument("--method", choices=("auto", "direct", "iterative"), default="auto")
    parser.add_argument("--no-outputs", action="store_true")
    parser.add_argument("--one", type=int, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(one_size(args.one, args.element_order, args.method, not args.no_outputs)))
        return
    if args.convergence:
        convergence()
        return
    print(f"load average at start: {os.getloadavg()[0]:.1f} (2 cores; timings under load are pessimistic)")
    results = []
    for n in args.sizes:
        command = [sys.executable, __file__, "--one", str(n), "--element-order", str(args.element_order)]
        command += ["--method", args.method] + (["--no-outputs"] if args.no_outputs else [])
        proc = subprocess.run(command, capture_output=True, text=True, check=True)
        r = json.loads(proc.stdout.strip().splitlines()[-1])
        results.append(r)
        phases = ", ".join(f"{k[:-2]} {r[k]:.1f} s" for k in ("system_s", "static_s", "modes_s", "newmark_s") if k in r)
        phases += "".join(f", {k.replace('_', ' ')} {r[k]}" for k in ("pcg_iterations", "lobpcg_iterations") if k in r)
        print(
            f"≈{n:>7d} tets ({args.element_order}-node): {r['tets']} tets, {r['dofs']} DOFs, {r['steps']} steps, "
            f"{r['solver']} | assembly {r['assembly_s']:.1f} s, solve {r['solve_s']:.1f} s ({phases}), "
            f"post-processing{' and outputs' if not args.no_outputs else ''} {r['postprocess_and_outputs_s']:.1f} s, "
            f"total {r['total_s']:.1f} s (CPU {r['cpu_s']:.1f} s, both threads) | peak RSS {r['peak_rss_MB']:.0f} MB | "
            f"f1 {r['first_frequency_Hz']:.2f} Hz, "
            f"robust σvM {r['robust_von_mises_MPa']:.2f} MPa | load average now {os.getloadavg()[0]:.1f}",
            flush=True,
        )
    if len(results) > 1:
        tets = [r["tets"] for r in results]
        print(
            f"growth exponent (time ∝ n^b): total {growth_exponent(tets, [r['total_s'] for r in results]):.2f}, "
            f"peak RSS {growth_exponent(tets, [r['peak_rss_MB'] for r in results]):.2f}"
        )


if __name__ == "__main__":
    main()
