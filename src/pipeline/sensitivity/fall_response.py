"""Peak GRF per hand of one fall as a function of the sensitivity inputs.

One fall is a de Leva (1996) person (height, mass; sex fixed) walking at v0,
landing with the arm at φ_arm to the vertical on a ground of stiffness k_y and
damping b_y (eqs. 3.1–3.8, Table 1). Table 2's T, λ exist for six speeds and
one body only, so the arm timing is the self-consistent one (the hand lands
at t = T, λ = π/(2T), mode ``self_consistent`` of the fall stage).

The landing time depends only weakly on T (d t_contact / dT ≈ −0.01…0.03 on
the paper's grid: the arms' reaction hardly moves body 1), so the secant
method on t_contact(T) − T from a fixed-point step converges in two or three
falls, where Brent's method from the stage's [0.01 s, t_max] bracket needs
seven (``fall/simulation.self_consistent_timing``, to which this falls back).
"""

from __future__ import annotations

import logging
import math
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from functools import cache

import numpy as np
import pandas as pd
import sympy as sp
from scipy.optimize import minimize_scalar

from pipeline.fall.anthropometry import body_parameters
from pipeline.fall.model import (
    PARAMETERS,
    ArmMotion,
    Contact,
    Solver,
    Subject,
    compiled,
    contact_force_N,
    contact_time_s,
    equations,
    initial_angular_velocity_rad_s,
    simulate_fall,
)
from pipeline.fall.scenarios import Scenario, theta2max_deg
from pipeline.fall.simulation import self_consistent_timing
from pipeline.logs import Progress

LOG = logging.getLogger(__name__)

#: The inputs of the fall model, in the column order of the design.
FALL_INPUTS = ("v0_m_s", "phi_arm_deg", "k_y_N_m3", "b_y_s_m", "mass_kg", "height_m")
#: Columns :func:`evaluate_falls` returns per row.
FALL_OUTPUTS = ("grf_peak_per_hand_N", "T_s", "t_contact_s", "t_peak_after_contact_s")
#: Sampling step of the force after contact before the peak is refined [s].
_PEAK_SCAN_DT_S = 5e-4
_SECANT_MAX_FALLS = 12


@dataclass(frozen=True)
class FallSettings:
    """What the sensitivity study takes from the ``fall`` block and its own (SI units).

    Attributes
    ----------
    sex : {"male", "female"}
        de Leva table of the sampled bodies.
    theta20_deg, g_m_s2 : float
        ``fall.subject`` values, as in the fall stage.
    formulation : {"paper", "consistent"}
    solver : Solver
    t_max_s, window_after_contact_s : float
        As in ``fall``.
    timing_tolerance_s : float
        |t_contact − T| accepted for the self-consistent T [s].
    guess_T_s : float
        First T of the secant iteration [s].
    """

    sex: str
    theta20_deg: float
    g_m_s2: float
    formulation: str
    solver: Solver
    t_max_s: float
    window_after_contact_s: float
    timing_tolerance_s: float = 1e-6
    guess_T_s: float = 0.6


def person_subject(height_m: float, mass_kg: float, settings: FallSettings) -> Subject:
    """:class:`Subject` of a de Leva person with the study's θ20 and g."""
    return Subject(
        **body_parameters(height_m, mass_kg, settings.sex), theta20_deg=settings.theta20_deg, g_m_s2=settings.g_m_s2
    )


@cache
def _hand_numpy(formulation: str):
    """Hand height and velocity of :func:`pipeline.fall.model.equations`, vectorised over time (numpy)."""
    from pipeline.fall.model import KINEMATICS

    eq = equations(formulation)
    th1, w1, _, th2, w2, _, _ = KINEMATICS
    return sp.lambdify((th1, w1, th2, w2, *PARAMETERS), (eq["hand_y"], eq["hand_vy"]), "numpy", cse=True)


