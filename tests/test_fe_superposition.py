"""One solved model, every load case: superposition against per-case solves, the risk map's exact maxima."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pipeline.config import validate_config
from pipeline.fe import boundary, case, dynamics, loads, superposition
from pipeline.fe.risk_map import case_peaks, peak_over_time
from pipeline.fe.table3 import table_row

FE_SCHEMA = Path(__file__).resolve().parents[1] / "config/schemas/fe.schema.yaml"
AXES = {"long_axis": [0.0, 0.0, 1.0], "second_axis": [1.0, 0.0, 0.0], "third_axis": [0.0, 1.0, 0.0]}


def settings(**overrides):
    return validate_config(overrides, FE_SCHEMA)


def pulse(duration_s: float, peak_N: float):
    """A sin² GRF pulse from contact: 0.1 s is quasi-static for the tube, 4 ms excites its first modes."""
    t_s = np.linspace(0.0, duration_s, 400)
    return t_s, peak_N * np.sin(np.pi * t_s / duration_s) ** 2


@pytest.fixture(scope="module")
def solved(tube, tmp_path_factory):
    cfg = settings()
    unit = superposition.unit_responses(tube, cfg["n_modes"])
    path = tmp_path_factory.mktemp("solved") / "model.npz"
    superposition.save(path, tube, unit, tube.robust_elements(cfg["robust"]["end_margin_mm"]))
    return unit, superposition.load(path)


def per_case(tube, phi, history, cfg):
    """Today's reference: the model built for this direction, solved on its own."""
    model = tube.redirected(boundary.load_direction(AXES, phi, cfg["load_plane"]))
    u_unit, response, _ = dynamics.solve(model, history.t_s, history.force_N, cfg)
    return model, u_unit, response


@pytest.mark.parametrize("phi", [0.0, 15.0, 30.0, 72.0])
@pytest.mark.parametrize("duration_s", [0.1, 0.004])
def test_superposed_case_equals_a_per_case_solve(tube, solved, phi, duration_s):
    cfg = settings(dt_s=duration_s / 60)
    history = loads.load_history(*pulse(duration_s, 2000.0), cfg["dt_s"], cfg["end_fraction_of_peak"])
    model, u_ref, response_ref = per_case(tube, phi, history, cfg)
    u_unit, response = case.case_response(model, solved[0], history, cfg)
    assert np.max(np.abs(u_unit - u_ref)) <= 1e-9 * np.max(np.abs(u_ref))
    u_all, u_all_ref = response.vectors @ response.coeffs, response_ref.vectors @ response_ref.coeffs
    assert np.max(np.abs(u_all - u_all_ref)) <= 1e-9 * np.max(np.abs(u_all_ref))
    summary, history_table, _ = case.evaluate(model, u_unit, response, history, cfg)
    reference, reference_table, _ = case.evaluate(model, u_ref, response_ref, history, cfg)
    for key in ("value", "robust_value"):
        assert summary["von_mises"][key] == pytest.approx(reference["von_mises"][key], rel=1e-9)
        assert summary["equiv_strain"][key] == pytest.approx(reference["equiv_strain"][key], rel=1e-9)
    for key in ("strain_factor_of_risk", "failure_load_N", "max_displacement_mm"):
        assert summary[key] == pytest.approx(reference[key], rel=1e-9)
    np.testing.assert_allclose(history_table.to_numpy(), reference_table.to_numpy(), rtol=1e-9, atol=1e-12)
    labels = {"phi_arm_deg": phi, "load_protocol": "distal_articular", "grf_scenario": "v1.5_phi15"}
    row, reference_row = (
        table_row({**s, **labels, "natural_frequencies_Hz": solved[0].frequencies_Hz}, 2400.0)
        for s in (summary, reference)
    )
    assert row.keys() == reference_row.keys()
    for key, value in row.items():
        if isinstance(value, float):
            assert value == pytest.approx(reference_row[key], rel=1e-9, abs=1e-12), key
        else:
            assert value == reference_row[key], key


@pytest.mark.parametrize("statistic", [{}, {"statistic": "percentile", "percentile": 99.0}])
@pytest.mark.parametrize(("phi", "duration_s"), [(30.0, 0.1), (0.0, 0.004), (45.0, 0.004)])
def test_risk_map_maxima_equal_the_step_by_step_evaluation(tube, solved, statistic, phi, duration_s):
    cfg = settings(robust=statistic, dt_s=duration_s / 60)
    history = loads.load_history(*pulse(duration_s, 1500.0), cfg["dt_s"], cfg["end_fraction_of_peak"])
    model, u_unit, response = per_case(tube, phi, history, cfg)
    summary, _, _ = case.evaluate(model, u_unit, response, history, cfg)
    peaks = case_peaks(solved[1], model.direction, history, cfg)
    assert peaks["robust_equiv_strain"] == pytest.approx(summary["equiv_strain"]["robust_value"], rel=1e-12)
    assert peaks["robust_von_mises_MPa"] == pytest.approx(summary["von_mises"]["robust_value"], rel=1e-12)
    assert peaks["max_equiv_strain"] == pytest.approx(summary["equiv_strain"]["value"], rel=1e-12)
    assert peaks["strain_factor_of_risk"] == pytest.approx(summary["strain_factor_of_risk"], rel=1e-12)
    assert peaks["failure_load_N"] == pytest.approx(summary["failure_load_N"], rel=1e-12)
    assert peaks["max_displacement_mm"] == pytest.approx(summary["max_displacement_mm"], rel=1e-12)
    assert peaks["linear"] == summary["validity"]["linear"]
    if duration_s == 0.1:  # quasi-static: the bound leaves a handful of steps around the GRF peak
        assert peaks["steps_evaluated"] <= 0.25 * peaks["n_steps"]


def test_pruned_maximum_is_the_maximum_for_any_valid_bound():
    rng = np.random.default_rng(0)
    for _ in range(200):
        fields = rng.normal(size=(5, int(rng.integers(1, 40))))
        exact = fields.max(axis=0)
        bound = exact + rng.exponential(rng.choice([0.01, 1.0]), exact.size)
        value, step, evaluated = peak_over_time(lambda k, f=fields: f[:, k], lambda f: float(f.max()), bound, 3)
        assert value == exact.max() and step == int(np.argmax(exact)) and evaluated <= exact.size
