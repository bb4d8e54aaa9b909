"""Per-element density and Young's modulus from CT numbers (§6.1, eq. 6.1).

Density is linear in HU, ρ = a·HU + b (kg/m³), and the modulus a power law
E = c·(f·ρ / u)^p (MPa), where u is the density unit the law was fitted in
(1 kg/m³ or 1000 kg/m³ = 1 g/cm³) and f converts apparent to the density the
law uses (ash / apparent = 0.6, Schileo et al. 2008, J Biomech 41:356–367).
Presets (E in MPa):

- ``rho1995`` — Rho, Hobatho & Ashman 1995, Med Eng Phys 17:347–355, as used
  in the paper (eq. 6.1): ρ = 1.067·HU + 131, E = 0.004·ρ^2.01 (ρ in kg/m³).
- ``morgan2003`` — Morgan, Bayraktar & Keaveny 2003, J Biomech 36:897–904,
  pooled sites: E = 8920·ρ_app^1.83 (ρ_app in g/cm³).
- ``keller1994`` — Keller 1994, J Biomech 27:1159–1168: E = 10500·ρ_ash^2.29
  (ρ_ash in g/cm³, ρ_ash = 0.6·ρ_app).

Morgan and Keller give E from density only; they use the same HU → apparent
density calibration as Rho here, for want of a calibration phantom.

The HU of an element is taken by one of three Bonemat-style modes
(Taddei et al. 2007, Med Eng Phys 29:973–979), all sampling the CT with
trilinear interpolation (``scipy.ndimage.map_coordinates``):

- ``mean_hu`` — arithmetic mean of HU at the interior points of a uniform
  barycentric lattice, then the law;
- ``integrate_hu`` — ∫HU dV / V by Gauss quadrature (scikit-fem), then the law;
- ``integrate_e`` — ∫E(HU) dV / V by the same quadrature (density likewise).

For a law convex in HU (p > 1) Jensen's inequality gives
E(integrate_e) ≥ E(integrate_hu) element by element.
"""

from __future__ import annotations

import json
import logging
import os
import time
from itertools import product
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
from scipy import ndimage as ndi  # noqa: E402
from skfem.quadrature import get_quadrature  # noqa: E402
from skfem.refdom import RefTet  # noqa: E402

from pipeline.calculix.inp import DeckError, write_mesh_inp  # noqa: E402
from pipeline.ct.volume_io import mm_to_voxel, read_volume  # noqa: E402
from pipeline.io import save_figure, write_json  # noqa: E402
from pipeline.mesh.tetmesh import read_tet_meshes, write_tet_meshes  # noqa: E402
from pipeline.tetra import tet_volumes_mm3  # noqa: E402
from pipeline.units import DENSITY_T_MM3_PER_KG_M3  # noqa: E402

log = logging.getLogger(__name__)

LAW_KEYS = (
    "density_slope_kg_m3",
    "density_intercept_kg_m3",
    "modulus_coefficient_MPa",
    "modulus_exponent",
    "modulus_density_unit_kg_m3",
    "modulus_density_factor",
)
LAW_PRESETS = {
    "rho1995": (1.067, 131.0, 0.004, 2.01, 1.0, 1.0),
    "morgan2003": (1.067, 131.0, 8920.0, 1.83, 1000.0, 1.0),
    "keller1994": (1.067, 131.0, 10500.0, 2.29, 1000.0, 0.6),
}
MODES = ("mean_hu", "integrate_hu", "integrate_e")


def resolve_law(settings: dict) -> dict:
    """The law's six numbers: from the preset named by ``settings["law"]``, or ``settings["custom_law"]``."""
    if settings["law"] == "custom":
        return {key: float(settings["custom_law"][key]) for key in LAW_KEYS}
    return dict(zip(LAW_KEYS, LAW_PRESETS[settings["law"]]))


def density_kg_m3(hu: np.ndarray, law: dict) -> np.ndarray:
    """Apparent density ρ = a·HU + b (kg/m³)."""
    return law["density_slope_kg_m3"] * np.asarray(hu, float) + law["density_intercept_kg_m3"]


