"""The FE model against closed-form mechanics (issue 4, "Verification").

Every reference is analytical: a linear displacement field (patch test),
σ = F/A in a compressed cylinder, Timoshenko's cantilever deflection, and the
step response of an undamped fixed–free bar (peak 2× static, period 4L/c).
"""

from __future__ import annotations

import numpy as np
import pytest
from skfem import condense, solve

from pipeline.fe import dynamics, elasticity, geometry, strain_stress
from pipeline.fe.model import build_model

E_MPA, NU, RHO_KG_M3 = 10_000.0, 0.3, 1800.0


def uniform(points, tets, axes, **kwargs):
    n = len(tets)
    return build_model(points, tets, np.full(n, E_MPA), np.full(n, NU), np.full(n, RHO_KG_M3), axes, **kwargs)


@pytest.mark.parametrize("order", [4, 10])
def test_patch_test_reproduces_a_linear_field_to_round_off(order):
    points, tets, axes = geometry.box((1.0, 1.0, 1.0), 0.4)
    mesh_model = uniform(
        points, tets, axes, element_order=order, fixed_length_mm=0.1, load_length_mm=0.1, phi_arm_deg=0.0
    )
    basis = mesh_model.basis
    gradient = np.array([[1.0, 2.0, -0.5], [0.3, -1.0, 0.7], [0.2, 0.4, 1.5]]) * 1e-3
    offset_mm = np.array([0.1, -0.2, 0.05])
    component = np.arange(basis.N) % 3
    exact = (gradient @ basis.doflocs)[component, np.arange(basis.N)] + offset_mm[component]
    K = elasticity.stiffness_matrix(basis, mesh_model.E_MPa, mesh_model.nu)
    boundary = basis.get_dofs().all()
    u = solve(*condense(K, np.zeros(basis.N), x=exact.copy(), D=boundary))
    assert np.abs(u - exact).max() < 1e-12
    strain = (mesh_model.strain_op @ u).reshape(-1, 6)
    sym = 0.5 * (gradient + gradient.T)
    expected = np.array([sym[0, 0], sym[1, 1], sym[2, 2], sym[1, 2], sym[0, 2], sym[0, 1]])
    assert np.abs(strain - expected).max() < 1e-12


def test_axial_compression_of_a_cylinder_gives_f_over_a_within_1_percent():
    length_mm, force_N = 60.0, 1000.0
    points, tets, axes = geometry.cylinder(6.0, length_mm, 2.0)
    model = uniform(points, tets, axes, element_order=10, fixed_length_mm=1e-6, load_length_mm=1e-6, phi_arm_deg=0.0)
    u = dynamics.static_unit_displacement(model) * force_N
    sigma = strain_stress.stress_MPa((model.strain_op @ u).reshape(-1, 6), model.E_MPa, model.nu)
    middle = (model.axial_mm > 0.3 * length_mm) & (model.axial_mm < 0.7 * length_mm)
    area_mm2 = model.volumes_mm3.sum() / length_mm  # the mesh's own (polygonal) cross-section
    sigma_zz = np.average(sigma[middle, 2], weights=model.volumes_mm3[middle])
    assert sigma_zz == pytest.approx(-force_N / area_mm2, rel=0.01)
    assert np.abs(sigma[middle, 2] / sigma_zz - 1.0).max() < 0.01  # uniform, not only on average
    vm = strain_stress.von_mises_MPa(sigma[middle])
    assert np.average(vm, weights=model.volumes_mm3[middle]) == pytest.approx(force_N / area_mm2, rel=0.01)


def cantilever_tip_mm(order: int) -> tuple[float, float]:
    """Tip deflection of a 10 × 10 × 100 mm cantilever under 100 N, and Timoshenko's value."""
    side_mm, length_mm, force_N = 10.0, 100.0, 100.0
    points, tets, axes = geometry.box((side_mm, side_mm, length_mm), 2.5)
    model = uniform(
        points, tets, axes, element_order=order, fixed_length_mm=1e-6, load_length_mm=1e-6, phi_arm_deg=90.0
    )
    u = model.nodal(dynamics.static_unit_displacement(model) * force_N)
    tip = model.node_coords_mm[:, 2] > length_mm - 1e-6
    inertia_mm4 = side_mm**4 / 12.0
    shear_MPa = E_MPA / (2.0 * (1.0 + NU))
    kappa = 10.0 * (1.0 + NU) / (12.0 + 11.0 * NU)
    timoshenko = force_N * length_mm**3 / (3.0 * E_MPA * inertia_mm4) + force_N * length_mm / (
        kappa * shear_MPa * side_mm**2
    )
    return float(-u[tip, 0].mean()), timoshenko


def test_cantilever_tip_deflection_within_2_percent_of_timoshenko_with_10_node_tets():
    tip, reference = cantilever_tip_mm(10)
    assert tip == pytest.approx(reference, rel=0.02)


def test_4_node_tets_are_too_stiff_in_bending_at_this_mesh_size():
    # docs/fe.md: 17 % too stiff with 3.6k tets, the reason 10-node tets are the default
    tip, reference = cantilever_tip_mm(4)
    assert 0.75 < tip / reference < 0.9


def test_suddenly_applied_load_on_undamped_bar_peaks_at_twice_static_and_rings_at_first_axial_frequency():
    length_mm, force_N = 100.0, 1000.0
    points, tets, axes = geometry.cylinder(5.0, length_mm, 2.5)
    model = uniform(points, tets, axes, element_order=10, fixed_length_mm=1e-6, load_length_mm=1e-6, phi_arm_deg=0.0)
    wave_speed_mm_s = np.sqrt(E_MPA / (RHO_KG_M3 * 1e-12))
    period_s = 4.0 * length_mm / wave_speed_mm_s  # fixed–free bar: f1 = c / 4L
    dt_s = period_s / 100.0
    t_s = dt_s * np.arange(251)
    response = dynamics.transient_direct(model, t_s, np.full(t_s.size, force_N), 0.0, 0.0)
    tip = np.repeat(model.node_coords_mm[:, 2] > length_mm - 1e-6, 3)
    tip[0::3] = tip[1::3] = False  # axial (z) DOFs only
    u_tip = -(response.vectors[tip] @ response.coeffs).mean(axis=0)
    u_static = -(dynamics.static_unit_displacement(model)[tip] * force_N).mean()
    assert u_tip.max() / u_static == pytest.approx(2.0, rel=0.025)
    offset = u_tip - u_static
    s = np.flatnonzero(np.diff(np.sign(offset)) != 0)
    crossings = t_s[s] - offset[s] * dt_s / (offset[s + 1] - offset[s])
    assert 2.0 * np.mean(np.diff(crossings)) == pytest.approx(period_s, rel=0.02)
    assert len(crossings) >= 4
