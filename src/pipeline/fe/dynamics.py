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

Linear algebra: up to :data:`DIRECT_MAX_FREE_DOFS` free DOFs the constrained
stiffness is factorised once by CHOLMOD and the modes come from ARPACK's
shift-invert Lanczos on that factor; above it (CHOLMOD's factor of a 943k-DOF
10-node model needs 7.3 GB) the static solutions use PCG with the two-level
preconditioner of :class:`pipeline.fe.solver.TwoLevelSolver` and the modes
LOBPCG started from the 4-node modes of the same mesh (docs/decisions.md,
"FE at 200k elements"). Several load cases on one model (Table 3's angles)
share the factorisation or the preconditioner and the modes
(:func:`solve_load_cases`).
"""

from __future__ import annotations

import functools
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import LinearOperator, eigsh

from pipeline.fe import elasticity
from pipeline.fe.model import FEModel
from pipeline.fe.solver import (
    LOBPCG_ITERATIONS,
    RowSplit,
    TwoLevelSolver,
    factorize,
    large_array_memory,
    lobpcg_lowest,
    one_blas_thread,
)
from pipeline.fe.strain_stress import StrainHistory, in_chunks
from pipeline.logs import Progress

NEWMARK_GAMMA = 0.5
NEWMARK_BETA = 0.25
#: above this many free DOFs K is solved iteratively (two-level PCG) instead of factorised: at 265k free DOFs
#: (57k 10-node tets) the two are about as fast, at 943k the factor alone needs 7.3 GB and 104 s
DIRECT_MAX_FREE_DOFS = 300_000
#: nodes per chunk of :meth:`Response.max_displacement_mm`
NODES_PER_CHUNK = 2048
#: guard vectors LOBPCG carries beyond the wanted modes (speeds up convergence of the last wanted one)
LOBPCG_GUARD_VECTORS = 4

log = logging.getLogger(__name__)
#: wall time (s) of the phases of the last modal solve: ``system`` (factorisation or preconditioner set-up),
#: ``static``, ``modes``, ``newmark`` — for the log and benchmarks/bench_fe.py
PHASE_TIMES: dict[str, float] = {}


@dataclass
class Response:
    """Displacement history ``u(t_k) = vectors @ coeffs[:, k]`` (full DOF vectors, mm)."""

    t_s: np.ndarray
    vectors: np.ndarray
    coeffs: np.ndarray

    def displacement_mm(self, step: int) -> np.ndarray:
        """Full DOF displacement vector (mm) at time step ``step``."""
        return self.vectors @ self.coeffs[:, step]

    def max_displacement_mm(self) -> np.ndarray:
        """Largest nodal displacement magnitude (mm) at each time.

        Nodes in chunks (on two threads), each over all steps: the squared magnitudes of a chunk stay in
        cache, and the square root is taken of the maxima only (the same values: the root is monotonic).
        """
        nodal = self.vectors.reshape(-1, 3, self.vectors.shape[1])

        def chunk(nodes: slice) -> np.ndarray:
            x, y, z = (nodal[nodes, a] @ self.coeffs for a in range(3))
            np.square(x, out=x)
            x += np.square(y, out=y)
            x += np.square(z, out=z)
            return x.max(axis=0)

        return np.sqrt(np.max(in_chunks(nodal.shape[0], NODES_PER_CHUNK, chunk), axis=0))

    def element_strains(self, strain_op: sp.csr_matrix) -> StrainHistory:
        """Element mean strains, shape (n_elements, n_times, 6), evaluated on demand.

        An array-like :class:`~pipeline.fe.strain_stress.StrainHistory`: ``[:, k]`` and
        ``[:, a:b]`` compute only those steps, ``np.asarray`` the whole history,
        :func:`~pipeline.fe.strain_stress.equivalent_strain` works through it in blocks.
        """
        return StrainHistory(RowSplit(strain_op) @ self.vectors, self.coeffs)


def _expand(model: FEModel, u_free: np.ndarray) -> np.ndarray:
    full = np.zeros((model.basis.N,) + u_free.shape[1:])
    full[model.free] = u_free
    return full


def _submatrix(matrix: sp.spmatrix, keep: np.ndarray) -> sp.csr_matrix:
    """``matrix[keep][:, keep]`` for sorted ``keep``: scipy's row selection, then the columns in one O(nnz) pass.

    scipy's column selection goes through a sparse product and took 5 s on a 943k-DOF stiffness.
    """
    rows = sp.csr_matrix(matrix)[keep]
    new_index = np.full(matrix.shape[1], -1, dtype=rows.indices.dtype)
    new_index[keep] = np.arange(keep.size, dtype=rows.indices.dtype)
    columns = new_index[rows.indices]
    inside = columns >= 0
    kept_before = np.concatenate([[0], np.cumsum(inside, dtype=np.int64)])
    indptr = kept_before[rows.indptr]
    return sp.csr_matrix((rows.data[inside], columns[inside], indptr), shape=(keep.size, keep.size))


def _reduced(model: FEModel) -> tuple[sp.csr_matrix, sp.csr_matrix, np.ndarray]:
    """Stiffness, mass and unit load on the free DOFs."""
    free = model.free
    return _submatrix(model.K, free), _submatrix(model.M, free), model.load_unit_N[free]


class _DirectSystem:
    """CHOLMOD factor of the constrained K; modes by shift-invert Lanczos (ARPACK) on it."""

    def __init__(self, model: FEModel, solve_K: Callable | None = None):
        self.model = model
        self.K, self.M, _ = _reduced(model)
        self.solve_free = solve_K or factorize(self.K)

    def solve(self, B: np.ndarray) -> np.ndarray:
        """Displacements (full DOF vectors) under full-length load vectors B (n,) or (n, k)."""
        return _expand(self.model, self.solve_free(B[self.model.free]))

    def modes(self, n_modes: int) -> tuple[np.ndarray, np.ndarray]:
        op_inv = LinearOperator(self.K.shape, matvec=self.solve_free, dtype=float)
        omega2, phi = eigsh(
            self.K, k=n_modes, M=self.M, sigma=0.0, which="LM", OPinv=op_inv, v0=np.ones(self.K.shape[0])
        )
        return omega2, _expand(self.model, phi)


class _TwoLevelSystem:
    """Two-level PCG for K (no factor of K); modes by LOBPCG from the 4-node modes of the same mesh."""

    def __init__(self, model: FEModel):
        self.model = model
        mesh = model.basis.mesh
        constrained = np.zeros(model.basis.N, dtype=bool)
        constrained[model.fixed] = True
        coarse_free = model.free[model.free < 3 * mesh.nvertices]  # vertex DOFs are numbered alike on both levels
        prolongation = sp.csc_matrix(elasticity.vertex_prolongation(model.basis))[:, coarse_free]
        # coarse level: the Galerkin products Pᵀ K P and Pᵀ M P on the 4-node space (no 4-node assembly); the
        # smoother in the model's numbering, whose vertices build_model numbered along a space-filling curve
        self.solver = TwoLevelSolver(model.K, constrained, prolongation)
        coarse_K = self.solver.coarse_matrix
        self.coarse_M = self.solver.galerkin(model.M)
        self.M = RowSplit(model.M)
        log.info("two-level solver: %d DOFs, %d coarse (4-node) DOFs", model.basis.N, coarse_K.shape[0])

    def solve(self, B: np.ndarray) -> np.ndarray:
        return self.solver.solve(B)

    @large_array_memory()
    def modes(self, n_modes: int) -> tuple[np.ndarray, np.ndarray]:
        """LOBPCG on the 10-node K, M from the 4-node modes (≈ 6 % stiffer) interpolated onto all nodes."""
        solver = self.solver
        n_start = min(n_modes + LOBPCG_GUARD_VECTORS, solver.coarse_matrix.shape[0] - 1)
        op_inv = LinearOperator(solver.coarse_matrix.shape, matvec=solver.coarse_solve, dtype=float)
        _, coarse_phi = eigsh(
            solver.coarse_matrix,
            k=n_start,
            M=self.coarse_M,
            sigma=0.0,
            which="LM",
            OPinv=op_inv,
            v0=np.ones(solver.coarse_matrix.shape[0]),
            tol=1e-4,  # only a start for LOBPCG, 6 % off the 10-node modes: 34 solves instead of 43 (206k tets)
        )
        M = _MaskedProduct(self.M, solver)
        # the V-cycle's work arrays are released after each block: its update's new blocks take their place
        precondition = functools.partial(solver.precondition, keep_workspace=False)
        return lobpcg_lowest(solver, M, precondition, solver.prolongation @ coarse_phi, n_modes)


class _MaskedProduct:
    """Π A X for a RowSplit A (the constrained mass on full-length vectors)."""

    def __init__(self, matrix: RowSplit, solver: TwoLevelSolver):
        self.matrix, self.solver = matrix, solver

    def __matmul__(self, X: np.ndarray) -> np.ndarray:
        return self.solver.mask(self.matrix @ X)


def _system(model: FEModel, method: str = "auto"):
    """CHOLMOD up to :data:`DIRECT_MAX_FREE_DOFS` free DOFs (or ``method="direct"``), else two-level PCG."""
    iterative = method == "iterative" or (method == "auto" and model.free.size > DIRECT_MAX_FREE_DOFS)
    if iterative and elasticity.element_order_of(model.basis) == 10:
        return _TwoLevelSystem(model)
    return _DirectSystem(model)


def static_unit_displacement(model: FEModel) -> np.ndarray:
    """Displacement (mm) under a 1 N resultant force; scale by the force in N."""
    with one_blas_thread():
        return _system(model).solve(model.load_unit_N)


def natural_modes(model: FEModel, n_modes: int, solve_K: Callable | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Lowest natural frequencies and mass-normalised mode shapes of the fixed bone.

    Parameters
    ----------
    solve_K : callable, optional
        A solver of the constrained stiffness on the free DOFs (e.g. a factor
        already at hand); without it the model's own system is set up.

    Returns
    -------
    frequencies_Hz : ndarray, shape (n_modes,)
    modes : ndarray, shape (n_dofs, n_modes)
        Full DOF vectors with φᵀ M φ = I.
    """
    with one_blas_thread():
        system = _DirectSystem(model, solve_K) if solve_K is not None else _system(model)
        return _frequencies_and_modes(system, n_modes)


def _frequencies_and_modes(system, n_modes: int) -> tuple[np.ndarray, np.ndarray]:
    omega2, phi = system.modes(n_modes)
    order = np.argsort(omega2)
    return np.sqrt(np.abs(omega2[order])) / (2.0 * np.pi), phi[:, order]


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
    (response,), frequencies_Hz = _modal_cases([model], t_s, force_N, alpha_per_s, beta_s, n_modes)
    return response, frequencies_Hz


def modal_coefficients(
    frequencies_Hz: np.ndarray,
    participation: np.ndarray,
    t_s: np.ndarray,
    force_N: np.ndarray,
    alpha_per_s: float,
    beta_s: float,
) -> np.ndarray:
    """Coefficients (1 + n_modes, n_times) of [K⁻¹p, φ₁ … φₙ] in the modal response to ``force_N(t) · p``.

    The modal equations q̈ + (α + β ω²) q̇ + ω² q = φᵀp f(t) by the Newmark scheme of
    :func:`transient_direct`, with static correction: u = f(t) K⁻¹p + Σ φⱼ (qⱼ − φⱼᵀp f(t) / ωⱼ²).

    Parameters
    ----------
    frequencies_Hz : ndarray, shape (n_modes,)
    participation : ndarray, shape (n_modes,)
        φⱼᵀp of the load vector p.
    """
    omega2 = (2.0 * np.pi * np.asarray(frequencies_Hz)) ** 2
    g = np.asarray(participation, dtype=float)
    dt_s = float(t_s[1] - t_s[0])
    k_coef, m_coef = _effective_coefficients(dt_s, alpha_per_s, beta_s)
    force_N = np.asarray(force_N, dtype=float)
    q = _newmark(
        lambda r: r / (k_coef * omega2 + m_coef),
        lambda x: x,
        lambda x: (alpha_per_s + beta_s * omega2) * x,
        g,
        force_N,
        force_N[0] * g,
        dt_s,
    )
    return np.vstack([force_N[None, :], q - np.outer(g / omega2, force_N)])


@large_array_memory()
def _modal_cases(models, t_s, force_N, alpha_per_s, beta_s, n_modes, method="auto"):
    """Modal transients of models sharing K and M (one system, one set of modes), one response per load vector."""
    PHASE_TIMES.clear()
    started = time.perf_counter()

    def phase(name):
        nonlocal started
        now = time.perf_counter()
        PHASE_TIMES[name] = now - started
        started = now

    with one_blas_thread():
        system = _system(models[0], method)
        phase("system")
        loads = np.column_stack([m.load_unit_N for m in models])
        u_unit = system.solve(loads)
        phase("static")
        frequencies_Hz, modes = _frequencies_and_modes(system, n_modes)
        phase("modes")
    responses = []
    for case, model in enumerate(models):
        coeffs = modal_coefficients(frequencies_Hz, modes.T @ model.load_unit_N, t_s, force_N, alpha_per_s, beta_s)
        vectors = np.column_stack([u_unit[:, case], modes])
        responses.append(Response(t_s=np.asarray(t_s), vectors=vectors, coeffs=coeffs))
    phase("newmark")
    iterations = ""
    if isinstance(system, _TwoLevelSystem):
        PHASE_TIMES["pcg_iterations"] = system.solver.iterations[-1]
        PHASE_TIMES["lobpcg_iterations"] = LOBPCG_ITERATIONS[-1]
        iterations = f" (PCG {system.solver.iterations[-1]}, LOBPCG {LOBPCG_ITERATIONS[-1]} iterations)"
    log.info(
        "%s, %d load case(s): set-up %.1f s, static %.1f s, %d modes %.1f s, Newmark %.2f s%s",
        type(system).__name__.strip("_"),
        len(models),
        PHASE_TIMES["system"],
        PHASE_TIMES["static"],
        n_modes,
        PHASE_TIMES["modes"],
        PHASE_TIMES["newmark"],
        iterations,
    )
    return responses, frequencies_Hz


def _check_shared(models: list[FEModel]) -> None:
    first = models[0]
    for m in models[1:]:
        if m.K is not first.K or m.M is not first.M or not np.array_equal(m.fixed, first.fixed):
            raise ValueError("load cases solved together must share the model's K, M and fixed DOFs")


def solve_load_cases(
    models: list[FEModel], t_s: np.ndarray, force_N: np.ndarray, settings: dict
) -> list[tuple[np.ndarray, Response, np.ndarray]]:
    """:func:`solve` for several load cases of one model (e.g. Table 3's φ_arm) at the cost of about one.

    The models must share K, M and the fixed DOFs and differ only in
    ``load_unit_N`` (:meth:`pipeline.fe.model.FEModel.redirected`): K is factorised (or its
    preconditioner set up) once, the static responses are one block solve and
    the modes are computed once. With ``method: direct`` every case runs its
    own direct Newmark.

    Returns
    -------
    list of (u_unit_mm, Response, frequencies_Hz), one per model.
    """
    _check_shared(models)
    alpha, beta = settings["rayleigh"]["alpha_per_s"], settings["rayleigh"]["beta_s"]
    if settings["method"] == "modal":
        responses, frequencies_Hz = _modal_cases(models, t_s, force_N, alpha, beta, settings["n_modes"])
        return [(r.vectors[:, 0], r, frequencies_Hz) for r in responses]
    with one_blas_thread():
        system = _system(models[0])
        u_unit = system.solve(np.column_stack([m.load_unit_N for m in models]))
        frequencies_Hz, _ = _frequencies_and_modes(system, settings["n_modes"])
    return [
        (u_unit[:, i], transient_direct(m, t_s, force_N, alpha, beta), frequencies_Hz) for i, m in enumerate(models)
    ]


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
    return solve_load_cases([model], t_s, force_N, settings)[0]
