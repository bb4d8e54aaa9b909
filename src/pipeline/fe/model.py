"""The assembled FE model of one bone under one load direction.

:func:`build_model` is the stage's stable entry point for other code (the
CalculiX deck writer in :mod:`pipeline.calculix` uses the same model): it
takes plain arrays, so it serves both the real mesh and test geometries.
"""

from __future__ import annotations

import json
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from pathlib import Path

import meshio
import numpy as np
import scipy.sparse as sp
from skfem import Basis, MeshTet

from pipeline.fe import boundary, elasticity
from pipeline.fe.errors import FEInputError
from pipeline.fe.solver import large_array_memory, spatial_order
from pipeline.units import DENSITY_T_MM3_PER_KG_M3


@dataclass
class FEModel:
    """Assembled linear-elastic model; see :func:`build_model`.

    Attributes
    ----------
    basis : skfem.Basis
        Vector basis; ``basis.doflocs`` (3, n_dofs) are the DOF positions in mm.
    E_MPa, nu, density_t_mm3 : ndarray, shape (n_elements,)
    K, M : scipy.sparse.csr_matrix
        Full (unconstrained) stiffness (N/mm) and consistent mass (tonne).
    fixed : ndarray of int
        Constrained DOFs (all three of each fixed node).
    free : ndarray of int
        The other DOFs.
    load_unit_N : ndarray, shape (n_dofs,)
        Nodal forces of a 1 N resultant in ``direction``; the applied load is
        ``force_N(t) · load_unit_N``.
    direction : ndarray, shape (3,)
        Unit GRF direction.
    load_facets : ndarray of int
        Loaded boundary facets of ``basis.mesh``.
    axial_mm : ndarray, shape (n_elements,)
        Axial coordinate of each element centroid (0 proximal, ``length_mm`` distal).
    length_mm : float
    fixed_length_mm, load_length_mm : float
        Extent of the fixed (proximal) and, for the default distal load, loaded regions along the axis
        (``load_length_mm`` is NaN when the load sits on given patches).
    volumes_mm3 : ndarray, shape (n_elements,)
    strain_op : scipy.sparse.csr_matrix
        DOF vector → element mean strains (:func:`pipeline.fe.elasticity.strain_operator`).
    fixed_end_mm : float
        Axial coordinate where the fixed region ends (``fixed_length_mm`` for a whole bone).
    load_range_mm : tuple of float
        Axial extent (lowest, highest) of the loaded region.
    load_patches : tuple of (facet indices, fraction)
        The loaded facets and the share of the resultant each set carries.
    modelled_length_mm : float
        Axial extent of the mesh (``length_mm`` for a whole bone, less for a segment).
    input_vertex : ndarray of int, shape (n_vertices,)
        The input mesh's vertex of each of ``basis.mesh``'s: the model numbers the vertices along a
        space-filling curve (:func:`pipeline.fe.solver.spatial_order`), the elements in the input's order.
    """

    basis: Basis
    E_MPa: np.ndarray
    nu: np.ndarray
    density_t_mm3: np.ndarray
    K: sp.csr_matrix
    M: sp.csr_matrix
    fixed: np.ndarray
    free: np.ndarray
    load_unit_N: np.ndarray
    direction: np.ndarray
    load_facets: np.ndarray
    axial_mm: np.ndarray
    length_mm: float
    fixed_length_mm: float
    load_length_mm: float
    volumes_mm3: np.ndarray
    strain_op: sp.csr_matrix = field(repr=False)
    fixed_end_mm: float = float("nan")
    load_range_mm: tuple[float, float] = (float("nan"), float("nan"))
    load_patches: tuple = field(default=(), repr=False)
    modelled_length_mm: float = float("nan")
    input_vertex: np.ndarray | None = field(default=None, repr=False)

    @property
    def node_coords_mm(self) -> np.ndarray:
        """Node positions (n_nodes, 3): vertices, then (10-node) edge nodes."""
        return self.basis.doflocs[:, ::3].T

    @property
    def cells(self) -> np.ndarray:
        """Element connectivity (n_elements, 4 or 10) in CalculiX C3D4/C3D10 node order."""
        return self.basis.element_dofs[::3].T // 3

    def model_vertex(self, input_vertices: np.ndarray) -> np.ndarray:
        """The model's numbers of vertices given by the input mesh's (e.g. triangles of its faces), same shape."""
        input_vertices = np.asarray(input_vertices)
        if self.input_vertex is None:
            return input_vertices
        number = np.empty_like(self.input_vertex)
        number[self.input_vertex] = np.arange(self.input_vertex.size)
        return number[input_vertices]

    def nodal(self, u: np.ndarray) -> np.ndarray:
        """Reshape a DOF vector to (n_nodes, 3)."""
        return np.asarray(u).reshape(-1, 3)

    def boundary_elements(self) -> np.ndarray:
        """Mask of elements touching a fixed or a loaded node."""
        loaded = np.flatnonzero(self.load_unit_N != 0.0)
        return boundary.elements_touching(self.basis, self.fixed) | boundary.elements_touching(self.basis, loaded)

    def robust_elements(self, end_margin_mm: float) -> np.ndarray:
        """Mask of the elements robust maxima are taken over.

        Those touching neither fixed nor loaded nodes and whose centroid lies
        more than ``end_margin_mm`` beyond the fixed and the loaded regions:
        the singular stress where the fixed nodes meet the free surface decays
        over a few millimetres, so excluding only the touching layer (one
        element thick) lets the "robust" maximum creep toward the singularity
        as the mesh is refined (+7.8 % from 19k to 48k tets on a radius-sized
        tube; +1.5 % with a 5 mm margin).

        The robust region is the load path between the two: an element beyond the loaded region
        (e.g. distal to a radial-neck band) carries no load. It is empty when the fixed and loaded
        regions lie within two margins of each other.
        """
        inside = (self.axial_mm > self.fixed_end_mm + end_margin_mm) & (
            self.axial_mm < self.load_range_mm[0] - end_margin_mm
        )
        return inside & ~self.boundary_elements()

    def redirected(self, direction: np.ndarray) -> FEModel:
        """The same model with the resultant along another unit ``direction`` (same patches and shares)."""
        direction = np.asarray(direction, dtype=float)
        return replace(
            self,
            direction=direction,
            load_unit_N=boundary.patch_load_vector(self.basis, list(self.load_patches), direction),
        )


