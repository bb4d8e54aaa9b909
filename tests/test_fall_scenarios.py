"""Fall scenarios: Table 2 modes, custom scenarios, config errors and outputs without partial files."""

import math

import pandas as pd
import pytest
import yaml

from pipeline.config import SCHEMA_PATH, ConfigError, validate_config
from pipeline.fall.model import Solver, Subject, contact_time_s
from pipeline.fall.scenarios import GRF_COLUMNS, PEAK_COLUMNS, fall_config, scenarios_from_config
from pipeline.fall.simulation import (
    arm_motion,
    initial_angular_velocity,
    self_consistent_timing,
    simulate_scenarios,
    table2_comparison,
    write_summary,
)

TABLE2 = {0.5: (1.0, 1.58), 1.0: (0.7, 2.23), 1.5: (0.58, 2.70), 2.0: (0.5, 3.15), 2.5: (0.4, 3.92), 3.0: (0.35, 4.50)}


def test_default_grid_is_the_papers_42_scenarios_plus_calibration_fall():
    scenarios = scenarios_from_config(fall_config())
    assert len(scenarios) == 43
    assert scenarios[0].name == "v0.5_phi0" and scenarios[-2].name == "v3_phi30"
    by_name = {s.name: s for s in scenarios}
    assert (by_name["v1.5_phi15"].T_s, by_name["v1.5_phi15"].lambda_1_s) == TABLE2[1.5]
    calibration = by_name["calibration_1m"]
    assert calibration.constant_theta2 and calibration.theta1_0_deg == 45.0 and calibration.theta1_dot_0_rad_s == 0.0
    assert by_name["v1.5_phi15"].theta1_dot_0_rad_s is None  # from v0 by eq. 3.8


def test_table_mode_refuses_a_speed_not_in_table2():
    with pytest.raises(
        ValueError, match=r"fall.mode: scenario v1.2_phi15 has v0_m_s = 1.2, which is not in fall.table2"
    ):
        scenarios_from_config(fall_config(dict(grid={"v0_m_s": [1.2], "phi_arm_deg": [15]})))


@pytest.mark.parametrize("v0", [0.3, 1.5, 3.5])
def test_self_consistent_T_makes_the_hand_land_at_T(v0):
    fall = fall_config(dict(mode="self_consistent", grid={"v0_m_s": [v0], "phi_arm_deg": [15]}, custom_scenarios={}))
    subject, solver = Subject(**fall["subject"]), Solver(**fall["solver"])
    (scenario,) = scenarios_from_config(fall)
    assert scenario.T_s is None
    T, lam = self_consistent_timing(scenario, subject, "paper", solver, fall["t_max_s"])
    assert lam == pytest.approx(math.pi / (2 * T), rel=1e-12)
    t_contact = contact_time_s(
        "x",
        subject,
        arm_motion(scenario, subject, T, lam),
        math.pi / 2,
        initial_angular_velocity(scenario, subject),
        "paper",
        solver,
        fall["t_max_s"],
    )
    assert t_contact == pytest.approx(T, abs=1e-9)


def test_table2_comparison_against_the_paper():
    table = table2_comparison(fall_config(dict(grid={"v0_m_s": [1.5], "phi_arm_deg": [15]})))
    assert list(table["v0_m_s"]) == sorted(TABLE2)
    assert list(zip(table["T_table_s"], table["lambda_table_1_s"])) == [TABLE2[v] for v in sorted(TABLE2)]
    # With the paper's T the hand lands within 17 % of T, and the self-consistent T is
    # within 17 % of the paper's: Table 2 is consistent with the model's fall durations.
    assert (table["t_contact_table_s"] / table["T_table_s"] - 1).abs().max() < 0.17
    assert table["T_difference_percent"].abs().max() < 17
    # faster walking, shorter fall (Table 2's trend)
    assert table["T_self_consistent_s"].is_monotonic_decreasing


def test_custom_scenario_own_timing_and_constant_arm():
    fall = fall_config(
        dict(
            grid={"v0_m_s": [], "phi_arm_deg": []},
            custom_scenarios={
                "slow_arms": {"v0_m_s": 1.5, "phi_arm_deg": 15, "T_s": 0.8, "lambda_1_s": 1.9},
                "bent_over": {"theta1_0_deg": 60, "theta1_dot_0_rad_s": -0.5, "theta2_const_deg": 90},
            },
        )
    )
    bent, slow = scenarios_from_config(fall)
    assert (slow.T_s, slow.lambda_1_s) == (0.8, 1.9)
    subject = Subject(**fall["subject"])
    assert initial_angular_velocity(slow, subject) == pytest.approx(-1.27538, rel=1e-5)
    assert bent.constant_theta2 and bent.theta2max_deg == 90 and bent.theta1_dot_0_rad_s == -0.5


