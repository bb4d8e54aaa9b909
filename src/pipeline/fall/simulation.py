"""Simulation of the fall scenarios and the stage's CSV outputs (grf.csv, peaks, summary, Table 2)."""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from pipeline.fall.model import (
    ArmMotion,
    Contact,
    Solver,
    Subject,
    contact_time_s,
    initial_angular_velocity_rad_s,
    sample_fall,
    simulate_fall,
)
from pipeline.fall.scenarios import (
    GRF_COLUMNS,
    PEAK_COLUMNS,
    SUMMARY_COLUMNS,
    Scenario,
    grid_scenario_name,
    person_fall_block,
    scenarios_from_config,
    subject_parameters,
    theta2max_deg,
)
from pipeline.io import write_csv

LOG = logging.getLogger(__name__)
#: Lower end of the bracket searched for the self-consistent T [s]; the upper end is ``t_max_s``.
_T_BRACKET_LOW_S = 0.01


def subject_from_config(subject: dict) -> Subject:
    """:class:`Subject` from the ``fall.subject`` block (a person's block through de Leva 1996)."""
    return Subject(**subject_parameters(subject))


def solver_from_config(solver: dict) -> Solver:
    """:class:`Solver` from the ``fall.solver`` block."""
    return Solver(**solver)


def arm_motion(
    scenario: Scenario, subject: Subject, T_s: float | None = None, lambda_1_s: float | None = None
) -> ArmMotion:
    """θ2(t) of a scenario, with its own T, λ unless given."""
    theta2max = math.radians(scenario.theta2max_deg)
    if scenario.constant_theta2:
        return ArmMotion(theta2max, theta2max, 0.0, 0.0)
    T = scenario.T_s if T_s is None else T_s
    lam = scenario.lambda_1_s if lambda_1_s is None else lambda_1_s
    return ArmMotion(math.radians(subject.theta20_deg), theta2max, T, lam)


def initial_angular_velocity(scenario: Scenario, subject: Subject) -> float:
    """θ̇1(0) [rad/s] of a scenario: its own, or from its v0 by eq. 3.8."""
    if scenario.theta1_dot_0_rad_s is not None:
        return scenario.theta1_dot_0_rad_s
    return initial_angular_velocity_rad_s(scenario.v0_m_s, subject)


def self_consistent_timing(
    scenario: Scenario, subject: Subject, formulation: str, solver: Solver, t_max_s: float
) -> tuple[float, float]:
    """T [s] such that the hand lands exactly at t = T with λ = π/(2T), so θ2 reaches θ2max at impact.

    Solved with Brent's method on ``t_contact(T) − T`` over [0.01 s, t_max_s].

    Raises
    ------
    ValueError
        No root in the bracket (the message names the scenario).
    """
    theta1_0 = math.radians(scenario.theta1_0_deg)

    def landing_lag_s(T):
        arm = arm_motion(scenario, subject, T, math.pi / (2.0 * T))
        return (
            contact_time_s(
                scenario.name,
                subject,
                arm,
                theta1_0,
                initial_angular_velocity(scenario, subject),
                formulation,
                solver,
                t_max_s,
            )
            - T
        )

    low, high = landing_lag_s(_T_BRACKET_LOW_S), landing_lag_s(t_max_s)
    if not low > 0.0 > high:
        raise ValueError(
            f"fall scenario {scenario.name}: no self-consistent T in [{_T_BRACKET_LOW_S:g}, "
            f"{t_max_s:g}] s (t_contact − T = {low:.3g} s and {high:.3g} s at the ends)"
        )
    T = brentq(landing_lag_s, _T_BRACKET_LOW_S, t_max_s, xtol=1e-12, rtol=1e-12)
    return T, math.pi / (2.0 * T)


def resolve_timing(scenario: Scenario, subject: Subject, formulation: str, solver: Solver, t_max_s: float) -> Scenario:
    """The scenario with T and λ filled in (self-consistent ones found now)."""
    if scenario.constant_theta2 or scenario.T_s is not None:
        return scenario
    T, lam = self_consistent_timing(scenario, subject, formulation, solver, t_max_s)
    return Scenario(
        scenario.name,
        scenario.v0_m_s,
        scenario.phi_arm_deg,
        scenario.theta2max_deg,
        scenario.theta1_0_deg,
        scenario.theta1_dot_0_rad_s,
        T,
        lam,
    )


def run_scenario(scenario: Scenario, fall: dict) -> tuple[dict[str, np.ndarray], dict]:
    """Simulate one scenario: its sampled GRF history and its row of ``peaks.csv``."""
    subject = subject_from_config(fall["subject"])
    solver = solver_from_config(fall["solver"])
    scenario = resolve_timing(scenario, subject, fall["formulation"], solver, fall["t_max_s"])
    result = simulate_fall(
        scenario.name,
        subject,
        Contact(**fall["contact"]),
        arm_motion(scenario, subject),
        math.radians(scenario.theta1_0_deg),
        initial_angular_velocity(scenario, subject),
        formulation=fall["formulation"],
        solver=solver,
        t_max_s=fall["t_max_s"],
        window_after_contact_s=fall["window_after_contact_s"],
    )
    history = sample_fall(result, fall["sample_dt_before_contact_s"], fall["sample_dt_after_contact_s"])
    peak = int(np.argmax(history["grf_per_hand_N"]))
    contact_row = int(np.argmax(history["t_s"] >= result.t_contact_s))
    phi = scenario.phi_arm_deg
    if phi is None:  # constant θ2: the arm's angle to the vertical where it actually lands
        phi = history["theta1_deg"][contact_row] + history["theta2_deg"][contact_row] - 90.0
    row = {
        "scenario": scenario.name,
        "v0_m_s": scenario.v0_m_s,
        "phi_arm_deg": phi,
        "theta2max_deg": scenario.theta2max_deg,
        "T_s": scenario.T_s if scenario.T_s is not None else np.nan,
        "lambda_1_s": scenario.lambda_1_s if scenario.lambda_1_s is not None else np.nan,
        "t_contact_s": result.t_contact_s,
        "t_peak_s": history["t_s"][peak],
        "grf_peak_per_hand_N": history["grf_per_hand_N"][peak],
    }
    return history, row


