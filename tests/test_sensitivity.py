"""Sensitivity study: Sobol' indices against the Ishigami function's analytic values, the fracture
probability against closed forms, the superposed FE response against direct static solutions, and the
sampled falls against the fall stage."""

from __future__ import annotations

import json
import math

import meshio
import numpy as np
import pandas as pd
import pytest

from pipeline.config import ConfigError, validate_config
from pipeline.fall.model import Solver
from pipeline.fall.scenarios import fall_config, scenarios_from_config
from pipeline.fall.simulation import run_scenario
from pipeline.fe import dynamics, geometry, protocols, statistics
from pipeline.fe.strain_stress import equivalent_strain
from pipeline.sensitivity import fall_response, fe_response, sobol, study

ISHIGAMI_A, ISHIGAMI_B = 7.0, 0.1


def ishigami(x):
    return np.sin(x[:, 0]) + ISHIGAMI_A * np.sin(x[:, 1]) ** 2 + ISHIGAMI_B * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_indices():
    """Closed form (Ishigami & Homma 1990; Sobol' & Levitan 1999) for x_i ~ U(−π, π)."""
    a, b, pi4, pi8 = ISHIGAMI_A, ISHIGAMI_B, math.pi**4, math.pi**8
    v1 = 0.5 * (1 + b * pi4 / 5) ** 2
    v2 = a**2 / 8
    v13 = b**2 * pi8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    return np.array([v1, v2, 0.0]) / v, np.array([v1 + v13, v2, v13]) / v


ISHIGAMI_PROBLEM = sobol.problem({f"x{i}": (-math.pi, math.pi) for i in (1, 2, 3)})


@pytest.fixture(scope="module")
def ishigami_table():
    x = sobol.design(ISHIGAMI_PROBLEM, 8192, seed=3)
    return sobol.indices(ISHIGAMI_PROBLEM, ishigami(x), "y", [2048, 4096, 8192], 300, 0.95, seed=3)


def test_ishigami_indices_match_the_analytic_values(ishigami_table):
    s1, st = ishigami_indices()
    assert s1 == pytest.approx([0.3139, 0.4424, 0.0], abs=1e-4)  # the published values
    assert st == pytest.approx([0.5576, 0.4424, 0.2437], abs=1e-4)
    final = ishigami_table[ishigami_table["base_samples"] == 8192]
    assert final["S1"].to_numpy() == pytest.approx(s1, abs=0.02)
    assert final["ST"].to_numpy() == pytest.approx(st, abs=0.02)
    # the bootstrap half-widths are honest: the truth within 3 of them, and they are small
    assert np.all(np.abs(final["S1"].to_numpy() - s1) < 3 * final["S1_conf"].to_numpy() + 1e-3)
    assert np.all(np.abs(final["ST"].to_numpy() - st) < 3 * final["ST_conf"].to_numpy() + 1e-3)
    assert final["S1_conf"].max() < 0.05


def test_doubling_the_samples_shrinks_the_error(ishigami_table):
    s1, st = ishigami_indices()
    error = {
        n: np.abs(group["ST"].to_numpy() - st).max() + np.abs(group["S1"].to_numpy() - s1).max()
        for n, group in ishigami_table.groupby("base_samples")
    }
    assert error[8192] < error[2048]
    conv = sobol.convergence(ishigami_table)
    assert list(conv["to_base_samples"]) == [4096, 8192]
    assert conv["max_change_ST"].iloc[-1] < 0.03


def test_a_prefix_of_the_design_is_the_smaller_design():
    """What makes N/4, N/2, N indices free: the first n (D + 2) rows of a design of N are the design of n."""
    big = sobol.design(ISHIGAMI_PROBLEM, 256, seed=5)
    small = sobol.design(ISHIGAMI_PROBLEM, 64, seed=5)
    np.testing.assert_array_equal(big[: len(small)], small)


