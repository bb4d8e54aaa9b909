"""The "broomstick" forward-fall model of §3 (eqs. 3.1–3.8, 4.1) and its integration.

Body 1 (torso, legs, head) pivots at the ankle, body 2 (both arms) at the
shoulder. θ1 is body 1's angle to the horizontal, θ2 the arm angle measured
from body 1 (a relative joint angle) and α = π − θ1 − θ2. θ2(t) is prescribed
(eq. 4.1); θ1(t) follows from the sum of the two moment equations (3.3), in
which the shoulder torque M2 cancels (eq. 3.5).

The equation of motion is derived once with sympy from the Newton–Euler form
(eqs. 3.1–3.4) and compiled to plain-float functions, so no sympy expression
is evaluated while integrating. Units here are SI (m, kg, s, N, rad): the FE
stage converts to mm–N–MPa–tonne–s itself.

Two formulations:

``paper``
    eq. 3.5 as printed: body 2's angular acceleration is I2·θ̈2.
``consistent``
    body 2's absolute angle is θ1 + θ2 − π, so its angular acceleration is
    θ̈1 + θ̈2; only with this one does the work–energy theorem hold exactly.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp
from scipy.integrate import quad, solve_ivp

FORMULATIONS = ("paper", "consistent")


class NoContactError(RuntimeError):
    """The hand did not reach the ground within the simulated time."""


@dataclass(frozen=True)
class Subject:
    """Body parameters of §4.1 (SI units).

    Attributes
    ----------
    a1_m, a2_m : float
        Ankle → centre of gravity of body 1, shoulder → centre of gravity of body 2.
    l1_m, l2_m : float
        Ankle → shoulder, shoulder → hand.
    r_m : float
        Ankle → whole-body centre of gravity with the arms along the body (eq. 3.8).
    m1_kg, m2_kg : float
        Masses of body 1 and of both arms.
    I1_kg_m2, I2_kg_m2 : float
        Moments of inertia about the bodies' own centres of gravity.
    I_kg_m2 : float
        Whole-body moment of inertia about the ankle (eq. 3.8).
    theta20_deg : float
        Arm angle at the trip, θ20 of eq. 4.1.
    g_m_s2 : float
        Gravitational acceleration.
    """

    a1_m: float
    a2_m: float
    l1_m: float
    l2_m: float
    r_m: float
    m1_kg: float
    m2_kg: float
    I1_kg_m2: float
    I2_kg_m2: float
    I_kg_m2: float
    theta20_deg: float
    g_m_s2: float

    def body_parameters(self) -> tuple[float, ...]:
        """Values in the order of :data:`PARAMETERS`."""
        return (
            self.a1_m,
            self.a2_m,
            self.l1_m,
            self.l2_m,
            self.m1_kg,
            self.m2_kg,
            self.I1_kg_m2,
            self.I2_kg_m2,
            self.g_m_s2,
        )


@dataclass(frozen=True)
class Contact:
    """Hand–ground contact law of eqs. 3.6–3.7, F_y = k_y |y|³ (1 − b_y ẏ) for y < 0."""

    k_y_N_m3: float
    b_y_s_m: float


@dataclass(frozen=True)
class ArmMotion:
    """Prescribed arm angle θ2(t) of eq. 4.1.

    θ2 = θ20 + (θ2max − θ20) sin²(λt) for t ≤ T and θ2max afterwards. A
    constant arm angle is ``ArmMotion(c, c, 0.0, 0.0)``.
    """

    theta20_rad: float
    theta2max_rad: float
    T_s: float
    lambda_1_s: float

    def __call__(self, t_s: float) -> tuple[float, float, float]:
        """Return θ2 [rad], θ̇2 [rad/s] and θ̈2 [rad/s²] at time ``t_s``."""
        if t_s > self.T_s:
            return self.theta2max_rad, 0.0, 0.0
        rise = self.theta2max_rad - self.theta20_rad
        lam = self.lambda_1_s
        return (
            self.theta20_rad + rise * math.sin(lam * t_s) ** 2,
            rise * lam * math.sin(2.0 * lam * t_s),
            2.0 * rise * lam**2 * math.cos(2.0 * lam * t_s),
        )


def initial_angular_velocity_rad_s(v0_m_s: float, subject: Subject) -> float:
    """θ̇1(0) of eq. 3.8: the walking momentum turned into rotation about the ankle.

    Negative because a forward fall decreases θ1 from 90°.

    Examples
    --------
    >>> s = Subject(1.01, .22, 1.4, .53, 1.03, 61.0, 7.4, 9.9, .232, 82.86, 5.0, 9.81)
    >>> round(initial_angular_velocity_rad_s(1.5, s), 4)
    -1.2754
    """
    return -(subject.m1_kg + subject.m2_kg) * v0_m_s * subject.r_m / subject.I_kg_m2


def contact_force_N(y_m: float, vy_m_s: float, contact: Contact) -> float:
    """Total vertical ground reaction on both hands, eqs. 3.6–3.7, clamped at ≥ 0 N.

    The damping factor 1 − b_y·ẏ turns negative when the hand rebounds faster
    than 1/b_y; the ground cannot pull, hence the clamp.
    """
    if y_m >= 0.0:
        return 0.0
    return max(contact.k_y_N_m3 * (-y_m) ** 3 * (1.0 - contact.b_y_s_m * vy_m_s), 0.0)


#: Symbols of the body parameters, in the order of :meth:`Subject.body_parameters`.
PARAMETERS = sp.symbols("a1 a2 l1 l2 m1 m2 I1 I2 g", positive=True)
#: Symbols of the kinematic state: θ1, θ̇1, θ̈1, θ2, θ̇2, θ̈2 and the contact force F_y.
KINEMATICS = sp.symbols("theta1 omega1 theta1_ddot theta2 omega2 theta2_ddot F_y")


@cache
def equations(formulation: str) -> dict[str, sp.Expr]:
    """Newton–Euler equations of §3.1 reduced to the one-DoF form.

    Returns
    -------
    dict
        ``theta1_ddot`` (θ̈1 solved from eq. 3.5 or its consistent variant),
        ``shoulder_torque`` (M2 from the second eq. 3.3, in terms of θ̈1 too),
        ``energy`` (kinetic + potential energy), ``hand_y`` and ``hand_vy``
        (eq. 3.1's l2 vector, y component and its rate), all in the symbols
        :data:`PARAMETERS` and :data:`KINEMATICS`.
    """
    if formulation not in FORMULATIONS:
        raise ValueError(f"config key fall.formulation: {formulation!r} is not one of {FORMULATIONS}")
    a1, a2, l1, l2, m1, m2, I1, I2, g = PARAMETERS
    th1_s, w1_s, acc1_s, th2_s, w2_s, acc2_s, Fy = KINEMATICS
    t = sp.Symbol("t")
    th1, th2 = sp.Function("th1")(t), sp.Function("th2")(t)
    alpha = sp.pi - th1 - th2

    # eq. 3.1
    x1, y1 = a1 * sp.cos(th1), a1 * sp.sin(th1)
    x2, y2 = l1 * sp.cos(th1) + a2 * sp.cos(alpha), l1 * sp.sin(th1) - a2 * sp.sin(alpha)
    hand_y = l1 * sp.sin(th1) - l2 * sp.sin(alpha)
    Fx = 0  # §3.2: the horizontal reaction is not modelled

    # eq. 3.4
    Px = Fx - m2 * x2.diff(t, 2)
    Py = Fy - m2 * y2.diff(t, 2) - m2 * g
    Rx = m1 * x1.diff(t, 2) - Px
    Ry = m1 * y1.diff(t, 2) + m1 * g - Py

    # eq. 3.3, both moment equations without their inertia terms
    moments_1_without_M2 = (
        a1 * Rx * sp.sin(th1) - a1 * Ry * sp.cos(th1) + (l1 - a1) * Py * sp.cos(th1) - (l1 - a1) * Px * sp.sin(th1)
    )
    moments_2_without_M2 = (
        a2 * Py * sp.cos(alpha)
        + a2 * Px * sp.sin(alpha)
        + (l2 - a2) * Fy * sp.cos(alpha)
        + (l2 - a2) * Fx * sp.sin(alpha)
    )
    body2_angular_acc = th2.diff(t, 2) if formulation == "paper" else th1.diff(t, 2) + th2.diff(t, 2)

    def to_symbols(expr):
        expr = expr.subs({th1.diff(t, 2): acc1_s, th2.diff(t, 2): acc2_s})
        expr = expr.subs({th1.diff(t): w1_s, th2.diff(t): w2_s})
        return expr.subs({th1: th1_s, th2: th2_s})

    # eq. 3.5: the sum of both moment equations, where M2 cancels; linear in θ̈1
    residual = to_symbols(I1 * th1.diff(t, 2) + I2 * body2_angular_acc - moments_1_without_M2 - moments_2_without_M2)
    theta1_ddot = -residual.subs(acc1_s, 0) / residual.diff(acc1_s)

    vx1, vy1, vx2, vy2 = (to_symbols(c.diff(t)) for c in (x1, y1, x2, y2))
    omega2_abs = w1_s + w2_s
    energy = (
        m1 * (vx1**2 + vy1**2) / 2
        + I1 * w1_s**2 / 2
        + m2 * (vx2**2 + vy2**2) / 2
        + I2 * omega2_abs**2 / 2
        + g * (m1 * to_symbols(y1) + m2 * to_symbols(y2))
    )
    return {
        "theta1_ddot": theta1_ddot,
        "shoulder_torque": to_symbols(I2 * body2_angular_acc - moments_2_without_M2),
        "energy": energy,
        "hand_y": to_symbols(hand_y),
        "hand_vy": to_symbols(hand_y.diff(t)),
    }


@dataclass(frozen=True)
class CompiledModel:
    """Plain-float functions of one formulation; arguments are KINEMATICS subsets then PARAMETERS."""

    theta1_ddot: Callable  # (θ1, θ̇1, θ2, θ̇2, θ̈2, F_y, *params)
    hand: Callable  # (θ1, θ̇1, θ2, θ̇2, *params) -> (y, ẏ)
    shoulder_torque: Callable  # (θ1, θ̇1, θ̈1, θ2, θ̇2, θ̈2, F_y, *params)
    energy: Callable  # (θ1, θ̇1, θ2, θ̇2, *params)


@cache
def compiled(formulation: str) -> CompiledModel:
    """Compile :func:`equations` once per formulation (``math``-module lambdas)."""
    eq = equations(formulation)
    th1, w1, acc1, th2, w2, acc2, Fy = KINEMATICS
    state = (th1, w1, th2, w2)
    return CompiledModel(
        theta1_ddot=sp.lambdify((th1, w1, th2, w2, acc2, Fy, *PARAMETERS), eq["theta1_ddot"], "math", cse=True),
        hand=sp.lambdify((*state, *PARAMETERS), (eq["hand_y"], eq["hand_vy"]), "math", cse=True),
        shoulder_torque=sp.lambdify(
            (th1, w1, acc1, th2, w2, acc2, Fy, *PARAMETERS), eq["shoulder_torque"], "math", cse=True
        ),
        energy=sp.lambdify((*state, *PARAMETERS), eq["energy"], "math", cse=True),
    )


@dataclass(frozen=True)
class Solver:
    """ODE solver settings: scipy ``solve_ivp`` method and tolerances."""

    method: str = "DOP853"
    rtol: float = 1e-9
    atol: float = 1e-11


@dataclass(frozen=True)
class FallResult:
    """One integrated fall: piecewise dense solutions of (θ1, θ̇1) and what drove them."""

    name: str
    subject: Subject
    contact: Contact
    arm: ArmMotion
    formulation: str
    t_contact_s: float
    t_end_s: float
    pieces: tuple  # ((t_start_s, t_stop_s, OdeSolution), ...) in time order

    def state(self, t_s: np.ndarray) -> np.ndarray:
        """θ1 [rad] and θ̇1 [rad/s] at times ``t_s`` (shape (2, n))."""
        t_s = np.atleast_1d(np.asarray(t_s, dtype=float))
        starts = np.array([p[0] for p in self.pieces])
        which = np.clip(np.searchsorted(starts, t_s, side="right") - 1, 0, len(self.pieces) - 1)
        out = np.empty((2, t_s.size))
        for k, (_, _, sol) in enumerate(self.pieces):
            mask = which == k
            if mask.any():
                out[:, mask] = sol(t_s[mask])
        return out

    def breakpoints_s(self) -> list[float]:
        """Times where the solution is only piecewise smooth (start, T, contact, end)."""
        return sorted({p[0] for p in self.pieces} | {self.t_end_s})


def _rhs(model: CompiledModel, subject: Subject, contact: Contact, arm: ArmMotion):
    params = subject.body_parameters()
    accel, hand = model.theta1_ddot, model.hand

    def rhs(t_s, s):
        th1, w1 = s
        th2, w2, acc2 = arm(t_s)
        y, vy = hand(th1, w1, th2, w2, *params)
        return (w1, accel(th1, w1, th2, w2, acc2, contact_force_N(y, vy, contact), *params))

    def hand_height(t_s, s):
        return hand(s[0], s[1], arm(t_s)[0], 0.0, *params)[0]

    hand_height.terminal = True
    hand_height.direction = -1
    return rhs, hand_height


def _integrate(rhs, t_span, s0, solver: Solver, breaks, event=None):
    """Integrate over ``t_span`` restarting at every break (θ̈2 jumps there).

    Returns the pieces and, if ``event`` fired, its (time, state).
    """
    edges = [t_span[0], *sorted(b for b in breaks if t_span[0] < b < t_span[1]), t_span[1]]
    pieces, s = [], np.asarray(s0, dtype=float)
    for start, stop in zip(edges[:-1], edges[1:]):
        sol = solve_ivp(
            rhs,
            (start, stop),
            s,
            method=solver.method,
            rtol=solver.rtol,
            atol=solver.atol,
            dense_output=True,
            events=event,
        )
        if sol.status < 0:
            raise RuntimeError(f"fall integration failed at t = {sol.t[-1]:.6g} s: {sol.message}")
        if event is not None and sol.t_events[0].size:
            t_hit = float(sol.t_events[0][0])
            pieces.append((start, t_hit, sol.sol))
            return pieces, (t_hit, sol.y_events[0][0])
        pieces.append((start, stop, sol.sol))
        s = sol.y[:, -1]
    return pieces, None


def simulate_fall(
    name: str,
    subject: Subject,
    contact: Contact,
    arm: ArmMotion,
    theta1_0_rad: float,
    omega1_0_rad_s: float,
    formulation: str = "paper",
    solver: Solver = Solver(),
    t_max_s: float = 3.0,
    window_after_contact_s: float = 0.3,
) -> FallResult:
    """Integrate one fall from the trip to ``window_after_contact_s`` after first hand contact.

    Parameters
    ----------
    name : str
        Scenario name, used in error messages.
    subject, contact, arm : Subject, Contact, ArmMotion
        Body parameters, contact law and prescribed θ2(t).
    theta1_0_rad, omega1_0_rad_s : float
        θ1(0) [rad] and θ̇1(0) [rad/s].
    formulation : {"paper", "consistent"}
    solver : Solver
    t_max_s : float
        Give up if the hand has not touched the ground by then [s].
    window_after_contact_s : float
        Simulated time after first contact [s].

    Raises
    ------
    NoContactError
        If the hand never reaches y = 0 before ``t_max_s``.
    ValueError
        If the hand starts on or below the ground.
    """
    model = compiled(formulation)
    rhs, hand_height = _rhs(model, subject, contact, arm)
    s0 = (theta1_0_rad, omega1_0_rad_s)
    if hand_height(0.0, s0) <= 0.0:
        raise ValueError(f"fall scenario {name}: the hand starts at or below the ground (y(0) <= 0)")
    falling, hit = _integrate(rhs, (0.0, t_max_s), s0, solver, [arm.T_s], event=hand_height)
    if hit is None:
        raise NoContactError(
            f"fall scenario {name}: the hand never reaches the ground within "
            f"t_max_s = {t_max_s:g} s (raise fall.t_max_s or check θ1(0), θ2)"
        )
    t_contact, s_contact = hit
    t_end = t_contact + window_after_contact_s
    impact, _ = _integrate(rhs, (t_contact, t_end), s_contact, solver, [arm.T_s])
    return FallResult(name, subject, contact, arm, formulation, t_contact, t_end, tuple(falling + impact))


def contact_time_s(
    name: str,
    subject: Subject,
    arm: ArmMotion,
    theta1_0_rad: float,
    omega1_0_rad_s: float,
    formulation: str,
    solver: Solver,
    t_max_s: float,
) -> float:
    """Time of first hand contact [s] (the fall up to contact does not depend on the contact law)."""
    model = compiled(formulation)
    rhs, hand_height = _rhs(model, subject, Contact(0.0, 0.0), arm)
    _, hit = _integrate(rhs, (0.0, t_max_s), (theta1_0_rad, omega1_0_rad_s), solver, [arm.T_s], event=hand_height)
    if hit is None:
        raise NoContactError(f"fall scenario {name}: the hand never reaches the ground within t_max_s = {t_max_s:g} s")
    return hit[0]


def sample_fall(result: FallResult, dt_before_contact_s: float, dt_after_contact_s: float) -> dict[str, np.ndarray]:
    """Sample a fall on the output grid of ``grf.csv``.

    Before contact every ``dt_before_contact_s`` from t = 0; then the contact
    instant itself (where ``hand_y_m`` is written as exactly 0, the event
    having located it to solver precision) and every ``dt_after_contact_s``
    after it up to the end of the window.

    Returns
    -------
    dict
        ``t_s``, ``theta1_deg``, ``theta2_deg``, ``hand_y_m``, ``hand_vy_m_s``,
        ``grf_total_N`` (both hands), ``grf_per_hand_N``.
    """
    tc = result.t_contact_s
    before = dt_before_contact_s * np.arange(math.ceil(tc / dt_before_contact_s))
    before = before[before < tc]
    n_after = int(round((result.t_end_s - tc) / dt_after_contact_s))
    t = np.concatenate([before, tc + dt_after_contact_s * np.arange(n_after + 1)])
    th1, w1 = result.state(t)
    arm = np.array([result.arm(ti) for ti in t]).T
    params = result.subject.body_parameters()
    hand = compiled(result.formulation).hand
    y, vy = np.array([hand(a, b, c, d, *params) for a, b, c, d in zip(th1, w1, arm[0], arm[1])]).T
    y[before.size] = 0.0
    force = np.array([contact_force_N(a, b, result.contact) for a, b in zip(y, vy)])
    return {
        "t_s": t,
        "theta1_deg": np.degrees(th1),
        "theta2_deg": np.degrees(arm[0]),
        "hand_y_m": y,
        "hand_vy_m_s": vy,
        "grf_total_N": force,
        "grf_per_hand_N": force / 2.0,
    }


def work_energy_balance(result: FallResult) -> dict[str, float]:
    """Energy change and external work over a whole simulated fall [J].

    The ankle reaction does no work (fixed pivot) and the shoulder force P is
    internal, so ΔE = W(M2) + W(F): the work of the shoulder torque on the
    relative angle θ2 (M2 from the second eq. 3.3) and of the ground force on
    the hand. Holds exactly only for ``formulation="consistent"``.

    Returns
    -------
    dict
        ``delta_energy_J``, ``shoulder_work_J``, ``contact_work_J``,
        ``arm_jump_energy_J`` (energy step where θ2 jumps at t = T, zero when
        λT = π/2) and ``residual_J`` (ΔE − W(M2) − W(F) − jump).
    """
    model = compiled(result.formulation)
    params = result.subject.body_parameters()

    def powers(t_s):
        th1, w1 = result.state(t_s)[:, 0]
        th2, w2, acc2 = result.arm(t_s)
        y, vy = model.hand(th1, w1, th2, w2, *params)
        force = contact_force_N(y, vy, result.contact)
        acc1 = model.theta1_ddot(th1, w1, th2, w2, acc2, force, *params)
        torque = model.shoulder_torque(th1, w1, acc1, th2, w2, acc2, force, *params)
        return torque * w2, force * vy

    edges = result.breakpoints_s()
    shoulder = contact = 0.0
    for a, b in zip(edges[:-1], edges[1:]):
        shoulder += quad(lambda t: powers(t)[0], a, b, epsabs=1e-10, epsrel=1e-12, limit=400)[0]
        contact += quad(lambda t: powers(t)[1], a, b, epsabs=1e-10, epsrel=1e-12, limit=400)[0]

    def energy(t_s):
        th1, w1 = result.state(t_s)[:, 0]
        th2, w2, _ = result.arm(t_s)
        return model.energy(th1, w1, th2, w2, *params)

    # With Table 2's T, λ (λT ≠ π/2) θ2 and θ̇2 jump at t = T: an impulsive
    # shoulder torque whose work is the energy step there.
    jump = 0.0
    T = result.arm.T_s
    if 0.0 < T < result.t_end_s:
        th1, w1 = result.state(T)[:, 0]
        th2_before, w2_before, _ = result.arm(T)
        jump = model.energy(th1, w1, result.arm.theta2max_rad, 0.0, *params) - model.energy(
            th1, w1, th2_before, w2_before, *params
        )
    delta = energy(result.t_end_s) - energy(0.0)
    return {
        "delta_energy_J": delta,
        "shoulder_work_J": shoulder,
        "contact_work_J": contact,
        "arm_jump_energy_J": jump,
        "residual_J": delta - shoulder - contact - jump,
    }
