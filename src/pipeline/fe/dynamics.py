"""Static, modal and transient solution of M ü + C u̇ + K u = f(t) p (paper §6.3).

The load's spatial pattern p is fixed and only its magnitude f(t) varies, so
a transient response is stored as ``u(t) = vectors @ coeffs[:, t]``: for the
direct method ``vectors`` is the displacement history itself, for the modal
method it is the static shape plus the lowest modes, which keeps the cost of
a transient close to that of one static solve.

Time integration: Newmark average acceleration (γ = ½, β = ¼; unconditionally
stable, no numerical damping), constant Δt so the effective matrix is
factorised once, zero initial displacement and velocity at hand contact.
Damping is Rayleigh, C = α M + β K.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import LinearOperator, eigsh

from pipeline.fe.model import FEModel
from pipeline.fe.solver import factorize, one_blas_thread
from pipeline.logs import Progress

NEWMARK_GAMMA = 0.5
NEWMARK_BETA = 0.25


@dataclass
class Response:
    """Displacement history ``u(t_k) = vectors @ coeffs[:, k]`` (full DOF vectors, mm)."""

    t_s: np.ndarray
    vectors: np.ndarray
    coeffs: np.ndarray

    def displacement_mm(self, step: int) -> np.ndarray:
        """Full DOF displacement vector (mm) at time step ``step``."""
        return self.vectors @ self.coeffs[:, step]

    def max_displacement_mm(self, steps_per_block: int = 64) -> np.ndarray:
        """Largest nodal displacement magnitude (mm) at each time, computed in blocks of steps to bound memory."""
        out = np.empty(self.coeffs.shape[1])
        for start in range(0, out.size, steps_per_block):
            block = (self.vectors @ self.coeffs[:, start : start + steps_per_block]).reshape(
                -1, 3, out[start : start + steps_per_block].size
            )
            out[start : start + steps_per_block] = np.sqrt((block**2).sum(axis=1)).max(axis=0)
        return out

    def element_strains(self, strain_op: sp.csr_matrix) -> np.ndarray:
        """Element mean strains, shape (n_elements, n_times, 6)."""
        per_vector = (strain_op @ self.vectors).reshape(-1, 6, self.vectors.shape[1])
        return np.einsum("ecv,vt->etc", per_vector, self.coeffs, optimize=True)


def _expand(model: FEModel, u_free: np.ndarray) -> np.ndarray:
    full = np.zeros((model.basis.N,) + u_free.shape[1:])
    full[model.free] = u_free
    return full


def _reduced(model: FEModel) -> tuple[sp.csc_matrix, sp.csc_matrix, np.ndarray]:
    free = model.free
    return (
        sp.csc_matrix(model.K[free][:, free]),
        sp.csc_matrix(model.M[free][:, free]),
        model.load_unit_N[free],
    )


def static_unit_displacement(model: FEModel) -> np.ndarray:
    """Displacement (mm) under a 1 N resultant force; scale by the force in N."""
    K, _, p = _reduced(model)
    return _expand(model, factorize(K)(p))


def natural_modes(model: FEModel, n_modes: int, solve_K: Callable | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Lowest natural frequencies and mass-normalised mode shapes of the fixed bone.

    Returns
    -------
    frequencies_Hz : ndarray, shape (n_modes,)
    modes : ndarray, shape (n_dofs, n_modes)
        Full DOF vectors with φᵀ M φ = I.
    """
    K, M, _ = _reduced(model)
    solve_K = solve_K or factorize(K)
    op_inv = LinearOperator(K.shape, matvec=solve_K, dtype=float)
    start = np.ones(K.shape[0])
    with one_blas_thread():
        omega2, phi = eigsh(K, k=n_modes, M=M, sigma=0.0, which="LM", OPinv=op_inv, v0=start)
    order = np.argsort(omega2)
    return np.sqrt(np.abs(omega2[order])) / (2.0 * np.pi), _expand(model, phi[:, order])


def _newmark(
    solve_eff: Callable,
    apply_M: Callable,
    apply_C: Callable,
    p: np.ndarray,
    force: np.ndarray,
    a_start: np.ndarray,
    dt_s: float,
) -> np.ndarray:
    """Average-acceleration Newmark from rest; returns displacements (n, n_times)."""
    c0 = 1.0 / (NEWMARK_BETA * dt_s**2)
    c1 = NEWMARK_GAMMA / (NEWMARK_BETA * dt_s)
    c2 = 1.0 / (NEWMARK_BETA * dt_s)
    c3 = 1.0 / (2.0 * NEWMARK_BETA) - 1.0
    c4 = NEWMARK_GAMMA / NEWMARK_BETA - 1.0
    c5 = 0.5 * dt_s * (NEWMARK_GAMMA / NEWMARK_BETA - 2.0)
    u = np.zeros_like(p)
    v = np.zeros_like(p)
    a = a_start
    history = np.zeros(p.shape + (force.size,))
    progress = Progress(f"Newmark time steps ({p.shape[0]} unknowns)", force.size - 1)
    for k in range(1, force.size):
        rhs = force[k] * p + apply_M(c0 * u + c2 * v + c3 * a) + apply_C(c1 * u + c4 * v + c5 * a)
        u_new = solve_eff(rhs)
        a_new = c0 * (u_new - u) - c2 * v - c3 * a
        v = v + dt_s * ((1.0 - NEWMARK_GAMMA) * a + NEWMARK_GAMMA * a_new)
        u, a = u_new, a_new
        history[..., k] = u
        progress.update(k)
    return history