def test_design_and_ranges_are_checked():
    with pytest.raises(ValueError, match="power of 2"):
        sobol.design(ISHIGAMI_PROBLEM, 100, seed=0)
    with pytest.raises(ValueError, match="config key sensitivity.inputs.v0_m_s: low 3 must be below high 1"):
        sobol.problem({"v0_m_s": (3.0, 1.0)})
    with pytest.raises(ConfigError, match="config key sensitivity.inputs.mass_kg"):
        validate_config({"sensitivity": {"inputs": {"mass_kg": [50.0]}}})


def test_clopper_pearson_interval_closed_forms():
    # k = 0 and k = n: the one-sided ends are (α/2)^(1/n)
    none = sobol.exceedance_probability(np.zeros(10), 1.0, 0.95)
    assert none["ci_low"] == 0.0 and none["ci_high"] == pytest.approx(1 - 0.025 ** (1 / 10))
    every = sobol.exceedance_probability(np.ones(10), 1.0, 0.95)
    assert every["ci_high"] == 1.0 and every["ci_low"] == pytest.approx(0.025 ** (1 / 10))
    # n = 2, k = 1: Beta(1, 2) has CDF 1 − (1 − x)², so the ends are 1 − sqrt(1 − α/2) and its mirror
    half = sobol.exceedance_probability(np.array([0.0, 2.0]), 1.0, 0.95)
    assert half["ci_low"] == pytest.approx(1 - math.sqrt(0.975)) and half["ci_high"] == pytest.approx(math.sqrt(0.975))


def test_probability_of_a_sum_of_uniforms():
    """P(X1 + X2 ≥ 1.5) = 1/8 for independent U(0, 1)."""
    prob = sobol.problem({"x1": (0.0, 1.0), "x2": (0.0, 1.0)})
    x = sobol.uniform_samples(prob, 20000, seed=11)
    p = sobol.exceedance_probability(x.sum(axis=1), 1.5, 0.99)
    assert p["ci_low"] < 0.125 < p["ci_high"]
    assert abs(p["probability"] - 0.125) < 4 * p["standard_error"]
    assert p["ci_high"] - p["ci_low"] == pytest.approx(2 * 2.5758 * math.sqrt(0.125 * 0.875 / 20000), rel=0.05)


def test_fracture_probability_with_a_closed_form():
    """A bone whose strain does not depend on the direction (A = B, C = 0): SFR = F a / ((1 + ν) s ε_y), so
    with s ~ U(0.8, 1.2) and F fixed P(SFR ≥ 1) = (c − 0.8) / 0.4 with c = F a / ((1 + ν) ε_y)."""
    n = 50
    a = 1.3e-6  # strain per N
    response = fe_response.UnitResponse(
        quadratic=np.column_stack([np.full(n, a**2), np.zeros(n), np.full(n, a**2)]),
        nu=np.full(n, 0.3),
        volumes_mm3=np.linspace(1.0, 2.0, n),
        info={},
    )
    force, yield_strain = 7700.0, 0.007
    c = force * a / (1.3 * yield_strain)
    prob = sobol.problem({"phi_arm_deg": (0.0, 30.0), "modulus_scale": (0.8, 1.2)})
    x = sobol.uniform_samples(prob, 40000, seed=2)
    sfr = fe_response.strain_factor_of_risk(response, np.full(len(x), force), x[:, 0], x[:, 1], 0.02, yield_strain)
    np.testing.assert_allclose(sfr, c / x[:, 1], rtol=1e-12)
    p = sobol.exceedance_probability(sfr, 1.0, 0.99)
    exact = (c - 0.8) / 0.4
    assert 0.2 < exact < 0.8
    assert p["ci_low"] < exact < p["ci_high"]


def test_row_wise_weighted_quantiles_equal_the_fe_stage_ones():
    rng = np.random.default_rng(4)
    weights = rng.uniform(0.2, 5.0, 3000)
    values = rng.lognormal(size=(9, 3000))
    values[0, :100] = values[0, 100]  # ties
    for q in (0.0, 0.5, 0.98, 1.0):
        expected = [statistics.weighted_quantile(row, weights, q) for row in values]
        np.testing.assert_array_equal(fe_response.weighted_quantiles(values, weights, q), expected)


