"""Boundary conditions of §6.2: a fixed region at the proximal end of the model, the GRF on loaded faces.

The loaded faces are the distal end's by default (:func:`load_facets`) or any patches located by
:mod:`pipeline.fe.sites` (radial neck band, fossae), each carrying a fraction of the force
(:func:`patch_load_vector`).

The bone's frame comes from ``bone_axes.json`` (docs/architecture.md): the
axial coordinate of a point x is ``s = (x − proximal_point_mm) · long_axis``,
0 at the proximal end and ``length_mm`` at the distal end.
"""

from __future__ import annotations

import numpy as np
from skfem import Basis, FacetBasis, LinearForm, MeshTet

from pipeline.fe.errors import FEInputError


def axial_coordinate_mm(points_mm: np.ndarray, axes: dict) -> np.ndarray:
    """Distance (mm) of each point from the proximal end along the long axis.

    Parameters
    ----------
    points_mm : ndarray, shape (n, 3)
    axes : dict
        ``proximal_point_mm`` and ``long_axis`` (unit, proximal → distal).
    """
    return (np.asarray(points_mm) - np.asarray(axes["proximal_point_mm"])) @ np.asarray(axes["long_axis"])


def load_direction(axes: dict, phi_arm_deg: float, load_plane: str) -> np.ndarray:
    """Unit direction of the GRF acting on the bone.

    The force is compressive: at φ_arm = 0 it points from the distal end toward
    the proximal end (−long_axis); φ_arm tilts it toward ``load_plane``'s axis
    (``second_axis`` or ``third_axis``), the angle between the bone's long axis
    and gravity in the paper's §6.2.
    """
    long_axis = np.asarray(axes["long_axis"], dtype=float)
    side = np.asarray(axes[load_plane], dtype=float)
    phi = np.deg2rad(phi_arm_deg)
    return -(np.cos(phi) * long_axis + np.sin(phi) * side)


def fixed_dofs(
    basis: Basis, axes: dict, fixed_length_mm: float, from_mm: float = 0.0, key: str = "fe.fixed_length_mm"
) -> np.ndarray:
    """All DOFs of nodes with axial coordinate ``s <= from_mm + fixed_length_mm`` (sorted).

    ``from_mm`` is 0 for a whole bone (its proximal end) and the cut's position for a segment;
    ``key`` is the config key named in the error.

    Raises
    ------
    FEInputError
        If fewer than 3 nodes lie in that region.
    """
    s = axial_coordinate_mm(basis.doflocs.T, axes)
    dofs = np.flatnonzero(s <= from_mm + fixed_length_mm)
    nodes = np.unique(dofs // 3)
    if nodes.size < 3:
        raise FEInputError(
            f"config key {key}: {fixed_length_mm} mm from the proximal end holds "
            f"{nodes.size} nodes (need at least 3 to fix the bone)"
        )
    return np.sort(dofs)


def load_facets(mesh: MeshTet, axes: dict, load_length_mm: float) -> np.ndarray:
    """Boundary facets whose vertices all lie within ``load_length_mm`` of the distal end.

    Raises
    ------
    FEInputError
        If no boundary facet is in that region.
    """
    s = axial_coordinate_mm(mesh.p.T, axes)
    boundary = mesh.boundary_facets()
    inside = np.all(s[mesh.facets[:, boundary]] >= float(axes["length_mm"]) - load_length_mm, axis=0)
    facets = boundary[inside]
    if facets.size == 0:
        raise FEInputError(
            f"config key fe.load_length_mm: no boundary face lies within {load_length_mm} mm of the distal end"
        )
    return facets


def unit_load_vector(basis: Basis, facets: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Consistent nodal forces (N) of a 1 N total force spread uniformly by area over ``facets``.

    Parameters
    ----------
    basis : Basis
        The vector basis of the model.
    facets : ndarray of int
        Loaded boundary facets.
    direction : ndarray, shape (3,)
        Unit force direction.
    """
    fbasis = FacetBasis(basis.mesh, basis.elem, facets=facets, intorder=basis.elem.maxdeg * 2)
    area_mm2 = float(fbasis.dx.sum())
    traction_MPa = np.asarray(direction, dtype=float) / area_mm2

    @LinearForm
    def traction(v, w):
        return sum(t * v[i] for i, t in enumerate(traction_MPa))

    forces = traction.assemble(fbasis)
    # shape functions of the nodes off the facets evaluate to round-off (1e-20) at its quadrature points:
    # zero them, so that exactly the facets' nodes count as loaded (FEModel.boundary_elements)
    forces[np.abs(forces) < 1e-12 * np.abs(forces).max()] = 0.0
    return forces


def facets_of_faces(mesh: MeshTet, faces: np.ndarray) -> np.ndarray:
    """Indices in ``mesh.facets`` of triangles given by their vertex indices (any order), shape (k, 3).

    Raises
    ------
    ValueError
        If a triangle is not a facet of the mesh.
    """
    n = np.int64(mesh.p.shape[1])
    keys = lambda f: (f[:, 0] * n + f[:, 1]) * n + f[:, 2]  # noqa: E731
    mesh_keys = keys(np.sort(mesh.facets.T.astype(np.int64), axis=1))
    order = np.argsort(mesh_keys, kind="stable")
    wanted = keys(np.sort(np.asarray(faces, dtype=np.int64), axis=1))
    pos = np.clip(np.searchsorted(mesh_keys[order], wanted), 0, order.size - 1)
    if not np.array_equal(mesh_keys[order][pos], wanted):
        raise ValueError("a loaded triangle is not a facet of the mesh")
    return order[pos]


def patch_load_vector(basis: Basis, patches: list[tuple[np.ndarray, float]], direction: np.ndarray) -> np.ndarray:
    """Nodal forces (N) of a 1 N resultant split between patches, uniform by area within each.

    Parameters
    ----------
    patches : list of (facet indices, fraction)
        Fractions of the resultant (summing to 1) carried by each set of boundary facets.
    direction : ndarray, shape (3,)
    """
    return sum(fraction * unit_load_vector(basis, facets, direction) for facets, fraction in patches)


def elements_touching(basis: Basis, dofs: np.ndarray) -> np.ndarray:
    """Boolean mask of elements having at least one node among those of ``dofs``."""
    nodes = np.zeros(basis.N // 3, dtype=bool)
    nodes[np.asarray(dofs) // 3] = True
    return nodes[basis.element_dofs[::3] // 3].any(axis=0)
