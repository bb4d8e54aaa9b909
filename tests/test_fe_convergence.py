"""Mesh convergence of the Table 3 figures (issue 4): three meshes of the same bowed tube.

The full transient Table 3 convergence run on the radius-sized tube is
``benchmarks/bench_fe.py --convergence``; the GRF pulse is quasi-static for the
bone (first mode ≫ 1 / pulse length, see test_fe_case.py), so the static
solution at the GRF peak is what converges here. The modulus varies smoothly
along the bone, so that every mesh samples the same material.
"""

from __future__ import annotations

import numpy as np
import pytest

from pipeline.fe import dynamics, geometry, statistics
from pipeline.fe.model import build_model
from pipeline.fe.strain_stress import equivalent_strain

ROBUST = {"statistic": "worst_volume", "volume_mm3": 1.0}


def peaks(size_mm: float) -> tuple[float, float, float]:
    """Robust σ_vM (MPa), robust ε_eq and raw σ_vM of a 30° GRF of 2400 N."""
    points, tets, axes = geometry.curved_tube(
        outer_radius_mm=8.0, inner_radius_mm=4.0, length_mm=120.0, bow_mm=5.0, size_mm=size_mm
    )
    n = len(tets)
    E_MPa = geometry.axial_modulus_MPa(points, tets, 120.0)
    model = build_model(
        points,
        tets,
        E_MPa,
        np.full(n, 0.3),
        np.full(n, 1500.0),
        axes,
        element_order=10,
        fixed_length_mm=8.0,
        load_length_mm=4.0,
        phi_arm_deg=30.0,
    )
    u = dynamics.static_unit_displacement(model) * 2400.0
    eq = equivalent_strain((model.strain_op @ u).reshape(-1, 6), model.nu)
    vm = eq * model.E_MPa
    eligible = model.robust_elements(end_margin_mm=5.0)
    return (
        statistics.robust_max(vm, model.volumes_mm3, eligible, ROBUST),
        statistics.robust_max(eq, model.volumes_mm3, eligible, ROBUST),
        float(vm.max()),
    )


@pytest.fixture(scope="module")
def three_meshes():
    return [peaks(size) for size in (3.0, 2.2, 1.7)]


def test_robust_table3_figures_change_at_most_5_percent_between_the_two_finest_meshes(three_meshes):
    _, fine, finest = three_meshes
    assert finest[0] == pytest.approx(fine[0], rel=0.05)
    assert finest[1] == pytest.approx(fine[1], rel=0.05)


def test_raw_maximum_keeps_growing_at_the_fixed_edge_singularity(three_meshes):
    coarse, fine, finest = three_meshes
    assert coarse[2] < fine[2] < finest[2]
    assert abs(finest[2] / fine[2] - 1.0) > abs(finest[0] / fine[0] - 1.0)