PROTOCOLS = ("radial_neck", "physiological", "distal_articular")


@pytest.fixture(scope="module")
def bone(tmp_path_factory):
    """A radius-like bone (head, neck, bowed shaft, distal flare): every load protocol finds its sites."""
    points, tets, axes = geometry.radius_like(size_mm=6.0)
    n = len(tets)
    arrays = {
        "points_mm": points,
        "tets": tets,
        "E_MPa": geometry.axial_modulus_MPa(points, tets, axes["length_mm"]),
        "nu": np.full(n, 0.3),
        "density_kg_m3": np.full(n, 1500.0),
    }
    root = tmp_path_factory.mktemp("sensitivity_bone")
    cell_data = {k: [arrays[k]] for k in ("E_MPa", "nu", "density_kg_m3")}
    meshio.write(root / "radius.vtu", meshio.Mesh(points, [("tetra", tets)], cell_data=cell_data))
    (root / "bone_axes.json").write_text(json.dumps(axes))
    fe = validate_config({}, "config/schemas/fe.schema.yaml")
    responses = {
        protocol: fe_response.unit_response(
            fe_response.unit_model(arrays, axes, fe, protocol), axes, fe["load_plane"], fe["robust"]["end_margin_mm"]
        )
        for protocol in PROTOCOLS
    }
    return {"root": root, "arrays": arrays, "axes": axes, "fe": fe, "responses": responses}


@pytest.mark.parametrize("protocol", PROTOCOLS)
@pytest.mark.parametrize("phi, scale", [(0.0, 1.0), (20.0, 1.25)])
def test_superposition_equals_a_direct_static_solution(bone, protocol, phi, scale):
    """ε_eq, the strain factor of risk, the largest displacement and the robust strain of F at φ on E·s:
    two unit solutions against one direct solve of the FE stage's model of that protocol."""
    fe, arrays, force = bone["fe"], dict(bone["arrays"]), 2300.0
    arrays["E_MPa"] = arrays["E_MPa"] * scale
    model, _ = protocols.protocol_model(arrays, bone["axes"], fe, protocol, phi)
    u = force * dynamics.static_unit_displacement(model)
    direct_eq = equivalent_strain((model.strain_op @ u).reshape(-1, 6), model.nu)
    response = bone["responses"][protocol]
    superposed_eq = force / scale * response.equivalent_strain([phi])[0]
    np.testing.assert_allclose(superposed_eq, direct_eq, rtol=1e-6, atol=1e-9 * direct_eq.max())
    fracture = fe["fracture"]
    direct_sfr = (
        statistics.weighted_quantile(direct_eq, model.volumes_mm3, 1 - fracture["critical_volume_fraction"])
        / fracture["yield_strains"][0]
    )
    sfr = fe_response.strain_factor_of_risk(
        response, [force], [phi], [scale], fracture["critical_volume_fraction"], fracture["yield_strains"][0]
    )
    assert sfr[0] == pytest.approx(direct_sfr, rel=1e-6)
    checked = fe_response.linear_range(response, [force], [phi], [scale], fe["robust"], fe["validity"])
    assert checked["max_displacement_mm"][0] == pytest.approx(np.linalg.norm(model.nodal(u), axis=1).max(), rel=1e-6)
    eligible = model.robust_elements(fe["robust"]["end_margin_mm"])
    direct_strain = (
        statistics.robust_max(direct_eq, model.volumes_mm3, eligible, fe["robust"])
        if eligible.any()
        else direct_eq.max()
    )
    assert checked["checked_strain"][0] == pytest.approx(direct_strain, rel=1e-6)


SETTINGS = fall_response.FallSettings("female", 5.0, 9.81, "paper", Solver("DOP853", 1e-9, 1e-11), 3.0, 0.3, 1e-7)