def _effective_coefficients(dt_s: float, alpha_per_s: float, beta_s: float) -> tuple[float, float]:
    """K_eff = k_coef K + m_coef M for Newmark with Rayleigh damping."""
    c0 = 1.0 / (NEWMARK_BETA * dt_s**2)
    c1 = NEWMARK_GAMMA / (NEWMARK_BETA * dt_s)
    return 1.0 + c1 * beta_s, c0 + c1 * alpha_per_s


def transient_direct(
    model: FEModel, t_s: np.ndarray, force_N: np.ndarray, alpha_per_s: float, beta_s: float
) -> Response:
    """Direct Newmark on all DOFs (the reference the modal method is tested against).

    Parameters
    ----------
    t_s, force_N : ndarray
        Uniform time grid from contact (s) and GRF magnitude (N) on it.
    alpha_per_s, beta_s : float
        Rayleigh coefficients: C = α M + β K.
    """
    dt_s = float(t_s[1] - t_s[0])
    K, M, p = _reduced(model)
    k_coef, m_coef = _effective_coefficients(dt_s, alpha_per_s, beta_s)
    solve_eff = factorize(k_coef * K + m_coef * M)
    a_start = factorize(M)(force_N[0] * p) if force_N[0] != 0.0 else np.zeros_like(p)
    with one_blas_thread():
        history = _newmark(
            solve_eff,
            lambda x: M @ x,
            lambda x: alpha_per_s * (M @ x) + beta_s * (K @ x),
            p,
            np.asarray(force_N, dtype=float),
            a_start,
            dt_s,
        )
    return Response(t_s=np.asarray(t_s), vectors=_expand(model, history), coeffs=np.eye(force_N.size))


def transient_modal(
    model: FEModel,
    t_s: np.ndarray,
    force_N: np.ndarray,
    alpha_per_s: float,
    beta_s: float,
    n_modes: int,
) -> tuple[Response, np.ndarray]:
    """Mode superposition with static correction (mode-acceleration method).

    The lowest ``n_modes`` modal equations q̈ + (α + β ω²) q̇ + ω² q = φᵀp f(t)
    are integrated with the same Newmark scheme as :func:`transient_direct`,
    and the truncated modes respond quasi-statically:
    u = f(t) K⁻¹p + Σ φ_i (q_i − φ_iᵀp f(t) / ω_i²).

    Returns
    -------
    response : Response
    frequencies_Hz : ndarray, shape (n_modes,)
    """
    dt_s = float(t_s[1] - t_s[0])
    K, _, p = _reduced(model)
    solve_K = factorize(K)
    u_unit = _expand(model, solve_K(p))
    frequencies_Hz, modes = natural_modes(model, n_modes, solve_K)
    omega2 = (2.0 * np.pi * frequencies_Hz) ** 2
    g = modes.T @ model.load_unit_N
    damping = alpha_per_s + beta_s * omega2
    k_coef, m_coef = _effective_coefficients(dt_s, alpha_per_s, beta_s)
    force_N = np.asarray(force_N, dtype=float)
    q = _newmark(
        lambda r: r / (k_coef * omega2 + m_coef),
        lambda x: x,
        lambda x: damping * x,
        g,
        force_N,
        force_N[0] * g,
        dt_s,
    )
    coeffs = np.vstack([force_N[None, :], q - np.outer(g / omega2, force_N)])
    return Response(t_s=np.asarray(t_s), vectors=np.column_stack([u_unit, modes]), coeffs=coeffs), frequencies_Hz


def solve(
    model: FEModel, t_s: np.ndarray, force_N: np.ndarray, settings: dict
) -> tuple[np.ndarray, Response, np.ndarray]:
    """Static unit response, transient response and natural frequencies of one case.

    Parameters
    ----------
    settings : dict
        The ``fe`` config block: ``method`` (``modal``/``direct``), ``n_modes``,
        ``rayleigh.alpha_per_s``, ``rayleigh.beta_s``.

    Returns
    -------
    u_unit_mm : ndarray, shape (n_dofs,)
        Static displacement under a 1 N resultant.
    response : Response
    frequencies_Hz : ndarray, shape (n_modes,)
    """
    alpha, beta = settings["rayleigh"]["alpha_per_s"], settings["rayleigh"]["beta_s"]
    with one_blas_thread():
        if settings["method"] == "modal":
            response, frequencies_Hz = transient_modal(model, t_s, force_N, alpha, beta, settings["n_modes"])
            return response.vectors[:, 0], response, frequencies_Hz
        frequencies_Hz, _ = natural_modes(model, settings["n_modes"])
        return static_unit_displacement(model), transient_direct(model, t_s, force_N, alpha, beta), frequencies_Hz
