"""What the viewer shows, read from the stage files (docs/architecture.md) into JSON-ready dicts.

Sizes are kept down on purpose: the bone is drawn from its boundary triangles only, per-frame fields
and displacements are 16-bit quantised (:func:`pipeline.viewer.encode.quantise`), the CT is cropped
around the segmentation and windowed to 8 bits, the fall histories are thinned before hand contact.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np
import pandas as pd

from pipeline.ct.volume_io import read_volume
from pipeline.fall.scenarios import subject_parameters
from pipeline.fe.boundary import load_direction
from pipeline.fe.export import boundary_triangles
from pipeline.viewer.encode import pack, quantise

log = logging.getLogger(__name__)

#: Fields the bone can be coloured by: key → (label, unit, colour map).
FIELDS = {
    "E_MPa": ("Young's modulus E", "MPa", "viridis"),
    "von_mises_MPa": ("von Mises stress σ_vM", "MPa", "turbo"),
    "equiv_strain": ("equivalent strain ε_eq", "", "turbo"),
}
#: Summary keys of the robust peaks (``summary.json``) of the time-dependent fields.
PEAK_KEYS = {"von_mises_MPa": "von_mises", "equiv_strain": "equiv_strain"}
#: LPS letters of the negative and positive end of each patient axis.
LPS_LETTERS = (("R", "L"), ("A", "P"), ("I", "S"))


def bone_frame(axes: dict) -> tuple[np.ndarray, np.ndarray]:
    """Origin (proximal end) and rotation of the bone frame: x along the bone (proximal → distal), y, z.

    ``local = (x_patient − origin) @ rotation.T``.

    Examples
    --------
    >>> axes = {"proximal_point_mm": [0, 0, 10], "long_axis": [0, 0, -1], "second_axis": [1, 0, 0],
    ...         "third_axis": [0, -1, 0]}
    >>> origin, rotation = bone_frame(axes)
    >>> ((np.array([[1.0, 2.0, 0.0]]) - origin) @ rotation.T).tolist()
    [[10.0, 1.0, -2.0]]
    """
    rotation = np.array([axes["long_axis"], axes["second_axis"], axes["third_axis"]], dtype=float)
    return np.asarray(axes["proximal_point_mm"], dtype=float), rotation


def outward_boundary(points: np.ndarray, tets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Boundary triangles of a tet mesh wound counter-clockwise seen from outside, and their elements.

    Examples
    --------
    >>> points = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> faces, owner = outward_boundary(points, np.array([[0, 1, 2, 3]]))
    >>> faces.shape, owner.tolist()
    ((4, 3), [0, 0, 0, 0])
    >>> normal = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    >>> bool(np.all(np.einsum("ij,ij->i", normal, points[faces].mean(axis=1) - 0.25) > 0))
    True
    """
    faces, owner = boundary_triangles(tets)
    faces = faces.copy()
    opposite = tets[owner].sum(axis=1) - faces.sum(axis=1)  # the element's fourth vertex
    p0, p1, p2 = (points[faces[:, k]] for k in range(3))
    inward = np.einsum("ij,ij->i", np.cross(p1 - p0, p2 - p0), points[opposite] - p0) > 0
    faces[inward] = faces[inward][:, [0, 2, 1]]
    return faces, owner


def bone_surface(mesh: meshio.Mesh, axes: dict) -> dict:
    """Boundary surface of a tet mesh in the bone frame.

    Returns
    -------
    dict
        ``vertex_ids`` (mesh point of each surface vertex), ``vertices_mm`` (bone frame), ``triangles``
        (into the surface vertices), ``owner`` (element of each triangle), ``points_mm`` and ``tets`` (the
        whole mesh, patient frame, for peak sites).
    """
    tets = np.concatenate([c.data for c in mesh.cells if c.type == "tetra"])
    points = np.asarray(mesh.points, dtype=float)
    faces, owner = outward_boundary(points, tets)
    vertex_ids, triangles = np.unique(faces, return_inverse=True)
    origin, rotation = bone_frame(axes)
    return {
        "vertex_ids": vertex_ids,
        "vertices_mm": (points[vertex_ids] - origin) @ rotation.T,
        "triangles": triangles.reshape(-1, 3),
        "owner": owner,
        "points_mm": points,
        "tets": tets,
    }


