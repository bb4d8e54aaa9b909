"""Fall model (§3–5): Table 1, eq. 3.8, the §5.2 peak forces, a pendulum limit and work–energy."""

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp

from pipeline.fall.model import (
    ArmMotion,
    Contact,
    NoContactError,
    Solver,
    Subject,
    compiled,
    initial_angular_velocity_rad_s,
    sample_fall,
    simulate_fall,
    work_energy_balance,
)
from pipeline.fall.scenarios import fall_config, scenarios_from_config, theta2max_deg
from pipeline.fall.simulation import run_scenario

FALL = fall_config()
SUBJECT = Subject(**FALL["subject"])
CONTACT = Contact(**FALL["contact"])

# Table 1 of the paper: φ_arm [°] -> θ2max [°]
TABLE1 = {0: 67.75, 5: 72.85, 10: 78.11, 15: 83.55, 20: 89.16, 25: 94.93, 30: 100.86}
# §5.2: (v0 [m/s], φ_arm [°]) -> peak GRF on one hand [N]
PAPER_PEAKS_N = {
    (1.5, 0): 2374,
    (1.5, 15): 2400,
    (1.5, 30): 2486,
    (0.5, 15): 2246,
    (2.0, 15): 2534,
    (0.5, 0): 2217,
    (3.0, 0): 2898,
    (0.5, 30): 2335,
    (3.0, 30): 3000,
}


def grid_config(v0_values, phi_values, **overrides):
    return fall_config(
        {"grid": {"v0_m_s": list(v0_values), "phi_arm_deg": list(phi_values)}, "custom_scenarios": {}, **overrides}
    )


@pytest.mark.parametrize("phi", sorted(TABLE1))
def test_table1_theta2max_from_contact_geometry(phi):
    assert theta2max_deg(phi, SUBJECT.l1_m, SUBJECT.l2_m) == pytest.approx(TABLE1[phi], abs=0.05)


def test_initial_angular_velocity_eq_3_8():
    # (61 + 7.4) kg * 1.5 m/s * 1.03 m / 82.86 kg m² = 1.27538 rad/s, falling forward (θ1 decreasing)
    assert initial_angular_velocity_rad_s(1.5, SUBJECT) == pytest.approx(-1.275380, rel=1e-6)


def test_peak_grf_per_hand_matches_section_5_2_within_3_percent():
    fall = grid_config([0.5, 1.5, 2.0, 3.0], [0, 15, 30])
    rows = {
        (s.v0_m_s, s.phi_arm_deg): run_scenario(s, fall)[1]
        for s in scenarios_from_config(fall)
        if (s.v0_m_s, s.phi_arm_deg) in PAPER_PEAKS_N
    }
    assert set(rows) == set(PAPER_PEAKS_N)
    for key, paper_N in PAPER_PEAKS_N.items():
        assert rows[key]["grf_peak_per_hand_N"] == pytest.approx(paper_N, rel=0.03), key
    # Fig 10's trends: the peak grows with v0 for every φ_arm
    for phi in (0, 15, 30):
        peaks = [rows[(v0, phi)]["grf_peak_per_hand_N"] for v0 in (0.5, 1.5, 3.0) if (v0, phi) in rows]
        assert peaks == sorted(peaks)


def test_equation_of_motion_reduces_to_a_rigid_pendulum_without_arms():
    # m2 = I2 = 0 and no ground force: I_ankle θ̈1 = −m1 g a1 cos θ1 with I_ankle = I1 + m1 a1²
    bare = dataclasses.replace(SUBJECT, m2_kg=0.0, I2_kg_m2=0.0)
    for formulation in ("paper", "consistent"):
        accel = compiled(formulation).theta1_ddot
        for theta1 in (1.4, 0.9, 0.3):
            got = accel(theta1, -1.1, 0.7, 2.0, 5.0, 0.0, *bare.body_parameters())
            expected = (
                -bare.m1_kg * bare.g_m_s2 * bare.a1_m * math.cos(theta1) / (bare.I1_kg_m2 + bare.m1_kg * bare.a1_m**2)
            )
            assert got == pytest.approx(expected, rel=1e-12)


def swing(T_s, lambda_1_s, phi=15.0):
    return ArmMotion(
        math.radians(SUBJECT.theta20_deg), math.radians(theta2max_deg(phi, SUBJECT.l1_m, SUBJECT.l2_m)), T_s, lambda_1_s
    )


def test_work_energy_theorem_consistent_formulation():
    # λT = π/2 so θ2 is C¹ at T: ΔE must equal the shoulder-torque and ground-force work
    T = 0.58
    result = simulate_fall(
        "energy",
        SUBJECT,
        CONTACT,
        swing(T, math.pi / (2 * T)),
        math.pi / 2,
        initial_angular_velocity_rad_s(1.5, SUBJECT),
        formulation="consistent",
        solver=Solver(rtol=1e-11, atol=1e-13),
    )
    balance = work_energy_balance(result)
    assert abs(balance["delta_energy_J"]) > 500.0  # the ground absorbs the whole fall
    assert abs(balance["arm_jump_energy_J"]) < 1e-9
    assert abs(balance["residual_J"]) <= 1e-4
    # the printed eq. 3.5 (I2·θ̈2) does not conserve energy: its residual is orders larger
    paper = simulate_fall(
        "energy",
        SUBJECT,
        CONTACT,
        swing(T, math.pi / (2 * T)),
        math.pi / 2,
        initial_angular_velocity_rad_s(1.5, SUBJECT),
        formulation="paper",
        solver=Solver(rtol=1e-11, atol=1e-13),
    )
    assert abs(work_energy_balance(paper)["residual_J"]) > 0.1


