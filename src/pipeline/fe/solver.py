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
import ctypes
import ctypes.util
import math
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import scipy.linalg
import scipy.sparse as sp
from scipy.sparse import _sparsetools
from sksparse.cholmod import CholmodNotPositiveDefiniteError, cholesky
from threadpoolctl import threadpool_limits

try:
    from numpy._core.multiarray import _set_madvise_hugepage
except ImportError:  # numpy < 2
    from numpy.core.multiarray import _set_madvise_hugepage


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


@contextlib.contextmanager
def no_hugepage_advice() -> Iterator[None]:
    """Run a block (or, as a decorator, a function) without numpy's transparent-huge-page advice.

    numpy asks the kernel (madvise) for huge pages for every array above 4 MB; where the kernel then
    compacts memory to find them at the first touch (``transparent_hugepage/defrag`` = ``madvise``, this
    machine's and a common default) every fresh large array costs far more than its 4 kB pages would. At
    206k 10-node tets the model assembly took 29–31 s with the advice and 14–15 s without (system time
    16–18 s against 3 s, two pairs of runs), the solver's float32 renumbered copy of K 5.9–9.7 s against
    0.8–0.9 s; the sparse products with blocks of vectors were no slower without it (docs/decisions.md,
    "FE at 200k elements"). Part of :func:`large_array_memory`.
    """
    previous = _set_madvise_hugepage(False)
    try:
        yield
    finally:
        _set_madvise_hugepage(previous)


#: glibc's mallopt parameters (malloc.h) and their defaults
_M_TRIM_THRESHOLD, _M_MMAP_MAX = -1, -4
_DEFAULT_TRIM_THRESHOLD, _DEFAULT_MMAP_MAX = 128 * 1024, 65536


