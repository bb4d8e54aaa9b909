"""Stress and strain measures from element strain components, and strain histories evaluated in blocks.

Strain components are tensor components in the order xx, yy, zz, yz, xz, xy
(:func:`pipeline.fe.elasticity.strain_operator`), on a trailing axis of length
6, so every function works on (n_elements, 6) and (n_elements, n_steps, 6).
:func:`equivalent_strain` also takes a :class:`StrainHistory` (what
:meth:`pipeline.fe.dynamics.Response.element_strains` returns) and then works
through it a block of time steps at a time, so the (n_elements × n_steps × 6)
array (3 GB at 200k elements and 313 steps) never exists.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from pipeline.fe.elasticity import lame_parameters

#: bytes of strain per block of time steps in :class:`StrainHistory` (the temporaries are a few times this)
BLOCK_BYTES = 128 * 2**20
#: elements per chunk of :meth:`StrainHistory.equivalent`: its six (chunk × steps) components stay in cache
ELEMENTS_PER_CHUNK = 1024
#: threads of the chunked evaluations (numpy's products and ufuncs release the GIL)
THREADS = 2


def in_chunks(n: int, chunk: int, function: Callable[[slice], object], threads: int = THREADS) -> list:
    """``function(slice)`` over consecutive chunks of ``range(n)``, on ``threads`` threads, results in order."""
    chunks = [slice(start, min(start + chunk, n)) for start in range(0, n, chunk)]
    if threads <= 1 or len(chunks) <= 1:
        return [function(c) for c in chunks]
    with ThreadPoolExecutor(threads) as pool:
        return list(pool.map(function, chunks))


class StrainHistory:
    """Element mean strains of a response, shape (n_elements, n_times, 6), computed on demand.

    A response is ``u(t_k) = V c_k`` (:class:`pipeline.fe.dynamics.Response`),
    so the strains are ``ε(t_k) = (S V) c_k``: ``S V`` (6·n_elements ×
    n_vectors, 13 columns for the modal method) is formed once and each time
    step is a small product with its coefficients. Indexing a time step or a
    range of steps (``h[:, k]``, ``h[:, a:b]``, ``h[e, k, c]``) computes only
    those; ``np.asarray(h)`` builds the whole array (small models, tests);
    :meth:`blocks` and :meth:`apply` walk through it in blocks of steps.

    Parameters
    ----------
    strain_of_vectors : ndarray, shape (6 · n_elements, n_vectors)
        Element strains of each response vector (rows ``6e + c``).
    coeffs : ndarray, shape (n_vectors, n_times)
    """

    def __init__(self, strain_of_vectors: np.ndarray, coeffs: np.ndarray):
        strain_of_vectors = np.asarray(strain_of_vectors, dtype=float)
        self.n_elements = strain_of_vectors.shape[0] // 6
        n_vectors = strain_of_vectors.shape[1]
        # component-major rows (c, e): a block of steps comes out as six contiguous (n_elements, k) arrays
        self.by_component = np.ascontiguousarray(
            strain_of_vectors.reshape(self.n_elements, 6, n_vectors).transpose(1, 0, 2)
        ).reshape(6 * self.n_elements, n_vectors)
        self.coeffs = np.asarray(coeffs, dtype=float)
        self.shape = (self.n_elements, self.coeffs.shape[1], 6)
        self.ndim = 3
        self.dtype = np.dtype(float)

    def __len__(self) -> int:
        return self.n_elements

    def components(self, index) -> np.ndarray:
        """Strains at time steps ``index`` component-first: (6, n_elements) for an int, else (6, n_elements, k)."""
        c = self.coeffs[:, index]
        return (self.by_component @ c).reshape((6, self.n_elements) + c.shape[1:])

    def steps(self, index) -> np.ndarray:
        """Strains at time steps ``index`` (int → (n_elements, 6); slice/array → (n_elements, k, 6), a view)."""
        return np.moveaxis(self.components(index), 0, -1)

    def __getitem__(self, key):
        key = key if isinstance(key, tuple) else (key,)
        if any(k is Ellipsis for k in key) or len(key) > 3:
            return np.asarray(self)[key]
        elements, steps, component = (tuple(key) + (slice(None),) * 3)[:3]
        out = self.steps(steps)
        if not (isinstance(elements, slice) and elements == slice(None)):
            out = out[elements]
        return out[..., component]

    def __array__(self, dtype=None, copy=None):
        out = self.steps(slice(None))
        return out if dtype is None else out.astype(dtype)

    def steps_per_block(self) -> int:
        return int(max(1, min(self.shape[1], BLOCK_BYTES // (8 * 6 * max(self.n_elements, 1)))))

    def blocks(self) -> Iterator[tuple[slice, np.ndarray]]:
        """(steps, strains (n_elements, k, 6)) for consecutive blocks of time steps."""
        step = self.steps_per_block()
        for start in range(0, self.shape[1], step):
            block = slice(start, min(start + step, self.shape[1]))
            yield block, self.steps(block)

    def equivalent(self, scale: np.ndarray) -> np.ndarray:
        """``_deviatoric_norm`` of the strains × ``scale`` per element, (n_elements, n_times).

        Element by element chunk over all steps, on :data:`THREADS` threads: each chunk's six components
        are six small products that stay in cache (the same values as :meth:`apply` with the same function,
        3–5× faster at 200k elements).
        """
        out = np.empty(self.shape[:2])
        by_component = self.by_component.reshape(6, self.n_elements, -1)
        scale = np.asarray(scale, dtype=float).reshape(-1, 1)

        def chunk(elements: slice) -> None:
            xx, yy, zz, yz, xz, xy = (by_component[c, elements] @ self.coeffs for c in range(6))
            norm = out[elements]
            _deviatoric_norm_into(norm, xx, yy, zz, yz, xz, xy)
            norm *= scale[elements]

        in_chunks(self.n_elements, ELEMENTS_PER_CHUNK, chunk)
        return out

    def apply(self, function: Callable[[np.ndarray], np.ndarray]) -> np.ndarray:
        """``function`` of the strains (n_elements, k, 6) → (n_elements, k), block by block: (n_elements, n_times)."""
        out = np.empty(self.shape[:2])
        for steps, strains in self.blocks():
            out[:, steps] = function(strains)
        return out


def stress_MPa(strain: np.ndarray, E_MPa: np.ndarray, nu: np.ndarray) -> np.ndarray:
    """Hooke's law σ = λ tr(ε) I + 2 μ ε, element-wise (E, ν broadcast over leading axes)."""
    strain = np.asarray(strain, dtype=float)
    lam, mu = lame_parameters(E_MPa, nu)
    shape = (-1,) + (1,) * (strain.ndim - 1)
    lam, mu = np.reshape(lam, shape), np.reshape(mu, shape)
    volumetric = strain[..., :3].sum(axis=-1, keepdims=True)
    sigma = 2.0 * mu * strain
    sigma[..., :3] += lam * volumetric
    return sigma


