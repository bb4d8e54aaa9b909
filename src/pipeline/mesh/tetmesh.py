"""Tetrahedral mesh of a closed bone surface with gmsh (§6.1).

The remeshed surface is kept as the mesh boundary (as Mimics' surface was in
the paper) and gmsh fills the inside; the element count is steered by an
interior size limit. gmsh's Delaunay mesher followed by the Netgen optimiser
gave the best dihedral angles on our surfaces, HXT is faster (both measured
in docs/decisions.md). Quadratic elements are made by gmsh with straight
edges (there is no CAD geometry to curve them onto), so they cannot invert
where the linear ones do not.
"""

from __future__ import annotations

import json
import logging
import time
from dataclasses import dataclass
from itertools import combinations
from pathlib import Path

import gmsh
import meshio
import numpy as np

from pipeline.atomic import atomic_path
from pipeline.ct.volume_io import read_volume
from pipeline.io import write_json
from pipeline.mesh.bone_axes import bone_axes, with_distal_neighbour, write_bone_axes
from pipeline.tetra import tet_volumes_mm3

log = logging.getLogger(__name__)

ALGORITHMS = {"delaunay": 1, "hxt": 10}
# gmsh numbers the last two mid-edge nodes of a 10-node tetrahedron (edges 2–3, 1–3) the other way round from VTK.
GMSH_TO_VTK_TET10 = [0, 1, 2, 3, 4, 5, 6, 7, 9, 8]
VTK_TET10_EDGES = [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)]


class MeshingError(RuntimeError):
    """gmsh failed or produced an unusable mesh."""


@dataclass(frozen=True)
class TetMesh:
    """Linear and quadratic tetrahedral meshes sharing corner nodes and element order.

    Attributes
    ----------
    points_mm : numpy.ndarray, shape (n, 3)
        Nodes of the 10-node mesh; the 4-node mesh uses the first ``n_corner`` of them.
    tet4 : numpy.ndarray of int64, shape (m, 4)
    tet10 : numpy.ndarray of int64, shape (m, 10)
        VTK node order.
    n_corner : int
        Number of corner nodes.
    """

    points_mm: np.ndarray
    tet4: np.ndarray
    tet10: np.ndarray
    n_corner: int