def read_series(series_pvd: str | Path) -> list[tuple[float, Path]]:
    """(time in s, VTU path) of every frame a ParaView collection lists, in time order."""
    series_pvd = Path(series_pvd)
    root = ET.parse(series_pvd).getroot()
    frames = [(float(d.get("timestep")), series_pvd.parent / d.get("file")) for d in root.iter("DataSet")]
    if not frames:
        raise ValueError(f"{series_pvd}: no frame listed")
    return sorted(frames, key=lambda frame: frame[0])


def _cell_field(mesh: meshio.Mesh, name: str, path) -> np.ndarray:
    if name not in mesh.cell_data:
        raise ValueError(f"{path}: cell data {name!r} missing")
    return np.concatenate([np.ravel(v) for v in mesh.cell_data[name]])


def _robust_peak(peak: dict) -> dict:
    """The robust peak of a ``summary.json`` field, or the raw one where the case has no robust value."""
    robust = peak.get("robust_value") is not None
    prefix = "robust_" if robust else ""
    return {
        "robust": robust,
        "value": float(peak[prefix + "value"]),
        "t_s": float(peak[prefix + "t_s"]),
        "site_pct": peak.get(prefix + "site_pct"),
        "region": peak.get(prefix + "region"),
        "raw_value": float(peak["value"]),
    }


def case_regions_mm(summary: dict, fe_settings: dict, length_mm: float) -> tuple[list[float], list[float]]:
    """Axial extent (mm from the proximal end) of the fixed and of the loaded region of a case.

    From the summary's ``load_site`` where the FE stage writes one (``cut_mm``, ``fixed_to_mm``,
    ``load_from_mm``, ``load_to_mm``), else from ``fe.fixed_length_mm`` and ``fe.load_length_mm``
    (proximal end fixed, distal end loaded).

    Examples
    --------
    >>> case_regions_mm({}, {"fixed_length_mm": 10.0, "load_length_mm": 5.0}, 200.0)
    ([0.0, 10.0], [195.0, 200.0])
    >>> case_regions_mm({"load_site": {"cut_mm": 150.0, "fixed_to_mm": 160.0, "load_from_mm": 198.0,
    ...                                "load_to_mm": 200.0}}, {}, 200.0)
    ([150.0, 160.0], [198.0, 200.0])
    """
    site = summary.get("load_site") or {}
    fixed = [float(site.get("cut_mm") or 0.0), float(site.get("fixed_to_mm", fe_settings.get("fixed_length_mm", 0.0)))]
    if site.get("load_from_mm") is not None and site.get("load_to_mm") is not None:
        load = [float(site["load_from_mm"]), float(site["load_to_mm"])]
    else:
        load = [length_mm - float(fe_settings.get("load_length_mm", 5.0)), length_mm]
    return fixed, load