def simulate_scenarios(fall: dict, grf_paths: dict[str, str], peaks_path: str | Path) -> pd.DataFrame:
    """Simulate every scenario of ``fall`` and write each ``grf.csv`` and ``peaks.csv``.

    Every scenario is simulated before anything is written, so a scenario that
    fails (e.g. the hand never lands) leaves no output at all.

    Parameters
    ----------
    fall : dict
        The validated ``fall`` config block.
    grf_paths : dict
        Scenario name → path of its ``grf.csv``; must name every scenario.
    peaks_path : path
        Where to write one row per scenario (:data:`PEAK_COLUMNS`).
    """
    scenarios = scenarios_from_config(fall)
    missing = sorted({s.name for s in scenarios} ^ set(grf_paths))
    if missing:
        raise ValueError(f"fall outputs and config scenarios differ: {', '.join(missing)}")
    histories, rows = {}, []
    for scenario in scenarios:
        histories[scenario.name], row = run_scenario(scenario, fall)
        rows.append(row)
        LOG.info(
            "%s: T %.4g s, contact at %.4f s, peak %.1f N per hand at %.4f s",
            scenario.name,
            row["T_s"],
            row["t_contact_s"],
            row["grf_peak_per_hand_N"],
            row["t_peak_s"],
        )
    for name, history in histories.items():
        write_csv(grf_paths[name], pd.DataFrame(history, columns=GRF_COLUMNS))
    peaks = pd.DataFrame(rows, columns=PEAK_COLUMNS)
    write_csv(peaks_path, peaks)
    return peaks


def write_summary(peaks_path: str | Path, fracture_threshold_per_hand_N: float, output: str | Path) -> pd.DataFrame:
    """``summary.csv``: ``peaks.csv`` plus whether each peak exceeds the per-hand fracture threshold."""
    summary = pd.read_csv(peaks_path)
    summary["exceeds_fracture_threshold"] = summary["grf_peak_per_hand_N"] > fracture_threshold_per_hand_N
    write_csv(output, summary[SUMMARY_COLUMNS])
    return summary


def simulate_person(
    fall: dict,
    person: dict,
    grf_paths: dict[str, str],
    peaks_path: str | Path,
    summary_path: str | Path,
    fracture_threshold_per_hand_N: float,
) -> pd.DataFrame:
    """Every scenario of ``fall`` for one entry of the ``subjects`` list: its GRF histories, peaks and summary.

    Parameters
    ----------
    fall : dict
        The validated ``fall`` block; its ``subject`` gives θ20 and g only.
    person : dict
        ``{name, height_m, mass_kg, sex}`` (:func:`pipeline.fall.scenarios.person_fall_block`).
    grf_paths, peaks_path
        As in :func:`simulate_scenarios`.
    summary_path : path
        :func:`write_summary` of the peaks.
    fracture_threshold_per_hand_N : float
    """
    block = person_fall_block(fall, person)
    LOG.info(
        "%s: %s", person["name"], ", ".join(f"{k} {v:.4g}" for k, v in subject_parameters(block["subject"]).items())
    )
    simulate_scenarios(block, grf_paths, peaks_path)
    return write_summary(peaks_path, fracture_threshold_per_hand_N, summary_path)


def table2_comparison(fall: dict) -> pd.DataFrame:
    """Table 2 of the paper against the self-consistent T, λ, for every Table-2 v0 and grid φ_arm.

    ``t_contact_table_s`` is when the hand lands with the paper's T, λ: the
    paper calls T the fall duration, so it should be close to T.
    """
    subject = subject_from_config(fall["subject"])
    solver = solver_from_config(fall["solver"])
    rows = []
    for entry in fall["table2"]:
        v0 = float(entry["v0_m_s"])
        for phi in fall["grid"]["phi_arm_deg"]:
            name = grid_scenario_name(v0, phi)
            scenario = Scenario(
                name,
                v0,
                float(phi),
                theta2max_deg(phi, subject.l1_m, subject.l2_m),
                90.0,
                None,
                float(entry["T_s"]),
                float(entry["lambda_1_s"]),
            )
            t_contact = contact_time_s(
                name,
                subject,
                arm_motion(scenario, subject),
                math.pi / 2.0,
                initial_angular_velocity(scenario, subject),
                fall["formulation"],
                solver,
                fall["t_max_s"],
            )
            T, lam = self_consistent_timing(scenario, subject, fall["formulation"], solver, fall["t_max_s"])
            LOG.info("%s: paper T %.3g s lands at %.4f s; self-consistent T %.4f s", name, scenario.T_s, t_contact, T)
            rows.append(
                {
                    "v0_m_s": v0,
                    "phi_arm_deg": float(phi),
                    "T_table_s": scenario.T_s,
                    "lambda_table_1_s": scenario.lambda_1_s,
                    "t_contact_table_s": t_contact,
                    "T_self_consistent_s": T,
                    "lambda_self_consistent_1_s": lam,
                    "T_difference_percent": 100.0 * (T / scenario.T_s - 1.0),
                }
            )
    return pd.DataFrame(rows)


def write_table2(fall: dict, output: str | Path) -> pd.DataFrame:
    """Write :func:`table2_comparison` to ``output`` (``table2.csv``)."""
    table = table2_comparison(fall)
    write_csv(output, table)
    return table
