"""Side by side in one run (issue 12 item 4): our whole transient Table 3 against one CalculiX static solve and
against CalculiX ``*DYNAMIC``, on the same exported model and time steps.

    python benchmarks/bench_ccx.py                          # phantom radius (results/phantom), paper protocol
    python benchmarks/bench_ccx.py --protocol distal_articular --dynamic-steps 20
    python benchmarks/bench_ccx.py --bar 30 3               # synthetic 10-node bar, no results/ needed
    python benchmarks/bench_ccx.py --per-case --outputs     # also: one case per φ as the workflow runs them, files

Ours, "Table 3": read the mesh, build the model of the protocol once, solve every φ_arm of the config together
(one factorisation or preconditioner, one set of modes, :func:`pipeline.fe.dynamics.solve_load_cases`), then
the stresses, strains and Table 3 statistics of every element at every step of every case (``case.evaluate``).
ccx static: the ``*STATIC`` step of our exported deck alone (peak GRF, first φ), which prints U and S of every
node and integration point. ccx ``*DYNAMIC``: the exported deck (``*DYNAMIC, DIRECT, ALPHA=0`` over the same
increments, then ``*STATIC``) on the first ``--dynamic-steps`` increments; ccx refactorises at every increment,
so its time per increment is extrapolated to the full history. Issue 12's goal: Table 3 ≤ 1.5 × ccx static.
Both programs run on the same two cores (ccx with ``--threads``, default 1: with other jobs on the machine its
2-thread run was slower); timings taken while other jobs use them are pessimistic for both.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import bench_fe
import numpy as np
import skfem
import yaml

from pipeline.calculix.results import ccx_to_fe_order, element_history, nodal_history, run_ccx
from pipeline.config import validate_config
from pipeline.fe import boundary, case, dynamics, loads, protocols, strain_stress
from pipeline.fe.export import write_fe_model_inp
from pipeline.fe.loads import LoadHistory
from pipeline.fe.model import build_model, read_axes, read_mesh
from pipeline.tetra import tet_volumes_mm3

RESULTS = Path("results/phantom")


def bar_arrays(n_long: int, n_across: int) -> tuple[dict, dict]:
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
    arrays = {
        "points_mm": points,
        "tets": tets,
        "E_MPa": rng.uniform(600, 12000, len(tets)),
        "nu": np.full(len(tets), 0.3),
        "density_kg_m3": rng.uniform(1000, 1900, len(tets)),
    }
    return arrays, axes


def fe_settings() -> dict:
    with open("config/config.yaml") as f:
        return validate_config(yaml.safe_load(f))["fe"]


def load_history(settings: dict, bar: bool) -> LoadHistory:
    grf = Path("results/fall") / settings["paper_scenario"] / "grf.csv"
    if not bar and grf.is_file():
        t_s, force_N = loads.read_grf(grf)
    else:  # the fall-like pulse of bench_fe.py
        t_s = np.arange(0.0, 0.3, 1e-4)
        force_N = 2400.0 * np.sin(np.pi * np.clip(t_s / 0.146, 0.0, 1.0)) ** 2
    return loads.load_history(t_s, force_N, settings["dt_s"], settings["end_fraction_of_peak"])


def build(args, settings: dict, phi_arm_deg: float):
    """(model, arrays) for one φ: the bar, or the protocol's model of the phantom radius read from its files."""
    if args.bar:
        arrays, axes = bar_arrays(*args.bar)
        model = build_model(
            **arrays, axes=axes, element_order=10, fixed_length_mm=1.0, load_length_mm=1.0, phi_arm_deg=phi_arm_deg
        )
        return model, axes
    arrays = read_mesh(RESULTS / "mesh/radius.vtu")
    axes = read_axes(RESULTS / "mesh/bone_axes.json")
    model, _ = protocols.protocol_model(arrays, axes, settings, args.protocol, phi_arm_deg)
    return model, axes