def check_materials(E_MPa: np.ndarray, nu: np.ndarray, density_kg_m3: np.ndarray, source: str) -> None:
    """Raise :class:`FEInputError` naming ``source`` if any material value is unusable."""
    for name, values in (("E_MPa", E_MPa), ("density_kg_m3", density_kg_m3)):
        values = np.asarray(values, dtype=float)
        if not np.all(np.isfinite(values)) or np.any(values <= 0.0):
            bad = int(np.count_nonzero(~(values > 0.0)))
            raise FEInputError(f"{source}: cell data {name} must be > 0 everywhere ({bad} elements are not)")
    nu = np.asarray(nu, dtype=float)
    if not np.all((nu > -1.0) & (nu < 0.5)):
        raise FEInputError(f"{source}: cell data nu must lie in (-1, 0.5)")


@large_array_memory()
def build_model(
    points_mm: np.ndarray,
    tets: np.ndarray,
    E_MPa: np.ndarray,
    nu: np.ndarray,
    density_kg_m3: np.ndarray,
    axes: dict,
    *,
    element_order: int = 10,
    fixed_length_mm: float,
    load_length_mm: float | None = None,
    phi_arm_deg: float,
    load_plane: str = "second_axis",
    source: str = "mesh",
    load_faces: list[tuple[np.ndarray, float]] | None = None,
    load_range_mm: tuple[float, float] | None = None,
    fixed_from_mm: float = 0.0,
    fixed_key: str = "fe.fixed_length_mm",
) -> FEModel:
    """Assemble the model of §6.2 from arrays.

    Parameters
    ----------
    points_mm : ndarray, shape (n_points, 3)
        Vertex coordinates (mm).
    tets : ndarray of int, shape (n_elements, 4)
        4-node connectivity; 10-node elements are built on its edges.
    E_MPa, nu, density_kg_m3 : ndarray, shape (n_elements,)
        Element-wise Young's modulus (MPa), Poisson's ratio, density (kg/m³).
    axes : dict
        Bone frame as in ``bone_axes.json``: ``long_axis``, ``second_axis``,
        ``third_axis``, ``proximal_point_mm``, ``length_mm``.
    element_order : {4, 10}
    fixed_length_mm : float
        Extent of the fixed region along the axis, from ``fixed_from_mm``.
    load_length_mm : float, optional
        Without ``load_faces``: the GRF is spread over the boundary faces within this of the distal end.
    phi_arm_deg : float
        Angle between the GRF and the long axis (degrees).
    load_plane : {"second_axis", "third_axis"}
        Axis that, with the long axis, spans the plane of the GRF.
    source : str
        Name of the input (file) used in error messages.
    load_faces : list of (ndarray of int, shape (k, 3); float), optional
        Loaded boundary triangles (vertex indices) and the share of the resultant each set carries
        (:mod:`pipeline.fe.sites`); replaces the distal ``load_length_mm`` region.
    load_range_mm : (float, float), optional
        Axial extent of the loaded region given by ``load_faces`` (default: that of their vertices).
    fixed_from_mm : float
        Axial coordinate the fixed region starts from (0: the bone's proximal end; a cut for a segment).
    fixed_key : str
        Config key named if the fixed region holds too few nodes.

    Raises
    ------
    FEInputError
        On non-positive E or density, an empty fixed region or no loaded face.
    """
    check_materials(E_MPa, nu, density_kg_m3, source)
    # the vertices renumbered along a space-filling curve (the elements keep their order): a row of K then
    # gathers its columns from cache, and the solver's single-precision copy of K can share K's index arrays
    # (206k 10-node tets: a product of K with 16 vectors 668 → 203 ms, with one 114 → 57 ms)
    input_vertex = spatial_order(points_mm)
    renumbered = np.empty_like(input_vertex)
    renumbered[input_vertex] = np.arange(input_vertex.size)
    mesh = MeshTet(
        np.ascontiguousarray(np.asarray(points_mm, dtype=float)[input_vertex].T),
        np.ascontiguousarray(renumbered[np.asarray(tets, dtype=np.int64)].T),
    )
    basis = elasticity.vector_basis(mesh, element_order)
    elasticity.node_pair_pattern(basis)  # once, for the stiffness and the mass on their two threads
    # the stiffness (60 % of the assembly) on a thread beside the rest (numpy and BLAS release the GIL): 206k
    # 10-node tets 11.7 -> 10.2 s, the same matrices to the bit
    with ThreadPoolExecutor(1) as pool:
        stiffness = pool.submit(elasticity.stiffness_matrix, basis, E_MPa, nu)
        density_t_mm3 = np.asarray(density_kg_m3, dtype=float) * DENSITY_T_MM3_PER_KG_M3
        fixed = boundary.fixed_dofs(basis, axes, fixed_length_mm, fixed_from_mm, fixed_key)
        length_mm = float(axes["length_mm"])
        if load_faces is None:
            patches = [(boundary.load_facets(mesh, axes, load_length_mm), 1.0)]
            load_range_mm = (length_mm - load_length_mm, length_mm)
        else:
            patches = [
                (boundary.facets_of_faces(mesh, renumbered[np.asarray(faces)]), float(share))
                for faces, share in load_faces
            ]
            if load_range_mm is None:
                s_loaded = boundary.axial_coordinate_mm(
                    np.asarray(points_mm)[np.concatenate([np.asarray(f).ravel() for f, _ in load_faces])], axes
                )
                load_range_mm = (float(s_loaded.min()), float(s_loaded.max()))
        facets = np.concatenate([f for f, _ in patches])
        direction = boundary.load_direction(axes, phi_arm_deg, load_plane)
        centroids = mesh.p[:, mesh.t].mean(axis=1).T
        return FEModel(
            basis=basis,
            E_MPa=np.asarray(E_MPa, dtype=float),
            nu=np.asarray(nu, dtype=float),
            density_t_mm3=density_t_mm3,
            M=elasticity.mass_matrix(basis, density_t_mm3),
            fixed=fixed,
            free=_complement(fixed, basis.N),
            load_unit_N=boundary.patch_load_vector(basis, patches, direction),
            direction=direction,
            load_facets=facets,
            axial_mm=boundary.axial_coordinate_mm(centroids, axes),
            length_mm=length_mm,
            fixed_length_mm=float(fixed_length_mm),
            load_length_mm=float(load_length_mm) if load_faces is None else float("nan"),
            volumes_mm3=elasticity.element_volumes_mm3(basis),
            strain_op=elasticity.strain_operator(basis),
            fixed_end_mm=float(fixed_from_mm + fixed_length_mm),
            load_range_mm=(float(load_range_mm[0]), float(load_range_mm[1])),
            load_patches=tuple(patches),
            modelled_length_mm=float(np.ptp(boundary.axial_coordinate_mm(mesh.p.T, axes))),
            input_vertex=input_vertex,
            K=stiffness.result(),  # last: the arguments before it are computed meanwhile
        )