def _landing_lag(T_s, scenario, subject, omega0, settings):
    arm = ArmMotion(math.radians(settings.theta20_deg), math.radians(scenario.theta2max_deg), T_s, math.pi / (2 * T_s))
    t_contact = contact_time_s(
        scenario.name,
        subject,
        arm,
        math.pi / 2.0,
        omega0,
        settings.formulation,
        settings.solver,
        settings.t_max_s,
    )
    return t_contact - T_s


def _secant_step(T0, g0, T1, g1):
    slope = (g1 - g0) / (T1 - T0) if T1 != T0 else -1.0
    return T1 - g1 / slope


def self_consistent_T_s(scenario: Scenario, subject: Subject, settings: FallSettings) -> float:
    """A T [s] with t_contact(T) = T (λ = π/(2T)), by a fixed-point step then secant steps.

    Two falls to contact give the first secant estimate; :func:`fall_peak` checks it on its own fall and
    comes back here (``_refine_T_s``) only if it is off by more than ``timing_tolerance_s``.
    """
    omega0 = initial_angular_velocity_rad_s(scenario.v0_m_s, subject)
    T0 = settings.guess_T_s
    g0 = _landing_lag(T0, scenario, subject, omega0, settings)
    T1 = T0 + g0  # one fixed-point step: T ← t_contact(T)
    g1 = _landing_lag(T1, scenario, subject, omega0, settings)
    if abs(g1) <= settings.timing_tolerance_s:
        return T1
    return _secant_step(T0, g0, T1, g1)


def _refine_T_s(scenario: Scenario, subject: Subject, settings: FallSettings, T0: float, g0: float) -> float:
    """Secant iteration from one off-target T; Brent's method (the fall stage's) if it does not converge."""
    omega0 = initial_angular_velocity_rad_s(scenario.v0_m_s, subject)
    T1 = T0 + g0
    for _ in range(_SECANT_MAX_FALLS):
        if not (0.01 < T1 < settings.t_max_s):
            break
        g1 = _landing_lag(T1, scenario, subject, omega0, settings)
        if abs(g1) <= settings.timing_tolerance_s:
            return T1
        T0, g0, T1 = T1, g1, _secant_step(T0, g0, T1, g1)
    LOG.warning("%s: secant iteration for T did not converge, using Brent's method", scenario.name)
    return self_consistent_timing(scenario, subject, settings.formulation, settings.solver, settings.t_max_s)[0]


def peak_after_contact(result) -> tuple[float, float]:
    """Largest per-hand GRF [N] of a simulated fall and its time after contact [s].

    Scans the dense solution every 0.5 ms from contact, then refines the
    maximum with a bounded scalar search between the neighbouring samples.
    The arm is taken at θ2max from contact on: with the self-consistent T it
    is within ``timing_tolerance_s`` = δ of it, a difference of at most
    (θ2max − θ20)(λδ)² ≈ 3e-7 rad at δ = 1e-4 s.

    Raises
    ------
    RuntimeError
        If the maximum is at the end of the window (the pulse is longer than ``window_after_contact_s``).
    """
    params = result.subject.body_parameters()
    hand = _hand_numpy(result.formulation)
    t_contact, t_end = result.t_contact_s, result.t_end_s
    theta2 = result.arm.theta2max_rad

    def force_N(t_s):
        th1, w1 = result.state(t_s)
        y, vy = hand(th1, w1, theta2, 0.0, *params)
        y, vy = np.broadcast_to(y, th1.shape), np.broadcast_to(vy, th1.shape)
        return np.array([contact_force_N(a, b, result.contact) for a, b in zip(y, vy)]) / 2.0

    t = np.arange(t_contact, t_end, _PEAK_SCAN_DT_S)
    f = force_N(t)
    k = int(np.argmax(f))
    if k >= t.size - 2:
        raise RuntimeError(
            f"{result.name}: the GRF is still rising {t_end - t_contact:g} s after contact "
            "(raise fall.window_after_contact_s)"
        )
    low, high = t[max(k - 1, 0)], t[k + 1]
    best = minimize_scalar(
        lambda s: -force_N(np.array([s]))[0], bounds=(low, high), method="bounded", options={"xatol": 1e-7}
    )
    if -best.fun < f[k]:
        return float(f[k]), float(t[k] - t_contact)
    return float(-best.fun), float(best.x - t_contact)


