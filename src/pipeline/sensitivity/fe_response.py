"""The radius' strain factor of risk of any GRF, by superposition of two static unit-load solutions.

The FE model is linear and static here (quasi-static: the transient analysis
of the same mesh gives a dynamic amplification of 1.0006–1.006, README), so
the strain of a GRF of magnitude F at φ_arm to the long axis, on a bone whose
modulus is scaled by s everywhere, is

    ε(F, φ, s) = F / s · (cos φ · ε_L + sin φ · ε_S),

with ε_L and ε_S the element strains of 1 N along −long axis and along
−``load_plane`` axis (:func:`pipeline.fe.boundary.load_direction` at 0° and
90°) on the loaded faces of one load protocol (:mod:`pipeline.fe.protocols`),
from one factorisation and two back-substitutions. The equivalent
strain is not linear in φ, but its square is a quadratic form of the strain,

    ε_eq² (1 + ν)² = cos²φ A + 2 cos φ sin φ C + sin²φ B,

with A, B, C per element the deviatoric products ⟨ε_L, ε_L⟩, ⟨ε_S, ε_S⟩,
⟨ε_L, ε_S⟩ (:func:`pipeline.fe.strain_stress.equivalent_strain`): three
numbers per element give ε_eq of every direction exactly. The strain factor
of risk is the fall stage's (Table 3, :func:`pipeline.fe.case.evaluate`):
the (1 − critical fraction) volume quantile of ε_eq over the whole bone
divided by the yield strain; a quantile is positively homogeneous, so per
sample only Q(φ) of the unit response needs sorting.

The same homogeneity gives each sample's place relative to the FE stage's
linear range (``fe.validity``, :func:`pipeline.fe.case.validity`): the
largest nodal displacement |u| is F/s · D(φ) with D² a quadratic form per
node, and the equivalent strain checked is F/s times the robust maximum (the
raw one where the protocol's robust set is empty) of the unit ε_eq.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import numpy as np

from pipeline.fe import boundary, protocols, statistics
from pipeline.fe import model as fe_model
from pipeline.fe.solver import factorize, one_blas_thread

LOG = logging.getLogger(__name__)


@dataclass(frozen=True)
class UnitResponse:
    """Per-element coefficients of the equivalent strain of a 1 N GRF in any direction of the load plane.

    Attributes
    ----------
    quadratic : ndarray, shape (n_elements, 3)
        A, C, B of ε_eq² (1 + ν)² = cos²φ A + 2 cosφ sinφ C + sin²φ B, for 1 N [1/N²].
    nu : ndarray, shape (n_elements,)
    volumes_mm3 : ndarray, shape (n_elements,)
    info : dict
        Elements, DOFs and the time of assembly and solution [s].
    displacement_quadratic : ndarray, shape (n_nodes, 3), optional
        The same form for |u|² of each node [mm²/N²].
    eligible : ndarray of bool, shape (n_elements,), optional
        Elements of the protocol's robust maximum (:meth:`pipeline.fe.model.FEModel.robust_elements`).
    modelled_length_mm : float
        Axial length of the modelled bone (for the displacement limit).
    """

    quadratic: np.ndarray
    nu: np.ndarray
    volumes_mm3: np.ndarray
    info: dict
    displacement_quadratic: np.ndarray | None = None
    eligible: np.ndarray | None = None
    modelled_length_mm: float = float("nan")

    def equivalent_strain(self, phi_arm_deg: np.ndarray) -> np.ndarray:
        """ε_eq of every element for 1 N at each angle, shape (n_angles, n_elements) [1/N]."""
        return _quadratic_form_root(self.quadratic, phi_arm_deg) / (1.0 + self.nu)


def deviatoric_products(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """½ Σ (aᵢ−aⱼ)(bᵢ−bⱼ) + 3 Σ a_shear b_shear of tensor strain components (..., 6), the bilinear form
    whose square root is :func:`pipeline.fe.strain_stress.equivalent_strain` times (1 + ν)."""
    a, b = np.moveaxis(first, -1, 0), np.moveaxis(second, -1, 0)
    normal = sum((a[i] - a[j]) * (b[i] - b[j]) for i, j in ((0, 1), (1, 2), (2, 0)))
    return 0.5 * normal + 3.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5])


def unit_model(arrays: dict, axes: dict, settings: dict, load_protocol: str, source: str = "mesh") -> fe_model.FEModel:
    """The FE stage's model of one dataset and load protocol (``fe`` settings), GRF along −long axis (φ = 0)."""
    return protocols.protocol_model(arrays, axes, settings, load_protocol, 0.0, source=source)[0]