@pytest.mark.parametrize(
    "spec, message",
    [
        ({"theta2_const_deg": 80, "phi_arm_deg": 10}, "give exactly one of phi_arm_deg, theta2_const_deg"),
        ({}, "give exactly one of phi_arm_deg, theta2_const_deg"),
        ({"phi_arm_deg": 10, "T_s": 0.5}, "give both T_s and lambda_1_s, or neither"),
    ],
)
def test_bad_custom_scenario_is_named(spec, message):
    with pytest.raises(ValueError, match=f"config key fall.custom_scenarios.mine: {message}"):
        scenarios_from_config(fall_config(dict(custom_scenarios={"mine": spec})))


@pytest.mark.parametrize(
    "fall, key",
    [
        ({"subject": {"m1_kg": -61.0}}, "fall.subject.m1_kg"),
        ({"subject": {"l2_m": 0.0}}, "fall.subject.l2_m"),
        ({"grid": {"v0_m_s": [1.0, -0.5]}}, "fall.grid.v0_m_s.1"),
        ({"grid": {"phi_arm_deg": [95]}}, "fall.grid.phi_arm_deg.0"),
        ({"grid": {"phi_arm_deg": [-50]}}, "fall.grid.phi_arm_deg.0"),
        ({"contact": {"k_y_N_m3": 0}}, "fall.contact.k_y_N_m3"),
        ({"contact": {"k_y": 5e4}}, r"fall.contact.k_y \(unknown key\)"),
        ({"formulation": "lagrange"}, "fall.formulation"),
        ({"custom_scenarios": {"c": {"phi_arm_deg": 100}}}, "fall.custom_scenarios.c.phi_arm_deg"),
    ],
)
def test_bad_config_names_the_key(fall, key):
    # the whole workflow config, validated as the Snakefile does
    config = yaml.safe_load((SCHEMA_PATH.parent / "config.yaml").read_text())
    with pytest.raises(ConfigError, match=rf"^config key {key}: "):
        validate_config({**config, "fall": fall})
    with pytest.raises(ConfigError, match=rf"^config key {key}: "):
        fall_config(fall)


def test_failing_scenario_leaves_no_output(tmp_path):
    fall = fall_config(
        dict(
            grid={"v0_m_s": [1.5], "phi_arm_deg": [15]},
            t_max_s=1.0,
            custom_scenarios={"arms_up": {"theta2_const_deg": 170}},
        )
    )
    paths = {name: str(tmp_path / name / "grf.csv") for name in ("v1.5_phi15", "arms_up")}
    with pytest.raises(RuntimeError, match="fall scenario arms_up: the hand never reaches the ground"):
        simulate_scenarios(fall, paths, tmp_path / "peaks.csv")
    assert not any(p.is_file() for p in tmp_path.rglob("*"))


def test_outputs_columns_and_threshold(tmp_path):
    fall = fall_config(
        dict(grid={"v0_m_s": [1.5], "phi_arm_deg": [0, 30]}, custom_scenarios={}, window_after_contact_s=0.15)
    )
    paths = {name: str(tmp_path / name / "grf.csv") for name in ("v1.5_phi0", "v1.5_phi30")}
    peaks = simulate_scenarios(fall, paths, tmp_path / "peaks.csv")
    assert list(pd.read_csv(tmp_path / "peaks.csv").columns) == PEAK_COLUMNS
    grf = pd.read_csv(paths["v1.5_phi30"])
    assert list(grf.columns) == GRF_COLUMNS
    contact = grf[grf["hand_y_m"] <= 0].iloc[0]
    assert contact["t_s"] == pytest.approx(peaks.loc[1, "t_contact_s"], abs=1e-9)
    assert grf["grf_per_hand_N"].max() == pytest.approx(peaks.loc[1, "grf_peak_per_hand_N"], rel=1e-9)
    # paper: 2374 N (φ 0) and 2486 N (φ 30), either side of the 2400 N threshold; ours 2391 N and 2423 N
    summary = write_summary(tmp_path / "peaks.csv", 2400.0, tmp_path / "summary.csv")
    assert list(summary["exceeds_fracture_threshold"]) == [False, True]
    first = {p: p.read_bytes() for p in tmp_path.rglob("*.csv")}
    simulate_scenarios(fall, paths, tmp_path / "peaks.csv")
    write_summary(tmp_path / "peaks.csv", 2400.0, tmp_path / "summary.csv")
    assert {p: p.read_bytes() for p in tmp_path.rglob("*.csv")} == first
