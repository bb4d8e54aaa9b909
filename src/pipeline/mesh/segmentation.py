"""Segment one bone (the radius) from a CT volume in Hounsfield units (§6.1).

Thresholding a forearm CT connects the radius to the ulna and the carpals
through joint spaces thinner than a voxel, so the thresholded bone is split
into bones by a marker-controlled watershed before the target is chosen:
markers are the thresholded bone eroded by ``separation_mm`` (the bridges
through joints are thinner than the bones' cores), and the flooding follows
the inverted HU so that neighbouring bones meet in the dark joint gap. The
target is then filled (marrow canal, cavities) so that the FE model is solid.

All positions given by the user (seed, ROI) are in patient LPS mm and are
mapped to voxels with the volume's affine.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy import ndimage as ndi
from skimage.segmentation import watershed

from pipeline.ct.volume_io import mm_to_voxel, read_volume, voxel_spacing_mm, voxel_volume_mm3, write_volume
from pipeline.io import write_json

log = logging.getLogger(__name__)

DATASET_OVERRIDES = ("seed_mm", "threshold_hu", "roi_mm", "distal_end")


class SegmentationError(ValueError):
    """The segmentation cannot produce a bone; the message names the config key."""


@dataclass(frozen=True)
class Segmentation:
    """Result of :func:`segment_bone`.

    Attributes
    ----------
    mask : numpy.ndarray of bool
        The solid target bone, same shape as the HU volume.
    n_bones : int
        Number of separate bones found above the threshold.
    touches_edge : bool
        True when the mask reaches the border of the volume (the bone is cut).
    """

    mask: np.ndarray
    n_bones: int
    touches_edge: bool


def with_dataset_overrides(block: dict, dataset: dict | None) -> dict:
    """Return ``block`` with the per-dataset values that override it.

    Parameters
    ----------
    block : dict
        A validated stage config block (``segmentation`` or ``mesh``).
    dataset : dict or None
        The dataset's entry in ``config["datasets"]``; of its keys, those in
        :data:`DATASET_OVERRIDES` that also exist in ``block`` and are not
        None replace the block's values.

    Examples
    --------
    >>> with_dataset_overrides({"threshold_hu": 400, "seed_mm": None}, {"threshold_hu": 300})
    {'threshold_hu': 300, 'seed_mm': None}
    """
    merged = dict(block)
    for key in DATASET_OVERRIDES:
        if key in merged and (dataset or {}).get(key) is not None:
            merged[key] = dataset[key]
    return merged


def roi_box_mask(shape: tuple[int, int, int], affine: np.ndarray, roi_mm) -> np.ndarray:
    """Boolean mask of the voxels whose centres lie in an LPS box.

    Parameters
    ----------
    shape : tuple of int
        Volume shape ``(ni, nj, nk)``.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm) affine.
    roi_mm : sequence
        ``[[xmin, xmax], [ymin, ymax], [zmin, zmax]]`` in patient LPS mm.
    """
    bounds = np.sort(np.asarray(roi_mm, float), axis=1)
    lo, hi = bounds[:, 0], bounds[:, 1]
    affine = np.asarray(affine, float)
    i, j = np.meshgrid(np.arange(shape[0]), np.arange(shape[1]), indexing="ij")
    plane = i[..., None] * affine[:3, 0] + j[..., None] * affine[:3, 1] + affine[:3, 3]
    mask = np.empty(shape, bool)
    # One slice at a time: a full coordinate grid of a 512² × 300 CT would need ~1 GB.
    for k in range(shape[2]):
        xyz = plane + k * affine[:3, 2]
        mask[:, :, k] = np.all((xyz >= lo) & (xyz <= hi), axis=-1)
    return mask


def bounding_box(mask: np.ndarray, margin: int) -> tuple[slice, slice, slice]:
    """Index box of the True voxels of a non-empty mask, grown by ``margin`` voxels and clipped to the array."""
    box = []
    for axis in range(3):
        present = np.flatnonzero(mask.any(axis=tuple(a for a in range(3) if a != axis)))
        box.append(slice(max(present[0] - margin, 0), min(present[-1] + margin + 1, mask.shape[axis])))
    return tuple(box)


def fill_solid(mask: np.ndarray) -> np.ndarray:
    """Fill cavities in 3D and holes in every k-slice (a marrow canal open at its ends).

    The slices are padded with an empty slice at both ends so that holes in
    the first and last slices are not taken for background touching the border.
    """
    in_plane = np.zeros((3, 3, 3), bool)
    in_plane[:, :, 1] = ndi.generate_binary_structure(2, 1)
    padded = np.pad(mask, ((0, 0), (0, 0), (1, 1)))
    filled = ndi.binary_fill_holes(padded, structure=in_plane)[:, :, 1:-1]
    return ndi.binary_fill_holes(filled)


def clean_topology(mask: np.ndarray, closing_iterations: int, opening_iterations: int) -> np.ndarray:
    """Close pinholes, cut thin spurs, fill, and keep the largest 6-connected piece.

    Noise along the cut between bones leaves voxel-sized pinholes and
    spurs joined to the bone only by an edge or a corner; marching cubes
    turns either into handles of the surface. The closing uses the 3×3×3
    cube (it fills diagonal pinholes), the opening the 6-neighbourhood
    (it removes diagonal-only links). The mask is padded so that neither
    erodes at the volume border.
    """
    pad = max(closing_iterations, opening_iterations) + 1
    work = np.pad(mask, pad)
    if closing_iterations:
        work = ndi.binary_closing(work, ndi.generate_binary_structure(3, 3), closing_iterations)
    if opening_iterations:
        work = ndi.binary_opening(work, ndi.generate_binary_structure(3, 1), opening_iterations)
    work = fill_solid(work[pad:-pad, pad:-pad, pad:-pad])
    pieces, n = ndi.label(work)
    if n > 1:
        work = pieces == 1 + int(np.argmax(np.bincount(pieces.ravel())[1:]))
    return work


def separate_bones(
    hu: np.ndarray, solid: np.ndarray, spacing_mm: np.ndarray, separation_hu: float, separation_mm: float
) -> np.ndarray:
    """Split a solid bone mask into the bones that touch through joints.

    Parameters
    ----------
    hu : numpy.ndarray
        CT volume in HU.
    solid : numpy.ndarray of bool
        Voxels above the bone threshold with their cavities filled (a thin,
        blurred cortex may leave a bone's shell open where a neighbour caps it).
    spacing_mm : numpy.ndarray
        Voxel edge lengths (mm) along i, j, k.
    separation_hu : float
        Marker threshold (HU): a joint space, blurred by the scanner, stays
        above the bone threshold but falls below this, so the cortices above
        it are one marker per bone.
    separation_mm : float
        The filled markers are eroded by this depth (mm) to break bridges
        that survive the marker threshold.

    Returns
    -------
    numpy.ndarray of int32
        0 outside the bone, 1..n one label per bone, ordered by volume, largest first.
    """
    cores = fill_solid(solid & (hu >= separation_hu))
    depth_mm = ndi.distance_transform_edt(cores, sampling=spacing_mm)
    markers, n = ndi.label(depth_mm > separation_mm)
    if n == 0:
        markers, n = ndi.label(solid)
    # Flood the inverted HU: two bones meet where the joint gap is darkest.
    labels = watershed(-hu.astype(np.float32), markers, mask=solid)
    sizes = np.bincount(labels.ravel(), minlength=n + 1)[1:]
    order = np.argsort(-sizes, kind="stable")
    relabel = np.zeros(n + 1, np.int32)
    relabel[order + 1] = np.arange(1, n + 1)
    return relabel[labels]


def elongation(mask: np.ndarray, spacing_mm: np.ndarray) -> float:
    """Ratio of the largest to the second principal standard deviation of a region (≥ 1)."""
    idx = np.argwhere(mask) * spacing_mm
    if len(idx) < 4:
        return 1.0
    eig = np.sort(np.linalg.eigvalsh(np.cov(idx.T)))[::-1]
    return float(np.sqrt(eig[0] / max(eig[1], 1e-12)))


def _select_label(labels, n, affine, spacing_mm, select, seed_mm, min_elongation):
    if select == "seed":
        if seed_mm is None:
            raise SegmentationError("config key segmentation.seed_mm: required when segmentation.select is 'seed'")
        ijk = np.rint(mm_to_voxel(np.asarray(seed_mm, float), affine)).astype(int)
        inside = np.all(ijk >= 0) and np.all(ijk < labels.shape)
        if not inside or labels[tuple(ijk)] == 0:
            raise SegmentationError(
                f"config key segmentation.seed_mm: point {list(seed_mm)} mm is not inside any bone "
                "(above segmentation.threshold_hu)"
            )
        return int(labels[tuple(ijk)])
    for label in range(1, n + 1):
        if elongation(labels == label, spacing_mm) >= min_elongation:
            return label
    raise SegmentationError(
        f"config key segmentation.select: no long bone found (no region with elongation ≥ {min_elongation}); "
        "give segmentation.seed_mm and select: seed"
    )


def segment_bone(
    hu: np.ndarray,
    affine: np.ndarray,
    *,
    threshold_hu: float,
    select: str = "auto",
    seed_mm=None,
    roi_mm=None,
    separation_hu: float = 900.0,
    separation_mm: float = 1.5,
    min_elongation: float = 3.0,
    closing_iterations: int = 1,
    opening_iterations: int = 1,
) -> Segmentation:
    """Segment the target bone as a solid mask.

    Parameters
    ----------
    hu : numpy.ndarray
        CT volume ``[i, j, k]`` in HU.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm) affine.
    threshold_hu : float
        Bone threshold (HU).
    select : {"auto", "seed"}
        ``auto`` takes the largest elongated bone; ``seed`` the bone containing ``seed_mm``.
    seed_mm : sequence of 3 float, optional
        A point inside the target bone (patient LPS mm).
    roi_mm : sequence, optional
        ``[[xmin, xmax], [ymin, ymax], [zmin, zmax]]`` (LPS mm): only voxels in this box are considered.
    separation_hu, separation_mm : float
        Marker threshold (HU) and erosion depth (mm), see :func:`separate_bones`.
    min_elongation : float
        For ``auto``: smallest ratio of the first to the second principal
        standard deviation for a bone to count as a long bone.
    closing_iterations, opening_iterations : int
        Voxels of morphological closing and opening of the target, see :func:`clean_topology`.

    Raises
    ------
    SegmentationError
        Nothing above the threshold, no long bone, or a seed outside any bone.
    """
    spacing_mm = voxel_spacing_mm(affine)
    if seed_mm is not None:
        ijk = np.rint(mm_to_voxel(np.asarray(seed_mm, float), affine))
        if np.any(ijk < 0) or np.any(ijk >= hu.shape):
            raise SegmentationError(
                f"config key segmentation.seed_mm: point {list(seed_mm)} mm is outside the CT volume"
            )
    bone = hu >= threshold_hu
    if roi_mm is not None:
        bone &= roi_box_mask(hu.shape, affine, roi_mm)
    if not bone.any():
        where = " inside segmentation.roi_mm" if roi_mm is not None else ""
        raise SegmentationError(
            f"config key segmentation.threshold_hu: no voxel ≥ {threshold_hu} HU{where} "
            f"(volume range {float(hu.min()):.0f}..{float(hu.max()):.0f} HU)"
        )
    # Work in the bounding box of the bone (plus the closing's reach): a full-field CT is mostly air.
    box = bounding_box(bone, margin=closing_iterations + 2)
    offset = np.eye(4)
    offset[:3, 3] = [b.start for b in box]
    labels = separate_bones(hu[box], fill_solid(bone[box]), spacing_mm, separation_hu, separation_mm)
    n = int(labels.max())
    target = _select_label(labels, n, np.asarray(affine, float) @ offset, spacing_mm, select, seed_mm, min_elongation)
    mask = np.zeros(hu.shape, bool)
    mask[box] = clean_topology(labels == target, closing_iterations, opening_iterations)
    if not mask.any():
        raise SegmentationError(
            "config key segmentation.opening_iterations: the opening removed the whole bone; lower it"
        )
    edge = np.zeros(mask.shape, bool)
    edge[[0, -1], :, :] = edge[:, [0, -1], :] = edge[:, :, [0, -1]] = True
    touches = bool((mask & edge).any())
    if touches:
        log.warning("the segmented bone touches the edge of the CT volume: the model is cut there")
    return Segmentation(mask=mask, n_bones=n, touches_edge=touches)


def dice(a: np.ndarray, b: np.ndarray) -> float:
    """Dice coefficient 2|A∩B| / (|A| + |B|) of two boolean masks."""
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    total = a.sum() + b.sum()
    return float(2.0 * np.logical_and(a, b).sum() / total) if total else 1.0


def segmentation_report(seg: Segmentation, affine: np.ndarray, settings: dict, truth: np.ndarray | None) -> dict:
    """Summary of a segmentation for ``report.json``.

    Returns voxel count, volume (mm³), the settings used, the number of bones,
    the edge flag and, when a ground-truth mask is given, Dice and the
    relative volume error (segmented / true − 1).
    """
    voxel_mm3 = voxel_volume_mm3(affine)
    voxels = int(seg.mask.sum())
    report = {
        "voxels": voxels,
        "volume_mm3": voxels * voxel_mm3,
        "n_bones_found": seg.n_bones,
        "touches_volume_edge": seg.touches_edge,
        "settings": settings,
    }
    if truth is not None:
        true_voxels = int(np.asarray(truth, bool).sum())
        report["dice"] = dice(seg.mask, truth)
        report["volume_error"] = voxels / true_voxels - 1.0 if true_voxels else None
    return report


def run_segmentation(
    volume: str | Path,
    mask_out: str | Path,
    report_out: str | Path,
    settings: dict,
    truth: str | Path | None = None,
) -> dict:
    """Stage entry point: segment ``volume`` (NRRD) and write the mask and report.

    Parameters
    ----------
    volume : path
        HU volume written by the CT stage.
    mask_out, report_out : path
        ``radius_mask.nrrd`` (uint8 0/1, same affine) and ``report.json``.
    settings : dict
        The ``segmentation`` block with dataset overrides applied.
    truth : path, optional
        Ground-truth label volume (1 = radius) for Dice and volume error.
    """
    hu, affine = read_volume(volume)
    seg = segment_bone(
        hu,
        affine,
        threshold_hu=settings["threshold_hu"],
        select=settings["select"],
        seed_mm=settings["seed_mm"],
        roi_mm=settings["roi_mm"],
        separation_hu=settings["separation_hu"],
        separation_mm=settings["separation_mm"],
        min_elongation=settings["min_elongation"],
        closing_iterations=settings["closing_iterations"],
        opening_iterations=settings["opening_iterations"],
    )
    truth_mask = None
    if truth:
        labels, _ = read_volume(truth)
        truth_mask = labels == 1
    report = segmentation_report(seg, affine, settings, truth_mask)
    log.info("segmented %d voxels (%.0f mm³), %d bones found", report["voxels"], report["volume_mm3"], seg.n_bones)
    write_volume(mask_out, seg.mask.astype(np.uint8), affine)
    write_json(report_out, report)
    return report
