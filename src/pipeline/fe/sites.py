"""Load sites found on the bone's own geometry: radial neck, articular surface, scaphoid and lunate fossae.

Every rule works on the tetrahedral mesh and the bone frame of ``bone_axes.json`` only (axial coordinate
``s = (x − proximal_point_mm) · long_axis``, 0 proximal, ``length_mm`` distal), so it is the same for a left
or a right radius and for either slice order; nothing here is tuned on the paper's Table 3.

- Radial neck (paper §6.2, "the GRF was applied in the region of the radial neck"): the narrowest
  cross-section distal to the radial head, the head being the widest section of the proximal
  ``search_pct`` % of the bone (:func:`radial_neck`), on the exact cross-section area profile of the mesh
  (:func:`area_profile`).
- Distal articular surface: boundary faces near the distal end whose outward normal points distally
  (:func:`articular_faces`).
- Scaphoid and lunate fossae: the articular surface split across its mediolateral (widest) axis at its
  area centroid, the scaphoid fossa on the lateral side (:func:`fossae`); lateral is away from the ulna at
  the wrist when the segmentation found it, else the convex side of the shaft's bow (:func:`bow_mm`), as the
  radius bows laterally (:func:`lateral_direction`).
"""

from __future__ import annotations

import numpy as np

from pipeline.fe.errors import FEInputError

#: Local vertices of the face opposite each vertex of a tet (row i: the three vertices other than i).
_FACES_OF_TET = np.array([[1, 2, 3], [0, 3, 2], [0, 1, 3], [0, 2, 1]])


def axial_mm(points_mm: np.ndarray, axes: dict) -> np.ndarray:
    """Axial coordinate (mm) of points: distance from the proximal end along the long axis."""
    return (np.asarray(points_mm, dtype=float) - np.asarray(axes["proximal_point_mm"])) @ np.asarray(
        axes["long_axis"], dtype=float
    )


