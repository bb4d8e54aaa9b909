"""One solved model, every load case: responses by superposition of unit-load responses (§6.3).

The model is linear and a load case differs from another only in the GRF's
direction d (a unit vector) and its history f(t). The nodal load of a uniform
traction is linear in d, p(d) = Σᵢ dᵢ p(eᵢ), so three static solves (the
resultant along x, y and z) and one set of modes give every direction:

- static: K⁻¹ p(d) = Σᵢ dᵢ K⁻¹ p(eᵢ);
- modal: the participation φⱼᵀ p(d) = Σᵢ dᵢ φⱼᵀ p(eᵢ), and the modal Newmark
  equations (12 scalars per step) are integrated for each history.

:func:`unit_responses` does the expensive part once per load protocol (K
factorised or its preconditioner set up, 3 static solves, the modes);
:func:`modal_response` is then the transient of any (direction, history) at
the cost of the modal Newmark alone, equal to
:func:`pipeline.fe.dynamics.solve` on the model built for that direction.

:func:`save` / :func:`load` keep what the fracture-risk map needs
(:mod:`pipeline.fe.risk_map`): the element strains and nodal displacements of
the unit responses and modes, so the map reads no mesh and assembles nothing.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pipeline.fe import dynamics
from pipeline.fe.model import FEModel
from pipeline.fe.solver import large_array_memory, one_blas_thread
from pipeline.io import read_npz, write_npz

CARTESIAN = np.eye(3)


@dataclass(frozen=True)
class UnitResponses:
    """Static responses to a 1 N resultant along x, y, z and the natural modes of one model.

    Attributes
    ----------
    static_mm : ndarray, shape (n_dofs, 3)
        Displacement (mm) under a 1 N resultant along each Cartesian axis.
    modes : ndarray, shape (n_dofs, n_modes)
        Mass-normalised mode shapes (φᵀ M φ = I).
    frequencies_Hz : ndarray, shape (n_modes,)
    participation : ndarray, shape (n_modes, 3)
        φⱼᵀ p(eᵢ): the modal force of a 1 N resultant along each axis.
    """

    static_mm: np.ndarray
    modes: np.ndarray
    frequencies_Hz: np.ndarray
    participation: np.ndarray

    def static(self, direction: np.ndarray) -> np.ndarray:
        """Displacement (mm, full DOF vector) under a 1 N resultant along the unit ``direction``."""
        return self.static_mm @ np.asarray(direction, dtype=float)

    @property
    def vectors(self) -> np.ndarray:
        """The unit responses then the modes, (n_dofs, 3 + n_modes): every response is a combination of these."""
        return np.column_stack([self.static_mm, self.modes])


@large_array_memory()
def unit_responses(model: FEModel, n_modes: int) -> UnitResponses:
    """Solve ``model`` once: three static unit loads and the lowest ``n_modes`` modes.

    ``model``'s own load direction is not used: its load patches (and shares)
    are loaded along x, y and z in turn.

    Examples
    --------
    >>> from pipeline.fe.geometry import cylinder
    >>> from pipeline.fe.model import build_model
    >>> points, tets, axes = cylinder(radius_mm=5.0, length_mm=60.0, size_mm=5.0)
    >>> n = len(tets)
    >>> model = build_model(points, tets, np.full(n, 1e4), np.full(n, 0.3), np.full(n, 1800.0), axes,
    ...                     element_order=4, fixed_length_mm=5.0, load_length_mm=5.0, phi_arm_deg=20.0)
    >>> unit = unit_responses(model, n_modes=2)
    >>> bool(np.allclose(unit.static(model.direction), dynamics.static_unit_displacement(model)))
    True
    """
    loads = np.column_stack([model.redirected(axis).load_unit_N for axis in CARTESIAN])
    with one_blas_thread():
        system = dynamics._system(model)
        static_mm = system.solve(loads)
        frequencies_Hz, modes = dynamics._frequencies_and_modes(system, n_modes)
    return UnitResponses(static_mm, modes, frequencies_Hz, modes.T @ loads)


def modal_response(
    unit: UnitResponses, direction: np.ndarray, t_s: np.ndarray, force_N: np.ndarray, alpha_per_s: float, beta_s: float
) -> dynamics.Response:
    """Transient response to ``force_N(t) · p(direction)`` by mode superposition with static correction.

    The method of :func:`pipeline.fe.dynamics.transient_modal` (same Newmark
    scheme, same modes): u = f(t) K⁻¹p + Σⱼ φⱼ (qⱼ − φⱼᵀp f(t) / ωⱼ²).

    Parameters
    ----------
    direction : ndarray, shape (3,)
        Unit GRF direction.
    t_s, force_N : ndarray
        Uniform time grid from contact (s) and the GRF magnitude on it (N).
    alpha_per_s, beta_s : float
        Rayleigh damping, C = α M + β K.

    Returns
    -------
    Response
        ``vectors`` = [K⁻¹ p(d), φ₁ … φₙ]; use :func:`coefficients` alone when
        only the combination of :attr:`UnitResponses.vectors` is needed.
    """
    direction = np.asarray(direction, dtype=float)
    vectors = np.column_stack([unit.static(direction), unit.modes])
    return dynamics.Response(
        t_s=np.asarray(t_s), vectors=vectors, coeffs=coefficients(unit, direction, force_N, t_s, alpha_per_s, beta_s)
    )


def coefficients(
    unit: UnitResponses, direction: np.ndarray, force_N: np.ndarray, t_s: np.ndarray, alpha_per_s: float, beta_s: float
) -> np.ndarray:
    """Coefficients (1 + n_modes, n_times) of [K⁻¹ p(d), φ₁ … φₙ] in the transient response."""
    participation = unit.participation @ np.asarray(direction, dtype=float)
    return dynamics.modal_coefficients(unit.frequencies_Hz, participation, t_s, force_N, alpha_per_s, beta_s)


def save(path: str | Path, model: FEModel, unit: UnitResponses, eligible: np.ndarray) -> None:
    """Write what a risk map needs of a solved model (:func:`load`): no mesh, no matrices.

    Parameters
    ----------
    eligible : ndarray of bool, shape (n_elements,)
        Elements of the robust maximum (:meth:`pipeline.fe.model.FEModel.robust_elements`).
    """
    vectors = unit.vectors
    write_npz(
        path,
        {
            "strain_of_vectors": np.asarray(model.strain_op @ vectors),
            "displacement_of_vectors": vectors,
            "frequencies_Hz": unit.frequencies_Hz,
            "participation": unit.participation,
            "E_MPa": model.E_MPa,
            "nu": model.nu,
            "volumes_mm3": model.volumes_mm3,
            "eligible": eligible,
            "axial_mm": model.axial_mm,
            "length_mm": np.array(model.length_mm),
            "modelled_length_mm": np.array(model.modelled_length_mm),
        },
    )


@dataclass(frozen=True)
class SolvedModel:
    """A solved model as :func:`save` writes it: unit-response and mode fields per element and node."""

    strain_of_vectors: np.ndarray
    displacement_of_vectors: np.ndarray
    frequencies_Hz: np.ndarray
    participation: np.ndarray
    E_MPa: np.ndarray
    nu: np.ndarray
    volumes_mm3: np.ndarray
    eligible: np.ndarray
    axial_mm: np.ndarray
    length_mm: float
    modelled_length_mm: float

    @property
    def unit(self) -> UnitResponses:
        """The unit responses with the displacement fields (for :func:`coefficients`)."""
        return UnitResponses(
            self.displacement_of_vectors[:, :3],
            self.displacement_of_vectors[:, 3:],
            self.frequencies_Hz,
            self.participation,
        )


def load(path: str | Path) -> SolvedModel:
    """Read a file written by :func:`save`."""
    arrays = read_npz(path, SolvedModel.__dataclass_fields__)
    for scalar in ("length_mm", "modelled_length_mm"):
        arrays[scalar] = float(arrays[scalar])
    return SolvedModel(**arrays)