def fe_case_view(
    name: str,
    summary: dict,
    history_csv: str | Path,
    series_pvd: str | Path,
    peaks_vtu: str | Path,
    axes: dict,
    fe_settings: dict,
) -> dict:
    """One FE case for the page: its surface, frames of displacement, σ_vM and ε_eq, GRF, robust peaks.

    The surface is the case's own mesh (a load protocol may cut the bone), E per element comes from
    ``peaks.vtu``.

    Parameters
    ----------
    name : str
        Case name (its folder under ``results/<dataset>/fe/``).
    summary : dict
        The case's ``summary.json``.
    history_csv, series_pvd, peaks_vtu : path
        The case's outputs.
    axes : dict
        ``bone_axes.json``.
    fe_settings : dict
        The ``fe`` block (``load_plane``; ``fixed_length_mm`` and ``load_length_mm`` where the summary
        does not say where the bone is held and loaded).

    Returns
    -------
    dict
        JSON-ready; per-frame arrays are quantised to 16 bits with their scale beside them.
    """
    origin, rotation = bone_frame(axes)
    frames = read_series(series_pvd)
    peaks_mesh = meshio.read(peaks_vtu)
    surface = bone_surface(peaks_mesh, axes)
    excluded = _cell_field(peaks_mesh, "excluded_from_robust", peaks_vtu) != 0
    eligible = ~excluded if not excluded.all() else np.ones_like(excluded)
    peaks = {}
    for field, key in PEAK_KEYS.items():
        element = int(np.argmax(np.where(eligible, _cell_field(peaks_mesh, field, peaks_vtu), -np.inf)))
        centroid = surface["points_mm"][surface["tets"][element]].mean(axis=0)
        peaks[field] = {"element": element, "site_mm": ((centroid - origin) @ rotation.T).tolist()}
        peaks[field].update(_robust_peak(summary[key]))
    displacement, fields = [], {field: [] for field in PEAK_KEYS}
    site_displacement = {field: [] for field in PEAK_KEYS}
    for _, path in frames:
        mesh = meshio.read(path)
        if len(mesh.points) != len(surface["points_mm"]):
            raise ValueError(f"{path}: {len(mesh.points)} points, {peaks_vtu} has {len(surface['points_mm'])}")
        u = np.asarray(mesh.point_data["displacement_mm"], dtype=float) @ rotation.T
        displacement.append(u[surface["vertex_ids"]])
        for field in PEAK_KEYS:
            fields[field].append(_cell_field(mesh, field, path)[surface["owner"]])
            site_displacement[field].append(u[surface["tets"][peaks[field]["element"]]].mean(axis=0))
    q_u, u_scale = quantise(np.array(displacement), signed=True)
    out_fields = {}
    for field, values in fields.items():
        q, scale = quantise(np.array(values))
        out_fields[field] = {"q": pack(q, "uint16"), "scale": scale}
    for field in PEAK_KEYS:
        peaks[field]["displacement_mm"] = pack(np.array(site_displacement[field]), "float32")
        del peaks[field]["element"]
    history = pd.read_csv(history_csv)
    phi = float(summary["phi_arm_deg"])
    direction = load_direction(axes, phi, fe_settings.get("load_plane", "second_axis")) @ rotation.T
    fixed_mm, load_mm = case_regions_mm(summary, fe_settings, float(axes["length_mm"]))
    frequencies = summary.get("natural_frequencies_Hz") or [None]
    return {
        "name": name,
        "phi_arm_deg": phi,
        "peak_grf_N": float(summary["peak_grf_N"]),
        "max_displacement_mm": float(np.max(np.linalg.norm(np.array(displacement), axis=-1))),
        "first_frequency_Hz": frequencies[0],
        "load_direction": direction.tolist(),
        "fixed_mm": fixed_mm,
        "load_mm": load_mm,
        "surface": {
            "vertices_mm": pack(surface["vertices_mm"], "float32"),
            "triangles": pack(surface["triangles"], "uint32"),
            "E_MPa": pack(_cell_field(peaks_mesh, "E_MPa", peaks_vtu)[surface["owner"]], "float32"),
        },
        "t_s": pack(np.array([t for t, _ in frames]), "float32"),
        "displacement": {"q": pack(q_u, "int16"), "scale": u_scale},
        "fields": out_fields,
        "peaks": peaks,
        "history": {
            "t_s": pack(history["t_s"].to_numpy(), "float32"),
            "grf_N": pack(history["grf_N"].to_numpy(), "float32"),
        },
    }


def orientation_letters(affine: np.ndarray) -> list[list[str]]:
    """For each voxel axis, the LPS letters of its low and high end.

    Examples
    --------
    >>> orientation_letters(np.diag([1.0, -1.0, 2.0, 1.0]))
    [['R', 'L'], ['P', 'A'], ['I', 'S']]
    """
    letters = []
    for column in np.asarray(affine, dtype=float)[:3, :3].T:
        axis = int(np.argmax(np.abs(column)))
        low, high = LPS_LETTERS[axis]
        letters.append([low, high] if column[axis] > 0 else [high, low])
    return letters