def unit_response(model: fe_model.FEModel, axes: dict, load_plane: str, end_margin_mm: float) -> UnitResponse:
    """Static responses to 1 N along −long axis and along −``load_plane`` axis, reduced to quadratic forms.

    Parameters
    ----------
    model : FEModel
        Built with φ_arm = 0 (:func:`unit_model`); the transverse unit load uses the same patches and shares.
    axes : dict
        The bone frame the model was built with.
    load_plane : {"second_axis", "third_axis"}
    end_margin_mm : float
        ``fe.robust.end_margin_mm``, for the elements of the robust maximum.
    """
    started = time.perf_counter()
    side = model.redirected(boundary.load_direction(axes, 90.0, load_plane)).load_unit_N
    loads_N = np.column_stack([model.load_unit_N, side])
    free = model.free
    with one_blas_thread():
        solve = factorize(model.K[free][:, free])
        u = np.zeros((model.basis.N, 2))
        u[free] = solve(loads_N[free])
        strain = (model.strain_op @ u).reshape(-1, 6, 2)
    along, across = strain[..., 0], strain[..., 1]
    quadratic = np.column_stack(
        [deviatoric_products(along, along), deviatoric_products(along, across), deviatoric_products(across, across)]
    )
    nodal = u.reshape(-1, 3, 2)
    displacement = np.column_stack(
        [
            (nodal[:, :, 0] ** 2).sum(axis=1),
            (nodal[:, :, 0] * nodal[:, :, 1]).sum(axis=1),
            (nodal[:, :, 1] ** 2).sum(axis=1),
        ]
    )
    info = {"n_elements": int(model.E_MPa.size), "n_dofs": int(model.basis.N), "solve_s": time.perf_counter() - started}
    return UnitResponse(
        quadratic,
        np.asarray(model.nu, dtype=float),
        np.asarray(model.volumes_mm3, dtype=float),
        info,
        displacement_quadratic=displacement,
        eligible=model.robust_elements(end_margin_mm),
        modelled_length_mm=float(model.modelled_length_mm),
    )


def _quadratic_form_root(coefficients: np.ndarray, phi_arm_deg: np.ndarray) -> np.ndarray:
    """sqrt(c² A + 2 c s C + s² B) per row of ``coefficients`` (A, C, B) and angle, shape (n_angles, n_rows)."""
    phi = np.deg2rad(np.atleast_1d(np.asarray(phi_arm_deg, dtype=float)))
    c, s = np.cos(phi), np.sin(phi)
    a, cross, b = coefficients.T
    return np.sqrt(np.maximum(np.outer(c * c, a) + np.outer(c * s, 2.0 * cross) + np.outer(s * s, b), 0.0))


def weighted_quantiles(values: np.ndarray, weights: np.ndarray, q: float) -> np.ndarray:
    """Row-wise :func:`pipeline.fe.statistics.weighted_quantile` of ``values`` (k, n), vectorised.

    The smallest value of each row whose cumulative weight (ascending) reaches ``q`` of the total. For
    an upper quantile only the largest values matter: they are picked with ``argpartition`` and sorted
    alone, with more of them taken until they carry more than 1 − ``q`` of the weight.
    """
    columns = np.asarray(values, dtype=float)
    k, n = columns.shape
    total = float(weights.sum())
    above_allowed = (1.0 - q) * total  # weight that may lie strictly above the quantile
    m = min(n, max(64, int(np.ceil(4.0 * (1.0 - q) * n))))
    while True:
        top = np.argpartition(columns, n - m, axis=1)[:, n - m :] if m < n else np.tile(np.arange(n), (k, 1))
        top_values = np.take_along_axis(columns, top, axis=1)
        order = np.argsort(-top_values, axis=1, kind="stable")
        top, top_values = np.take_along_axis(top, order, axis=1), np.take_along_axis(top_values, order, axis=1)
        heavier = np.cumsum(weights[top], axis=1) - weights[top]  # weight strictly before each, descending
        enough = heavier[:, -1] + weights[top[:, -1]] > above_allowed
        if m == n or enough.all():
            break
        m = min(n, 2 * m)
    # deepest rank (descending) whose heavier weight is within the allowance: the smallest such value
    rank = np.count_nonzero(heavier <= above_allowed, axis=1) - 1
    return top_values[np.arange(k), np.maximum(rank, 0)]


