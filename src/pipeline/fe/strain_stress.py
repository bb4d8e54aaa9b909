"""Stress and strain measures from element strain components.

Strain components are tensor components in the order xx, yy, zz, yz, xz, xy
(:func:`pipeline.fe.elasticity.strain_operator`), on a trailing axis of length
6, so every function works on (n_elements, 6) and (n_elements, n_steps, 6).
"""

from __future__ import annotations

import numpy as np

from pipeline.fe.elasticity import lame_parameters


def stress_MPa(strain: np.ndarray, E_MPa: np.ndarray, nu: np.ndarray) -> np.ndarray:
    """Hooke's law σ = λ tr(ε) I + 2 μ ε, element-wise (E, ν broadcast over leading axes)."""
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


def von_mises_MPa(sigma_MPa: np.ndarray) -> np.ndarray:
    """Von Mises stress σ_vM = sqrt(½[(σ1−σ2)² + (σ2−σ3)² + (σ3−σ1)²]) (MPa)."""
    return _deviatoric_norm(sigma_MPa)


def equivalent_strain(strain: np.ndarray, effective_nu: np.ndarray) -> np.ndarray:
    """Ansys equivalent elastic strain (EPEL EQV).

    ε_eq = 1/(1 + ν') · sqrt(½[(ε1−ε2)² + (ε2−ε3)² + (ε3−ε1)²]) with ε1..3 the
    principal strains and ν' the effective Poisson's ratio, which Ansys takes
    as the material's ν for elastic strain. For linear isotropic elasticity
    this equals σ_vM / E, so it is the uniaxial strain of the same von Mises
    stress.

    Parameters
    ----------
    strain : ndarray, (..., 6)
        Tensor strain components (mm/mm).
    effective_nu : ndarray, shape (n_elements,)
        ν' per element (leading axis of ``strain``).
    """
    shape = (-1,) + (1,) * (strain.ndim - 2)
    return _deviatoric_norm(strain) / (1.0 + np.reshape(effective_nu, shape))


def principal_strains(strain: np.ndarray) -> np.ndarray:
    """Principal strains, ascending, shape (..., 3): index 0 minimum, 2 maximum."""
    xx, yy, zz, yz, xz, xy = np.moveaxis(strain, -1, 0)
    tensor = np.stack([np.stack([xx, xy, xz], -1), np.stack([xy, yy, yz], -1), np.stack([xz, yz, zz], -1)], -2)
    return np.linalg.eigvalsh(tensor)