def modulus_MPa(density: np.ndarray, law: dict) -> np.ndarray:
    """Young's modulus E = c·(f·ρ/u)^p (MPa); densities ≤ 0 give 0 (then clamped by the caller)."""
    scaled = (
        np.maximum(law["modulus_density_factor"] * np.asarray(density, float), 0.0) / law["modulus_density_unit_kg_m3"]
    )
    return law["modulus_coefficient_MPa"] * scaled ** law["modulus_exponent"]


def lattice_points(order: int) -> tuple[np.ndarray, np.ndarray]:
    """Interior points of the barycentric lattice of ``order`` (all four indices ≥ 1), equal weights.

    The lattice is symmetric in the four barycentric coordinates, so the
    mean of a linear field over it is the field at the centroid, exactly.

    Returns
    -------
    bary : numpy.ndarray, shape (q, 4)
    weights : numpy.ndarray, shape (q,), summing to 1
    """
    rows = [(i, j, k, order - i - j - k) for i, j, k in product(range(1, order), repeat=3) if order - i - j - k >= 1]
    if not rows:
        raise ValueError(f"config key materials.lattice_order: must be ≥ 4 to have interior points, got {order}")
    bary = np.array(rows, float) / order
    return bary, np.full(len(bary), 1.0 / len(bary))


def quadrature_points(order: int) -> tuple[np.ndarray, np.ndarray]:
    """scikit-fem Gauss rule on the reference tetrahedron as barycentric points and weights summing to 1."""
    xi, w = get_quadrature(RefTet, order)
    bary = np.column_stack([1.0 - xi.sum(axis=0), xi.T])
    return bary, w / w.sum()


def element_hu_samples(
    volume_hu: np.ndarray, affine: np.ndarray, nodes_mm: np.ndarray, tets: np.ndarray, bary: np.ndarray
) -> np.ndarray:
    """HU at barycentric points ``bary`` (q, 4) of every element by trilinear interpolation; shape (m, q).

    The corners are mapped to voxel indices first (the affine is linear, so
    barycentric points map to barycentric points); outside the volume the
    nearest voxel's value is used.
    """
    corners_ijk = mm_to_voxel(nodes_mm[tets[:, :4]], affine)
    points = np.matmul(bary[None], corners_ijk)
    values = ndi.map_coordinates(volume_hu, points.reshape(-1, 3).T, order=1, mode="nearest")
    return values.reshape(points.shape[:-1])


def element_materials(
    volume_hu: np.ndarray, affine: np.ndarray, nodes_mm: np.ndarray, tets: np.ndarray, settings: dict
) -> dict[str, np.ndarray]:
    """Per-element ``hu``, ``density_kg_m3``, ``E_MPa``, ``nu`` (and ``material_id`` when binned).

    Parameters
    ----------
    volume_hu : numpy.ndarray
        CT ``[i, j, k]`` in HU.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm).
    nodes_mm, tets : numpy.ndarray
        Mesh nodes (mm) and 4-node (or 10-node; corners used) elements.
    settings : dict
        The ``materials`` block: ``mode``, ``law``, ``custom_law``,
        ``lattice_order``, ``quadrature_order``, ``E_min_MPa``, ``E_max_MPa``,
        ``poisson_ratio``, ``n_bins``.

    Returns
    -------
    dict of numpy.ndarray
        ``hu`` is the element HU the law was applied to (for ``integrate_e``:
        the integrated HU, for the record).
    """
    mode = settings["mode"]
    law = resolve_law(settings)
    if mode == "mean_hu":
        bary, weights = lattice_points(settings["lattice_order"])
    else:
        bary, weights = quadrature_points(settings["quadrature_order"])
    samples = element_hu_samples(volume_hu, affine, nodes_mm, tets, bary)
    hu = samples @ weights
    if mode == "integrate_e":
        density = density_kg_m3(samples, law) @ weights
        modulus = modulus_MPa(density_kg_m3(samples, law), law) @ weights
    else:
        density = density_kg_m3(hu, law)
        modulus = modulus_MPa(density, law)
    modulus = np.clip(modulus, settings["E_min_MPa"], settings["E_max_MPa"])
    result = {
        "hu": hu,
        "density_kg_m3": density,
        "E_MPa": modulus,
        "nu": np.full(len(tets), float(settings["poisson_ratio"])),
    }
    if settings["n_bins"]:
        result.update(bin_materials(modulus, density, settings["n_bins"]))
    return result