def _glibc() -> ctypes.CDLL | None:
    """The C library if it is glibc (has ``mallopt`` and ``malloc_trim``), else None."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        return libc if hasattr(libc, "mallopt") and hasattr(libc, "malloc_trim") else None
    except OSError:
        return None


#: depth of nested :func:`reused_heap_blocks` blocks (the outermost sets and restores glibc's parameters)
_HEAP_REUSE_DEPTH = [0]
_HEAP_REUSE_LOCK = threading.Lock()


@contextlib.contextmanager
def reused_heap_blocks() -> Iterator[None]:
    """Run a block with glibc serving large arrays from its heap instead of fresh ``mmap`` pages.

    glibc maps every allocation above 32 MB afresh and unmaps it when freed, so each new (n × 16) block
    of LOBPCG (120 MB at 206k tets, a dozen per iteration) is faulted in and zeroed by the kernel page by
    page. With ``mmap`` off and no trimming the freed blocks are handed out again as they are; at the
    end the defaults are restored and the free heap is returned to the system (``malloc_trim``). The
    arithmetic is the same: the 206k modes came out bit-identical in 22.5 s against 24.3 s (CPU 31.7 s
    against 35.5 s), peak RSS 4.95 and 4.96 GB (docs/decisions.md, "FE at 200k elements", fourth pass).

    Blocks nest: only the outermost one sets and restores the parameters, so a block around a whole FE
    job (:func:`pipeline.fe.case.run_protocol`) keeps the heap of one phase for the next. On a virtual
    machine a page the process has not touched before can cost 20 µs to fault in (this machine beyond the
    memory other processes freed just before: 4–8 s per GB); at 206k tets one case faulted 4.6 M pages
    (18 GB) with the heap returned between phases and 1.8 M (7 GB, its peak 5 GB) with it kept, system time
    23.6 → 15.8–17.0 s (docs/decisions.md, "Fifth pass"). Threads' allocations above glibc's 64 MB
    thread-heap size fall back to the main heap. Elsewhere than glibc a no-op.
    """
    libc = _glibc()
    if libc is None:
        yield
        return
    with _HEAP_REUSE_LOCK:
        outermost = _HEAP_REUSE_DEPTH[0] == 0
        _HEAP_REUSE_DEPTH[0] += 1
        if outermost:
            libc.mallopt(_M_MMAP_MAX, 0)
            libc.mallopt(_M_TRIM_THRESHOLD, 2**31 - 1)
    try:
        yield
    finally:
        with _HEAP_REUSE_LOCK:
            _HEAP_REUSE_DEPTH[0] -= 1
            if outermost:
                libc.mallopt(_M_MMAP_MAX, _DEFAULT_MMAP_MAX)
                libc.mallopt(_M_TRIM_THRESHOLD, _DEFAULT_TRIM_THRESHOLD)
                libc.malloc_trim(0)


@contextlib.contextmanager
def large_array_memory() -> Iterator[None]:
    """The FE stage's memory policy for its large arrays: :func:`no_hugepage_advice` and
    :func:`reused_heap_blocks` together (both nest, so a decorated phase inside a decorated job keeps the job's).

    Every FE entry point that builds, solves or evaluates a model runs under it, the workflow's job
    (:func:`pipeline.fe.case.run_protocol`) around all of them.
    """
    with no_hugepage_advice(), reused_heap_blocks():
        yield


#: worker threads for sparse products with a block of vectors (scipy's sparse kernels release the GIL)
MATMAT_THREADS = 2
#: Chebyshev smoothing degree of the two-level V-cycle (2·degree K products per V-cycle). At 250k DOFs, PCG to
#: 1e-8 took 41 / 24 / 18 / 15 / 13 iterations with degree 1 / 2 / 3 / 4 / 5 (about the same time for degrees
#: 2–5), and LOBPCG from the 4-node modes reached frequencies within 2.5e-7 of ARPACK's in 5 iterations with
#: degree 2 and in 3 with degree 4 (docs/decisions.md, "FE at 200k elements")
CHEBYSHEV_DEGREE = 4
#: the smoothed part of the spectrum of D⁻¹K: [λmax / CHEBYSHEV_RATIO, λmax]
CHEBYSHEV_RATIO = 30.0
#: relative residual of the static PCG solves: at 250k DOFs 1e-8 (24 iterations) and 1e-10 (28) both gave
#: displacements and strains within 5e-11 of CHOLMOD's, 1e-6 (19) within 5e-9 (docs/decisions.md)
STATIC_RTOL = 1e-8
#: Lanczos steps of the estimate of λmax(D⁻¹K) for the Chebyshev smoother
LANCZOS_STEPS = 15
#: iterations of each :func:`lobpcg_lowest` call (for logs and benchmarks)
LOBPCG_ITERATIONS: list[int] = []


class RowSplit:
    """``A @ X`` with A's rows split across threads (views of A's arrays, no copy).

    scipy's CSR kernels release the GIL, so a product runs on both cores: 1.8× faster on a 943k-DOF
    stiffness for one vector (0.088 → 0.048 s in single precision) as for a block of 16 (0.243 → 0.133 s),
    when the cores are free.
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
        return self.product(X)

    def product(self, X: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """``A @ X``, written into ``out`` (C-contiguous, of the product's shape and type) if given."""
        if len(self.parts) == 1 or X.shape[0] < 10_000 or X.ndim > 2 or X.dtype != self.matrix.dtype:
            if out is None:
                return self.matrix @ X
            out[...] = self.matrix @ X
            return out
        if out is None:
            out = np.empty((self.shape[0],) + X.shape[1:], dtype=X.dtype)
        elif not out.flags.c_contiguous or out.shape != (self.shape[0],) + X.shape[1:] or out.dtype != X.dtype:
            # the kernels write through out's raveled rows: a strided ``out`` would get a copy, and no result
            raise ValueError(
                f"RowSplit.product: out must be C-contiguous {X.dtype} of shape {(self.shape[0],) + X.shape[1:]}"
            )
        X = np.ascontiguousarray(X)

        def run(part):
            # scipy's own CSR kernel (``A @ X`` calls it), accumulating straight into the rows of ``out``: the
            # public product would return a new array for each part, to be copied into ``out`` (at 206k tets
            # 120 MB per block of 16 vectors, each fresh page zeroed by the kernel)
            r0, r1, block = part
            # zeroed by a write, not np.zeros: the kernels add into ``out``, and adding into calloc's pages first
            # maps the shared zero page, then copies it on the write; each copy flushes the other core's TLB
            # (an interprocessor interrupt, costly in a virtual machine: 12 s against 0.7 s per 2 GB measured)
            out[r0:r1].fill(0.0)
            if X.ndim == 1 or X.shape[1] == 1:
                # one vector, also as an (n, 1) block (the PCG's): scipy's single-vector kernel, twice as fast as its
                # block kernel on one column (0.13 → 0.075 s for K at 206k tets), the same sums in the same order
                _sparsetools.csr_matvec(
                    r1 - r0, self.shape[1], block.indptr, block.indices, block.data, X.ravel(), out[r0:r1].ravel()
                )
            else:
                _sparsetools.csr_matvecs(
                    r1 - r0,
                    self.shape[1],
                    X.shape[1],
                    block.indptr,
                    block.indices,
                    block.data,
                    X.ravel(),
                    out[r0:r1].ravel(),
                )

        with ThreadPoolExecutor(len(self.parts) - 1) as pool:
            others = [pool.submit(run, part) for part in self.parts[1:]]
            run(self.parts[0])  # on this thread, which would only wait
            for future in others:
                future.result()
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
    is formed. CHOLMOD's factor of a 943k-DOF 10-node stiffness held 916 M
    non-zeros (7.3 GB; docs/decisions.md, "FE at 200k elements").

    The V-cycle runs in single precision on a copy of K: its products move 8
    instead of 12 bytes per non-zero. With neighbouring nodes numbered together
    a product with a block of 16 vectors gathers its rows from cache (in a mesh
    generator's vertex numbering 2–3× slower): :func:`pipeline.fe.model.build_model`
    numbers the vertices along a space-filling curve, and ``node_order`` renumbers
    the smoother's copy for matrices that are not. PCG and LOBPCG residuals are
    products with K itself in double precision, so their answers are as accurate
    as before. Memory: K's float32 values (4 bytes per non-zero, 8 with its own
    index array when renumbered), a few vectors and the coarse factor.

    Parameters
    ----------
    matrix : scipy.sparse matrix, shape (n, n)
        Unconstrained fine-level stiffness (N/mm), DOFs in node triples.
    constrained : ndarray of bool, shape (n,)
        Fixed DOFs.
    prolongation : scipy.sparse matrix, shape (n, n_coarse)
        Coarse → fine interpolation onto the unconstrained coarse DOFs.
    coarse_matrix : scipy.sparse matrix, shape (n_coarse, n_coarse), optional
        SPD coarse matrix; default the Galerkin product Pᵀ (Π K Π) P with the prolongation P zero at the
        constrained DOFs (for the 4-node space of a 10-node mesh, the 4-node stiffness except near the
        constrained DOFs).
    node_order : ndarray of int, shape (n / 3,), optional
        The nodes in the order the smoother numbers them (e.g. :func:`spatial_order` of their positions);
        default K's own numbering, whose float32 copy then shares K's index arrays (for models of
        :func:`pipeline.fe.model.build_model`, whose vertices are numbered along the curve already).
    """

    def __init__(
        self,
        matrix: sp.spmatrix,
        constrained: np.ndarray,
        prolongation: sp.spmatrix,
        coarse_matrix: sp.spmatrix | None = None,
        node_order: np.ndarray | None = None,
    ):
        self.matrix = RowSplit(matrix)
        K = self.matrix.matrix
        n = K.shape[0]
        self.constrained = np.asarray(constrained, dtype=bool)
        prolongation = sp.csr_matrix(prolongation, copy=True)
        prolongation.data[np.repeat(self.constrained, np.diff(prolongation.indptr))] = 0.0
        prolongation.eliminate_zeros()
        self.prolongation = prolongation
        self.restriction = prolongation.T.tocsr()
        # scipy's sparse products and CHOLMOD release the GIL: the Galerkin product and the coarse factorisation
        # (2.4 s and 3–4 s at 206k tets) run beside the rest of the set-up
        with ThreadPoolExecutor(1) as pool:
            coarse_factor = pool.submit(self._coarse_level, K, coarse_matrix)
            #: 3 × 3 nodal diagonal blocks' inverses, in the smoother's numbering below
            block_inverse = nodal_block_inverse(K, self.constrained)
            if node_order is None:  # K's own numbering: the float32 copy shares K's index arrays
                self.order = self.inverse_order = None
                smoother = _with_data(K, K.data.astype(np.float32))
                smoother_prolongation = prolongation
            else:
                node_order = np.asarray(node_order)
                #: DOF of each row of the smoother's numbering
                self.order = (3 * node_order[:, None] + np.arange(3)).ravel()
                self.inverse_order = np.empty_like(self.order)
                self.inverse_order[self.order] = np.arange(n)
                smoother = _permuted_float32(K, self.order)
                smoother_prolongation = prolongation[self.order]
                block_inverse = block_inverse[node_order]
            self.smoother_matrix = RowSplit(smoother)
            self.smoother_constrained = self.constrained if self.order is None else self.constrained[self.order]
            self.prolongation32 = RowSplit(smoother_prolongation.astype(np.float32))
            self.block_inverse = block_inverse
            self.restriction32 = self.prolongation32.matrix.T.tocsr()
            # as a block-diagonal sparse matrix: one C product instead of a batched einsum (3× faster on 16 columns)
            n_nodes = self.block_inverse.shape[0]
            self.jacobi_matrix = RowSplit(
                sp.bsr_matrix(
                    (self.block_inverse.astype(np.float32), np.arange(n_nodes), np.arange(n_nodes + 1)), shape=K.shape
                ).tocsr()
            )
            # a few Lanczos steps underestimate λmax (15 steps: 2.88 of 2.91 converged at 250k DOFs); Chebyshev
            # must not: too small an upper bound cost 25 PCG iterations, a generous margin 1–2
            self.lambda_max = 1.25 * self._largest_jacobi_eigenvalue()
            self.coarse_matrix, self.coarse_solve = coarse_factor.result()
        self.iterations: list[int] = []
        self._workspace: dict[str, np.ndarray] = {}

    @property
    def shape(self) -> tuple[int, int]:
        return self.matrix.shape

    def _coarse_level(self, K: sp.csr_matrix, coarse_matrix: sp.spmatrix | None):
        """The coarse matrix (default :meth:`galerkin` of ``K``) and its Cholesky solve."""
        coarse = self.galerkin(K) if coarse_matrix is None else sp.csr_matrix(coarse_matrix)
        return coarse, factorize(coarse)

    def galerkin(self, matrix: sp.spmatrix) -> sp.csr_matrix:
        """Pᵀ A P: a fine-level matrix on the coarse space (zero rows and columns of A at constrained DOFs do not
        enter). The 4-node stiffness and mass of a 10-node mesh are Pᵀ K P and Pᵀ M P exactly (to 1e-15),
        at a third of the cost of assembling them."""
        return sp.csr_matrix(self.restriction @ sp.csr_matrix(matrix @ self.prolongation))

    def mask(self, X: np.ndarray) -> np.ndarray:
        """``X`` with its constrained rows zeroed (in place)."""
        X[self.constrained] = 0.0
        return X

    def __matmul__(self, X: np.ndarray) -> np.ndarray:
        """Π K X for X zero at the constrained DOFs."""
        return self.mask(self.matrix @ X)

    def _smoother_product(self, X: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """Π K X in single precision and the smoother's numbering (X float32, zero at the constrained DOFs)."""
        out = self.smoother_matrix.product(X, out)
        out[self.smoother_constrained] = 0.0
        return out

    def _work(self, name: str, like: np.ndarray, dtype=np.float32) -> np.ndarray:
        """A work array of ``like``'s shape, kept from one V-cycle to the next: on a block of 16 vectors at 206k
        tets each is 60 MB, and a fresh one at every step cost its page faults and the kernel's zeroing
        (the V-cycle's system time)."""
        array = self._workspace.get(name)
        if array is None or array.shape != like.shape or array.dtype != dtype:
            array = self._workspace[name] = np.empty(like.shape, dtype)
        return array

    def _largest_jacobi_eigenvalue(self, steps: int = LANCZOS_STEPS) -> float:
        """Largest eigenvalue of D⁻¹K (D the nodal blocks) from ``steps`` Lanczos steps (a lower bound, ≈ 1 % low).

        Lanczos on D⁻¹K in the D inner product (K and D⁻¹ products only, in single precision; the
        eigenvalue estimate needs no more). ARPACK to a tolerance of 1e-2 took 2.5× the products and came
        out 7.5 % low (2.66 against 2.88 converged) where 8 power iterations gave 2.43, with which
        Chebyshev smoothing made PCG take 51 iterations instead of 25.
        """
        v = np.random.default_rng(0).standard_normal(self.shape[0]).astype(np.float32)
        v[self.smoother_constrained] = 0.0
        Dv = np.linalg.solve(self.block_inverse, v.reshape(-1, 3, 1).astype(float)).ravel().astype(np.float32)
        scale = math.sqrt(float(v @ Dv))
        v, Dv = v / scale, Dv / scale
        previous_Dv, beta = np.zeros_like(v), 0.0
        alphas, betas = [], []
        for _ in range(steps):
            Kv = self._smoother_product(v)  # = D w for the next Lanczos vector w = D⁻¹ K v
            alpha = float(v @ Kv)
            Dw = Kv - alpha * Dv - beta * previous_Dv
            w = self.jacobi(Dw)
            beta = math.sqrt(max(float(w @ Dw), 0.0))  # a Python float: keeps the vectors float32
            alphas.append(alpha)
            if beta == 0.0:
                break
            betas.append(beta)
            previous_Dv, v, Dv = Dv, w / beta, Dw / beta
        return float(scipy.linalg.eigvalsh_tridiagonal(np.array(alphas), np.array(betas[: len(alphas) - 1]))[-1])

    def jacobi(self, R: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """D⁻¹ R, D the 3 × 3 nodal diagonal blocks of K (single precision, the smoother's numbering)."""
        return self.jacobi_matrix.product(R, out)

    def _chebyshev(self, R: np.ndarray, X: np.ndarray | None) -> np.ndarray:
        """``CHEBYSHEV_DEGREE`` Chebyshev steps for K X = R on [λmax/30, λmax] of D⁻¹K (single precision).

        ``X`` (if given) is updated in place, else it is the work array ``x``; the temporaries are work
        arrays updated in place (on a block of 16 vectors each whole-array operation moves 60 MB at 206k
        elements).
        """
        upper = self.lambda_max
        lower = upper / CHEBYSHEV_RATIO
        theta, delta = 0.5 * (upper + lower), 0.5 * (upper - lower)
        sigma = theta / delta
        rho = 1.0 / sigma
        residual, product = self._work("residual", R), self._work("product", R)
        if X is None:
            residual[...] = R
        else:
            self._smoother_product(X, out=residual)
            np.subtract(R, residual, out=residual)
        step = self.jacobi(residual, out=self._work("step", R))
        step *= np.float32(1.0 / theta)
        if X is None:
            X = self._work("x", R)
            X[...] = step
        else:
            X += step
        correction = self._work("correction", R)
        for _ in range(CHEBYSHEV_DEGREE - 1):
            residual -= self._smoother_product(step, out=product)
            rho_next = 1.0 / (2.0 * sigma - rho)
            step *= np.float32(rho_next * rho)
            self.jacobi(residual, out=correction)
            correction *= np.float32(2.0 * rho_next / delta)
            step += correction
            rho = rho_next
            X += step
        return X

    def precondition(self, R: np.ndarray, keep_workspace: bool = True) -> np.ndarray:
        """One symmetric V-cycle applied to ``R`` (n,) or (n, k), zero at the constrained DOFs.

        Smoothing, restriction and prolongation in single precision, the coarse solve (CHOLMOD) in double;
        the result is double. With ``keep_workspace`` false the work arrays are released at the end (LOBPCG's:
        seven (n × 16) float32 arrays, 420 MB at 206k tets, that would sit idle beside its update's new blocks).
        """
        single = self._work("single", R)
        single[...] = R
        # mode "clip" (the indices are in range): with the default "raise" np.take writes through a temporary copy
        R32 = (
            single if self.order is None else np.take(single, self.order, axis=0, out=self._work("rhs", R), mode="clip")
        )
        X = self._chebyshev(R32, None)
        residual = self._smoother_product(X, out=self._work("residual", R))
        np.subtract(R32, residual, out=residual)
        coarse = self.coarse_solve((self.restriction32 @ residual).astype(float))
        X += self.prolongation32.product(coarse.astype(np.float32), out=self._work("product", R))
        X = self._chebyshev(R32, X)
        if self.order is not None:
            X = np.take(X, self.inverse_order, axis=0, out=single, mode="clip")
        result = X.astype(float)
        if not keep_workspace:
            self._workspace.clear()
        return result

    def solve(self, B: np.ndarray, rtol: float = STATIC_RTOL, maxiter: int = 500) -> np.ndarray:
        """K⁻¹ B on the unconstrained DOFs by PCG, each column to ``rtol`` relative residual.

        ``B`` (n,) or (n, k) full-length; its constrained entries are ignored and
        those of the result are zero.
        """
        X, iterations = pcg(self, self.precondition, self.mask(np.array(B, dtype=float)), rtol=rtol, maxiter=maxiter)
        self.iterations.append(iterations)
        return X

    __call__ = solve


def spatial_order(points: np.ndarray, bits: int = 21) -> np.ndarray:
    """Indices that sort ``points`` (n, 3) along a Morton (Z-order) space-filling curve.

    Points close in space get close indices, whatever the shape (unlike a sort along one axis), in
    O(n log n) (reverse Cuthill–McKee on the 10-node graph of 206k tets: 4.7 s, with the same speed-up
    of the products).
    """
    points = np.asarray(points, dtype=float)
    span = float(np.ptp(points, axis=0).max()) or 1.0
    q = ((points - points.min(axis=0)) / span * (2**bits - 1)).astype(np.uint64)

    def spread(v):  # bit i of v to bit 3i
        v = v & np.uint64(0x1FFFFF)
        for shift, mask in ((32, 0x1F00000000FFFF), (16, 0x1F0000FF0000FF), (8, 0x100F00F00F00F00F)):
            v = (v | v << np.uint64(shift)) & np.uint64(mask)
        v = (v | v << np.uint64(4)) & np.uint64(0x10C30C30C30C30C3)
        return (v | v << np.uint64(2)) & np.uint64(0x1249249249249249)

    code = spread(q[:, 0]) | spread(q[:, 1]) << np.uint64(1) | spread(q[:, 2]) << np.uint64(2)
    return np.argsort(code, kind="stable")


def _permuted_float32(matrix: sp.csr_matrix, order: np.ndarray) -> sp.csr_matrix:
    """``matrix[order][:, order]`` in single precision (column indices left unsorted within each row)."""
    inverse = np.empty(order.size, dtype=np.int32)
    inverse[order] = np.arange(order.size, dtype=np.int32)
    single = _with_data(matrix, matrix.data.astype(np.float32))
    rows = single[order]  # scipy's C row gather
    del single
    rows.indices = inverse[rows.indices]
    rows.has_sorted_indices = False
    return rows


def _with_data(matrix: sp.csr_matrix, data: np.ndarray) -> sp.csr_matrix:
    """``matrix``'s structure (its index arrays, not copies) with other values."""
    out = sp.csr_matrix(matrix.shape, dtype=data.dtype)
    out.data, out.indices, out.indptr = data, matrix.indices, matrix.indptr
    return out


def pcg(matrix, precondition: Callable, B: np.ndarray, rtol: float = 1e-10, maxiter: int = 500):
    """Flexible preconditioned conjugate gradients for SPD ``matrix``, one independent recurrence per column of B.

    β is Polak–Ribière's, rᵀ(z − z_prev)/(r_prevᵀ z_prev), which keeps the convergence of PCG when the
    preconditioner is not exactly the same linear map at every iteration (a single-precision V-cycle:
    with Fletcher–Reeves' β the iterations stall near the preconditioner's rounding level).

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
        Z_next = precondition(R)
        rz_next = np.einsum("ij,ij->j", R, Z_next)
        P = Z_next + ((rz_next - np.einsum("ij,ij->j", R, Z)) / rz) * P
        Z, rz = Z_next, rz_next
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
    below half ``eigenvalue_rtol`` for the ``n_wanted`` lowest pairs (against
    ARPACK at 250k DOFs the estimate was 0.6–0.75 of the true error at every
    iteration). Pairs already converged get no new search direction (soft
    locking).

    Each step is one Rayleigh–Ritz on [X, W, P] (W = T R of the active pairs,
    P the previous correction of the same pairs) done on the small Gram
    matrices of the raw blocks: their M-orthonormalisation is a small
    eigen-decomposition, not new (n × m) blocks. The K products of X, W and P
    are carried along (K is the costly product); the M products are formed
    afresh where needed (M X for the residual, M W and M P for the Gram
    matrices) and dropped: three products with the cheap mass instead of three
    more (n × m) blocks held through the step (at 206k tets a block is 120 MB of
    memory, and a product with M 0.1 s). A step costs the products with T, K
    and M, ten (n × m)ᵀ(n × m) Gram blocks and the combinations of the new X,
    KX, P and KP.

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
    KX, MX = matrix @ X, mass @ X
    values, C = _rayleigh_ritz(_symmetric(X.T @ KX), _symmetric(X.T @ MX))
    del MX
    m = min(X.shape[1], values.size)
    C = C[:, :m]
    X, KX, values = X @ C, KX @ C, values[:m]
    P = KP = None
    error_estimate = np.full(m, np.inf)
    for iteration in range(maxiter):
        active = np.flatnonzero(error_estimate >= 0.1 * eigenvalue_rtol)
        MX = mass @ X
        if active.size == m:
            R = MX * -values
            R += KX
        else:
            R = KX[:, active] - MX[:, active] * values[active]
        del MX
        W = precondition(R)
        error_estimate[active] = np.abs(np.einsum("ij,ij->j", R, W)) / np.abs(values[active])
        del R
        if np.all(error_estimate[:n_wanted] < 0.5 * eigenvalue_rtol):
            LOBPCG_ITERATIONS.append(iteration)
            return values[:n_wanted], X[:, :n_wanted]
        blocks = [(W, matrix @ W)] + ([] if P is None else [(P, KP)])
        new_values, C = _lobpcg_step(values, X, KX, blocks, mass)
        if C is None:  # [X, W, P] numerically dependent: the step without P
            blocks = blocks[:1]
            new_values, C = _lobpcg_step(values, X, KX, blocks, mass)
        C = C[:, :m]
        values = new_values[:m]
        # the next correction P = [W, P] C_rest of the pairs still active, then X = X C_x + [W, P] C_rest;
        # the old blocks are released as the new ones are formed (at most two new (n × m) blocks at a time)
        rest = C[m:]
        old = [X, KX]
        parts = [[block[part] for block in blocks] for part in range(2)]
        del X, KX, P, KP, W, blocks
        new = []
        for part in range(2):  # the vectors and their K products
            combined = _combine(parts[part], rest)
            parts[part] = None
            updated = old[part] @ C[:m]
            old[part] = None
            updated += combined
            new.append((combined if active.size == m else combined[:, active], updated))
            del combined, updated
        (P, X), (KP, KX) = new
        del new
    raise RuntimeError(f"LOBPCG did not converge in {maxiter} iterations")


def _symmetric(A: np.ndarray) -> np.ndarray:
    return 0.5 * (A + A.T)


#: directions of an LOBPCG basis whose M-Gram eigenvalue (of the column-normalised basis) is below this are
#: dropped as numerically dependent
GRAM_DROP = 1e-10


def _rayleigh_ritz(gram_K: np.ndarray, gram_M: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """Ritz values (ascending) and coefficients of the basis with these Gram matrices.

    The basis is M-orthonormalised through ``gram_M``'s eigen-decomposition after scaling its columns to unit
    M-norm; directions below :data:`GRAM_DROP` are dropped. Coefficients are M-orthonormal.
    """
    scale = 1.0 / np.sqrt(np.abs(np.diag(gram_M)))
    d, V = np.linalg.eigh(_symmetric(gram_M * np.outer(scale, scale)))
    keep = d > GRAM_DROP * d.max()
    B = (V[:, keep] / np.sqrt(d[keep])) * scale[:, None]
    values, Y = np.linalg.eigh(_symmetric(B.T @ gram_K @ B))
    return values, B @ Y


def _lobpcg_step(values, X, KX, blocks, mass):
    """Rayleigh–Ritz on [X, *blocks] (each block (V, K V)) with X M-orthonormal Ritz vectors (XᵀKX = diag(values)).

    Each block's M product is formed for its Gram entries and dropped.
    """
    m = X.shape[1]
    widths = [m] + [b[0].shape[1] for b in blocks]
    starts = np.concatenate([[0], np.cumsum(widths)])
    gram_K = np.zeros((starts[-1], starts[-1]))
    gram_M = np.zeros_like(gram_K)
    gram_K[:m, :m], gram_M[:m, :m] = np.diag(values), np.eye(m)
    vectors = [X] + [b[0] for b in blocks]
    K_products = [KX] + [b[1] for b in blocks]
    for j in range(1, len(vectors)):
        M_product = mass @ vectors[j]
        cols = slice(starts[j], starts[j + 1])
        for i in range(j + 1):
            rows = slice(starts[i], starts[i + 1])
            gram_K[rows, cols] = vectors[i].T @ K_products[j]
            gram_M[rows, cols] = vectors[i].T @ M_product
            gram_K[cols, rows], gram_M[cols, rows] = gram_K[rows, cols].T, gram_M[rows, cols].T
        del M_product
    new_values, C = _rayleigh_ritz(gram_K, gram_M)
    if C.shape[1] < m:
        return new_values, None
    return new_values, C


def _combine(blocks: list[np.ndarray], C: np.ndarray) -> np.ndarray:
    """Σ blocks[i] @ C[rows of block i] without concatenating the blocks."""
    out, start = None, 0
    for block in blocks:
        part = block @ C[start : start + block.shape[1]]
        if out is None:
            out = part
        else:
            out += part
        start += block.shape[1]
    return out