def test_table2_timing_makes_theta2_jump_at_T():
    # λT = 2.70 * 0.58 = 1.566 ≠ π/2: the energy step at T is the impulsive torque's work
    result = simulate_fall(
        "jump",
        SUBJECT,
        CONTACT,
        swing(0.58, 2.70),
        math.pi / 2,
        initial_angular_velocity_rad_s(1.5, SUBJECT),
        formulation="consistent",
        solver=Solver(rtol=1e-11, atol=1e-13),
    )
    balance = work_energy_balance(result)
    assert 1e-3 < abs(balance["arm_jump_energy_J"]) < 1.0
    assert abs(balance["residual_J"]) <= 1e-4


def test_paper_and_consistent_formulations_differ_little():
    # I2 = 0.232 kg m² against ≈ 80 kg m² about the ankle: the peaks differ by < 0.2 %
    fall = grid_config([1.5], [0, 30])
    peaks = {}
    for formulation in ("paper", "consistent"):
        fall["formulation"] = formulation
        peaks[formulation] = np.array(
            [run_scenario(s, fall)[1]["grf_peak_per_hand_N"] for s in scenarios_from_config(fall)]
        )
    relative = peaks["consistent"] / peaks["paper"] - 1.0
    assert np.all(np.abs(relative) < 2e-3)
    assert np.any(relative != 0.0)


def test_sampled_history_has_contact_row_and_uniform_impact_grid():
    result = simulate_fall(
        "v1.5_phi15",
        SUBJECT,
        CONTACT,
        swing(0.58, 2.70),
        math.pi / 2,
        initial_angular_velocity_rad_s(1.5, SUBJECT),
        window_after_contact_s=0.05,
    )
    history = sample_fall(result, 1e-3, 1e-4)
    t, y = history["t_s"], history["hand_y_m"]
    first = int(np.argmax(y <= 0.0))
    assert t[first] == result.t_contact_s and y[first] == 0.0 and history["grf_total_N"][first] == 0.0
    assert np.all(y[:first] > 0.0) and np.all(np.diff(t[:first]) == pytest.approx(1e-3))
    assert np.diff(t[first:]) == pytest.approx(np.full(500, 1e-4))
    assert np.array_equal(history["grf_per_hand_N"] * 2.0, history["grf_total_N"])
    assert np.all(history["grf_total_N"] >= 0.0)


def test_hand_that_never_lands_names_the_scenario():
    # arms held above the head (θ2 = 170°) from a standing start with no forward speed
    with pytest.raises(NoContactError, match="fall scenario upright"):
        simulate_fall(
            "upright", SUBJECT, CONTACT, ArmMotion(*[math.radians(170.0)] * 2, 0.0, 0.0), math.pi / 2, 0.0, t_max_s=0.5
        )


def test_consistent_equation_of_motion_matches_an_independent_lagrangian_derivation():
    # Lagrange's equation for θ1 with θ2(t) prescribed and the ground force as a generalised force
    # F_y ∂y_hand/∂θ1: a different route to the same physics as the Newton–Euler eqs. 3.2–3.5.
    a1, a2, l1, l2, m1, m2, I1, I2, g = sp.symbols("a1 a2 l1 l2 m1 m2 I1 I2 g")
    t, Fy = sp.symbols("t F_y")
    q1, q2 = sp.Function("q1")(t), sp.Function("q2")(t)
    x1, y1 = a1 * sp.cos(q1), a1 * sp.sin(q1)
    x2, y2 = l1 * sp.cos(q1) - a2 * sp.cos(q1 + q2), l1 * sp.sin(q1) - a2 * sp.sin(q1 + q2)
    hand_y = l1 * sp.sin(q1) - l2 * sp.sin(q1 + q2)
    kinetic = (
        m1 * (x1.diff(t) ** 2 + y1.diff(t) ** 2)
        + I1 * q1.diff(t) ** 2
        + m2 * (x2.diff(t) ** 2 + y2.diff(t) ** 2)
        + I2 * (q1.diff(t) + q2.diff(t)) ** 2
    ) / 2
    lagrangian = kinetic - g * (m1 * y1 + m2 * y2)
    residual = lagrangian.diff(q1.diff(t)).diff(t) - lagrangian.diff(q1) - Fy * hand_y.diff(q1)
    A1, A2, w1, w2, th1, th2 = sp.symbols("A1 A2 w1 w2 th1 th2")
    residual = residual.subs({q1.diff(t, 2): A1, q2.diff(t, 2): A2}).subs({q1.diff(t): w1, q2.diff(t): w2})
    residual = residual.subs({q1: th1, q2: th2})
    accel = sp.lambdify(
        (th1, w1, th2, w2, A2, Fy, a1, a2, l1, l2, m1, m2, I1, I2, g), -residual.subs(A1, 0) / residual.diff(A1)
    )
    ours = compiled("consistent").theta1_ddot
    rng = np.random.default_rng(0)
    for th1_, w1_, th2_, w2_, acc2_, force in zip(
        rng.uniform(0.2, 1.6, 5),
        rng.uniform(-3, 0, 5),
        rng.uniform(0, 1.8, 5),
        rng.uniform(-5, 5, 5),
        rng.uniform(-30, 30, 5),
        rng.uniform(0, 5000, 5),
    ):
        args = (th1_, w1_, th2_, w2_, acc2_, force, *SUBJECT.body_parameters())
        assert ours(*args) == pytest.approx(accel(*args), rel=1e-10)