def bin_materials(E_MPa: np.ndarray, density: np.ndarray, n_bins: int) -> dict[str, np.ndarray]:
    """Group elements into ``n_bins`` equal-width modulus bins (as Mimics does).

    Every element takes its bin's mean modulus and mean density; empty bins
    are dropped and ``material_id`` numbers the remaining ones from 1 in
    increasing modulus.
    """
    edges = np.linspace(E_MPa.min(), E_MPa.max(), n_bins + 1)
    raw = np.clip(np.searchsorted(edges, E_MPa, side="right") - 1, 0, n_bins - 1)
    used, ids = np.unique(raw, return_inverse=True)
    counts = np.bincount(ids)
    return {
        "E_MPa": (np.bincount(ids, E_MPa) / counts)[ids],
        "density_kg_m3": (np.bincount(ids, density) / counts)[ids],
        "material_id": (ids + 1).astype(np.int32),
    }


def material_summary(materials: dict[str, np.ndarray], volumes_mm3: np.ndarray, settings: dict) -> dict:
    """Ranges and volume-weighted percentiles of the element properties, with the law used."""

    def stats(values):
        order = np.argsort(values, kind="stable")
        cum = np.cumsum(volumes_mm3[order]) / volumes_mm3.sum()
        pct = {f"p{p}": float(values[order][np.searchsorted(cum, p / 100.0)]) for p in (1, 5, 50, 95, 99)}
        return {"min": float(values.min()), "max": float(values.max()), **pct}

    return {
        "elements": int(len(volumes_mm3)),
        "mode": settings["mode"],
        "law": resolve_law(settings),
        "law_name": settings["law"],
        "hu": stats(materials["hu"]),
        "density_kg_m3": stats(materials["density_kg_m3"]),
        "E_MPa": stats(materials["E_MPa"]),
        "elements_at_E_min": int(np.sum(materials["E_MPa"] <= settings["E_min_MPa"])),
        "elements_at_E_max": int(np.sum(materials["E_MPa"] >= settings["E_max_MPa"])),
        "materials": int(len(np.unique(materials["E_MPa"]))),
    }


def material_figure(path: str | Path, nodes_mm, tets, materials: dict, axes: dict) -> None:
    """Fig 11-like figure: histograms of element HU and E, and sections coloured by E.

    The sections show the elements whose centroids lie within one mean edge
    length of a plane: the longitudinal plane through the centroid spanned by
    the long and second axes, and transverse planes at 85, 50 and 15 % of the
    length from the distal end (positions are from the distal end, as in Table 3).
    """
    centroids = nodes_mm[tets[:, :4]].mean(axis=1)
    edge_mm = np.linalg.norm(nodes_mm[tets[:, 0]] - nodes_mm[tets[:, 1]], axis=1).mean()
    s = (centroids - np.asarray(axes["proximal_point_mm"])) @ np.asarray(axes["long_axis"])
    rel = centroids - np.asarray(axes["centroid_mm"])
    t, d = rel @ np.asarray(axes["second_axis"]), rel @ np.asarray(axes["third_axis"])
    e = materials["E_MPa"]
    style = {"c": None, "s": 8, "cmap": "jet", "marker": "s", "vmin": e.min(), "vmax": e.max()}
    fig = plt.figure(figsize=(13, 10), layout="constrained")
    grid = fig.add_gridspec(3, 6, height_ratios=[1, 0.8, 1])
    ax_hu, ax_e = fig.add_subplot(grid[0, :3]), fig.add_subplot(grid[0, 3:])
    ax_hu.hist(materials["hu"], bins=60, color="0.4")
    ax_hu.set(xlabel="element HU", ylabel="elements", title="HU over elements")
    ax_e.hist(e, bins=60, color="tab:blue")
    ax_e.set(xlabel="E (MPa)", ylabel="elements", title="Young's modulus over elements")
    ax_long = fig.add_subplot(grid[1, :])
    near = np.abs(d) < edge_mm
    length = float(axes.get("length_mm", s.max()))
    # one convention with Table 3: positions from the distal end
    sc = ax_long.scatter(length - s[near], t[near], **{**style, "c": e[near]})
    ax_long.set(xlabel="distance from the distal end (mm)", ylabel="transverse (mm)", title="longitudinal section")
    ax_long.set_aspect("equal")
    for col, fraction in enumerate((0.15, 0.5, 0.85)):
        ax = fig.add_subplot(grid[2, 2 * col : 2 * col + 2])
        near = np.abs(s - fraction * length) < edge_mm
        ax.scatter(t[near], d[near], **{**style, "c": e[near]})
        ax.set(
            title=f"cross-section, {100 * (1 - fraction):.0f} % from the distal end",
            xlabel="second axis (mm)",
            ylabel="third axis (mm)",
        )
        ax.set_aspect("equal")
    fig.colorbar(sc, ax=fig.axes, label="E (MPa)", shrink=0.6)
    save_figure(fig, path)


