"""Transient analysis: the modal fast path against direct Newmark, natural frequencies against theory."""

from __future__ import annotations

import numpy as np
import pytest

from pipeline.fe import dynamics, geometry
from pipeline.fe.model import build_model

RAYLEIGH_ALPHA_PER_S, RAYLEIGH_BETA_S = 20.0, 1e-5


def pulse(first_period_s: float):
    """A sine² pulse one first-mode period long: short enough to ring the bone, unlike a fall's GRF."""
    duration_s = first_period_s
    t_s = np.arange(0.0, 2.0 * duration_s, duration_s / 60.0)
    return t_s, 2400.0 * np.sin(np.pi * np.clip(t_s / duration_s, 0.0, 1.0)) ** 2


def peak_displacement_mm(model, response):
    return max(np.abs(model.nodal(response.displacement_mm(k))).max() for k in range(response.t_s.size))


def test_modal_fast_path_matches_direct_newmark_within_half_a_percent_at_the_peak(tube):
    frequencies_Hz, _ = dynamics.natural_modes(tube, 1)
    t_s, force_N = pulse(1.0 / frequencies_Hz[0])
    direct = dynamics.transient_direct(tube, t_s, force_N, RAYLEIGH_ALPHA_PER_S, RAYLEIGH_BETA_S)
    modal, _ = dynamics.transient_modal(tube, t_s, force_N, RAYLEIGH_ALPHA_PER_S, RAYLEIGH_BETA_S, n_modes=12)
    u_direct, u_modal = peak_displacement_mm(tube, direct), peak_displacement_mm(tube, modal)
    assert u_modal == pytest.approx(u_direct, rel=0.005)
    strain_direct = direct.element_strains(tube.strain_op)
    strain_modal = modal.element_strains(tube.strain_op)
    peak_step = int(np.argmax(np.abs(strain_direct).max(axis=(0, 2))))
    assert np.abs(strain_modal[:, peak_step]).max() == pytest.approx(
        np.abs(strain_direct[:, peak_step]).max(), rel=0.005
    )
    # the pulse really is dynamic, so agreement is not just two quasi-static answers
    static_mm = np.abs(tube.nodal(dynamics.static_unit_displacement(tube) * force_N.max())).max()
    assert abs(u_direct / static_mm - 1.0) > 0.05


def test_static_correction_is_what_makes_few_modes_enough(tube):
    frequencies_Hz, _ = dynamics.natural_modes(tube, 1)
    t_s, force_N = pulse(1.0 / frequencies_Hz[0])
    direct = dynamics.transient_direct(tube, t_s, force_N, 0.0, 0.0)
    modal, frequencies_Hz = dynamics.transient_modal(tube, t_s, force_N, 0.0, 0.0, n_modes=2)
    modes = modal.vectors[:, 1:]
    quasi_static = np.outer((modes.T @ tube.load_unit_N) / (2.0 * np.pi * frequencies_Hz) ** 2, force_N)
    plain = dynamics.Response(t_s=t_s, vectors=modes, coeffs=modal.coeffs[1:] + quasi_static)
    u_direct = peak_displacement_mm(tube, direct)
    assert peak_displacement_mm(tube, modal) == pytest.approx(u_direct, rel=0.01)
    assert abs(peak_displacement_mm(tube, plain) / u_direct - 1.0) > 0.01


def test_first_bending_frequency_of_a_cantilevered_cylinder_matches_euler_bernoulli():
    radius_mm, length_mm, E_MPa, rho_kg_m3 = 5.0, 150.0, 10_000.0, 1800.0
    points, tets, axes = geometry.cylinder(radius_mm, length_mm, 2.5)
    n = len(tets)
    model = build_model(
        points,
        tets,
        np.full(n, E_MPa),
        np.full(n, 0.3),
        np.full(n, rho_kg_m3),
        axes,
        element_order=10,
        fixed_length_mm=1e-6,
        load_length_mm=1e-6,
        phi_arm_deg=0.0,
    )
    frequencies_Hz, _ = dynamics.natural_modes(model, 2)
    area_mm2 = model.volumes_mm3.sum() / length_mm
    inertia_mm4 = area_mm2**2 / (4.0 * np.pi)  # the polygonal section's I, from its area
    beta_l = 1.8751040687
    expected_Hz = (
        beta_l**2 / (2.0 * np.pi * length_mm**2) * np.sqrt(E_MPa * inertia_mm4 / (rho_kg_m3 * 1e-12 * area_mm2))
    )
    assert frequencies_Hz[0] == pytest.approx(expected_Hz, rel=0.02)
    assert frequencies_Hz[1] == pytest.approx(frequencies_Hz[0], rel=0.01)  # the two bending planes