def _deviatoric_norm(tensor: np.ndarray) -> np.ndarray:
    """sqrt(½[(a1−a2)² + (a2−a3)² + (a3−a1)²]) of a symmetric tensor, from components."""
    xx, yy, zz, yz, xz, xy = np.moveaxis(tensor, -1, 0)
    return np.sqrt(0.5 * ((xx - yy) ** 2 + (yy - zz) ** 2 + (zz - xx) ** 2) + 3.0 * (yz**2 + xz**2 + xy**2))


def _deviatoric_norm_into(out, xx, yy, zz, yz, xz, xy) -> None:
    """:func:`_deviatoric_norm` of the components into ``out``, in the same order of operations (same values);
    the component arrays are overwritten."""
    np.subtract(xx, yy, out=out)
    np.square(out, out=out)
    np.subtract(yy, zz, out=yy)
    np.square(yy, out=yy)
    out += yy
    np.subtract(zz, xx, out=zz)
    np.square(zz, out=zz)
    out += zz
    out *= 0.5
    np.square(yz, out=yz)
    np.square(xz, out=xz)
    yz += xz
    np.square(xy, out=xy)
    yz += xy
    yz *= 3.0
    out += yz
    np.sqrt(out, out=out)


def von_mises_MPa(sigma_MPa: np.ndarray) -> np.ndarray:
    """Von Mises stress σ_vM = sqrt(½[(σ1−σ2)² + (σ2−σ3)² + (σ3−σ1)²]) (MPa)."""
    return _deviatoric_norm(np.asarray(sigma_MPa, dtype=float))


def equivalent_strain(strain: np.ndarray | StrainHistory, effective_nu: np.ndarray) -> np.ndarray:
    """Ansys equivalent elastic strain (EPEL EQV).

    ε_eq = 1/(1 + ν') · sqrt(½[(ε1−ε2)² + (ε2−ε3)² + (ε3−ε1)²]) with ε1..3 the
    principal strains and ν' the effective Poisson's ratio, which Ansys takes
    as the material's ν for elastic strain. For linear isotropic elasticity
    this equals σ_vM / E, so it is the uniaxial strain of the same von Mises
    stress.

    Parameters
    ----------
    strain : ndarray, (..., 6), or StrainHistory
        Tensor strain components (mm/mm); a :class:`StrainHistory` is
        evaluated a block of time steps at a time, giving (n_elements, n_times).
    effective_nu : ndarray, shape (n_elements,)
        ν' per element (leading axis of ``strain``).
    """
    if isinstance(strain, StrainHistory):
        return strain.equivalent(1.0 / (1.0 + np.asarray(effective_nu, dtype=float)))
    strain = np.asarray(strain, dtype=float)
    shape = (-1,) + (1,) * (strain.ndim - 2)
    return _deviatoric_norm(strain) / (1.0 + np.reshape(effective_nu, shape))


def principal_strains(strain: np.ndarray) -> np.ndarray:
    """Principal strains, ascending, shape (..., 3): index 0 minimum, 2 maximum.

    Closed form for symmetric 3 × 3 tensors (trigonometric solution of the
    characteristic cubic; Smith 1961), ten times faster than ``np.linalg.eigvalsh``
    on 200k elements (0.03 vs 0.32 s per time step). It agrees with eigvalsh to
    ≈ 1e-15 of the tensor's norm for well-separated eigenvalues and ≈ 1e-8 when
    two nearly coincide (the cubic's root is ill-conditioned there).
    """
    strain = np.asarray(strain, dtype=float)
    xx, yy, zz, yz, xz, xy = np.moveaxis(strain, -1, 0)
    mean = (xx + yy + zz) / 3.0
    dx, dy, dz = xx - mean, yy - mean, zz - mean
    off = xy**2 + xz**2 + yz**2
    p = np.sqrt((dx**2 + dy**2 + dz**2 + 2.0 * off) / 6.0)
    safe = np.where(p > 0.0, p, 1.0)
    # half the determinant of (ε − mean I) / p
    det = dx * (dy * dz - yz**2) - xy * (xy * dz - yz * xz) + xz * (xy * yz - dy * xz)
    r = np.clip(0.5 * det / safe**3, -1.0, 1.0)
    phi = np.arccos(r) / 3.0
    largest = mean + 2.0 * p * np.cos(phi)
    smallest = mean + 2.0 * p * np.cos(phi + 2.0 * np.pi / 3.0)
    middle = 3.0 * mean - largest - smallest
    return np.stack([smallest, middle, largest], axis=-1)