def ct_view(
    volume_nrrd: str | Path,
    mask_nrrd: str | Path,
    window_hu: tuple[float, float] = (-400.0, 1600.0),
    margin_mm: float = 15.0,
    max_voxels: int = 6_000_000,
) -> dict:
    """The CT around the segmented radius, 8-bit windowed, and the mask, for three orthogonal planes.

    Parameters
    ----------
    volume_nrrd, mask_nrrd : path
        ``ct/volume.nrrd`` (HU) and ``segmentation/radius_mask.nrrd``, on the same grid.
    window_hu : (float, float)
        HU mapped to grey 0 and 255.
    margin_mm : float
        Kept around the mask's bounding box.
    max_voxels : int
        Larger crops are subsampled by the smallest integer step that fits.
    """
    hu, affine = read_volume(volume_nrrd)
    mask, _ = read_volume(mask_nrrd)
    if mask.shape != hu.shape:
        raise ValueError(f"{mask_nrrd}: grid {mask.shape} differs from the CT's {hu.shape} ({volume_nrrd})")
    spacing = np.linalg.norm(np.asarray(affine, dtype=float)[:3, :3], axis=0)
    inside = np.argwhere(mask > 0)
    lo, hi = (inside.min(axis=0), inside.max(axis=0) + 1) if inside.size else (np.zeros(3, int), np.array(hu.shape))
    pad = np.ceil(margin_mm / spacing).astype(int)
    lo, hi = np.maximum(lo - pad, 0), np.minimum(hi + pad, hu.shape)
    crop = tuple(slice(a, b) for a, b in zip(lo, hi))
    step = 1
    while np.prod([len(range(a, b, step)) for a, b in zip(lo, hi)]) > max_voxels:
        step += 1
    crop = tuple(slice(s.start, s.stop, step) for s in crop)
    grey = np.clip(np.rint((hu[crop] - window_hu[0]) / (window_hu[1] - window_hu[0]) * 255.0), 0, 255)
    bone = (mask[crop] > 0).astype(np.uint8)
    centre = np.argwhere(bone).mean(axis=0) if bone.any() else np.array(bone.shape) / 2.0
    log.info("CT for the viewer: crop %s of %s, step %d, %d voxels", grey.shape, hu.shape, step, grey.size)
    # JavaScript index i + ni (j + nj k): C order of the [k, j, i] transpose
    return {
        "shape": list(grey.shape),
        "spacing_mm": (spacing * step).tolist(),
        "offset_voxels": lo.tolist(),
        "step": step,
        "window_hu": list(window_hu),
        "letters": orientation_letters(affine),
        "centre": [int(round(c)) for c in centre],
        "grey": pack(grey.transpose(2, 1, 0), "uint8"),
        "mask": pack(bone.transpose(2, 1, 0), "uint8"),
    }


def fall_view(
    grf_csvs: dict[str, str | Path],
    subject: dict,
    threshold_N: float,
    default: str | None,
    pre_contact_step: int = 5,
    contact_step: int = 5,
) -> dict:
    """Fall histories for the Fig 7 stick figure and the GRF curve, every scenario.

    Parameters
    ----------
    grf_csvs : dict
        Scenario name → ``results/fall/<scenario>/grf.csv``.
    subject : dict
        The validated ``fall.subject`` block (its ankle–shoulder and shoulder–hand lengths ``l1_m``, ``l2_m``,
        also when they come from a person's height through :func:`pipeline.fall.scenarios.subject_parameters`).
    threshold_N : float
        Fracture threshold per hand, drawn on the curve.
    default : str or None
        Scenario shown first (the first one if not among them).
    pre_contact_step, contact_step : int
        Keep every n-th sample before hand contact (the fall stage writes them 1 ms apart) and after
        it (0.1 ms apart), and always the contact and the peak sample. The hand height is not
        kept: the page computes it from θ1, θ2, l1 and l2.
    """
    scenarios = []
    for name, path in grf_csvs.items():
        table = pd.read_csv(path)
        contact = np.flatnonzero(table["hand_y_m"].to_numpy() <= 0.0)
        first = int(contact[0]) if contact.size else len(table)
        grf = table["grf_per_hand_N"].to_numpy()
        peak = int(np.argmax(grf))
        keep = np.unique(
            np.concatenate(
                [
                    np.arange(0, first, pre_contact_step),
                    np.arange(first, len(table), contact_step),
                    [min(first, len(table) - 1), peak, len(table) - 1],
                ]
            )
        )
        rows = table.iloc[keep]
        scenarios.append(
            {
                "name": name,
                "t_contact_s": float(table["t_s"].iloc[first]) if contact.size else None,
                "peak_N": float(grf.max()),
                "t_peak_s": float(table["t_s"].iloc[peak]),
                **{
                    column: pack(rows[column].to_numpy(), "float32")
                    for column in ("t_s", "theta1_deg", "theta2_deg", "grf_per_hand_N")
                },
            }
        )
    names = [s["name"] for s in scenarios]
    body = subject_parameters(subject)
    return {
        "l1_m": float(body["l1_m"]),
        "l2_m": float(body["l2_m"]),
        "threshold_N": float(threshold_N),
        "default": default if default in names else (names[0] if names else None),
        "scenarios": scenarios,
    }