def _edge_points(P: np.ndarray, h: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
    """Where edge (i, j) of each tet crosses the plane h = 0 (h: signed heights, i/j: local vertex indices)."""
    rows = np.arange(P.shape[0])
    hi, hj = h[rows, i], h[rows, j]
    w = hi / (hi - hj)
    return P[rows, i] + w[:, None] * (P[rows, j] - P[rows, i])


def _triangle_area(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=-1)


def section_area_mm2(points_mm: np.ndarray, tets: np.ndarray, s_points_mm: np.ndarray, s_mm: float) -> float:
    """Exact area (mm²) of the plane section ``s = s_mm`` through a tetrahedral mesh.

    Each tet crossed by the plane contributes a triangle (one vertex on one side) or a
    quadrilateral (two on each side) whose corners are the edge crossings.

    Parameters
    ----------
    points_mm : ndarray, shape (n, 3)
    tets : ndarray of int, shape (m, 4)
    s_points_mm : ndarray, shape (n,)
        Axial coordinate of every point.
    s_mm : float
        Axial position of the plane.

    Examples
    --------
    >>> cube = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    >>> round(section_area_mm2(cube, np.array([[0, 1, 2, 3]]), cube[:, 2], 0.5), 6)  # (½)² / 2
    0.125
    """
    h = s_points_mm[tets] - s_mm
    crossing = (h.min(axis=1) < 0.0) & (h.max(axis=1) >= 0.0)
    h, P = h[crossing], np.asarray(points_mm, dtype=float)[tets[crossing]]
    below = h < 0.0
    n_below = below.sum(axis=1)
    area = 0.0
    for count in (1, 3):
        rows = np.flatnonzero(n_below == count)
        if rows.size:
            lone = np.argmax(below[rows] if count == 1 else ~below[rows], axis=1)
            others = _FACES_OF_TET[lone]
            corners = [_edge_points(P[rows], h[rows], lone, others[:, c]) for c in range(3)]
            area += float(_triangle_area(*corners).sum())
    rows = np.flatnonzero(n_below == 2)
    if rows.size:
        order = np.argsort(~below[rows], axis=1, kind="stable")  # the two below first
        a0, a1, b0, b1 = order.T
        q = [_edge_points(P[rows], h[rows], i, j) for i, j in ((a0, b0), (a0, b1), (a1, b1), (a1, b0))]
        area += float((_triangle_area(q[0], q[1], q[2]) + _triangle_area(q[0], q[2], q[3])).sum())
    return area


def area_profile(points_mm: np.ndarray, tets: np.ndarray, axes: dict, step_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """Cross-section area (mm²) of the bone at planes every ``step_mm`` along the long axis.

    Returns
    -------
    s_mm, area_mm2 : ndarray
        Plane positions (mm from the proximal end, at the middle of each step) and areas.
    """
    s_points = axial_mm(points_mm, axes)
    length = float(axes["length_mm"])
    s_mm = np.arange(0.5 * step_mm, length, step_mm)
    return s_mm, np.array([section_area_mm2(points_mm, tets, s_points, s) for s in s_mm])


def moving_average(values: np.ndarray, n: int) -> np.ndarray:
    """Centred moving average over ``n`` samples (odd), the window shrinking at the ends."""
    n = max(1, int(n) | 1)
    kernel = np.ones(n)
    return np.convolve(values, kernel, mode="same") / np.convolve(np.ones_like(values), kernel, mode="same")


#: A radial head's cross-section is about twice its neck's (adult radius: head ≈ 22 mm, neck ≈ 12–14 mm across);
#: a widest-to-narrowest ratio below this means the window holds no head (a shaft, or a scan cut below the elbow).
MIN_HEAD_TO_NECK_AREA = 1.3


def radial_neck(
    s_mm: np.ndarray, area_mm2: np.ndarray, length_mm: float, search_pct: float, smoothing_mm: float
) -> dict:
    """Axial position of the radial neck: the narrowest section distal to the radial head.

    The profile is smoothed over ``smoothing_mm``; the head is its largest area within the proximal
    ``search_pct`` % of the length, the neck its smallest area between the head and the end of that
    window. A minimum at the window's end means the area is still falling there (no neck in the window);
    a head less than :data:`MIN_HEAD_TO_NECK_AREA` times the neck's area means there is no head.

    Returns
    -------
    dict
        ``neck_s_mm``, ``neck_area_mm2``, ``head_s_mm``, ``head_area_mm2`` (mm from the proximal end, mm²),
        ``search_end_mm``.

    Raises
    ------
    FEInputError
        Naming ``fe.radial_neck.search_pct`` if the window holds no head-then-neck pattern.

    Examples
    --------
    >>> s = np.arange(0.5, 100.0)
    >>> area = 100 + 150 * np.exp(-((s - 5) / 6) ** 2) + 0.2 * np.clip(s - 20, 0, None)
    >>> radial_neck(s, area, 100.0, 30.0, 3.0)["neck_s_mm"]
    20.5
    """
    step = float(s_mm[1] - s_mm[0])
    smooth = moving_average(np.asarray(area_mm2, dtype=float), round(smoothing_mm / step))
    search_end = 0.01 * search_pct * length_mm
    window = np.flatnonzero(s_mm <= search_end)
    if window.size < 3:
        raise FEInputError(f"config key fe.radial_neck.search_pct: {search_pct} % of the length holds < 3 sections")
    head = int(window[np.argmax(smooth[window])])
    distal = window[window > head]
    if distal.size < 2:
        raise FEInputError(
            f"config key fe.radial_neck.search_pct: the widest section of the proximal {search_pct:g} % "
            f"({search_end:.1f} mm) lies at its end; no radial head found"
        )
    neck = int(distal[np.argmin(smooth[distal])])
    if neck == distal[-1]:
        raise FEInputError(
            f"config key fe.radial_neck.search_pct: the cross-section still narrows at {search_end:.1f} mm "
            f"({search_pct:g} % of the length); no radial neck found distal to the head at {s_mm[head]:.1f} mm"
        )
    if smooth[head] < MIN_HEAD_TO_NECK_AREA * smooth[neck]:
        raise FEInputError(
            f"config key fe.radial_neck.search_pct: the widest section of the proximal {search_pct:g} % is only "
            f"{100 * (smooth[head] / smooth[neck] - 1):.0f} % larger than the narrowest (a radial head is "
            f">= {100 * (MIN_HEAD_TO_NECK_AREA - 1):.0f} % larger than its neck); does the scan hold the elbow end?"
        )
    return {
        "neck_s_mm": float(s_mm[neck]),
        "neck_area_mm2": float(smooth[neck]),
        "head_s_mm": float(s_mm[head]),
        "head_area_mm2": float(smooth[head]),
        "search_end_mm": float(search_end),
    }


def boundary_faces(points_mm: np.ndarray, tets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Boundary triangles of a tet mesh, wound so that their normal points out of the body.

    Returns
    -------
    faces : ndarray of int, shape (k, 3)
    normals : ndarray, shape (k, 3)
        Unit outward normals.
    """
    tets = np.asarray(tets)[:, :4]
    faces = tets[:, _FACES_OF_TET].reshape(-1, 3)
    opposite = np.repeat(tets, 4, axis=0)[np.arange(faces.shape[0]), np.tile(np.arange(4), tets.shape[0])]
    _, index, counts = np.unique(np.sort(faces, axis=1), axis=0, return_index=True, return_counts=True)
    single = np.sort(index[counts == 1])
    faces, opposite = faces[single], opposite[single]
    x = np.asarray(points_mm, dtype=float)
    normals = np.cross(x[faces[:, 1]] - x[faces[:, 0]], x[faces[:, 2]] - x[faces[:, 0]])
    inward = np.einsum("ij,ij->i", normals, x[opposite] - x[faces[:, 0]]) > 0.0
    faces[inward] = faces[inward][:, [0, 2, 1]]
    normals[inward] *= -1.0
    return faces, normals / np.linalg.norm(normals, axis=1, keepdims=True)


def face_areas_mm2(points_mm: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Areas (mm²) of triangles."""
    x = np.asarray(points_mm, dtype=float)[faces]
    return _triangle_area(x[:, 0], x[:, 1], x[:, 2])


def band_faces(faces: np.ndarray, s_points_mm: np.ndarray, lo_mm: float, hi_mm: float) -> np.ndarray:
    """Indices of the ``faces`` whose vertices all lie in ``lo_mm <= s <= hi_mm``."""
    s = s_points_mm[faces]
    return np.flatnonzero(np.all((s >= lo_mm) & (s <= hi_mm), axis=1))


def articular_faces(
    points_mm: np.ndarray, faces: np.ndarray, normals: np.ndarray, axes: dict, depth_mm: float, max_angle_deg: float
) -> np.ndarray:
    """Indices of the boundary ``faces`` of the distal articular surface.

    Faces whose vertices all lie within ``depth_mm`` of the distal end and whose outward normal is within
    ``max_angle_deg`` of the distal direction (the metaphysis' sides face outward, its flare proximally).

    Raises
    ------
    FEInputError
        Naming ``fe.physiological.articular_depth_mm`` if no face qualifies.
    """
    s = axial_mm(points_mm, axes)
    near = band_faces(faces, s, float(axes["length_mm"]) - depth_mm, np.inf)
    facing = normals[near] @ np.asarray(axes["long_axis"], dtype=float) >= np.cos(np.deg2rad(max_angle_deg))
    found = near[facing]
    if found.size == 0:
        raise FEInputError(
            f"config key fe.physiological.articular_depth_mm: no boundary face within {depth_mm} mm of the distal "
            f"end faces distally (within {max_angle_deg}° of the long axis)"
        )
    return found


def _transverse(vectors: np.ndarray, axes: dict) -> np.ndarray:
    long_axis = np.asarray(axes["long_axis"], dtype=float)
    vectors = np.asarray(vectors, dtype=float)
    return (
        vectors - np.outer(vectors @ long_axis, long_axis)
        if vectors.ndim == 2
        else vectors - (vectors @ long_axis) * long_axis
    )


def bow_mm(points_mm: np.ndarray, tets: np.ndarray, axes: dict, stations_pct=(20.0, 50.0, 80.0)) -> np.ndarray:
    """Transverse offset (mm) of the mid-shaft from the chord of the shaft: the bow, pointing to its convex side.

    Section centroids (volume-weighted element centroids within ±5 % of the length) at the three
    ``stations_pct`` (% from the proximal end); the bow is the middle one minus the mean of the other two,
    without its long-axis component.
    """
    x = np.asarray(points_mm, dtype=float)[np.asarray(tets)[:, :4]]
    centroids = x.mean(axis=1)
    volumes = np.abs(np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]), x[:, 3] - x[:, 0])) / 6.0
    s = axial_mm(centroids, axes)
    length = float(axes["length_mm"])
    stations = []
    for pct in stations_pct:
        near = np.abs(s - 0.01 * pct * length) <= 0.05 * length
        if not near.any():
            raise FEInputError(f"mesh: no element near {pct:g} % of the length to measure the shaft's bow")
        stations.append(np.average(centroids[near], axis=0, weights=volumes[near]))
    return _transverse(stations[1] - 0.5 * (stations[0] + stations[2]), axes)


