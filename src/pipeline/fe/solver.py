"""Sparse symmetric positive-definite factorisation.

CHOLMOD (scikit-sparse) was chosen over SuperLU and PARDISO by measurement
(docs/decisions.md, section "FE solver and assembly"): it factorises the
10-node-tet stiffness of a radius mesh several times faster, and a factor is
reused for every time step, so its cost is paid once per analysis. METIS
ordering gave 7 % less fill than AMD on the phantom radius and skips the
second analysis CHOLMOD's default ordering runs.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator

import numpy as np
import scipy.sparse as sp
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
