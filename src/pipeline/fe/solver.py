"""Sparse symmetric positive-definite factorisation.

CHOLMOD (scikit-sparse) was chosen over SuperLU and PARDISO by measurement
(docs/decisions.md, section "FE solver and assembly"): it factorises the
10-node-tet stiffness of a radius mesh several times faster, and a factor is
reused for every time step, so its cost is paid once per analysis. METIS
ordering gave 7 % less fill than AMD on the phantom radius and skips the
second analysis CHOLMOD's default ordering runs.

For 10-node models too large to factorise (the factor of a 943k-DOF stiffness
held 916 M non-zeros, 7.3 GB) :class:`TwoLevelSolver` solves K by PCG with a
two-level preconditioner and :func:`lobpcg_lowest` finds the lowest modes
(docs/decisions.md, "FE at 200k elements").
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import scipy.linalg
import scipy.sparse as sp
from scipy.sparse.linalg import LinearOperator, eigsh
from sksparse.cholmod import CholmodNotPositiveDefiniteError, cholesky
from threadpoolctl import threadpool_limits


def factorize(matrix: sp.spmatrix) -> Callable[[np.ndarray], np.ndarray]:
    """Cholesky-factorise a sparse SPD matrix once and return its solve function.

    Parameters
    ----------
    matrix : scipy.sparse matrix, shape (n, n)
        Symmetric positive definite (e.g. a constrained stiffness in N/mm).

    Returns
    -------
    callable
        ``solve(b)`` for ``b`` of shape (n,) or (n, k), returning ``matrix⁻¹ b``.

    Raises
    ------
    RuntimeError
        If the matrix is not positive definite (an unconstrained rigid mode,
        or a non-positive modulus that slipped through validation).
    """
    try:
        with one_blas_thread():
            factor = cholesky(sp.csc_matrix(matrix), ordering_method="metis")
    except CholmodNotPositiveDefiniteError as err:
        raise RuntimeError(f"FE matrix is not positive definite ({err}): the model has a rigid-body mode") from err
    return factor


@contextlib.contextmanager
def one_blas_thread() -> Iterator[None]:
    """Run many small solves with every BLAS pool limited to one thread.

    CHOLMOD (Debian OpenBLAS), numpy and scipy (their own OpenBLAS builds)
    each keep a spinning thread pool; interleaving their calls in a time loop
    or an eigen-solver oversubscribes two cores and made each back-solve 5–10×
    slower; on a machine shared with other jobs the factorisation itself was
    also faster single-threaded (docs/decisions.md, section "FE solver and assembly").
    """
    with threadpool_limits(limits=1):
        yield


#: worker threads for sparse products with a block of vectors (scipy's sparse kernels release the GIL)
MATMAT_THREADS = 2
#: Chebyshev smoothing degree of the two-level V-cycle (28 PCG iterations to 1e-10 on 265k DOFs; 94 with
#: one damped Jacobi step; 21 with degree 3 but more products per iteration)
CHEBYSHEV_DEGREE = 2
#: iterations of each :func:`lobpcg_lowest` call (for logs and benchmarks)
LOBPCG_ITERATIONS: list[int] = []


class RowSplit:
    """``A @ X`` with A's rows split across threads (views of A's arrays, no copy).

    scipy's CSR kernels release the GIL, so a product with a block of vectors runs
    on both cores (≈ 1.8× faster for 8–16 columns; a single vector is memory-bound
    and gains nothing, so it runs on one thread).
    """

    def __init__(self, matrix: sp.csr_matrix, threads: int = MATMAT_THREADS):
        self.matrix = sp.csr_matrix(matrix)
        self.shape = self.matrix.shape
        bounds = np.searchsorted(self.matrix.indptr, np.linspace(0, self.matrix.nnz, threads + 1))
        bounds[0], bounds[-1] = 0, self.shape[0]
        self.parts = []
        for r0, r1 in zip(bounds[:-1], bounds[1:]):
            lo, hi = self.matrix.indptr[r0], self.matrix.indptr[r1]
            # arrays set after construction: scipy's constructor would copy a view of less than half its base
            part = sp.csr_matrix((r1 - r0, self.shape[1]), dtype=self.matrix.dtype)
            part.data, part.indices = self.matrix.data[lo:hi], self.matrix.indices[lo:hi]
            part.indptr = self.matrix.indptr[r0 : r1 + 1] - lo
            self.parts.append((r0, r1, part))

    def __matmul__(self, X: np.ndarray) -> np.ndarray:
        if X.ndim == 1 or X.shape[1] < 4 or len(self.parts) == 1:
            return self.matrix @ X
        out = np.empty((self.shape[0], X.shape[1]))
        X = np.ascontiguousarray(X)

        def run(part):
            r0, r1, block = part
            out[r0:r1] = block @ X

        with ThreadPoolExecutor(len(self.parts)) as pool:
            list(pool.map(run, self.parts))
        return out


def nodal_block_inverse(matrix: sp.csr_matrix, constrained: np.ndarray) -> np.ndarray:
    """Inverses of the 3 × 3 diagonal (node) blocks of ``matrix``, (n/3, 3, 3).

    Rows and columns of ``constrained`` DOFs are replaced by the identity, so
    the inverse leaves a zero there zero and never couples it to a free DOF.
    """
    n = matrix.shape[0]
    blocks = np.zeros((n // 3, 3, 3))
    diagonals = {k: matrix.diagonal(k) for k in range(-2, 3)}  # entries (i, i + k), indexed by min(row, column)
    for a in range(3):
        for c in range(3):
            blocks[:, a, c] = diagonals[c - a][np.arange(min(a, c), n - abs(c - a), 3)]
    mask = constrained.reshape(-1, 3)
    blocks[mask[:, :, None] | mask[:, None, :]] = 0.0
    for a in range(3):
        blocks[mask[:, a], a, a] = 1.0
    return np.linalg.inv(blocks)


class TwoLevelSolver:
    """K⁻¹ of a constrained 10-node-tet stiffness without factorising it: PCG with a two-level preconditioner.

    Coarse level: the 4-node (vertex) stiffness of the same mesh, factorised by
    CHOLMOD (7× fewer DOFs, far less fill than the 10-node factor); fine level:
    Chebyshev smoothing on the 3 × 3 nodal block Jacobi of K. One symmetric
    V-cycle (smooth, coarse correction, smooth) per PCG iteration. Vectors are
    full-length DOF vectors that are zero at the constrained DOFs: the operator
    is Π K Π on them (Π zeroes constrained DOFs), so no constrained copy of K
    is formed. Memory is K's plus a few vectors and the coarse factor, where
    CHOLMOD's factor of a 943k-DOF 10-node stiffness held 916 M non-zeros
    (7.3 GB; docs/decisions.md, "FE at 200k elements").

    Parameters
    ----------
    matrix : scipy.sparse matrix, shape (n, n)
        Unconstrained fine-level stiffness (N/mm), DOFs in node triples.
    constrained : ndarray of bool, shape (n,)
        Fixed DOFs.
    prolongation : scipy.sparse matrix, shape (n, n_coarse)
        Coarse → fine interpolation onto the unconstrained coarse DOFs.
    coarse_matrix : scipy.sparse matrix, shape (n_coarse, n_coarse)
        SPD coarse matrix (the 4-node stiffness restricted to its unconstrained DOFs).
    """

    def __init__(
        self, matrix: sp.spmatrix, constrained: np.ndarray, prolongation: sp.spmatrix, coarse_matrix: sp.spmatrix
    ):
        self.matrix = RowSplit(matrix)
        self.constrained = np.asarray(constrained, dtype=bool)
        prolongation = sp.csr_matrix(prolongation, copy=True)
        prolongation.data[np.repeat(self.constrained, np.diff(prolongation.indptr))] = 0.0
        prolongation.eliminate_zeros()
        self.prolongation = prolongation
        self.restriction = prolongation.T.tocsr()
        self.coarse_matrix = sp.csr_matrix(coarse_matrix)
        self.coarse_solve = factorize(self.coarse_matrix)
        self.block_inverse = nodal_block_inverse(self.matrix.matrix, self.constrained)
        # as a block-diagonal sparse matrix: one C product instead of a batched einsum (3× faster on 16 columns)
        n_nodes = self.block_inverse.shape[0]
        self.jacobi_matrix = sp.bsr_matrix(
            (self.block_inverse, np.arange(n_nodes), np.arange(n_nodes + 1)), shape=matrix.shape
        ).tocsr()
        # Lanczos to ARPACK's tol 1e-2 came out 7.5 % low (2.66 against 2.88 converged) in 0.4 s where the
        # converged value took 1.5 s: a generous margin costs 1–2 PCG iterations, too small a one 25
        self.lambda_max = 1.25 * self._largest_jacobi_eigenvalue()
        self.iterations: list[int] = []
        self.kind = "vcycle"

    @property
    def shape(self) -> tuple[int, int]:
        return self.matrix.shape

    def mask(self, X: np.ndarray) -> np.ndarray:
        """``X`` with its constrained rows zeroed (in place)."""
        X[self.constrained] = 0.0
        return X

    def __matmul__(self, X: np.ndarray) -> np.ndarray:
        """Π K X for X zero at the constrained DOFs."""
        return self.mask(self.matrix @ X)

    def _largest_jacobi_eigenvalue(self) -> float:
        """Largest eigenvalue of D⁻¹K (D the nodal blocks) by a few Lanczos steps (within ≈ 10 %).

        Chebyshev smoothing must not underestimate it: 8 power iterations gave
        2.43 where the value is 2.88, and PCG then needed 51 iterations instead of 25.
        """
        free = ~self.constrained
        n = int(free.sum())

        def on_free(function):
            def apply(x):
                full = np.zeros(self.shape[0])
                full[free] = x
                return function(full)[free]

            return LinearOperator((n, n), matvec=apply, dtype=float)

        blocks = np.linalg.inv(self.block_inverse)
        D = on_free(lambda x: np.einsum("nac,nc->na", blocks, x.reshape(-1, 3)).ravel())
        values = eigsh(
            on_free(lambda x: self @ x),
            k=1,
            M=D,
            Minv=on_free(self.jacobi),
            which="LA",
            tol=1e-2,
            v0=np.ones(n),
            return_eigenvectors=False,
        )
        return float(values[0])

    def jacobi(self, R: np.ndarray) -> np.ndarray:
        """D⁻¹ R, D the 3 × 3 nodal diagonal blocks of K."""
        return self.jacobi_matrix @ R

    def _chebyshev(self, R: np.ndarray, X: np.ndarray | None) -> np.ndarray:
        """``CHEBYSHEV_DEGREE`` Chebyshev steps for K X = R on [λmax/30, λmax] of D⁻¹K."""
        upper = self.lambda_max
        lower = upper / 30.0
        theta, delta = 0.5 * (upper + lower), 0.5 * (upper - lower)
        sigma = theta / delta
        rho = 1.0 / sigma
        residual = R if X is None else R - self @ X
        step = self.jacobi(residual) / theta
        X = step if X is None else X + step
        for _ in range(CHEBYSHEV_DEGREE - 1):
            residual = residual - self @ step
            rho_next = 1.0 / (2.0 * sigma - rho)
            step = rho_next * rho * step + (2.0 * rho_next / delta) * self.jacobi(residual)
            rho = rho_next
            X = X + step
        return X

    def precondition(self, R: np.ndarray) -> np.ndarray:
        """One symmetric V-cycle applied to ``R`` (n,) or (n, k), zero at the constrained DOFs."""
        if self.kind == "additive":
            return self.prolongation @ self.coarse_solve(self.restriction @ R) + self.jacobi(R) / self.lambda_max
        X = self._chebyshev(R, None)
        X = X + self.prolongation @ self.coarse_solve(self.restriction @ (R - self @ X))
        return self._chebyshev(R, X)

    def solve(self, B: np.ndarray, rtol: float = 1e-10, maxiter: int = 500) -> np.ndarray:
        """K⁻¹ B on the unconstrained DOFs by PCG, each column to ``rtol`` relative residual.

        ``B`` (n,) or (n, k) full-length; its constrained entries are ignored and
        those of the result are zero.
        """
        X, iterations = pcg(self, self.precondition, self.mask(np.array(B, dtype=float)), rtol=rtol, maxiter=maxiter)
        self.iterations.append(iterations)
        return X

    __call__ = solve


def pcg(matrix, precondition: Callable, B: np.ndarray, rtol: float = 1e-10, maxiter: int = 500):
    """Preconditioned conjugate gradients for SPD ``matrix``, one independent recurrence per column of B.

    Returns
    -------
    X : ndarray, like B
    iterations : int

    Raises
    ------
    RuntimeError
        If some column has not reached ``rtol`` after ``maxiter`` iterations.
    """
    single = B.ndim == 1
    B = B.reshape(B.shape[0], -1)
    X = np.zeros_like(B)
    R = B.copy()
    norms = np.linalg.norm(B, axis=0)
    norms[norms == 0.0] = 1.0
    Z = precondition(R)
    P = Z.copy()
    rz = np.einsum("ij,ij->j", R, Z)
    for iteration in range(1, maxiter + 1):
        Q = matrix @ P
        alpha = rz / np.einsum("ij,ij->j", P, Q)
        X += alpha * P
        R -= alpha * Q
        if np.all(np.linalg.norm(R, axis=0) <= rtol * norms):
            return (X[:, 0] if single else X), iteration
        Z = precondition(R)
        rz_next = np.einsum("ij,ij->j", R, Z)
        P = Z + (rz_next / rz) * P
        rz = rz_next
    raise RuntimeError(f"PCG did not reach a relative residual of {rtol:g} in {maxiter} iterations")


def lobpcg_lowest(
    matrix,
    mass,
    precondition: Callable,
    X: np.ndarray,
    n_wanted: int,
    eigenvalue_rtol: float = 1e-6,
    maxiter: int = 60,
) -> tuple[np.ndarray, np.ndarray]:
    """Lowest eigenpairs of K x = λ M x by LOBPCG (Knyazev 2001) from a good initial block.

    The block ``X`` (n, m ≥ n_wanted) may hold guard vectors beyond the wanted
    ones, which speeds up convergence of the last wanted pair. With T the
    preconditioner (≈ K⁻¹) and r = K x − λ M x, rᵀ T r / λ estimates the
    relative error of λ (errors are quadratic in r); iteration stops when it is
    below ``eigenvalue_rtol`` for the ``n_wanted`` lowest pairs and their
    Ritz values moved by less than 10× that in the last step. Pairs already
    converged get no new search direction (soft locking), which also avoids
    the loss of orthogonality that scaling their vanishing residuals causes.

    Returns
    -------
    eigenvalues : ndarray, shape (n_wanted,)
    vectors : ndarray, shape (n, n_wanted)
        M-orthonormal.

    Raises
    ------
    RuntimeError
        If not converged within ``maxiter`` iterations.
    """

    def gram(blocks_a, blocks_b):
        return np.block([[a.T @ b for b in blocks_b] for a in blocks_a])

    def rayleigh_ritz(S, KS, MS):
        """Ritz values and coefficients on the basis given as lists of blocks (no (n × 3m) copy is formed)."""
        gram_K, gram_M = gram(S, KS), gram(S, MS)
        return scipy.linalg.eigh(0.5 * (gram_K + gram_K.T), 0.5 * (gram_M + gram_M.T))

    def combine(blocks, C):
        out, start = None, 0
        for block in blocks:
            part = block @ C[start : start + block.shape[1]]
            out = part if out is None else out + part
            start += block.shape[1]
        return out

    def m_orthonormal(W, MW, KW):
        gram_M = W.T @ MW
        values, vectors = np.linalg.eigh(0.5 * (gram_M + gram_M.T))
        keep = values > values.max() * 1e-12
        T = vectors[:, keep] / np.sqrt(values[keep])
        return W @ T, MW @ T, KW @ T

    m = X.shape[1]
    X, MX, KX = m_orthonormal(X, mass @ X, matrix @ X)
    values, C = rayleigh_ritz([X], [KX], [MX])
    m = min(m, values.size)
    X, KX, MX, values = X @ C[:, :m], KX @ C[:, :m], MX @ C[:, :m], values[:m]
    P = KP = MP = None
    error_estimate = np.full(m, np.inf)
    change = np.full(n_wanted, np.inf)
    for iteration in range(maxiter):
        active = error_estimate >= 0.1 * eigenvalue_rtol
        R = KX[:, active] - MX[:, active] * values[active]
        W = precondition(R)
        error_estimate[active] = np.abs(np.einsum("ij,ij->j", R, W)) / np.abs(values[active])
        del R
        if np.all(error_estimate[:n_wanted] < eigenvalue_rtol) and np.all(change < 10.0 * eigenvalue_rtol):
            LOBPCG_ITERATIONS.append(iteration)
            return values[:n_wanted], X[:, :n_wanted]
        W -= X @ (MX.T @ W)  # M-orthogonal to X
        W, MW, KW = m_orthonormal(W, mass @ W, matrix @ W)
        S, KS, MS = [X, W], [KX, KW], [MX, MW]
        if P is not None:
            P, MP, KP = m_orthonormal(P, MP, KP)
            S, KS, MS = S + [P], KS + [KP], MS + [MP]
        try:
            new_values, C = rayleigh_ritz(S, KS, MS)
        except np.linalg.LinAlgError:  # ill-conditioned Gram matrix: restart without the P block
            S, KS, MS = S[:2], KS[:2], MS[:2]
            new_values, C = rayleigh_ritz(S, KS, MS)
        C = C[:, :m]
        rest = C[X.shape[1] :]  # the W and P parts: the next search direction
        P, KP, MP = combine(S[1:], rest), combine(KS[1:], rest), combine(MS[1:], rest)
        X, KX, MX = X @ C[: X.shape[1]] + P, KX @ C[: X.shape[1]] + KP, MX @ C[: X.shape[1]] + MP
        del S, KS, MS, W, KW, MW
        change = np.abs(new_values[:n_wanted] / values[:n_wanted] - 1.0)
        values = new_values[:m]
    raise RuntimeError(f"LOBPCG did not converge in {maxiter} iterations")