def unit_quantile_per_N(response: UnitResponse, phi_arm_deg: np.ndarray, critical_fraction: float, batch: int = 256):
    """Q(φ): the (1 − ``critical_fraction``) volume quantile of ε_eq for 1 N at each angle [1/N]."""
    phi = np.atleast_1d(np.asarray(phi_arm_deg, dtype=float))
    out = np.empty(phi.size)
    for start in range(0, phi.size, batch):
        eq = response.equivalent_strain(phi[start : start + batch])
        out[start : start + batch] = weighted_quantiles(eq, response.volumes_mm3, 1.0 - critical_fraction)
    return out


def strain_factor_of_risk(
    response: UnitResponse,
    force_N: np.ndarray,
    phi_arm_deg: np.ndarray,
    modulus_scale: np.ndarray,
    critical_fraction: float,
    yield_strain: float,
) -> np.ndarray:
    """Strain factor of risk F Q(φ) / (s ε_yield) of each sample (the quasi-static Table 3 criterion).

    Q is computed once per distinct angle (a Saltelli design has 2N of them in N (D + 2) rows).
    """
    phi = np.asarray(phi_arm_deg, dtype=float)
    distinct, inverse = np.unique(phi, return_inverse=True)
    started = time.perf_counter()
    q = unit_quantile_per_N(response, distinct, critical_fraction)[np.ravel(inverse)]
    LOG.info(
        "strain quantile of %d elements at %d distinct angles (%d samples) in %.1f s",
        response.volumes_mm3.size,
        distinct.size,
        phi.size,
        time.perf_counter() - started,
    )
    return np.asarray(force_N, dtype=float) * q / (np.asarray(modulus_scale, dtype=float) * yield_strain)


def linear_range(
    response: UnitResponse,
    force_N: np.ndarray,
    phi_arm_deg: np.ndarray,
    modulus_scale: np.ndarray,
    robust: dict,
    limits: dict,
    batch: int = 256,
) -> dict[str, np.ndarray]:
    """Each sample's largest displacement and checked strain, and whether it stays in ``fe.validity``.

    Returns
    -------
    dict
        ``max_displacement_mm``, ``checked_strain`` (robust maximum of ε_eq, the raw maximum where the
        protocol has no robust element, as :func:`pipeline.fe.case.evaluate`) and ``linear`` (bool).
    """
    phi = np.asarray(phi_arm_deg, dtype=float)
    distinct, inverse = np.unique(phi, return_inverse=True)
    displacement = np.empty(distinct.size)
    strain = np.empty(distinct.size)
    use_robust = response.eligible is not None and bool(response.eligible.any())
    for start in range(0, distinct.size, batch):
        angles = distinct[start : start + batch]
        displacement[start : start + batch] = _quadratic_form_root(response.displacement_quadratic, angles).max(axis=1)
        eq = response.equivalent_strain(angles)
        if use_robust:
            strain[start : start + batch] = [
                statistics.robust_max(row, response.volumes_mm3, response.eligible, robust) for row in eq
            ]
        else:
            strain[start : start + batch] = eq.max(axis=1)
    scale = np.asarray(force_N, dtype=float) / np.asarray(modulus_scale, dtype=float)
    inverse = np.ravel(inverse)
    out = {"max_displacement_mm": scale * displacement[inverse], "checked_strain": scale * strain[inverse]}
    out["linear"] = (
        out["max_displacement_mm"] <= limits["max_displacement_fraction"] * response.modelled_length_mm
    ) & (out["checked_strain"] <= limits["max_strain"])
    return out