def table3_shared(args, settings: dict, history: LoadHistory) -> tuple[float, list[dict], dict]:
    """Our whole Table 3: one model, every φ solved together, every case evaluated. Returns (s, summaries, parts)."""
    start = time.perf_counter()
    phis = settings["phi_arm_deg"]
    model, axes = build(args, settings, phis[0])
    built = time.perf_counter()
    models = [model] + [
        model.redirected(boundary.load_direction(axes, phi, settings["load_plane"])) for phi in phis[1:]
    ]
    solved_cases = dynamics.solve_load_cases(models, history.t_s, history.force_N, settings)
    solved = time.perf_counter()
    summaries = [case.evaluate(m, u, r, history, settings)[0] for m, (u, r, _) in zip(models, solved_cases)]
    done = time.perf_counter()
    parts = {"build": built - start, "solve": solved - built, "evaluate": done - solved, **dynamics.PHASE_TIMES}
    return done - start, summaries, {"models": models, "solved": solved_cases, **parts}


def table3_per_case(args, settings: dict, history: LoadHistory, outputs: bool) -> float:
    """One case per φ as the ``fe_case`` rule runs them (each builds and solves its own model), in sequence."""
    start = time.perf_counter()
    for phi in settings["phi_arm_deg"]:
        model, _ = build(args, settings, phi)
        u, response, _ = dynamics.solve(model, history.t_s, history.force_N, settings)
        summary, _, strains = case.evaluate(model, u, response, history, settings)
        if outputs:
            with tempfile.TemporaryDirectory() as work:
                bench_fe.write_case_outputs(model, u, response, summary, strains, history, settings, Path(work))
    return time.perf_counter() - start