LATERAL_CHOICES = ("auto", "ulna", "bow", "second_axis", "-second_axis", "third_axis", "-third_axis")
MIN_BOW_MM = 1.0
#: Least transverse distance between the radius and the ulna at the wrist that sets the lateral side, mm
MIN_NEIGHBOUR_OFFSET_MM = 5.0


def resolved_lateral_rule(axes: dict, rule: str) -> str:
    """The rule :func:`lateral_direction` applies: ``auto`` is ``ulna`` when ``axes`` place the ulna, else ``bow``."""
    if rule != "auto":
        return rule
    return "ulna" if axes.get("neighbour_distal_band_centroid_mm") is not None else "bow"


def lateral_direction(points_mm: np.ndarray, tets: np.ndarray, axes: dict, rule: str) -> tuple[np.ndarray, float]:
    """Unit transverse vector toward the lateral (radial styloid, thumb) side, and the bow (mm) it came from.

    ``rule``:

    - ``ulna`` – away from the other long bone at the distal end (``neighbour_distal_band_centroid_mm`` of
      ``bone_axes.json``): the ulnar head sits in the radius' ulnar notch in any pronation, on either side,
      and also on a scan of the distal forearm only;
    - ``bow`` – the convex side of the shaft's bow (:func:`bow_mm`): the radius bows laterally; needs the shaft;
    - ``auto`` – ``ulna`` when the segmentation found the ulna at the wrist, else ``bow``;
    - a signed axis of ``bone_axes.json`` (``second_axis``, ``-third_axis``, ...).

    The bow is NaN unless the bow set the side.

    Raises
    ------
    FEInputError
        ``ulna`` without the ulna at the distal end, or with its centroid less than
        :data:`MIN_NEIGHBOUR_OFFSET_MM` from the radius' across the long axis.
    """
    rule = resolved_lateral_rule(axes, rule)
    if rule == "ulna":
        if axes.get("neighbour_distal_band_centroid_mm") is None:
            raise FEInputError(
                "config key fe.physiological.lateral: ulna, but the segmentation found no other long bone at the "
                "distal end (bone_axes.json neighbour_distal_band_centroid_mm is null); use bow or a signed axis"
            )
        away = np.asarray(axes["distal_band_centroid_mm"], float) - np.asarray(
            axes["neighbour_distal_band_centroid_mm"], float
        )
        vector = _transverse(away, axes)
        offset = float(np.linalg.norm(vector))
        if offset < MIN_NEIGHBOUR_OFFSET_MM:
            raise FEInputError(
                f"config key fe.physiological.lateral: ulna, but the other long bone lies {offset:.1f} mm from the "
                f"radius across the long axis at the distal end (need >= {MIN_NEIGHBOUR_OFFSET_MM:g} mm); use bow "
                "or a signed axis"
            )
        return vector / offset, float("nan")
    if rule == "bow":
        bow = bow_mm(points_mm, tets, axes)
        size = float(np.linalg.norm(bow))
        return bow / max(size, 1e-12), size
    sign = -1.0 if rule.startswith("-") else 1.0
    vector = _transverse(sign * np.asarray(axes[rule.lstrip("-")], dtype=float), axes)
    return vector / np.linalg.norm(vector), float("nan")