@pytest.mark.parametrize("v0, phi, height, mass", [(1.5, 15.0, 1.60, 55.0), (3.0, 30.0, 1.85, 90.0)])
def test_sampled_fall_equals_the_fall_stage(v0, phi, height, mass):
    """fall_peak against the fall stage in mode self_consistent (Brent's T, 0.1 ms sampled peak)."""
    fall = fall_config(
        {
            "subject": {"height_m": height, "mass_kg": mass, "sex": "female"},
            "mode": "self_consistent",
            "grid": {"v0_m_s": [v0], "phi_arm_deg": [phi]},
            "custom_scenarios": {},
            "contact": {"k_y_N_m3": 40000.0, "b_y_s_m": 0.7},
        }
    )
    _, row = run_scenario(scenarios_from_config(fall)[0], fall)
    peak = fall_response.fall_peak(v0, phi, 40000.0, 0.7, mass, height, SETTINGS)
    assert peak["T_s"] == pytest.approx(row["T_s"], abs=1e-6)
    assert peak["t_contact_s"] == pytest.approx(row["t_contact_s"], abs=1e-6)
    # the refined maximum is at least the sampled one and within the 0.1 ms sampling of it
    assert row["grf_peak_per_hand_N"] - 1e-6 <= peak["grf_peak_per_hand_N"] <= row["grf_peak_per_hand_N"] + 0.5
    assert peak["t_contact_s"] + peak["t_peak_after_contact_s"] == pytest.approx(row["t_peak_s"], abs=2e-4)


def test_parallel_falls_equal_serial_ones_and_duplicates_are_simulated_once():
    rows = np.array([[1.0, 10.0, 5e4, 0.6, 70.0, 1.75], [2.5, 25.0, 3e4, 0.4, 60.0, 1.65]])
    rows = np.vstack([rows, rows[:1]])
    serial = fall_response.evaluate_falls(rows, SETTINGS, processes=1)
    parallel = fall_response.evaluate_falls(rows, SETTINGS, processes=2, chunk_rows=1)
    pd.testing.assert_frame_equal(serial, parallel)
    pd.testing.assert_series_equal(serial.iloc[0], serial.iloc[2], check_names=False)


def test_study_from_files_to_files(bone, tmp_path):
    """A small study end to end: the modulus scale cannot move the GRF (its indices are exactly 0), every
    protocol has its indices and probability, and the probability is that of the written samples."""
    settings = validate_config(
        {"sensitivity": {"base_samples": 16, "probability_samples": 120, "bootstrap_resamples": 50}}
    )["sensitivity"]
    fall = fall_config()
    paths = {k: tmp_path / f"{k}.csv" for k in ("design", "mc", "grf", "indices", "convergence", "samples")}
    grf = study.run_fall_study(fall, settings, paths["design"], paths["mc"], paths["grf"], processes=1)
    assert list(grf["base_samples"].unique()) == [16]
    scale = grf.set_index("input").loc["modulus_scale"]
    assert scale["S1"] == 0.0 and scale["ST"] == 0.0
    summary = study.run_fe_study(
        paths["design"],
        paths["mc"],
        paths["grf"],
        bone["root"] / "radius.vtu",
        bone["root"] / "bone_axes.json",
        bone["fe"],
        settings,
        paths["indices"],
        paths["convergence"],
        paths["samples"],
        tmp_path / "probability.json",
        tmp_path / "indices.png",
    )
    samples = pd.read_csv(paths["samples"])
    assert len(samples) == 120 and len(pd.read_csv(paths["design"])) == 16 * 9
    assert set(summary["protocols"]) == set(PROTOCOLS)
    for protocol, result in summary["protocols"].items():
        p = result["strain_criterion_probability"]
        assert p["exceeding"] == int((samples[f"strain_factor_of_risk_{protocol}"] >= 1.0).sum())
        assert result["linear_range"]["fraction_of_draws"] == pytest.approx(samples[f"linear_{protocol}"].mean())
    assert json.loads((tmp_path / "probability.json").read_text())["protocols"] == summary["protocols"]
    table = pd.read_csv(paths["indices"], keep_default_na=False)
    assert set(table["load_protocol"]) == {"", *PROTOCOLS}
    assert len(pd.read_csv(paths["convergence"])) == 0  # a single prefix size: nothing to compare
    assert (tmp_path / "indices.png").stat().st_size > 10_000
