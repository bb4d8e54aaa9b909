"""Our FE solver (pipeline.fe) against CalculiX on the same mesh, materials and loads.

Issue 4 asks for max |u| and max σ_vM within 1 % static and the transient
peak within 2 %. The model is exported with
:func:`pipeline.calculix.inp.write_fe_model_inp`, so ccx sees exactly our
nodes, cells, per-element materials, fixed nodes, nodal load vector and
resampled GRF. Like is compared with like: nodal displacements node by node
(midside nodes included); stresses per element as the volume average, which
for ccx is the mean over the integration points (one for C3D4; four equal-
weight points for C3D10, exact for the linear stress of a straight-sided
10-node tet) and for us Hooke's law on the element-mean strain.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_calculix import box_tets

from pipeline.calculix.results import ccx_to_fe_order, element_history, nodal_history, run_ccx
from pipeline.fe import dynamics, strain_stress
from pipeline.fe.export import write_fe_frequency_inp, write_fe_model_inp
from pipeline.fe.loads import load_history
from pipeline.fe.model import build_model

RAYLEIGH_ALPHA_PER_S, RAYLEIGH_BETA_S = 20.0, 2e-5
N_MODES = 4
#: (element order, cubes along, cubes across, time step s): ccx refactorises at
#: every increment, so the 10-node model is kept smaller to stay within seconds.
CASES = {4: (30, 3, 5e-5), 10: (16, 2, 1e-4)}


def grf_pulse() -> tuple[np.ndarray, np.ndarray]:
    """A 3 ms sine² GRF pulse peaking at 1500 N, sampled every 0.25 ms.

    Shorter than a fall's GRF so that it excites the bar's first bending
    modes (≈ 300–500 Hz) and the dynamic step is really tested.
    """
    t_s = np.linspace(0.0, 0.004, 17)
    return t_s, 1500.0 * np.sin(np.pi * np.clip(t_s / 0.003, 0.0, 1.0)) ** 2


def solved(order: int, tmp_path_factory):
    n_long, n_across, dt_s = CASES[order]
    length_mm, width_mm = 4.0 * n_long, 4.0 * n_across
    points, tets = box_tets(length_mm, width_mm, n_long, n_across)
    rng = np.random.default_rng(4)
    E_MPa = rng.uniform(600.0, 12000.0, len(tets))  # the paper's range, element by element
    density_kg_m3 = rng.uniform(1000.0, 1900.0, len(tets))
    axes = {
        "long_axis": [1.0, 0, 0],
        "second_axis": [0, 1.0, 0],
        "third_axis": [0, 0, 1.0],
        "proximal_point_mm": [0, 0, 0],
        "length_mm": length_mm,
    }
    model = build_model(
        points,
        tets,
        E_MPa,
        np.full(len(tets), 0.3),
        density_kg_m3,
        axes,
        element_order=order,
        fixed_length_mm=1.0,
        load_length_mm=1.0,
        phi_arm_deg=15.0,
    )
    history = load_history(*grf_pulse(), dt_s=dt_s, end_fraction_of_peak=0.2)
    deck = tmp_path_factory.mktemp(f"c3d{order}") / "model.inp"
    write_fe_model_inp(deck, model, history, rayleigh_alpha_per_s=RAYLEIGH_ALPHA_PER_S, rayleigh_beta_s=RAYLEIGH_BETA_S)
    write_fe_frequency_inp(deck.with_name("modes.inp"), model, N_MODES)
    run = run_ccx(deck)
    n_nodes, n_elements = len(model.node_coords_mm), len(model.E_MPa)
    _, u_ccx = nodal_history(run.blocks, n_nodes=n_nodes)
    _, s_ccx = element_history(run.blocks, n_elements)
    static = dynamics.static_unit_displacement(model) * history.peak_N
    direct = dynamics.transient_direct(model, history.t_s, history.force_N, RAYLEIGH_ALPHA_PER_S, RAYLEIGH_BETA_S)
    u_direct = (direct.vectors @ direct.coeffs).reshape(n_nodes, 3, -1)
    strains = direct.element_strains(model.strain_op)
    return {
        "order": order,
        "model": model,
        "u_static": model.nodal(static),
        "vm_static": strain_stress.von_mises_MPa(
            strain_stress.stress_MPa((model.strain_op @ static).reshape(-1, 6), model.E_MPa, model.nu)
        ),
        "u_dyn": np.moveaxis(u_direct[..., 1:], -1, 0),  # ccx prints increments 1..n, not the start
        "vm_dyn": strain_stress.von_mises_MPa(strain_stress.stress_MPa(strains, model.E_MPa, model.nu))[:, 1:].T,
        "history": history,
        "u_ccx_static": u_ccx[-1],
        "u_ccx_dyn": u_ccx[:-1],
        "vm_ccx_static": strain_stress.von_mises_MPa(ccx_to_fe_order(s_ccx[-1].mean(axis=1))),
        "vm_ccx_dyn": strain_stress.von_mises_MPa(ccx_to_fe_order(s_ccx[:-1].mean(axis=2))),
        "f_ccx_Hz": run_ccx(deck.with_name("modes.inp")).frequencies_Hz,
    }


@pytest.fixture(scope="module", params=[4, 10], ids=["C3D4", "C3D10"])
def case(request, tmp_path_factory):
    return solved(request.param, tmp_path_factory)


def relative(ours: np.ndarray, ccx: np.ndarray) -> float:
    return float(np.max(np.abs(ours - ccx)) / np.max(np.abs(ccx)))


def test_static_max_displacement_and_von_mises_within_1_percent(case):
    u_ours, u_ccx = np.linalg.norm(case["u_static"], axis=1), np.linalg.norm(case["u_ccx_static"], axis=1)
    assert u_ours.max() == pytest.approx(u_ccx.max(), rel=0.01)
    assert case["vm_static"].max() == pytest.approx(case["vm_ccx_static"].max(), rel=0.01)
    # node by node and element by element too: ccx prints 7 significant digits
    assert relative(case["u_static"], case["u_ccx_static"]) < 1e-5
    assert relative(case["vm_static"], case["vm_ccx_static"]) < 1e-5


def test_transient_peaks_within_2_percent_of_ccx_dynamic(case):
    peak_ours = np.linalg.norm(case["u_dyn"], axis=2).max()
    peak_ccx = np.linalg.norm(case["u_ccx_dyn"], axis=2).max()
    assert peak_ours == pytest.approx(peak_ccx, rel=0.02)
    assert case["vm_dyn"].max() == pytest.approx(case["vm_ccx_dyn"].max(), rel=0.02)
    assert relative(case["u_dyn"], case["u_ccx_dyn"]) < 1e-3
    # the response is dynamic (not a rescaled static solve), so the comparison means something
    static_peak = np.linalg.norm(case["u_static"], axis=1).max()
    assert abs(peak_ccx / static_peak - 1.0) > 0.02


def test_modal_fast_path_matches_ccx_dynamic_within_2_percent(case):
    model, history = case["model"], case["history"]
    modal, _ = dynamics.transient_modal(
        model, history.t_s, history.force_N, RAYLEIGH_ALPHA_PER_S, RAYLEIGH_BETA_S, n_modes=12
    )
    u_modal = (modal.vectors @ modal.coeffs).reshape(len(model.node_coords_mm), 3, -1)[..., 1:]
    peak_modal = np.linalg.norm(u_modal, axis=1).max()
    assert peak_modal == pytest.approx(np.linalg.norm(case["u_ccx_dyn"], axis=2).max(), rel=0.02)


def test_natural_frequencies_match_ccx_frequency_step(case):
    """C3D10: same K and consistent M, agreement to ccx's printed digits.

    C3D4: ccx's frequencies are 0.02–0.2 % higher, growing with the mode, as
    from a mass integrated at the centroid only (it lacks the element's own
    rotational inertia) where ours is the exactly integrated consistent mass;
    it is also why the C3D4 transient agrees to 5e-4 rather than 1e-6.
    """
    frequencies_Hz, _ = dynamics.natural_modes(case["model"], N_MODES)
    assert case["f_ccx_Hz"].size == N_MODES
    np.testing.assert_allclose(frequencies_Hz, case["f_ccx_Hz"], rtol=5e-3 if case["order"] == 4 else 1e-5)
    if case["order"] == 4:
        assert np.all(case["f_ccx_Hz"] > frequencies_Hz)


# ---- every load protocol's exported deck (issue 10) ----

#: The radius-like test bone is 120 mm long: the protocols' lengths scaled to it.
PROTOCOL_SETTINGS = {
    "element_order": 10,
    "load_plane": "second_axis",
    "fixed_length_mm": 4.0,
    "load_length_mm": 3.0,
    "radial_neck": {
        "search_pct": 15.0,
        "band_length_mm": 5.0,
        "offset_mm": 0.0,
        "profile_step_mm": 1.0,
        "smoothing_mm": 5.0,
    },
    "physiological": {
        "segment_length_mm": 40.0,
        "pot_depth_mm": 5.0,
        "scaphoid_fraction": 0.6,
        "articular_depth_mm": 10.0,
        "articular_max_angle_deg": 45.0,
        "lateral": "bow",
    },
}


@pytest.fixture(scope="module")
def radius_bone():
    from pipeline.fe import geometry

    points, tets, axes = geometry.radius_like(length_mm=120.0, bow_mm=4.0, size_mm=4.5)
    rng = np.random.default_rng(10)
    n = len(tets)
    return {
        "points_mm": points,
        "tets": tets,
        "E_MPa": rng.uniform(600.0, 12000.0, n),
        "nu": np.full(n, 0.3),
        "density_kg_m3": rng.uniform(1000.0, 1900.0, n),
    }, axes


@pytest.mark.parametrize("load_protocol", ["radial_neck", "physiological", "distal_articular"])
def test_every_protocols_exported_deck_runs_in_ccx_and_matches_our_static_solution(
    radius_bone, load_protocol, tmp_path
):
    from pipeline.fe.loads import LoadHistory
    from pipeline.fe.protocols import protocol_model

    arrays, axes = radius_bone
    model, _ = protocol_model(arrays, axes, PROTOCOL_SETTINGS, load_protocol, 20.0)
    # two dynamic increments only: the comparison is the static step at the peak force
    history = LoadHistory(
        t_s=np.array([0.0, 1e-4, 2e-4]), force_N=np.array([0.0, 750.0, 1500.0]), dt_s=1e-4, peak_N=1500.0, t_peak_s=2e-4
    )
    write_fe_model_inp(tmp_path / "model.inp", model, history)
    run = run_ccx(tmp_path / "model.inp")
    n_nodes, n_elements = len(model.node_coords_mm), len(model.E_MPa)
    _, u_ccx = nodal_history(run.blocks, n_nodes=n_nodes)
    _, s_ccx = element_history(run.blocks, n_elements)
    static = dynamics.static_unit_displacement(model) * history.peak_N
    vm = strain_stress.von_mises_MPa(
        strain_stress.stress_MPa((model.strain_op @ static).reshape(-1, 6), model.E_MPa, model.nu)
    )
    vm_ccx = strain_stress.von_mises_MPa(ccx_to_fe_order(s_ccx[-1].mean(axis=1)))
    assert relative(model.nodal(static), u_ccx[-1]) < 1e-5
    assert relative(vm, vm_ccx) < 1e-5
    assert np.linalg.norm(u_ccx[-1], axis=1).max() > 0.0