def fossae(
    points_mm: np.ndarray, faces: np.ndarray, articular: np.ndarray, axes: dict, lateral: np.ndarray, bow: float
) -> dict:
    """Split the articular surface into the scaphoid (lateral) and lunate (medial) fossae.

    The split line crosses the surface's mediolateral axis — its widest transverse direction (area-weighted
    principal axis of the face centroids), signed toward ``lateral`` — at the surface's area centroid.

    Parameters
    ----------
    articular : ndarray of int
        Indices into ``faces`` (:func:`articular_faces`).
    lateral : ndarray, shape (3,)
        Unit lateral direction (:func:`lateral_direction`).
    bow : float
        Bow (mm) ``lateral`` came from (NaN if set by an axis); only its mediolateral component counts.

    Returns
    -------
    dict
        ``scaphoid``, ``lunate`` (indices into ``faces``), ``mediolateral_axis``, centres (mm) and areas
        (mm²) of each fossa.

    Raises
    ------
    FEInputError
        Naming ``fe.physiological.lateral`` if the bow does not tell the sides apart (< 1 mm across).
    """
    x = np.asarray(points_mm, dtype=float)
    centres = x[faces[articular]].mean(axis=1)
    areas = face_areas_mm2(x, faces[articular])
    centre = np.average(centres, axis=0, weights=areas)
    d = _transverse(centres - centre, axes)
    cov = (d * areas[:, None]).T @ d
    _, vecs = np.linalg.eigh(cov)
    ml = vecs[:, -1]
    if ml @ lateral < 0.0:
        ml = -ml
    if np.isfinite(bow) and bow * abs(float(ml @ lateral)) < MIN_BOW_MM:
        raise FEInputError(
            f"config key fe.physiological.lateral: the shaft's bow has {bow * abs(float(ml @ lateral)):.2f} mm "
            f"across the articular surface's mediolateral axis (need >= {MIN_BOW_MM:g} mm to tell lateral from "
            "medial); set it to ulna (the side away from the ulna at the wrist) or a signed bone axis"
        )
    side = d @ ml >= 0.0
    out = {"scaphoid": articular[side], "lunate": articular[~side], "mediolateral_axis": ml.tolist()}
    for name, mask in (("scaphoid", side), ("lunate", ~side)):
        if not mask.any():
            raise FEInputError(f"config key fe.physiological.articular_depth_mm: the {name} fossa has no face")
        out[f"{name}_centre_mm"] = np.average(centres[mask], axis=0, weights=areas[mask]).tolist()
        out[f"{name}_area_mm2"] = float(areas[mask].sum())
    return out