def fall_peak(
    v0_m_s: float,
    phi_arm_deg: float,
    k_y_N_m3: float,
    b_y_s_m: float,
    mass_kg: float,
    height_m: float,
    settings: FallSettings,
) -> dict[str, float]:
    """Peak GRF per hand of one fall and its timing (:data:`FALL_OUTPUTS`).

    Examples
    --------
    >>> s = FallSettings("male", 5.0, 9.81, "paper", Solver(), 3.0, 0.3)
    >>> round(fall_peak(1.5, 15.0, 5e4, 0.6, 68.4, 1.769, s)["grf_peak_per_hand_N"])
    2209
    """
    subject = person_subject(height_m, mass_kg, settings)
    name = f"v{v0_m_s:.4g}_phi{phi_arm_deg:.4g}_m{mass_kg:.4g}_h{height_m:.4g}"
    scenario = Scenario(
        name, v0_m_s, phi_arm_deg, theta2max_deg(phi_arm_deg, subject.l1_m, subject.l2_m), 90.0, None, None, None
    )

    def fall(T):
        return simulate_fall(
            name,
            subject,
            Contact(k_y_N_m3, b_y_s_m),
            ArmMotion(math.radians(settings.theta20_deg), math.radians(scenario.theta2max_deg), T, math.pi / (2 * T)),
            math.pi / 2.0,
            initial_angular_velocity_rad_s(v0_m_s, subject),
            formulation=settings.formulation,
            solver=settings.solver,
            t_max_s=settings.t_max_s,
            window_after_contact_s=settings.window_after_contact_s,
        )

    T = self_consistent_T_s(scenario, subject, settings)
    result = fall(T)
    if abs(result.t_contact_s - T) > settings.timing_tolerance_s:
        T = _refine_T_s(scenario, subject, settings, T, result.t_contact_s - T)
        result = fall(T)
    peak, t_peak = peak_after_contact(result)
    return {"grf_peak_per_hand_N": peak, "T_s": T, "t_contact_s": result.t_contact_s, "t_peak_after_contact_s": t_peak}


def _evaluate_chunk(args) -> np.ndarray:
    rows, settings = args
    peaks = [fall_peak(*row, settings) for row in rows]
    return np.array([[peak[k] for k in FALL_OUTPUTS] for peak in peaks]).reshape(-1, len(FALL_OUTPUTS))


def evaluate_falls(rows: np.ndarray, settings: FallSettings, processes: int = 1, chunk_rows: int = 64) -> pd.DataFrame:
    """:func:`fall_peak` of every row of ``rows`` (columns :data:`FALL_INPUTS`), on ``processes`` processes.

    Identical rows are simulated once. The result does not depend on ``processes`` or ``chunk_rows``.

    Returns
    -------
    pandas.DataFrame
        One row per input row, columns :data:`FALL_OUTPUTS`.
    """
    rows = np.asarray(rows, dtype=float)
    unique, inverse = np.unique(rows, axis=0, return_inverse=True)
    compiled(settings.formulation)  # compile once before forking
    _hand_numpy(settings.formulation)
    chunks = [(unique[i : i + chunk_rows], settings) for i in range(0, len(unique), chunk_rows)]
    progress = Progress(f"falls ({len(unique)} distinct of {len(rows)})", total=len(unique))
    done, out = 0, []
    if processes <= 1:
        results = map(_evaluate_chunk, chunks)
        for block in results:
            out.append(block)
            done += len(block)
            progress.update(done)
    else:
        with ProcessPoolExecutor(max_workers=processes) as pool:
            for block in pool.map(_evaluate_chunk, chunks):
                out.append(block)
                done += len(block)
                progress.update(done)
    values = np.concatenate(out) if out else np.empty((0, len(FALL_OUTPUTS)))
    return pd.DataFrame(values[np.ravel(inverse)], columns=list(FALL_OUTPUTS))
