"""Long axis and ends of a long bone from its tetrahedral mesh.

The axes are the principal directions of the bone's volume (element
centroids weighted by element volume). Which end is distal is either given
in slice terms (``first_slice`` / ``last_slice``) or found automatically: the
distal metaphysis of the radius is wider than its head, so the end whose
last ``end_fraction`` of the length holds more volume is distal.
The result is the ``bone_axes.json`` contract in docs/architecture.md.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pipeline.io import write_json

DISTAL_END_CHOICES = ("auto", "first_slice", "last_slice")


def principal_axes(points_mm: np.ndarray, weights: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Weighted centroid (mm) and principal axes (rows, by decreasing variance).

    Signs are fixed so that the result is deterministic: the second axis has
    a positive largest component, and the third completes a right-handed set.
    """
    w = np.asarray(weights, float) / np.sum(weights)
    centroid = w @ points_mm
    d = points_mm - centroid
    cov = (d * w[:, None]).T @ d
    _, vecs = np.linalg.eigh(cov)
    axes = vecs[:, ::-1].T.copy()
    if axes[1, np.argmax(np.abs(axes[1]))] < 0:
        axes[1] *= -1
    axes[2] = np.cross(axes[0], axes[1])
    return centroid, axes


def end_volumes(s_mm: np.ndarray, weights: np.ndarray, end_fraction: float) -> tuple[float, float]:
    """Weight within ``end_fraction`` of the length from the low and the high end of ``s_mm``."""
    lo, hi = s_mm.min(), s_mm.max()
    band = end_fraction * (hi - lo)
    return float(weights[s_mm <= lo + band].sum()), float(weights[s_mm >= hi - band].sum())


def bone_axes(
    centroids_mm: np.ndarray,
    volumes_mm3: np.ndarray,
    nodes_mm: np.ndarray,
    slice_direction: np.ndarray,
    distal_end: str = "auto",
    end_fraction: float = 0.15,
) -> dict:
    """Bone axes in the ``bone_axes.json`` format.

    Parameters
    ----------
    centroids_mm, volumes_mm3 : numpy.ndarray
        Element centroids (mm, ``(m, 3)``) and volumes (mm³, ``(m,)``).
    nodes_mm : numpy.ndarray
        Mesh nodes (mm); their extremes along the axis give the ends.
    slice_direction : numpy.ndarray
        Patient direction of increasing slice index (third column of the volume affine).
    distal_end : {"auto", "first_slice", "last_slice"}
        Where the distal end lies; ``auto`` takes the wider end.
    end_fraction : float
        Fraction of the length at each end compared by ``auto``.

    Returns
    -------
    dict
        ``centroid_mm``, ``long_axis`` (proximal → distal), ``second_axis``,
        ``third_axis``, ``proximal_point_mm``, ``distal_point_mm``, ``length_mm``,
        ``distal_end`` (the slice end it turned out to be) and, for the
        record, ``distal_end_setting`` and the two end volumes.
    """
    if distal_end not in DISTAL_END_CHOICES:
        raise ValueError(f"config key segmentation.distal_end: must be one of {DISTAL_END_CHOICES}, got {distal_end!r}")
    centroid, axes = principal_axes(centroids_mm, volumes_mm3)
    long_axis = axes[0]
    slice_direction = np.asarray(slice_direction, float)
    # Start from an axis pointing towards increasing slice index, then flip it to point distally.
    if long_axis @ slice_direction < 0:
        long_axis = -long_axis
    s = (centroids_mm - centroid) @ long_axis
    low_end_mm3, high_end_mm3 = end_volumes(s, volumes_mm3, end_fraction)
    distal_is_last = {"first_slice": False, "last_slice": True}.get(distal_end, high_end_mm3 >= low_end_mm3)
    if not distal_is_last:
        long_axis = -long_axis
        low_end_mm3, high_end_mm3 = high_end_mm3, low_end_mm3
    second = axes[1]
    third = np.cross(long_axis, second)
    s_nodes = (nodes_mm - centroid) @ long_axis
    proximal = centroid + s_nodes.min() * long_axis
    distal = centroid + s_nodes.max() * long_axis
    return {
        "centroid_mm": centroid.tolist(),
        "long_axis": long_axis.tolist(),
        "second_axis": second.tolist(),
        "third_axis": third.tolist(),
        "proximal_point_mm": proximal.tolist(),
        "distal_point_mm": distal.tolist(),
        "length_mm": float(s_nodes.max() - s_nodes.min()),
        "distal_end": "last_slice" if distal_is_last else "first_slice",
        "distal_end_setting": distal_end,
        "proximal_end_volume_mm3": low_end_mm3,
        "distal_end_volume_mm3": high_end_mm3,
    }


def with_distal_neighbour(axes: dict, neighbour: dict | None) -> dict:
    """``axes`` with where the other long bone lies at the distal end (the ulna at the wrist), from the segmentation.

    Parameters
    ----------
    axes : dict
        :func:`bone_axes` output.
    neighbour : dict or None
        ``neighbour_long_bone`` of the segmentation report (:func:`pipeline.mesh.segmentation.neighbour_at_ends`).

    Returns
    -------
    dict
        A copy with ``distal_band_centroid_mm`` (the bone's own centroid there) and
        ``neighbour_distal_band_centroid_mm`` (LPS mm), both None when no neighbour was found at that end.

    Examples
    --------
    >>> axes = {"distal_point_mm": [0.0, 0.0, 100.0]}
    >>> ends = [{"target_centroid_mm": [0, 0, 10], "neighbour_centroid_mm": [20, 0, 10]},
    ...         {"target_centroid_mm": [0, 0, 90], "neighbour_centroid_mm": [18, 1, 90]}]
    >>> with_distal_neighbour(axes, {"ends": ends})["neighbour_distal_band_centroid_mm"]
    [18, 1, 90]
    """
    out = {**axes, "distal_band_centroid_mm": None, "neighbour_distal_band_centroid_mm": None}
    if neighbour is None:
        return out
    distal = np.asarray(axes["distal_point_mm"], float)
    end = min(neighbour["ends"], key=lambda e: float(np.linalg.norm(np.asarray(e["target_centroid_mm"]) - distal)))
    if end["neighbour_centroid_mm"] is not None:
        out["distal_band_centroid_mm"] = end["target_centroid_mm"]
        out["neighbour_distal_band_centroid_mm"] = end["neighbour_centroid_mm"]
    return out


def write_bone_axes(path: str | Path, axes: dict) -> None:
    """Write ``bone_axes.json`` (sorted keys, stable float text)."""
    write_json(path, axes)