def write_mesh_inp_from_vtu(vtu_path: str | os.PathLike, inp_path: str | os.PathLike) -> None:
    """Convert a mesh-stage ``radius.vtu`` / ``radius_tet10.vtu`` to an ``.inp`` with materials.

    Reads the ``tetra`` or ``tetra10`` cells and the cell data ``E_MPa``, ``nu``
    and ``density_kg_m3`` (× 1e-12 → tonne/mm³, as in the FE stage).
    """
    mesh = meshio.read(vtu_path)
    blocks = [(i, c) for i, c in enumerate(mesh.cells) if c.type in ("tetra", "tetra10")]
    if len(blocks) != 1:
        raise DeckError(f"{vtu_path}: expected one tetra or tetra10 cell block, found {[c.type for c in mesh.cells]}")
    index, block = blocks[0]
    data = {}
    for key in ("E_MPa", "nu", "density_kg_m3"):
        if key not in mesh.cell_data:
            raise DeckError(f"{vtu_path}: cell data {key!r} missing")
        data[key] = np.asarray(mesh.cell_data[key][index], dtype=float)
    try:
        write_mesh_inp(
            inp_path,
            mesh.points,
            block.data,
            data["E_MPa"],
            data["nu"],
            data["density_kg_m3"] * DENSITY_T_MM3_PER_KG_M3,
        )
    except DeckError as err:
        raise DeckError(f"{vtu_path}: {err}") from None


def run_materials(
    tet4: str | Path,
    tet10: str | Path,
    volume: str | Path,
    axes: str | Path,
    settings: dict,
    vtu_out: str | Path,
    vtu10_out: str | Path,
    inp_out: str | Path,
    summary_out: str | Path,
    figure_out: str | Path,
) -> dict:
    """Stage entry point: map the CT onto the mesh and write ``radius.vtu``, ``radius_tet10.vtu``, ``radius.inp``.

    Parameters
    ----------
    tet4, tet10 : path
        Geometry-only meshes from :func:`pipeline.mesh.tetmesh.run_volume_mesh`.
    volume : path
        HU volume (NRRD).
    axes : path
        ``bone_axes.json`` (for the section in the figure).
    settings : dict
        The ``materials`` block.
    """
    mesh = read_tet_meshes(tet4, tet10)
    hu, affine = read_volume(volume)
    corners = mesh.points_mm[: mesh.n_corner]
    started = time.perf_counter()
    materials = element_materials(hu, affine, corners, mesh.tet4, settings)
    elapsed_s = time.perf_counter() - started
    log.info(
        "mapped HU onto %d elements in %.2f s (%.0f elements/s)",
        len(mesh.tet4),
        elapsed_s,
        len(mesh.tet4) / max(elapsed_s, 1e-9),
    )
    summary = material_summary(materials, tet_volumes_mm3(corners, mesh.tet4), settings)
    log.info(
        "materials (%s, %s): E %.0f–%.0f MPa (p1 %.0f, p99 %.0f), %d distinct",
        settings["law"],
        settings["mode"],
        summary["E_MPa"]["min"],
        summary["E_MPa"]["max"],
        summary["E_MPa"]["p1"],
        summary["E_MPa"]["p99"],
        summary["materials"],
    )
    write_tet_meshes(mesh, vtu_out, vtu10_out, cell_data=materials)
    write_mesh_inp_from_vtu(vtu_out, inp_out)
    material_figure(figure_out, corners, mesh.tet4, materials, json.loads(Path(axes).read_text()))
    write_json(summary_out, summary)
    return summary