def dihedral_angles_deg(points_mm: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """The six interior dihedral angles (degrees) of each tetrahedron, shape (m, 6).

    With outward unit normals n_p, n_q of the faces opposite vertices p and q,
    the dihedral angle at the edge they share is π − arccos(n_p · n_q).
    """
    x = points_mm[tets[:, :4]]
    normals = []
    for opposite in range(4):
        a, b, c = (x[:, n] for n in range(4) if n != opposite)
        n = np.cross(b - a, c - a)
        n *= -np.sign(np.einsum("ij,ij->i", n, x[:, opposite] - a))[:, None]
        normals.append(n / np.linalg.norm(n, axis=1, keepdims=True))
    cosines = np.stack([np.einsum("ij,ij->i", normals[p], normals[q]) for p, q in combinations(range(4), 2)], axis=1)
    return 180.0 - np.degrees(np.arccos(np.clip(cosines, -1.0, 1.0)))


def radius_ratios(points_mm: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Normalised radius ratio 3·r_in / R_circ (1 for a regular tetrahedron, 0 for a flat one)."""
    x = points_mm[tets[:, :4]]
    a, b, c = x[:, 1] - x[:, 0], x[:, 2] - x[:, 0], x[:, 3] - x[:, 0]
    vol6 = np.abs(np.einsum("ij,ij->i", np.cross(a, b), c))
    area2 = sum(
        np.linalg.norm(np.cross(x[:, j] - x[:, i], x[:, k] - x[:, i]), axis=1)
        for i, j, k in ((1, 2, 3), (0, 2, 3), (0, 1, 3), (0, 1, 2))
    )
    r_in = vol6 / area2
    circ = (
        np.sum(a * a, 1)[:, None] * np.cross(b, c)
        + np.sum(b * b, 1)[:, None] * np.cross(c, a)
        + np.sum(c * c, 1)[:, None] * np.cross(a, b)
    )
    r_circ = np.linalg.norm(circ, axis=1) / np.maximum(2.0 * vol6, 1e-300)
    return 3.0 * r_in / r_circ


def quality_report(mesh: TetMesh, target_volume_mm3: float | None = None) -> dict:
    """Counts, volume, inverted elements, dihedral angle and radius-ratio statistics."""
    corner = mesh.points_mm[: mesh.n_corner]
    vols = tet_volumes_mm3(corner, mesh.tet4)
    min_dihedral = dihedral_angles_deg(corner, mesh.tet4).min(axis=1)
    ratio = radius_ratios(corner, mesh.tet4)
    report = {
        "elements": int(len(mesh.tet4)),
        "nodes_tet4": int(mesh.n_corner),
        "nodes_tet10": int(len(mesh.points_mm)),
        "volume_mm3": float(vols.sum()),
        "inverted_elements": int(np.sum(vols <= 0)),
        "min_dihedral_deg": float(min_dihedral.min()),
        "p1_min_dihedral_deg": float(np.percentile(min_dihedral, 1)),
        "median_min_dihedral_deg": float(np.median(min_dihedral)),
        "min_radius_ratio": float(ratio.min()),
        "p1_radius_ratio": float(np.percentile(ratio, 1)),
        "median_radius_ratio": float(np.median(ratio)),
        "elements_min_dihedral_below_10deg": int(np.sum(min_dihedral < 10.0)),
    }
    if target_volume_mm3:
        report["volume_error_vs_mask"] = report["volume_mm3"] / target_volume_mm3 - 1.0
    return report


def _gmsh_tetrahedralize(vertices_mm, faces, size_mm, algorithm, optimize_netgen):
    gmsh.initialize(interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.model.add("bone")
        surf = gmsh.model.addDiscreteEntity(2)
        gmsh.model.mesh.addNodes(2, surf, np.arange(1, len(vertices_mm) + 1), np.asarray(vertices_mm, float).ravel())
        gmsh.model.mesh.addElementsByType(surf, 2, [], (np.asarray(faces) + 1).ravel())
        loop = gmsh.model.geo.addSurfaceLoop([surf])
        gmsh.model.geo.addVolume([loop])
        gmsh.model.geo.synchronize()
        gmsh.option.setNumber("Mesh.Algorithm3D", ALGORITHMS[algorithm])
        gmsh.option.setNumber("Mesh.OptimizeNetgen", int(optimize_netgen))
        gmsh.option.setNumber("Mesh.SecondOrderLinear", 1)
        if size_mm is not None:
            gmsh.option.setNumber("Mesh.MeshSizeMax", size_mm)
        gmsh.model.mesh.generate(3)
        gmsh.model.mesh.setOrder(2)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        _, elem_nodes = gmsh.model.mesh.getElementsByType(11)
    except Exception as err:  # gmsh raises bare Exception with its own message
        raise MeshingError(f"gmsh could not mesh the surface: {err}") from err
    finally:
        gmsh.finalize()
    return tags, coords.reshape(-1, 3), elem_nodes.reshape(-1, 10)


def _compact(tags, coords, tet10_tags) -> TetMesh:
    """Renumber gmsh nodes: corner nodes first (so the 4-node mesh is a prefix), VTK order."""
    tet10_tags = tet10_tags[:, GMSH_TO_VTK_TET10]
    position = np.empty(int(tags.max()) + 1, np.int64)
    position[tags] = np.arange(len(tags))
    corner_tags = np.unique(tet10_tags[:, :4])
    mid_tags = np.setdiff1d(np.unique(tet10_tags[:, 4:]), corner_tags)
    order = np.concatenate([corner_tags, mid_tags])
    new_index = np.empty(int(tags.max()) + 1, np.int64)
    new_index[order] = np.arange(len(order))
    tet10 = new_index[tet10_tags]
    return TetMesh(points_mm=coords[position[order]], tet4=tet10[:, :4].copy(), tet10=tet10, n_corner=len(corner_tags))


def tetrahedralize(
    vertices_mm: np.ndarray,
    faces: np.ndarray,
    *,
    target_elements: int | None,
    algorithm: str = "delaunay",
    optimize_netgen: bool = True,
    tolerance: float = 0.05,
    max_iterations: int = 4,
) -> TetMesh:
    """Fill a closed, outward surface with tetrahedra.

    Parameters
    ----------
    vertices_mm, faces : numpy.ndarray
        Closed triangle surface (mm); it becomes the boundary of the mesh unchanged.
    target_elements : int or None
        Desired element count. The interior size limit h is scaled by
        (n / target)^(1/3) until the count is within ``tolerance``; None, or a
        target below what the surface alone gives, keeps the surface's size.
    algorithm : {"delaunay", "hxt"}
        gmsh 3D algorithm.
    optimize_netgen : bool
        Run gmsh's Netgen optimiser after meshing.

    Raises
    ------
    MeshingError
        If gmsh fails or an element is inverted.
    """
    mesh = _compact(*_gmsh_tetrahedralize(vertices_mm, faces, None, algorithm, optimize_netgen))
    if target_elements is not None and len(mesh.tet4) < target_elements * (1 - tolerance):
        edges = (
            np.asarray(vertices_mm)[np.asarray(faces)[:, [0, 1, 2]]]
            - np.asarray(vertices_mm)[np.asarray(faces)[:, [1, 2, 0]]]
        )
        size_mm = float(np.linalg.norm(edges, axis=2).mean())
        for _ in range(max_iterations):
            size_mm *= (len(mesh.tet4) / target_elements) ** (1.0 / 3.0)
            mesh = _compact(*_gmsh_tetrahedralize(vertices_mm, faces, size_mm, algorithm, optimize_netgen))
            if abs(len(mesh.tet4) / target_elements - 1) <= tolerance:
                break
    elif target_elements is not None and len(mesh.tet4) > target_elements * (1 + tolerance):
        log.warning(
            "the surface alone gives %d tetrahedra, more than mesh.target_elements=%d: "
            "lower surface.target_triangles to coarsen",
            len(mesh.tet4),
            target_elements,
        )
    inverted = int(np.sum(tet_volumes_mm3(mesh.points_mm, mesh.tet4) <= 0))
    if inverted:
        raise MeshingError(f"gmsh produced {inverted} inverted tetrahedra")
    return mesh


def read_surface(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Read a triangle surface (STL or any meshio format) as merged vertices and faces."""
    surf = meshio.read(path)
    faces = surf.get_cells_type("triangle")
    if faces.size == 0:
        raise MeshingError(f"{path}: no triangles")
    # STL stores each triangle's corners separately: merge coincident points back into one node.
    points, inverse = np.unique(np.round(surf.points, 9), axis=0, return_inverse=True)
    return points.astype(float), inverse.reshape(-1)[faces]


def write_tet_meshes(mesh: TetMesh, tet4_out: str | Path, tet10_out: str | Path, cell_data: dict | None = None) -> None:
    """Write the 4-node and 10-node meshes as VTU (ParaView), with optional per-element data."""
    data = {name: [np.asarray(values)] for name, values in (cell_data or {}).items()}
    with atomic_path(tet4_out) as tmp:
        meshio.write(
            tmp, meshio.Mesh(mesh.points_mm[: mesh.n_corner], [("tetra", mesh.tet4)], cell_data=data), file_format="vtu"
        )
    with atomic_path(tet10_out) as tmp:
        meshio.write(tmp, meshio.Mesh(mesh.points_mm, [("tetra10", mesh.tet10)], cell_data=data), file_format="vtu")


def read_tet_meshes(tet4_path: str | Path, tet10_path: str | Path) -> TetMesh:
    """Read the pair written by :func:`write_tet_meshes`."""
    m4, m10 = meshio.read(tet4_path), meshio.read(tet10_path)
    return TetMesh(
        points_mm=np.asarray(m10.points, float),
        tet4=m4.get_cells_type("tetra").astype(np.int64),
        tet10=m10.get_cells_type("tetra10").astype(np.int64),
        n_corner=len(m4.points),
    )


def run_volume_mesh(
    surface: str | Path,
    volume: str | Path,
    segmentation_report: str | Path,
    tet4_out: str | Path,
    tet10_out: str | Path,
    quality_out: str | Path,
    axes_out: str | Path,
    settings: dict,
    distal_end: str,
) -> dict:
    """Stage entry point: surface STL → 4/10-node meshes, ``mesh_quality.json`` and ``bone_axes.json``.

    Parameters
    ----------
    surface : path
        Closed surface (``radius_surface.stl``).
    volume : path
        The CT volume; only its affine is used (slice direction for ``distal_end``).
    segmentation_report : path
        ``report.json`` of the segmentation, for the mask volume the mesh is checked against and where the
        other long bone lies at the distal end (``bone_axes.json``, the physiological protocol's lateral side).
    settings : dict
        The ``mesh`` block.
    distal_end : {"auto", "first_slice", "last_slice"}
        From the ``segmentation`` block with the dataset's override.
    """
    vertices, faces = read_surface(surface)
    started = time.perf_counter()
    log.info(
        "meshing %d surface triangles with gmsh %s, target %s",
        len(faces),
        settings["algorithm"],
        f"{settings['target_elements']} tets" if settings["target_elements"] else "none (what the surface gives)",
    )
    mesh = tetrahedralize(
        vertices,
        faces,
        target_elements=settings["target_elements"],
        algorithm=settings["algorithm"],
        optimize_netgen=settings["optimize_netgen"],
        tolerance=settings["element_count_tolerance"],
    )
    log.info("gmsh done in %.1f s", time.perf_counter() - started)
    segmentation = json.loads(Path(segmentation_report).read_text())
    report = quality_report(mesh, segmentation["volume_mm3"])
    _, affine = read_volume(volume)
    corners = mesh.points_mm[: mesh.n_corner]
    axes = bone_axes(
        corners[mesh.tet4].mean(axis=1),
        tet_volumes_mm3(corners, mesh.tet4),
        corners,
        affine[:3, 2],
        distal_end=distal_end,
        end_fraction=settings["end_fraction"],
    )
    axes = with_distal_neighbour(axes, segmentation.get("neighbour_long_bone"))
    log.info(
        "mesh: %d tets, volume %.0f mm³ (%+.2f %% vs mask), min dihedral %.1f°, length %.1f mm, distal end %s",
        report["elements"],
        report["volume_mm3"],
        100 * report["volume_error_vs_mask"],
        report["min_dihedral_deg"],
        axes["length_mm"],
        axes["distal_end"],
    )
    write_tet_meshes(mesh, tet4_out, tet10_out)
    write_json(quality_out, report)
    write_bone_axes(axes_out, axes)
    return report
