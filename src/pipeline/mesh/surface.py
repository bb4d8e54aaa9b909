"""Closed, outward-oriented, uniformly remeshed bone surface from a mask (§6.1).

Marching cubes (scikit-image) on the lightly blurred mask gives a watertight
but staircase surface with needle triangles; Taubin smoothing (trimesh)
removes the staircase without the shrinkage of plain Laplacian smoothing;
Botsch–Kobbelt isotropic remeshing (gpytoolbox) makes the near-equilateral
triangles a tetrahedral mesher needs (quadric decimation leaves slivers, see
docs/decisions.md). Remeshing a curved surface with long edges cuts chords
through it, so the volume is restored afterwards by a uniform normal offset.
"""

from __future__ import annotations

import logging
from pathlib import Path

import gpytoolbox
import meshio
import numpy as np
import trimesh
from scipy import ndimage as ndi
from skimage import measure

from pipeline.atomic import atomic_path
from pipeline.ct.volume_io import read_volume, voxel_spacing_mm, voxel_volume_mm3
from pipeline.io import write_json

log = logging.getLogger(__name__)


class SurfaceError(RuntimeError):
    """The surface could not be made closed and consistently oriented."""


def marching_cubes_mm(mask: np.ndarray, affine: np.ndarray, blur_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """Iso-surface of a boolean mask in patient mm, faces oriented outward.

    Parameters
    ----------
    mask : numpy.ndarray of bool
        Solid object ``[i, j, k]``.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm) affine.
    blur_mm : float
        Standard deviation (mm) of the Gaussian applied to the mask before
        taking the 0.5 level; 0 keeps the binary staircase.

    Returns
    -------
    vertices_mm : numpy.ndarray, shape (n, 3)
    faces : numpy.ndarray of int64, shape (m, 3)
        Oriented so that the signed volume is positive (normals point out).
    """
    field = np.pad(mask.astype(np.float32), 2)
    if blur_mm > 0:
        field = ndi.gaussian_filter(field, blur_mm / voxel_spacing_mm(affine))
    verts, faces, _, _ = measure.marching_cubes(field, 0.5)
    affine = np.asarray(affine, float)
    verts_mm = (verts - 2.0) @ affine[:3, :3].T + affine[:3, 3]
    faces = faces.astype(np.int64)
    if signed_volume_mm3(verts_mm, faces) < 0:
        faces = faces[:, ::-1].copy()
    return verts_mm, faces


def signed_volume_mm3(vertices_mm: np.ndarray, faces: np.ndarray) -> float:
    """Signed enclosed volume (mm³) by the divergence theorem; positive for outward faces."""
    a, b, c = (vertices_mm[faces[:, n]] for n in range(3))
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def taubin_smooth(vertices_mm: np.ndarray, faces: np.ndarray, iterations: int, lamb: float, mu: float) -> np.ndarray:
    """Taubin λ|μ smoothing (trimesh); returns the smoothed vertices (mm)."""
    mesh = trimesh.Trimesh(vertices_mm.copy(), faces, process=False)
    trimesh.smoothing.filter_taubin(mesh, lamb=lamb, nu=-mu, iterations=iterations)
    return np.asarray(mesh.vertices)


def edge_length_for_triangles_mm(area_mm2: float, n_triangles: int) -> float:
    """Edge length (mm) of equilateral triangles that tile ``area_mm2`` with ``n_triangles``."""
    return float(np.sqrt(4.0 * area_mm2 / (np.sqrt(3.0) * n_triangles)))


def restore_volume(vertices_mm: np.ndarray, faces: np.ndarray, volume_mm3: float) -> np.ndarray:
    """Offset vertices along their normals so that the enclosed volume becomes ``volume_mm3``.

    The offset δ = ΔV / area is the first-order solution; it is applied
    twice so that the residual is second order in δ / curvature radius.
    """
    verts = np.asarray(vertices_mm, float)
    for _ in range(2):
        mesh = trimesh.Trimesh(verts, faces, process=False)
        delta_mm = (volume_mm3 - signed_volume_mm3(verts, faces)) / mesh.area
        verts = verts + delta_mm * np.asarray(mesh.vertex_normals)
    return verts


def remesh_to_triangles(
    vertices_mm: np.ndarray, faces: np.ndarray, n_triangles: int, iterations: int
) -> tuple[np.ndarray, np.ndarray]:
    """Isotropic remeshing (gpytoolbox ``remesh_botsch``) to about ``n_triangles`` faces.

    The target edge length follows from the surface area; one correction
    pass rescales it by the square root of the count ratio.
    """
    area = trimesh.Trimesh(vertices_mm, faces, process=False).area
    h_mm = edge_length_for_triangles_mm(area, n_triangles)
    v0, f0 = np.ascontiguousarray(vertices_mm, float), np.ascontiguousarray(faces, np.int32)
    for _ in range(2):
        v, f = gpytoolbox.remesh_botsch(v0, f0, i=iterations, h=h_mm, project=True)
        h_mm *= np.sqrt(len(f) / n_triangles)
    return np.asarray(v, float), np.asarray(f, np.int64)


def surface_quality(vertices_mm: np.ndarray, faces: np.ndarray) -> dict:
    """Counts, area (mm²), volume (mm³), closedness and triangle angles (degrees)."""
    mesh = trimesh.Trimesh(vertices_mm, faces, process=False)
    min_angle_deg = np.degrees(trimesh.triangles.angles(mesh.triangles).min(axis=1))
    edges = mesh.edges_unique_length
    return {
        "vertices": int(len(vertices_mm)),
        "triangles": int(len(faces)),
        "area_mm2": float(mesh.area),
        "volume_mm3": signed_volume_mm3(vertices_mm, faces),
        "watertight": bool(mesh.is_watertight),
        "winding_consistent": bool(mesh.is_winding_consistent),
        "euler_number": int(mesh.euler_number),
        "min_angle_deg": float(min_angle_deg.min()),
        "p1_min_angle_deg": float(np.percentile(min_angle_deg, 1)),
        "mean_edge_mm": float(edges.mean()),
    }


def bone_surface(mask: np.ndarray, affine: np.ndarray, settings: dict) -> tuple[np.ndarray, np.ndarray, dict]:
    """Mask → smoothed, remeshed, volume-preserving closed surface.

    Parameters
    ----------
    mask : numpy.ndarray of bool
        Solid bone.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm) affine.
    settings : dict
        The ``surface`` config block (``blur_mm``, ``smoothing_iterations``,
        ``taubin_lambda``, ``taubin_mu``, ``target_triangles``, ``remesh_iterations``).

    Returns
    -------
    vertices_mm, faces, report
        The report holds :func:`surface_quality` plus the mask volume.

    Raises
    ------
    SurfaceError
        If the result is not closed, consistently wound and outward.
    """
    mask = np.asarray(mask, bool)
    if not mask.any():
        raise SurfaceError("the bone mask is empty")
    mask_volume_mm3 = float(mask.sum()) * voxel_volume_mm3(affine)
    verts, faces = marching_cubes_mm(mask, affine, settings["blur_mm"])
    verts = taubin_smooth(
        verts, faces, settings["smoothing_iterations"], settings["taubin_lambda"], settings["taubin_mu"]
    )
    verts, faces = remesh_to_triangles(verts, faces, settings["target_triangles"], settings["remesh_iterations"])
    verts = restore_volume(verts, faces, mask_volume_mm3)
    report = surface_quality(verts, faces)
    report["mask_volume_mm3"] = mask_volume_mm3
    if report["euler_number"] != 2:
        log.warning(
            "the surface has %d handle(s) (Euler number %d): the mask has tunnels; "
            "raise segmentation.closing_iterations / opening_iterations",
            (2 - report["euler_number"]) // 2,
            report["euler_number"],
        )
    if not (report["watertight"] and report["winding_consistent"] and report["volume_mm3"] > 0):
        raise SurfaceError(
            f"surface is not closed and outward (watertight={report['watertight']}, "
            f"winding={report['winding_consistent']}, volume={report['volume_mm3']:.0f} mm³)"
        )
    return verts, faces, report


def run_surface(mask: str | Path, stl_out: str | Path, report_out: str | Path, settings: dict) -> dict:
    """Stage entry point: ``radius_mask.nrrd`` → ``radius_surface.stl`` (binary, mm) and its report."""
    mask_array, affine = read_volume(mask)
    verts, faces, report = bone_surface(mask_array > 0, affine, settings)
    log.info(
        "surface: %d triangles, %.0f mm³ (mask %.0f mm³), min angle %.1f°",
        report["triangles"],
        report["volume_mm3"],
        report["mask_volume_mm3"],
        report["min_angle_deg"],
    )
    with atomic_path(stl_out) as tmp:
        meshio.write(tmp, meshio.Mesh(verts, [("triangle", faces)]), file_format="stl", binary=True)
    write_json(report_out, report)
    return report