def _complement(indices: np.ndarray, n: int) -> np.ndarray:
    """The sorted integers in [0, n) not in ``indices`` (``np.setdiff1d``'s result, by a mask: no sort)."""
    keep = np.ones(n, dtype=bool)
    keep[indices] = False
    return np.flatnonzero(keep)


def read_mesh(path: str | Path) -> dict:
    """Read ``radius.vtu`` into arrays for :func:`build_model`.

    Returns
    -------
    dict
        ``points_mm``, ``tets``, ``E_MPa``, ``nu``, ``density_kg_m3``.

    Raises
    ------
    FileNotFoundError, FEInputError
        Missing file, no tetra block, or missing cell data.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: mesh file not found")
    mesh = meshio.read(path)
    blocks = [i for i, c in enumerate(mesh.cells) if c.type == "tetra"]
    if not blocks:
        raise FEInputError(f"{path}: no 4-node tetrahedra in the mesh")
    data = {}
    for name in ("E_MPa", "nu", "density_kg_m3"):
        if name not in mesh.cell_data:
            raise FEInputError(f"{path}: cell data {name!r} missing")
        data[name] = np.concatenate([np.asarray(mesh.cell_data[name][i], dtype=float).ravel() for i in blocks])
    tets = np.concatenate([mesh.cells[i].data for i in blocks])
    return {"points_mm": np.asarray(mesh.points, dtype=float), "tets": tets, **data}


def read_axes(path: str | Path) -> dict:
    """Read ``bone_axes.json``; raise naming the file if a needed key is missing."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: bone axes file not found")
    axes = json.loads(path.read_text())
    for key in ("long_axis", "second_axis", "third_axis", "proximal_point_mm", "length_mm"):
        if key not in axes:
            raise FEInputError(f"{path}: key {key!r} missing")
    return axes