def static_only(deck: str) -> str:
    """The deck without its ``*DYNAMIC`` step (the ``*STATIC`` step at the peak GRF remains)."""
    begin = deck.index("*STEP, INC=")
    end = deck.index("*END STEP", begin) + len("*END STEP\n")
    return deck[:begin] + deck[end:]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--protocol", default=protocols.PAPER_LITERAL, choices=protocols.LOAD_PROTOCOLS)
    parser.add_argument("--bar", type=int, nargs=2, metavar=("LONG", "ACROSS"), help="synthetic bar of cubes")
    parser.add_argument("--dynamic-steps", type=int, default=10, help="ccx *DYNAMIC increments actually run")
    parser.add_argument("--threads", type=int, default=1, help="ccx threads")
    parser.add_argument("--per-case", action="store_true", help="also time one case per φ as the workflow runs")
    parser.add_argument("--outputs", action="store_true", help="with --per-case: also write each case's files")
    args = parser.parse_args()
    settings = fe_settings()
    history = load_history(settings, bool(args.bar))
    n_steps = history.t_s.size - 1
    print(f"load average at start: {os.getloadavg()[0]:.1f} (2 cores; timings under load are pessimistic)")

    ours_s, summaries, parts = table3_shared(args, settings, history)
    model = parts["models"][0]
    name = f"bar {args.bar}" if args.bar else f"{RESULTS}/mesh/radius.vtu, protocol {args.protocol}"
    print(
        f"mesh: {name}, {model.E_MPa.size} C3D10, {model.basis.N // 3} nodes, {model.free.size} free DOFs; "
        f"{n_steps} steps of {history.dt_s:g} s; φ_arm {settings['phi_arm_deg']}"
    )
    print(
        f"ours, whole transient Table 3 ({len(summaries)} cases): {ours_s:.1f} s = build {parts['build']:.1f} s "
        f"+ solve {parts['solve']:.1f} s (set-up {parts['system']:.1f}, static {parts['static']:.2f}, modes "
        f"{parts['modes']:.1f}, Newmark {parts['newmark']:.2f}) + stresses/strains/statistics {parts['evaluate']:.1f} s"
    )
    for s, phi in zip(summaries, settings["phi_arm_deg"]):
        vm = s["von_mises"]
        robust = "–" if vm["robust_value"] is None else f"{vm['robust_value']:.2f}"
        print(f"  φ {phi:>4g}: max σvM {vm['value']:.2f} MPa at {vm['t_s']:.4f} s, robust {robust} MPa")
    if args.per_case:
        per_case_s = table3_per_case(args, settings, history, args.outputs)
        print(
            f"ours, one case per φ in sequence (as the fe_case rule{', with its files' if args.outputs else ''}): "
            f"{per_case_s:.1f} s"
        )

    u_unit, response, _ = parts["solved"][0]
    with tempfile.TemporaryDirectory() as work:
        full = Path(work) / "model.inp"
        rayleigh = {f"rayleigh_{k}": v for k, v in settings["rayleigh"].items()}
        write_fe_model_inp(full, model, history, **rayleigh)
        static_deck = Path(work) / "static.inp"
        static_deck.write_text(static_only(full.read_text()))
        k = min(args.dynamic_steps, n_steps)
        short = LoadHistory(history.t_s[: k + 1], history.force_N[: k + 1], history.dt_s, history.peak_N, 0.0)
        dynamic_deck = Path(work) / "dynamic.inp"
        write_fe_model_inp(dynamic_deck, model, short, **rayleigh)
        static_run = run_ccx(static_deck, threads=args.threads)
        dynamic_run = run_ccx(dynamic_deck, threads=args.threads)
    per_increment_s = (dynamic_run.wall_s - static_run.wall_s) / k
    dynamic_full_s = static_run.wall_s + per_increment_s * n_steps
    print(f"ccx *STATIC (threads {args.threads}): {static_run.wall_s:.1f} s")
    print(
        f"ccx *DYNAMIC: {k} increments + *STATIC in {dynamic_run.wall_s:.1f} s → {per_increment_s:.2f} s/increment, "
        f"≈ {dynamic_full_s:.0f} s for the {n_steps} increments of one case, "
        f"≈ {len(summaries) * dynamic_full_s:.0f} s for the {len(summaries)} cases of Table 3"
    )
    print(
        f"ratio ours (whole Table 3) / ccx static: {ours_s / static_run.wall_s:.2f} (goal ≤ 1.5); "
        f"ccx *DYNAMIC (Table 3) / ours: {len(summaries) * dynamic_full_s / ours_s:.0f}×"
    )

    n_nodes = model.basis.N // 3
    peak_u = summaries[0]["peak_grf_N"] * u_unit
    _, u_static_ccx = nodal_history(static_run.blocks, n_nodes=n_nodes)
    _, s_static_ccx = element_history(static_run.blocks, model.E_MPa.size)
    vm_ours = strain_stress.von_mises_MPa(
        strain_stress.stress_MPa((model.strain_op @ peak_u).reshape(-1, 6), model.E_MPa, model.nu)
    )
    vm_ccx = strain_stress.von_mises_MPa(ccx_to_fe_order(s_static_ccx[-1].mean(axis=1)))
    u_ours = np.linalg.norm(model.nodal(peak_u), axis=1)
    u_ccx = np.linalg.norm(u_static_ccx[-1], axis=1)
    print(
        f"static: max |u| ours {u_ours.max():.6g} vs ccx {u_ccx.max():.6g} mm "
        f"({100 * (u_ours.max() / u_ccx.max() - 1):+.1e} %), max σvM {vm_ours.max():.6g} vs {vm_ccx.max():.6g} MPa "
        f"({100 * (vm_ours.max() / vm_ccx.max() - 1):+.1e} %); element by element "
        f"{np.abs(vm_ours - vm_ccx).max() / vm_ccx.max():.1e} of the max"
    )
    _, u_dynamic_ccx = nodal_history(dynamic_run.blocks, n_nodes=n_nodes)
    u_dyn_ours = np.stack([model.nodal(response.displacement_mm(j)) for j in range(1, k + 1)])
    difference = np.abs(u_dyn_ours - u_dynamic_ccx[:-1]).max() / np.abs(u_dynamic_ccx[:-1]).max()
    print(
        f"*DYNAMIC, first {k} increments: nodal displacements ours (modal) vs ccx differ by {difference:.1e} of the max"
    )


if __name__ == "__main__":
    main()
