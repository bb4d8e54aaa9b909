"""Our transient FE (pipeline.fe) side by side with CalculiX ``*DYNAMIC`` on the same mesh and steps.

Prints wall times (ours: assembly, direct Newmark, modal fast path, stresses
at every step; ccx: the whole run of the exported deck), the speed ratio
(issue 4's goal: ≥ 10×) and the peak differences.

    python benchmarks/bench_ccx.py                      # 10-node bar, 300 steps
    python benchmarks/bench_ccx.py --order 4 --cubes 60 6
    python benchmarks/bench_ccx.py --vtu results/phantom/mesh/radius.vtu \
        --axes results/phantom/mesh/bone_axes.json --steps 300

ccx refactorises its matrix at every increment (≈0.5 s per increment for
3k 10-node tets here), so ``--steps`` shortens its run; the ratio is per step.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import skfem

from pipeline.calculix.results import ccx_to_fe_order, element_history, nodal_history, run_ccx
from pipeline.fe import dynamics, strain_stress
from pipeline.fe.export import write_fe_model_inp
from pipeline.fe.loads import LoadHistory
from pipeline.fe.model import build_model, read_axes, read_mesh
from pipeline.tetra import tet_volumes_mm3

PEAK_GRF_N = 1500.0


def bar_mesh(n_long: int, n_across: int) -> dict:
    """Heterogeneous bar (4 mm cubes, 6 tets each), E 600–12000 MPa as in the paper, seeded."""
    length_mm, width_mm = 4.0 * n_long, 4.0 * n_across
    mesh = skfem.MeshTet.init_tensor(
        np.linspace(0, length_mm, n_long + 1),
        np.linspace(0, width_mm, n_across + 1),
        np.linspace(0, width_mm, n_across + 1),
    )
    points, tets = mesh.p.T.copy(), mesh.t.T.copy()
    flip = tet_volumes_mm3(points, tets) < 0
    tets[flip] = tets[flip][:, [0, 2, 1, 3]]
    rng = np.random.default_rng(0)
    axes = {
        "long_axis": [1.0, 0, 0],
        "second_axis": [0, 1.0, 0],
        "third_axis": [0, 0, 1.0],
        "proximal_point_mm": [0, 0, 0],
        "length_mm": length_mm,
    }
    return {
        "points_mm": points,
        "tets": tets,
        "E_MPa": rng.uniform(600, 12000, len(tets)),
        "nu": np.full(len(tets), 0.3),
        "density_kg_m3": rng.uniform(1000, 1900, len(tets)),
        "axes": axes,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--order", type=int, choices=[4, 10], default=10)
    parser.add_argument("--cubes", type=int, nargs=2, default=[30, 3], metavar=("LONG", "ACROSS"))
    parser.add_argument("--vtu", type=Path, help="mesh-stage radius.vtu instead of the synthetic bar")
    parser.add_argument("--axes", type=Path, help="bone_axes.json of --vtu")
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--dt", type=float, default=1e-5, help="time step, s (pulse: sine² over 0.8 of the window)")
    parser.add_argument("--modes", type=int, default=20)
    parser.add_argument("--alpha", type=float, default=20.0, help="Rayleigh α, 1/s")
    parser.add_argument("--beta", type=float, default=2e-5, help="Rayleigh β, s")
    parser.add_argument("--threads", type=int, default=2, help="ccx threads")
    args = parser.parse_args()

    if args.vtu:
        data = {**read_mesh(args.vtu), "axes": read_axes(args.axes)}
        fixed_mm, loaded_mm, name = 10.0, 5.0, str(args.vtu)
    else:
        data = bar_mesh(*args.cubes)
        fixed_mm, loaded_mm, name = 1.0, 1.0, f"bar {args.cubes[0]}x{args.cubes[1]}x{args.cubes[1]} cubes"
    start = time.perf_counter()
    model = build_model(
        data["points_mm"],
        data["tets"],
        data["E_MPa"],
        data["nu"],
        data["density_kg_m3"],
        data["axes"],
        element_order=args.order,
        fixed_length_mm=fixed_mm,
        load_length_mm=loaded_mm,
        phi_arm_deg=15.0,
    )
    build_s = time.perf_counter() - start
    t_s = args.dt * np.arange(args.steps + 1)
    force_N = PEAK_GRF_N * np.sin(np.pi * np.clip(t_s / (0.8 * t_s[-1]), 0.0, 1.0)) ** 2
    history = LoadHistory(t_s=t_s, force_N=force_N, dt_s=args.dt, peak_N=PEAK_GRF_N, t_peak_s=0.4 * t_s[-1])

    def timed(func, *a, **k):
        begin = time.perf_counter()
        out = func(*a, **k)
        return out, time.perf_counter() - begin

    direct, direct_s = timed(dynamics.transient_direct, model, t_s, force_N, args.alpha, args.beta)
    (modal, _), modal_s = timed(dynamics.transient_modal, model, t_s, force_N, args.alpha, args.beta, args.modes)

    def peaks(response):
        u = (response.vectors @ response.coeffs).reshape(len(model.node_coords_mm), 3, -1)[..., 1:]
        strains = response.element_strains(model.strain_op)[:, 1:]
        vm = strain_stress.von_mises_MPa(strain_stress.stress_MPa(strains, model.E_MPa, model.nu))
        return np.linalg.norm(u, axis=1).max(), vm.max()

    (u_direct, vm_direct), post_s = timed(peaks, direct)
    u_modal, vm_modal = peaks(modal)

    with tempfile.TemporaryDirectory() as work:
        deck = Path(work) / "model.inp"
        write_fe_model_inp(deck, model, history, rayleigh_alpha_per_s=args.alpha, rayleigh_beta_s=args.beta)
        run = run_ccx(deck, threads=args.threads)
    _, u_ccx = nodal_history(run.blocks, n_nodes=len(model.node_coords_mm))
    _, s_ccx = element_history(run.blocks, len(model.E_MPa))
    u_peak_ccx = np.linalg.norm(u_ccx[:-1], axis=2).max()
    vm_peak_ccx = strain_stress.von_mises_MPa(ccx_to_fe_order(s_ccx[:-1].mean(axis=2))).max()

    ours_direct_s = build_s + direct_s + post_s
    ours_modal_s = build_s + modal_s + post_s
    print(
        f"mesh: {name}, {len(model.E_MPa)} C3D{args.order}, {len(model.node_coords_mm)} nodes, "
        f"{model.free.size} free DOF; {args.steps} steps of {args.dt:g} s; ccx threads {args.threads}"
    )
    print(
        f"ours: assembly {build_s:.2f} s, direct Newmark {direct_s:.2f} s "
        f"({1e3 * direct_s / args.steps:.2f} ms/step), modal ({args.modes} modes) {modal_s:.2f} s, "
        f"stresses at all steps {post_s:.2f} s"
    )
    print(f"ccx *DYNAMIC + *STATIC: {run.wall_s:.1f} s ({1e3 * run.wall_s / (args.steps + 1):.0f} ms/increment)")
    print(
        f"speed ratio ccx / ours: direct {run.wall_s / ours_direct_s:.1f}x, modal {run.wall_s / ours_modal_s:.1f}x "
        "(goal >= 10x)"
    )
    for label, u, vm in (("direct", u_direct, vm_direct), ("modal", u_modal, vm_modal)):
        print(
            f"peak |u| {label} {u:.6g} mm vs ccx {u_peak_ccx:.6g} mm ({100 * (u / u_peak_ccx - 1):+.2e} %); "
            f"peak von Mises {vm:.6g} MPa vs ccx {vm_peak_ccx:.6g} MPa ({100 * (vm / vm_peak_ccx - 1):+.2e} %)"
        )


if __name__ == "__main__":
    main()