def distal_segment(arrays: dict, axes: dict, segment_length_mm: float) -> dict:
    """The elements whose centroid lies within ``segment_length_mm`` of the distal end (a cut distal radius).

    Parameters
    ----------
    arrays : dict
        ``points_mm``, ``tets``, ``E_MPa``, ``nu``, ``density_kg_m3`` (:func:`pipeline.fe.model.read_mesh`).

    Returns
    -------
    dict
        The same keys for the segment, points renumbered; ``cut_s_mm``, the cut's axial position.
    """
    length = float(axes["length_mm"])
    if not 0.0 < segment_length_mm < length:
        raise FEInputError(
            f"config key fe.physiological.segment_length_mm: {segment_length_mm} mm is not shorter than the "
            f"bone ({length:.1f} mm)"
        )
    tets = np.asarray(arrays["tets"])
    centroid_s = axial_mm(np.asarray(arrays["points_mm"])[tets].mean(axis=1), axes)
    cut = length - segment_length_mm
    keep = centroid_s >= cut
    used, inverse = np.unique(tets[keep], return_inverse=True)
    out = {"points_mm": np.asarray(arrays["points_mm"])[used], "tets": inverse.reshape(-1, tets.shape[1])}
    for name in ("E_MPa", "nu", "density_kg_m3"):
        out[name] = np.asarray(arrays[name])[keep]
    out["cut_s_mm"] = cut
    return out
