"""Segment one whole bone (the radius) from a CT volume in Hounsfield units (§6.1).

The mask is the bone's outer boundary with its trabecular ends and marrow
canal included (what Mimics' threshold + "fill" gives), not the set of voxels
above a cortical threshold: at the ends of an adult long bone the cortex is
0.3–1.5 mm thick and, at 1 mm voxels, mostly below 600 HU, while the inside is
trabecular bone at 100–400 HU (``shared/notes/real-ct-facts.md``). A fixed
600 HU threshold therefore ends the mask in a flat cut across each metaphysis
(``method: threshold``, kept for comparison). The default ``method: whole_bone``:

1. **Candidate bone** — hysteresis threshold of the lightly smoothed HU: voxels
   ≥ ``low_hu`` connected to voxels ≥ ``threshold_hu`` (cortex); a bright shell
   that encloses other bones (a cast) is left out (:func:`without_enclosures`).
2. **Outer boundary at the local half maximum** — a voxel is bone-edge if it is
   above the midpoint between the soft tissue (median HU just outside the
   candidate) and the brightest bone within ``local_max_mm``; so the boundary
   sits at the half-maximum of a thick shaft cortex and of a thin end shell alike.
3. **Gap closing and hole filling** — the edge set is closed over
   ``seal_mm`` (sub-millimetre holes of a thin shell) and filled in 3-D and in
   every slice, an interior open in single slices between filled ones bridged
   (:func:`bridge_axial_gaps`); what the closing added on the outside (webs
   between bones) is removed again, what it enclosed (trabecular interior,
   marrow) is kept.
4. **Separating touching bones** — markers are the cortical cores (filled bone
   ≥ ``separation_hu`` eroded by ``separation_mm``) joined with each bone's
   interior (below ``interior_hu``, deeper than ``interior_depth_mm``, not in a
   joint gap, not in a bright sheet: two end plates merged across a joint
   thinner than the blur); joint gaps are the voxels whose black top-hat over
   ``gap_mm`` exceeds ``gap_hu``. A compact marker-controlled watershed floods
   the top-hat, so neighbouring bones meet in a visible joint space, or
   half-way across a fused one, and no front runs far along a neighbour's cortex.
5. **Thin-shell correction** — one outer layer whose HU is below an edge level
   raised towards the local maximum where the shell is thin (a sub-voxel
   cortex's half-maximum lies outside the bone) is peeled.
6. **Ends along the slice axis** — for the selected bone, each end face is
   placed at its end plate's mass centroid plus half the plate's thickness,
   with sub-slice resolution (:func:`place_axial_ends`): a plate thinner than
   a slice, or a cartilage wedge or neighbour's plate beyond it, no longer
   adds a slice to the bone.

All positions given by the user (seed, ROI) are in patient LPS mm and are
mapped to voxels with the volume's affine; ``seed_ras_mm`` (what 3D Slicer's
views and Data Probe show) and a Slicer point list (``.mrk.json``) are
converted to LPS first.
"""

from __future__ import annotations

import json
import logging
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import ndimage as ndi
from skimage.filters import apply_hysteresis_threshold
from skimage.segmentation import watershed

from pipeline.ct.volume_io import mm_to_voxel, read_volume, voxel_spacing_mm, voxel_volume_mm3, write_volume
from pipeline.io import write_json

log = logging.getLogger(__name__)

#: Dataset keys that override the segmentation block (the seed keys replace each other as one).
DATASET_OVERRIDES = ("seed_mm", "seed_ras_mm", "seed_file", "threshold_hu", "roi_mm", "distal_end")
SEED_KEYS = ("seed_mm", "seed_ras_mm", "seed_file")
METHODS = ("whole_bone", "threshold")
#: LPS = diag(-1, -1, 1) · RAS (and back).
RAS_TO_LPS = np.array([-1.0, -1.0, 1.0])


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
        Number of separate bones (labels) found.
    touches_edge : bool
        True when the mask reaches the border of the volume (the bone is cut).
    labels : numpy.ndarray of int32 or None
        Every bone found (0 background), same shape as the volume.
    target : int
        The label of the selected bone in ``labels``.
    selection : dict
        How the bone was chosen (``seed`` or ``anatomy`` with the measured widths).
    """

    mask: np.ndarray
    n_bones: int
    touches_edge: bool
    labels: np.ndarray | None = None
    target: int = 0
    selection: dict = field(default_factory=dict)


def with_dataset_overrides(block: dict, dataset: dict | None, name: str | None = None) -> dict:
    """Return ``block`` with the per-dataset values that override it.

    Parameters
    ----------
    block : dict
        A validated stage config block (``segmentation`` or ``mesh``).
    dataset : dict or None
        The dataset's entry in ``config["datasets"]``; of its keys, those in
        :data:`DATASET_OVERRIDES` that also exist in ``block`` and are not
        None replace the block's values. A seed given by the dataset (any of
        :data:`SEED_KEYS`) replaces the block's seed whatever its kind.
    name : str, optional
        Dataset name; with it, ``seed_key`` records which config key the seed
        came from (for error messages).

    Examples
    --------
    >>> with_dataset_overrides({"threshold_hu": 400, "seed_mm": None}, {"threshold_hu": 300})
    {'threshold_hu': 300, 'seed_mm': None}
    """
    dataset = dataset or {}
    merged = dict(block)
    if any(dataset.get(key) is not None for key in SEED_KEYS):
        for key in SEED_KEYS:
            if key in merged:
                merged[key] = None
    for key in DATASET_OVERRIDES:
        if key in merged and dataset.get(key) is not None:
            merged[key] = dataset[key]
    if name is not None and "seed_mm" in merged:
        given = [key for key in SEED_KEYS if merged.get(key) is not None]
        from_dataset = any(dataset.get(key) is not None for key in SEED_KEYS)
        prefix = f"datasets.{name}." if from_dataset else "segmentation."
        merged["seed_key"] = prefix + (given[0] if given else "seed_mm")
    return merged


def read_slicer_point(path: str | Path, key: str = "seed_file") -> np.ndarray:
    """The single control point of a 3D Slicer markups file (``.mrk.json``), in patient LPS mm.

    Slicer writes the point's ``position`` in the file's ``coordinateSystem``
    (``LPS`` since Slicer 4.11, ``RAS`` in older files); both are accepted and
    returned as LPS.

    Raises
    ------
    SegmentationError
        Not a markups file, no or several control points, or an unknown coordinate system.
    """
    path = Path(path)
    if not path.is_file():
        raise SegmentationError(f"config key {key}: file {path.name} not found")
    try:
        doc = json.loads(path.read_text())
        markups = doc["markups"]
    except (ValueError, KeyError, TypeError) as err:
        raise SegmentationError(f"config key {key}: {path.name} is not a 3D Slicer markups (.mrk.json) file") from err
    points = [(m, p) for m in markups for p in m.get("controlPoints", [])]
    if len(points) != 1:
        raise SegmentationError(
            f"config key {key}: {path.name} holds {len(points)} control points; place exactly one inside the bone"
        )
    markup, point = points[0]
    system = str(markup.get("coordinateSystem", "LPS")).upper()
    if system not in ("LPS", "RAS"):
        raise SegmentationError(f"config key {key}: {path.name} has coordinateSystem {system!r}; expected LPS or RAS")
    position = np.asarray(point.get("position", []), float)
    if position.shape != (3,) or not np.all(np.isfinite(position)):
        raise SegmentationError(f"config key {key}: {path.name}: the control point has no 3-D position")
    return position * RAS_TO_LPS if system == "RAS" else position


def resolve_seed(settings: dict) -> tuple[np.ndarray | None, str]:
    """The seed point in patient LPS mm (or None) and the config key it came from.

    ``seed_mm`` is LPS (DICOM patient coordinates, what Slicer writes in its
    files), ``seed_ras_mm`` is RAS (what Slicer's views and Data Probe show: x
    and y negated), ``seed_file`` a Slicer point list.

    Examples
    --------
    >>> resolve_seed({"seed_mm": None, "seed_ras_mm": [10.0, -20.0, 30.0], "seed_file": None})
    (array([-10.,  20.,  30.]), 'segmentation.seed_ras_mm')
    """
    given = [key for key in SEED_KEYS if settings.get(key) is not None]
    prefix = settings.get("seed_key", "segmentation.seed_mm").rsplit(".", 1)[0]
    if len(given) > 1:
        raise SegmentationError(f"config key {prefix}.{given[1]}: give one of {', '.join(SEED_KEYS)}, not several")
    if not given:
        return None, settings.get("seed_key", "segmentation.seed_mm")
    key = f"{prefix}.{given[0]}"
    if given[0] == "seed_file":
        return read_slicer_point(settings["seed_file"], key), key
    point = np.asarray(settings[given[0]], float)
    return (point * RAS_TO_LPS if given[0] == "seed_ras_mm" else point), key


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


def _fill_from_border(mask: np.ndarray, structure: np.ndarray, faces) -> np.ndarray:
    """``mask`` with every background component (``structure`` connectivity) that touches none of ``faces`` filled.

    The same as :func:`scipy.ndimage.binary_fill_holes`, by one labelling pass instead of an iterated dilation.
    """
    background, _ = ndi.label(~mask, structure=structure)
    border = np.unique(np.concatenate([background[face].ravel() for face in faces]))
    keep_open = np.zeros(int(background.max()) + 1, bool)
    keep_open[border] = True
    keep_open[0] = True
    return mask | ~keep_open[background]


def fill_solid(mask: np.ndarray) -> np.ndarray:
    """Fill holes in every k-slice (a marrow canal open at its ends), then cavities in 3D.

    A hole in a slice is background not 4-connected, within the slice, to the
    slice's border (the first and last slices are not treated as border).
    """
    in_plane = np.zeros((3, 3, 3), bool)
    in_plane[:, :, 1] = ndi.generate_binary_structure(2, 1)
    sides = [np.s_[0, :, :], np.s_[-1, :, :], np.s_[:, 0, :], np.s_[:, -1, :]]
    filled = _fill_from_border(np.asarray(mask, bool), in_plane, sides)
    every_face = sides + [np.s_[:, :, 0], np.s_[:, :, -1]]
    return _fill_from_border(filled, ndi.generate_binary_structure(3, 1), every_face)


def without_enclosures(
    candidate: np.ndarray, affine: np.ndarray, min_mm3: float = 1000.0, enclosed_fraction: float = 0.5
) -> tuple[np.ndarray, list[float]]:
    """Bone candidates without the bright shells that enclose other bones (a plaster cast, a splint).

    No bone holds another inside it, slice by slice; a cast around the forearm holds both its bones. A
    component of at least ``min_mm3`` is left out when, filled (:func:`fill_solid`), it contains at least
    ``enclosed_fraction`` of another such component (the capitulum's tip in the radial head's cup is a
    small part of the humerus).

    Returns
    -------
    candidate : numpy.ndarray of bool
        Without the enclosures.
    volumes_mm3 : list of float
        The enclosures left out.

    Examples
    --------
    >>> shell = np.zeros((30, 30, 20), bool)
    >>> shell[2:28, 2:28] = True
    >>> shell[5:25, 5:25] = False        # a tube (the cast) ...
    >>> shell[10:14, 10:14, 2:18] = True  # ... around a rod (the bone)
    >>> kept, left_out = without_enclosures(shell, np.eye(4), min_mm3=100.0)
    >>> int(kept.sum()), left_out
    (256, [5520.0])
    """
    voxel_mm3 = voxel_volume_mm3(affine)
    components, n = ndi.label(candidate)
    sizes = np.bincount(components.ravel(), minlength=n + 1)
    big = [c for c in range(1, n + 1) if sizes[c] * voxel_mm3 >= min_mm3]
    enclosing = []
    for c in big:
        box = bounding_box(components == c, margin=0)
        inside = components[box][fill_solid(components[box] == c)]
        held = np.bincount(inside, minlength=n + 1)
        if any(held[d] >= enclosed_fraction * sizes[d] for d in big if d != c):
            enclosing.append(c)
    if not enclosing:
        return candidate, []
    return candidate & ~np.isin(components, enclosing), [float(sizes[c] * voxel_mm3) for c in enclosing]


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


def ball_footprint(radius_mm: float, spacing_mm: np.ndarray) -> np.ndarray:
    """Boolean ball of ``radius_mm`` on an anisotropic voxel grid (at least the centre voxel).

    Examples
    --------
    >>> ball_footprint(1.0, np.array([1.0, 1.0, 1.5])).shape
    (3, 3, 1)
    """
    n = np.maximum(np.floor(radius_mm / np.asarray(spacing_mm, float) + 1e-9).astype(int), 0)
    grid = np.ogrid[tuple(slice(-m, m + 1) for m in n)]
    distance2 = sum((g * s) ** 2 for g, s in zip(grid, spacing_mm))
    return distance2 <= radius_mm**2 + 1e-9


def _soft_tissue_hu(hs: np.ndarray, candidate: np.ndarray, spacing_mm: np.ndarray) -> float:
    """Median HU of the shell 3–5 mm outside the candidate bone (soft tissue), clipped to −150…100 HU.

    Measured on every second voxel along each axis: a robust level, not a contour.
    """
    sub = candidate[::2, ::2, ::2]
    distance = ndi.distance_transform_edt(~sub, sampling=2 * np.asarray(spacing_mm, float))
    ring = (distance > 3.0) & (distance <= 5.0)
    values = hs[::2, ::2, ::2][ring]
    return float(np.clip(np.median(values), -150.0, 100.0)) if values.size else 0.0


def local_max_footprint(radius_mm: float, axial_mm: float, spacing_mm: np.ndarray) -> np.ndarray:
    """The ball of ``radius_mm`` cut to ``±axial_mm`` along the slice axis (the last array axis), keeping at
    least the adjacent slices.

    Examples
    --------
    >>> spacing = np.array([1.0, 1.0, 1.0])
    >>> local_max_footprint(2.5, 1.5, spacing).shape, ball_footprint(2.5, spacing).shape
    ((5, 5, 3), (5, 5, 5))
    >>> [np.array_equal(local_max_footprint(2.5, 1.5, spacing * s), ball_footprint(2.5, spacing * s)) for s in (1.5, 2)]
    [True, True]
    """
    ball = ball_footprint(radius_mm, spacing_mm)
    centre = ball.shape[2] // 2
    reach = max(int(np.floor(axial_mm / float(spacing_mm[2]) + 1e-9)), 1)
    return ball[:, :, max(centre - reach, 0) : centre + reach + 1]


def _edge_levels(hs, candidate, spacing_mm, local_max_mm, local_max_axial_mm, thin_shell_correction):
    """Local half-maximum edge level and its thin-shell-corrected version (HU), and the soft-tissue level.

    The half maximum is ``soft + 0.5 (local max − soft)``, the local maximum
    taken over :func:`local_max_footprint`. Where the local
    maximum is well below the bone's cortical level (a shell thinner than the
    blur), the corrected level moves towards the local maximum by
    ``thin_shell_correction × (1 − contrast ratio)``.
    """
    soft = _soft_tissue_hu(hs, candidate, spacing_mm)
    local_max = ndi.maximum_filter(
        np.where(candidate, hs, np.float32(-1000.0)),
        footprint=local_max_footprint(local_max_mm, local_max_axial_mm, spacing_mm),
    )
    half = soft + 0.5 * (local_max - soft)
    cortical = float(np.percentile(hs[candidate], 99))
    ratio = np.clip((local_max - soft) / max(cortical - soft, 1.0), 0.0, 1.0)
    strict = soft + (1.0 - thin_shell_correction * ratio) * (local_max - soft)
    return half, strict, soft


def _open_to_outside(valley: np.ndarray, solid: np.ndarray, min_contact: float = 0.05) -> np.ndarray:
    """The parts of ``valley`` (26-connected) open to the outside of ``solid``: a joint gap, not a bone's interior.

    A joint gap is a sheet between two bones, open to the soft tissue along its rim: on the phantoms 18 % or more
    of a gap's voxels are face-adjacent to the outside. The trabecular interior of a bone thinner than the top-hat
    (a small carpal's) is a valley too, which its cortex closes except for a voxel or two of partial volume (2 % of
    it on the 160 mm forearm): a part is open when at least ``min_contact`` of it touches the outside.
    """
    parts, n = ndi.label(valley, np.ones((3, 3, 3), bool))
    rim = ndi.binary_dilation(np.pad(~solid, 1, constant_values=True))[1:-1, 1:-1, 1:-1]
    sizes = np.bincount(parts.ravel(), minlength=n + 1)
    contact = np.bincount(parts[rim & valley], minlength=n + 1)
    is_open = contact >= min_contact * np.maximum(sizes, 1)
    is_open[0] = False
    return is_open[parts]


def _markers(seeds: np.ndarray, min_voxels: float, min_share: float = 0.1) -> tuple[np.ndarray, int]:
    """One marker per bone: the components of ``seeds`` of at least ``min_voxels``, each split where one erosion
    (6-neighbourhood) breaks it into two or more parts of at least ``min_share`` of it.

    Through a joint blurred and noisy enough, a chain of voxels one voxel wide can pass the interior tests and join
    two bones' interiors into one marker, and then one label (radius and ulna through the distal radioulnar joint
    on blurred_noisy, one noise seed in three). A split component's marker is its eroded parts (the flooding grows
    back what the erosion took off); every other component stays whole, so that a small bone's marker keeps its
    reach.
    """
    whole, n_whole = ndi.label(seeds)
    sizes = np.bincount(whole.ravel(), minlength=n_whole + 1)
    eroded, n_eroded = ndi.label(ndi.binary_erosion(seeds, ndi.generate_binary_structure(3, 1)))
    parent = np.zeros(n_eroded + 1, np.int64)
    parent[eroded.ravel()] = whole.ravel()  # an eroded part lies inside one component
    part_sizes = np.bincount(eroded.ravel(), minlength=n_eroded + 1)
    big_part = (part_sizes >= np.maximum(min_voxels, min_share * sizes[parent])) & (np.arange(n_eroded + 1) > 0)
    split = np.bincount(parent[big_part], minlength=n_whole + 1) >= 2
    split[0] = False
    keep_whole = (sizes >= min_voxels) & ~split
    keep_whole[0] = False
    big_part &= split[parent]
    whole_ids = np.zeros(n_whole + 1, np.int32)
    whole_ids[keep_whole] = np.arange(1, keep_whole.sum() + 1)
    part_ids = np.zeros(n_eroded + 1, np.int32)
    part_ids[big_part] = np.arange(keep_whole.sum() + 1, keep_whole.sum() + big_part.sum() + 1)
    markers = np.where(split[whole], part_ids[eroded], whole_ids[whole])
    return markers, int(keep_whole.sum() + big_part.sum())


def bridge_axial_gaps(solid: np.ndarray, edge: np.ndarray, slices: int = 2) -> np.ndarray:
    """``solid`` with every run of at most ``slices`` unfilled voxels along the slice axis (the last array axis)
    filled where filled interior (``solid`` but not ``edge``) lies directly on both sides of it.

    A thin end shell over dim trabecular bone is closed in most slices but broken by the noise in one or two: the
    slice filling leaves those slices' interiors open, and the 3-D filling leaks through them to the outside.
    Across a joint the interiors of two bones are apart by both end plates (edge) and the joint space: the run
    between them is bounded by edge, not interior, and stays open.

    Examples
    --------
    >>> ring = np.zeros((5, 5, 4), bool)
    >>> ring[0, :, :] = ring[-1, :, :] = ring[:, 0, :] = ring[:, -1, :] = True
    >>> solid = ring.copy()
    >>> solid[1:-1, 1:-1, [0, 3]] = True  # filled at both ends, open in the two slices between
    >>> int(solid.sum()), int(bridge_axial_gaps(solid, ring).sum()), int(bridge_axial_gaps(solid, ring, 1).sum())
    (82, 100, 82)
    """
    interior = solid & ~edge
    nk = solid.shape[2]
    bridged = solid.copy()
    for run in range(1, slices + 1):
        if nk < run + 2:
            break
        span = nk - run - 1
        bounded = interior[:, :, :span] & interior[:, :, run + 1 :]
        for d in range(1, run + 1):
            bounded &= ~solid[:, :, d : d + span]
        for d in range(1, run + 1):
            bridged[:, :, d : d + span] |= bounded
    return bridged


def _seal_and_fill(edge: np.ndarray, spacing_mm: np.ndarray, seal_mm: float) -> np.ndarray:
    """Close the edge set over ``seal_mm`` (0: the centre voxel, no closing), fill it, bridge interiors open in one
    or two slices (:func:`bridge_axial_gaps`), fill again, and drop what the closing added on the outside."""
    footprint = ball_footprint(seal_mm, spacing_mm)
    pad = max(footprint.shape) // 2 + 1
    closed = ndi.binary_closing(np.pad(edge, pad), footprint)[pad:-pad, pad:-pad, pad:-pad]
    filled = fill_solid(bridge_axial_gaps(fill_solid(closed), closed))
    near_outside = ndi.binary_dilation(np.pad(~filled, 1, constant_values=True), footprint)[1:-1, 1:-1, 1:-1]
    return filled & ~(closed & ~edge & near_outside)


def whole_bone_labels(
    hu: np.ndarray,
    affine: np.ndarray,
    *,
    threshold_hu: float = 600.0,
    low_hu: float = 150.0,
    smoothing_mm: float = 0.5,
    local_max_mm: float = 2.5,
    local_max_axial_mm: float = 1.5,
    seal_mm: float = 1.6,
    gap_mm: float = 1.5,
    gap_hu: float = 200.0,
    interior_hu: float = 450.0,
    interior_depth_mm: float = 2.0,
    separation_hu: float = 900.0,
    separation_mm: float = 1.5,
    thin_shell_correction: float = 0.5,
    min_marker_mm3: float = 20.0,
    compactness: float = 5.0,
) -> tuple[np.ndarray, dict]:
    """Every bone of a (cropped) HU volume as a solid label, trabecular ends and canal included.

    Parameters
    ----------
    hu : numpy.ndarray
        CT volume ``[i, j, k]``, HU (already cropped to the bones).
    affine : numpy.ndarray
        4×4 IJK→LPS (mm) affine (only its voxel sizes are used).
    threshold_hu, low_hu : float
        Hysteresis levels, HU: cortical bone seeds and the weakest bone connected to them.
    smoothing_mm : float
        Gaussian σ of the smoothing before any decision, mm.
    local_max_mm : float
        Radius of the neighbourhood whose brightest bone sets the local edge level, mm.
    local_max_axial_mm : float
        Its reach along the slice axis, mm, at most (at least the adjacent slices): one 1.5 mm slice, as
        the default was set on; a ball reaching further along a finer slice axis takes a neighbouring
        bone's brighter cortex across a tilted joint for this bone's own (docs/decisions.md).
    seal_mm : float
        Closing radius that seals holes in a thin shell before filling, mm.
    gap_mm, gap_hu : float
        Black top-hat radius (mm) and level (HU) above which a voxel is a joint gap.
    interior_hu, interior_depth_mm : float
        A bone's interior (marker) is darker than ``interior_hu`` and deeper than ``interior_depth_mm``.
    separation_hu, separation_mm : float
        Cortical core markers: filled bone ≥ ``separation_hu`` eroded by ``separation_mm``.
    thin_shell_correction : float
        0: no correction; 0.5: the outer layer of a sub-voxel shell is peeled where it is below
        the corrected edge level (see :func:`_edge_levels`).
    min_marker_mm3 : float
        Smaller markers are dropped (noise), mm³.
    compactness : float
        Priority added per voxel of distance from a marker in the flooding, HU (compact watershed).

    Returns
    -------
    labels : numpy.ndarray of int32
        0 background, 1..n one label per bone (not ordered).
    info : dict
        ``soft_tissue_hu`` and ``markers``.
    """
    spacing = voxel_spacing_mm(affine)
    hs = ndi.gaussian_filter(hu.astype(np.float32), smoothing_mm / spacing)
    candidate, enclosures = without_enclosures(apply_hysteresis_threshold(hs, low_hu, threshold_hu), affine)
    if enclosures:
        log.warning(
            "left out %d bright shell(s) enclosing the bones (%s cm³: a cast or splint?), not bone",
            len(enclosures),
            ", ".join(f"{v / 1000:.0f}" for v in enclosures),
        )
    if not candidate.any():
        return np.zeros(hu.shape, np.int32), {"soft_tissue_hu": None, "markers": 0}
    half, strict, soft = _edge_levels(hs, candidate, spacing, local_max_mm, local_max_axial_mm, thin_shell_correction)
    edge = candidate & (hs >= np.maximum(half, low_hu))
    del half
    solid = _seal_and_fill(edge, spacing, seal_mm)
    # joint gaps: narrow valleys between brighter bone (black top-hat), below the edge level
    tophat = ndi.grey_closing(hs, footprint=ball_footprint(gap_mm, spacing)) - hs
    valley = (tophat >= gap_hu) & (hs < strict) & solid
    gap = _open_to_outside(valley, solid)
    solid &= ~gap
    tophat[valley & ~gap] = 0.0
    del valley
    depth = ndi.distance_transform_edt(np.pad(solid, 1), sampling=spacing)[1:-1, 1:-1, 1:-1]
    # Two end plates facing each other across a joint thinner than the blur merge into one bright sheet with no
    # valley (no top-hat): a bone's interior is not such a sheet either (white top-hat over a box of half-width
    # local_max_mm; separable, half the ball's cost), so the markers of neighbouring bones do not join
    # through it.
    sheet = hs - ndi.grey_opening(hs, size=ball_footprint(local_max_mm, spacing).shape)
    interior = solid & (hs < interior_hu) & (sheet < gap_hu) & (depth > interior_depth_mm)
    del depth, sheet
    cores = fill_solid(solid & (hs >= separation_hu))
    cores = ndi.distance_transform_edt(cores, sampling=spacing) > separation_mm
    markers, n = _markers(cores | interior, min_marker_mm3 / voxel_volume_mm3(affine))
    del cores, interior
    # Compact flooding: bright cortex has no top-hat, so without a cost for distance one bone's front runs along a
    # neighbour's cortex (the carpals' facing cortices) before the neighbour's own front reaches it.
    labels = watershed(tophat, markers, mask=solid, compactness=compactness).astype(np.int32)
    del tophat, markers
    if thin_shell_correction > 0:
        bone = labels > 0
        outer = bone & ~ndi.binary_erosion(np.pad(bone, 1), ndi.generate_binary_structure(3, 1))[1:-1, 1:-1, 1:-1]
        labels[outer & (hs < strict)] = 0
    return labels, {"soft_tissue_hu": soft, "markers": n}


#: Placement of a bone's ends along the slice axis (:func:`place_axial_ends`): the in-plane radius over which an end
#: face is taken as flat (mm), the depth window inside an end whose median is the trabecular reference level (past
#: the plate's thickness and blur, and past a mask that overshoots by a few slices, mm), the voxels past the mask's
#: end that may hold the plate's blurred mass, and the steepest face (axial rise per in-plane mm) placed this way.
END_FACE_MM = 1.5
END_REFERENCE_MM = (4.0, 10.0)
END_BEYOND_VOXELS = 2
END_MAX_SLOPE = 1.0


def _face_height(mask: np.ndarray, window: tuple[int, int]) -> np.ndarray:
    """Per column, the index along k where the mask starts, as a median over the face window (a spur is not the face).

    Columns without the mask take the value of the nearest column with it, so that a rim column's face is as
    steep as the bone's face there, not as steep as the drop to the columns beside the bone.
    """
    present = mask.any(axis=2)
    first = np.argmax(mask, axis=2)
    nearest = ndi.distance_transform_edt(~present, return_distances=False, return_indices=True)
    return ndi.median_filter(first[tuple(nearest)], size=window, mode="nearest")


def _face_median(values: np.ndarray, window: tuple[int, int]) -> np.ndarray:
    """Median of each column's value and its neighbours' over ``window``, NaN (no value) left out.

    An end face is smooth over the window, so a column whose end stands out from its neighbours' is not the
    face: across a joint thinner than the blur, a neighbour's facing cortex adds to that column's plate mass.
    """
    ri, rj = window[0] // 2, window[1] // 2
    padded = np.pad(values, ((ri, ri), (rj, rj)), constant_values=np.nan)
    ni, nj = values.shape
    shifted = [padded[a : a + ni, b : b + nj] for a in range(window[0]) for b in range(window[1])]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN windows: no value there
        return np.nanmedian(np.stack(shifted), axis=0)


def _past_a_valley(values: np.ndarray, rise_hu: float) -> np.ndarray:
    """Profile positions (index 0 outermost) outward of a valley: a drop and then a rise of more than ``rise_hu``.

    Walking outward from the bone's inside, a fall below the highest value so far followed by a rise above
    the lowest value since is a joint space crossed into the neighbour: from there on the mass is the
    neighbour's, not this bone's plate.
    """
    past = np.zeros(values.shape, bool)
    highest = np.full(values.shape[:-1], -np.inf, np.float32)
    lowest = np.full(values.shape[:-1], np.inf, np.float32)
    dropped = np.zeros(values.shape[:-1], bool)
    crossed = np.zeros(values.shape[:-1], bool)
    for q in range(values.shape[-1] - 1, -1, -1):  # inward to outward
        v = values[..., q]
        crossed |= dropped & (v > lowest + rise_hu)
        highest = np.maximum(highest, v)
        dropped |= v < highest - rise_hu
        lowest = np.where(dropped, np.minimum(lowest, v), lowest)
        past[..., q] = crossed
    return past


def _end_limit(profile, own, others, reference, beyond, cortical_hu, soft_hu, iterations=3):
    """Where an end lies, from the axial HU profiles of its columns (voxels outward from the face voxel).

    The profile is modelled as a step from the trabecular level (inside) to the soft-tissue level (outside)
    at the end, plus an end plate whose mass is its HU above that step: the end is the plate's centroid plus
    half the thickness its mass has at the cortical level. Blur and partial volume move HU between voxels but
    keep this mass and its centroid (a blurred step adds none), so the end is found to a fraction of a slice.
    Starting from the plate's mass above the trabecular level alone, the step is placed at the current end
    estimate and the estimate is repeated ``iterations`` times.

    Parameters
    ----------
    profile : numpy.ndarray
        ``(ni, nj, beyond + depth + 1)`` face-averaged HU from ``beyond`` voxels past the face (index 0) inwards.
    own : numpy.ndarray of bool
        Same shape: the voxel is inside the bone's mask and inside the volume.
    others : numpy.ndarray of bool
        Same shape: the voxel belongs to another bone (or lies outside the volume); its mass is not this plate's.
    reference : slice
        Profile positions of the trabecular reference window (the zone before it holds the plate).
    beyond : int
        Profile index of the face voxel.
    cortical_hu, soft_hu : float
        The bone's cortical level (the density that turns the plate's mass into a thickness) and the soft-tissue
        level outside the bone, HU.
    iterations : int
        Refinements of the step position.

    Returns
    -------
    end : numpy.ndarray
        End position, voxels outward from the face voxel; NaN where no plate stands out of the noise.
    """
    trabecular = np.median(profile[..., reference], axis=2)
    inner = own[..., beyond:].all(axis=2)
    deviation = (profile[..., reference] - trabecular[..., None])[inner]
    sigma = float(1.4826 * np.median(np.abs(deviation))) if deviation.size else 0.0
    zone = slice(0, reference.start)
    values, counted = profile[..., zone], ~others[..., zone]
    counted &= ~_past_a_valley(values, 3.0 * max(sigma, 1.0))
    outward = (beyond - np.arange(zone.stop)).astype(np.float32)
    density = np.maximum(cortical_hu - trabecular, 1.0)
    # first estimate: the plate's mass above the trabecular level (one noise level removed)
    excess = np.clip(values - trabecular[..., None] - sigma, 0.0, None) * counted
    for _ in range(iterations + 1):
        mass = excess.sum(axis=2)
        centroid = (excess * outward).sum(axis=2) / np.where(mass > 0, mass, 1.0)
        end = centroid + 0.5 * mass / density
        inside = np.clip(end[..., None] - (outward - 0.5), 0.0, 1.0)
        step = soft_hu + (trabecular[..., None] - soft_hu) * inside
        excess = (values - step) * counted
    significant = mass >= 3.0 * max(sigma, 1.0) * np.sqrt(zone.stop)
    return np.where(inner & significant, end, np.nan)


def place_axial_ends(
    mask: np.ndarray,
    hu: np.ndarray,
    affine: np.ndarray,
    others: np.ndarray | None = None,
    *,
    smoothing_mm: float = 0.5,
    face_mm: float = END_FACE_MM,
    reference_mm: tuple[float, float] = END_REFERENCE_MM,
    beyond: int = END_BEYOND_VOXELS,
    max_slope: float = END_MAX_SLOPE,
    soft_hu: float | None = None,
) -> np.ndarray:
    """A bone mask with its ends along the slice axis cut at the end plate's centroid plus half its thickness.

    At 1–1.5 mm slices a 0.3–0.8 mm end plate fills part of one slice. Its
    partial-volume peak is the brightest voxel there, so an edge at half of the
    local maximum keeps that slice whatever its bone fraction, and a cartilage
    wedge or a neighbour's facing plate beyond it joins the bone too. Along each
    column the plate's mass (HU above a step from the trabecular level to soft
    tissue at the end, summed along the axis) and its centroid are kept by blur
    and partial volume: the end is placed at the centroid plus half the
    thickness that mass has at the bone's cortical density (sub-slice; see
    :func:`_end_limit`), and a voxel is kept when its centre lies inside. Mass
    past a valley (a joint space crossed into the neighbour) or in another
    bone does not count, nor does a voxel beyond the face that touches another
    bone (its facing cortex, given to this bone across a joint thinner than
    the blur). Columns are averaged over ``face_mm`` in-plane (the
    face is flat at that scale, the noise falls about fivefold), each column's
    end is the median of the placed ends within ``face_mm`` (a neighbour's
    cortex across a joint thinner than the blur adds mass to a few columns
    only), and only faces within ``atan(max_slope)`` of the slices are placed;
    steeper ones are side walls, placed by the in-plane edge, except that
    next to a placed face nothing of them lies beyond that face's end.

    Parameters
    ----------
    mask : numpy.ndarray of bool
        The bone, ``[i, j, k]``.
    hu : numpy.ndarray
        CT volume, HU.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm) affine (its voxel sizes are used).
    others : numpy.ndarray of bool, optional
        Voxels of the other bones.
    smoothing_mm : float
        Gaussian σ before the profiles are taken, mm.
    face_mm : float
        In-plane averaging radius of the profiles, mm.
    reference_mm : tuple of float
        Depth window inside the face whose median HU is the trabecular reference level, mm.
    beyond : int
        Voxels past the face that may hold the plate's blurred mass.
    max_slope : float
        Steepest face (axial rise per in-plane mm) that is placed.
    soft_hu : float, optional
        Soft-tissue level outside the bone, HU (default: measured 3–5 mm outside the bones in ``hu``).

    Returns
    -------
    numpy.ndarray of bool
        The mask with the voxels beyond each end removed (never added).
    """
    if not mask.any():
        return mask
    spacing = voxel_spacing_mm(affine)
    reference = [int(np.ceil(d / spacing[2])) for d in reference_mm]  # voxels inside the face
    box = list(bounding_box(mask, margin=0))
    box[2] = slice(max(box[2].start - beyond - 1, 0), min(box[2].stop + beyond + 1, mask.shape[2]))
    box = tuple(box)
    own_all = mask[box]
    other_all = others[box] if others is not None else np.zeros_like(own_all)
    hs = ndi.gaussian_filter(hu[box].astype(np.float32), smoothing_mm / spacing)
    cortical = float(np.percentile(hs[own_all], 99))
    if soft_hu is None:
        soft_hu = _soft_tissue_hu(ndi.gaussian_filter(hu.astype(np.float32), smoothing_mm / spacing), mask, spacing)
    radius = np.maximum(np.round(face_mm / spacing[:2]).astype(int), 1)
    window = (2 * radius[0] + 1, 2 * radius[1] + 1)
    touching_other = own_all & ndi.binary_dilation(other_all, np.ones((3, 3, 3), bool))
    keep = own_all.copy()
    nk = own_all.shape[2]
    offsets = np.arange(-beyond, reference[1] + 1)
    for flip in (False, True):
        axis_view = (lambda a: a[:, :, ::-1]) if flip else (lambda a: a)
        own, hs_view = axis_view(own_all), axis_view(hs)
        face = _face_height(own, window)
        # beyond the face, a voxel touching another bone is that bone's facing cortex (the joint thinner than the blur)
        other = axis_view(other_all) | (axis_view(touching_other) & (np.arange(nk) < face[..., None]))
        # average over the face's columns only (the bone's, not soft tissue beside it), without other bones' voxels
        weight = own.any(axis=2)[..., None] & ~other
        total = ndi.uniform_filter(
            np.where(weight, hs_view, 0.0).astype(np.float32), size=(*window, 1), mode="constant"
        )
        count = ndi.uniform_filter(weight.astype(np.float32), size=(*window, 1), mode="constant")
        averaged = np.where(count > 0, total / np.maximum(count, 1e-6), 0.0)
        rise_i, rise_j = np.gradient(face * spacing[2], spacing[0], spacing[1])
        index = face[..., None] + offsets
        inside_volume = (index >= 0) & (index < nk)
        index = np.clip(index, 0, nk - 1)
        end = _end_limit(
            np.take_along_axis(averaged, index, axis=2),
            np.take_along_axis(own, index, axis=2) & inside_volume,
            np.take_along_axis(other, index, axis=2) | ~inside_volume,
            slice(beyond + reference[0], None),
            beyond,
            cortical,
            soft_hu,
        )
        placed = (np.hypot(rise_i, rise_j) <= max_slope) & np.isfinite(end)
        # voxel k's centre lies beyond the end when (face - k) > end
        # A steep side wall is placed by the in-plane edge, but next to a placed face nothing of it lies beyond that
        # face's end.
        limit = np.nan_to_num(_face_median(np.where(placed, face - end, np.nan), window), nan=-1.0)
        beyond_end = np.arange(nk)[None, None, :] < limit[..., None] - 1e-6
        keep &= ~axis_view(beyond_end & own)
    out = mask.copy()
    out[box] = keep
    return out


def mask_points_mm(mask: np.ndarray, affine: np.ndarray) -> np.ndarray:
    """Patient positions (LPS mm, ``(n, 3)``) of a mask's voxel centres (found within its bounding box)."""
    if not mask.any():
        return np.zeros((0, 3))
    box = bounding_box(mask, margin=0)
    start = np.array([b.start for b in box], float)
    affine = np.asarray(affine, float)
    return (np.argwhere(mask[box]) + start) @ affine[:3, :3].T + affine[:3, 3]


def principal_axis(mask: np.ndarray, affine: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Centroid (LPS mm) and unit long axis (first principal direction) of a mask's voxel centres."""
    points = mask_points_mm(mask, affine)
    centroid = points.mean(axis=0)
    _, vectors = np.linalg.eigh(np.cov((points - centroid).T))
    axis = vectors[:, -1]
    return centroid, axis / np.linalg.norm(axis)


def mask_length_mm(mask: np.ndarray, affine: np.ndarray, axis: np.ndarray | None = None) -> float:
    """Extent (mm) of a mask's voxel centres along ``axis`` (default: its own principal axis)."""
    if not mask.any():
        return 0.0
    points = mask_points_mm(mask, affine)
    if axis is None:
        centroid = points.mean(axis=0)
        axis = np.linalg.eigh(np.cov((points - centroid).T))[1][:, -1]
    s = points @ (np.asarray(axis, float) / np.linalg.norm(axis))
    return float(s.max() - s.min())


def _end_area_mm2(mask, affine, axis, origin, s_lo, s_hi, end_fraction=0.15):
    """Largest cross-section area (mm²) of a mask within ``end_fraction`` of [s_lo, s_hi] from each end."""
    s = (mask_points_mm(mask, affine) - origin) @ axis
    bin_mm = float(voxel_spacing_mm(affine).max())
    voxel_mm3 = voxel_volume_mm3(affine)
    band = end_fraction * (s_hi - s_lo)
    areas = []
    for lo, hi in ((s.min(), s.min() + band), (s.max() - band, s.max())):
        inside = s[(s >= lo) & (s <= hi)]
        counts = np.bincount(((inside - lo) / bin_mm).astype(int)) if inside.size else np.zeros(1)
        areas.append(float(counts.max() * voxel_mm3 / bin_mm))
    return areas


def long_bones_of(labels: np.ndarray, affine: np.ndarray, min_elongation: float = 3.0) -> list[tuple[float, int]]:
    """The long bones among labelled bones, as (length mm, label), longest first.

    A long bone has at least 1 % of the bones' volume and an elongation (:func:`elongation`) of at least
    ``min_elongation``, or is at least half as long as the longest such bone: on a scan of the distal forearm
    only, the radius' wide metaphysis leaves its piece less elongated than the ulna's, though as long.

    Examples
    --------
    >>> labels = np.zeros((30, 30, 40), np.int32)
    >>> labels[2:6, 2:6, 2:38] = 1      # a slender shaft
    >>> labels[10:28, 10:28, 2:34] = 2  # as long, but wide
    >>> labels[10:14, 2:6, 2:6] = 3     # a small bone
    >>> [label for _, label in long_bones_of(labels, np.eye(4))]
    [1, 2]
    """
    spacing = voxel_spacing_mm(affine)
    ids, sizes = np.unique(labels[labels > 0], return_counts=True)
    big = [int(label) for label, size in zip(ids, sizes) if size >= 0.01 * sizes.sum()]
    length = {label: mask_length_mm(labels == label, affine) for label in big}
    elongated = [label for label in big if elongation(labels == label, spacing) >= min_elongation]
    if not elongated:
        return []
    longest = max(length[label] for label in elongated)
    return sorted(
        ((length[label], label) for label in big if label in elongated or length[label] >= 0.5 * longest), reverse=True
    )


#: Share of a bone's length at each end over which it and its neighbour are averaged (:func:`neighbour_at_ends`).
END_BAND_FRACTION = 0.2
#: Least neighbour volume in an end band for a centroid there, mm³ (a few stray voxels say nothing).
MIN_BAND_VOLUME_MM3 = 200.0


def neighbour_at_ends(
    labels: np.ndarray,
    target: int,
    affine: np.ndarray,
    min_elongation: float = 3.0,
    band_fraction: float = END_BAND_FRACTION,
) -> dict | None:
    """Where the nearest other long bone lies at each end of the target bone: the ulna beside the radius.

    At the wrist the ulnar head sits in the radius' ulnar notch whatever the forearm's pronation and side, so
    the direction from the ulna to the radius there is the radius' lateral direction, also on a scan that shows
    only the distal forearm (where the shaft's bow is not seen).

    Parameters
    ----------
    labels : numpy.ndarray of int
        Every bone found (0 background), ``[i, j, k]``.
    target : int
        The selected bone's label.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm) affine.
    min_elongation : float
        A neighbour must be a long bone (:func:`elongation` at least this).
    band_fraction : float
        Share of the target's length at each end that is averaged.

    Returns
    -------
    dict or None
        ``axis`` (the target's principal axis, LPS) and ``ends``: for its low and high end along that axis,
        ``target_centroid_mm`` and ``neighbour_centroid_mm`` (LPS mm; None where the neighbour has less than
        :data:`MIN_BAND_VOLUME_MM3` in that band); None without another long bone of at least 1 % of the
        bones' volume.

    Examples
    --------
    >>> labels = np.zeros((20, 12, 60), np.int32)
    >>> labels[3:7, 4:8, 5:55] = 1
    >>> labels[12:16, 4:8, 5:50] = 2
    >>> ends = neighbour_at_ends(labels, 1, np.diag([2.0, 2.0, 2.0, 1.0]))["ends"]
    >>> [round(e["neighbour_centroid_mm"][0] - e["target_centroid_mm"][0], 1) for e in ends]
    [18.0, 18.0]
    """
    affine = np.asarray(affine, float)
    candidates = [label for _, label in long_bones_of(labels, affine, min_elongation) if label != target]
    if not candidates:
        return None
    centroid, axis = principal_axis(labels == target, affine)
    # the bone beside it, as a forearm pairs them (:func:`_forearm_pairs`): with both forearms in view the
    # longest other bone may be the other arm's ulna
    neighbour = _nearest(target, candidates, {**_centroids(labels, affine, candidates), target: centroid})
    own = mask_points_mm(labels == target, affine)
    other = mask_points_mm(labels == neighbour, affine)
    s_own, s_other = (own - centroid) @ axis, (other - centroid) @ axis
    band = band_fraction * float(s_own.max() - s_own.min())
    voxel_mm3 = voxel_volume_mm3(affine)
    ends = []
    for lo, hi in ((s_own.min(), s_own.min() + band), (s_own.max() - band, s_own.max())):
        near = (s_other >= lo) & (s_other <= hi)
        ends.append(
            {
                "target_centroid_mm": own[(s_own >= lo) & (s_own <= hi)].mean(axis=0).tolist(),
                "neighbour_centroid_mm": other[near].mean(axis=0).tolist()
                if near.sum() * voxel_mm3 >= MIN_BAND_VOLUME_MM3
                else None,
            }
        )
    return {"axis": axis.tolist(), "ends": ends}


def _describe(candidates, labels, affine):
    voxel_mm3 = voxel_volume_mm3(affine)
    parts = []
    for label in candidates:
        centroid, _ = principal_axis(labels == label, affine)
        volume_cm3 = (labels == label).sum() * voxel_mm3 / 1000.0
        parts.append(f"[{centroid[0]:.1f}, {centroid[1]:.1f}, {centroid[2]:.1f}] ({volume_cm3:.0f} cm³)")
    return "; ".join(parts)


#: Smallest separate bone counted beyond an end when :func:`select_by_anatomy` looks for the carpals, mm³
MIN_SMALL_BONE_MM3 = 100.0
#: A single bone beyond an end counts as a carpal only below this share of the smaller forearm bone's volume
SINGLE_CARPAL_FRACTION = 0.2


def _cut_at_end(mask: np.ndarray, affine: np.ndarray, toward: np.ndarray, end_fraction: float = 0.1) -> bool:
    """True when a bone reaches a face of the volume within ``end_fraction`` of its length from its end ``toward``.

    Along the bone's own principal axis: the pair's axis of two short side-by-side pieces tilts towards the
    line between them.
    """
    border = np.zeros(mask.shape, bool)
    border[[0, -1], :, :] = border[:, [0, -1], :] = border[:, :, [0, -1]] = True
    centroid, axis = principal_axis(mask, affine)
    axis = axis if axis @ toward >= 0 else -axis
    s = (mask_points_mm(mask, affine) - centroid) @ axis
    s_cut = (mask_points_mm(mask & border, affine) - centroid) @ axis
    return bool(np.any(s_cut >= s.max() - end_fraction * (s.max() - s.min())))


#: The forearm's two bones outweigh any other pair of long bones side by side: a pair with less than this fraction
#: of the heaviest pair's volume (neighbouring metacarpals on a wrist CT) is not a forearm. Both forearms in view
#: weigh alike.
FOREARM_MIN_VOLUME_FRACTION = 0.5


def _forearm_pairs(
    long_bones: list[tuple[float, int]], labels: np.ndarray, affine: np.ndarray
) -> list[tuple[int, int]]:
    """Long bones that lie side by side, each the other's nearest (by centroid): one pair per forearm in view.

    A piece of humerus or a second limb's bones pair with neither; both forearms in view give two pairs;
    metacarpals side by side are a pair too light to be a forearm (:data:`FOREARM_MIN_VOLUME_FRACTION`).
    Pairs are ordered by their bones' length; without any mutual pair, the two longest bones.
    """
    labels_of = [label for _, label in long_bones]
    centroids = _centroids(labels, affine, labels_of)
    voxels = np.bincount(labels.ravel(), minlength=max(labels_of) + 1)
    pairs = []
    for label in labels_of:
        partner = _nearest(label, labels_of, centroids)
        if _nearest(partner, labels_of, centroids) == label and (partner, label) not in pairs:
            pairs.append((label, partner))
    if pairs:
        heaviest = max(voxels[a] + voxels[b] for a, b in pairs)
        return [(a, b) for a, b in pairs if voxels[a] + voxels[b] >= FOREARM_MIN_VOLUME_FRACTION * heaviest]
    return [(labels_of[0], labels_of[1])]


def _centroids(labels: np.ndarray, affine: np.ndarray, ids: list[int]) -> dict[int, np.ndarray]:
    """Centroid (mm) of each labelled bone in ``ids``."""
    return {label: principal_axis(labels == label, affine)[0] for label in ids}


def _nearest(label: int, others: list[int], centroids: dict[int, np.ndarray]) -> int:
    """The bone of ``others`` (``label`` itself aside) whose centroid is nearest ``label``'s."""
    return min((x for x in others if x != label), key=lambda x: float(np.linalg.norm(centroids[x] - centroids[label])))


def _radius_of_pair(a: int, b: int, labels: np.ndarray, affine: np.ndarray, distal_end: str) -> tuple[int | None, dict]:
    """The radius of one forearm's two long bones by :func:`select_by_anatomy`'s rule, or None with the reason."""
    ids = np.unique(labels[labels > 0])
    pair = (labels == a) | (labels == b)
    origin, axis = principal_axis(pair, affine)
    s_pair = (mask_points_mm(pair, affine) - origin) @ axis
    s_lo, s_hi = float(s_pair.min()), float(s_pair.max())
    area = {lab: _end_area_mm2(labels == lab, affine, axis, origin, s_lo, s_hi) for lab in (a, b)}
    # Which end is the wrist: the configured slice end, or the end with more separate bones beyond it (the
    # carpals). Counted, not weighed: an elbow in the field of view puts one humerus, larger than all the
    # carpals together, beyond the other end.
    voxel_mm3 = voxel_volume_mm3(affine)
    beyond = {0: [], 1: []}  # volumes (mm³) of the separate bones beyond each end
    for label in ids:
        volume_mm3 = (labels == label).sum() * voxel_mm3
        if label in (a, b) or volume_mm3 < MIN_SMALL_BONE_MM3:
            continue
        centroid, _ = principal_axis(labels == label, affine)
        s = float((centroid - origin) @ axis)
        if s < s_lo + 0.1 * (s_hi - s_lo):
            beyond[0].append(volume_mm3)
        elif s > s_hi - 0.1 * (s_hi - s_lo):
            beyond[1].append(volume_mm3)
    more = 1 if len(beyond[1]) > len(beyond[0]) else 0
    # one bone beyond an end is a carpal only if small beside the forearm bones: a humerus is not
    smaller_bone_mm3 = min((labels == lab).sum() for lab in (a, b)) * voxel_mm3
    carpal_like = len(beyond[more]) >= 2 or (
        len(beyond[more]) == 1 and beyond[more][0] <= SINGLE_CARPAL_FRACTION * smaller_bone_mm3
    )
    slice_dir = affine[:3, 2] / np.linalg.norm(affine[:3, 2])
    if distal_end in ("first_slice", "last_slice"):
        high_is_last = float(axis @ slice_dir) > 0
        wrist = 1 if (distal_end == "last_slice") == high_is_last else 0
        how = f"distal_end {distal_end}"
    elif len(beyond[0]) != len(beyond[1]) and carpal_like:
        wrist = more
        how = f"more separate bones (carpals) beyond that end ({len(beyond[more])} against {len(beyond[1 - more])})"
    else:
        wrist = None
        how = (
            f"{len(beyond[0])} and {len(beyond[1])} separate bones beyond the two ends: no end is clearly the "
            "wrist, and distal_end is auto"
        )
    record = {
        "rule": "wider at the wrist",
        "wrist_from": how,
        "end_areas_mm2": {str(lab): [round(x, 1) for x in area[lab]] for lab in (a, b)},
    }
    if wrist is None:
        return None, record
    elbow = 1 - wrist
    radius, ulna = (a, b) if area[a][wrist] >= area[b][wrist] else (b, a)
    wider_at_wrist = area[radius][wrist] >= 1.2 * area[ulna][wrist]
    ulna_wider_at_elbow = area[ulna][elbow] >= area[radius][elbow]
    # a wrist CT: both bones run out of the volume before the elbow, whose widths then say nothing
    toward_elbow = axis if elbow == 1 else -axis
    elbow_outside = all(_cut_at_end(labels == lab, affine, toward_elbow) for lab in (a, b))
    if wider_at_wrist and (ulna_wider_at_elbow or elbow_outside):
        record["elbow"] = "outside the volume (both bones cut there)" if elbow_outside else "in the volume"
        return radius, record
    record["wrist_from"] = "the bone wider at the wrist is not also narrower at the elbow"
    return None, record


def select_by_anatomy(
    labels: np.ndarray, affine: np.ndarray, min_elongation: float = 3.0, distal_end: str = "auto"
) -> tuple[int, dict]:
    """The radius among the bones found, by anatomy rather than size.

    The forearm is two long bones (:func:`long_bones_of`) side by side (:func:`_forearm_pairs`); of the two,
    the radius is the one wider at the wrist, the ulna the one wider at the elbow. The wrist is the
    ``distal_end`` slice end when it is given, else the end with more separate bones (the carpals: at
    least two, or one small beside the forearm bones) beyond it. When both bones run out of the volume at
    the elbow end (a wrist CT), the wrist alone decides. With a single long bone, that is the one.

    Raises
    ------
    SegmentationError
        No long bone; both forearms in view (the message lists each one's radius); or the rule cannot
        decide (the message lists the candidates' centroids in patient LPS mm, to paste into ``seed_mm``).
    """
    affine = np.asarray(affine, float)
    long_bones = long_bones_of(labels, affine, min_elongation)
    if not long_bones:
        raise SegmentationError(
            f"config key segmentation.select: no long bone found (no region with elongation ≥ {min_elongation}); "
            "give segmentation.seed_mm (a point inside the bone)"
        )
    if len(long_bones) == 1:
        return long_bones[0][1], {"rule": "only long bone"}
    pairs = _forearm_pairs(long_bones, labels, affine)
    found = [_radius_of_pair(a, b, labels, affine, distal_end) for a, b in pairs]
    if len(pairs) > 1:
        candidates = []
        for (radius, _), pair in zip(found, pairs):
            candidates += [radius] if radius is not None else list(pair)
        raise SegmentationError(
            f"config key segmentation.select: auto found {len(pairs)} forearms (pairs of long bones side by side); "
            f"their radius candidates' centroids in patient LPS mm: {_describe(candidates, labels, affine)}; "
            "set the dataset's seed_mm to the radius to model"
        )
    (radius, record), (a, b) = found[0], pairs[0]
    if radius is not None:
        return radius, record
    raise SegmentationError(
        f"config key segmentation.select: auto cannot tell the radius from the other long bone "
        f"({record['wrist_from']}); candidates' centroids in patient LPS mm: {_describe([a, b], labels, affine)}; "
        "set the dataset's seed_mm to the radius's"
    )


def _select_label(labels, affine, settings) -> tuple[int, dict]:
    seed, key = resolve_seed(settings)
    if seed is None:
        if settings.get("select") == "seed":
            raise SegmentationError(
                "config key segmentation.seed_mm: required when segmentation.select is 'seed' "
                "(or give seed_ras_mm or seed_file)"
            )
        return select_by_anatomy(labels, affine, settings["min_elongation"], settings.get("distal_end", "auto"))
    ijk = np.rint(mm_to_voxel(seed, affine)).astype(int)
    label = int(labels[tuple(ijk)]) or _enclosing_label(labels, ijk, affine)
    if label == 0:
        raise SegmentationError(
            f"config key {key}: point {[round(float(x), 2) for x in seed]} mm (LPS) is not inside any bone "
            f"({settings['_seed_hu']:.0f} HU there: soft tissue or air)"
        )
    return label, {"rule": "seed", "seed_lps_mm": [float(x) for x in seed], "seed_key": key}


def _enclosing_label(labels: np.ndarray, ijk: np.ndarray, affine: np.ndarray, reach_mm: float = 20.0) -> int:
    """The bone whose filled mask contains voxel ``ijk`` (a seed in a canal or gap the filling closes), else 0."""
    reach = np.ceil(reach_mm / voxel_spacing_mm(affine)).astype(int)
    box = tuple(slice(max(c - r, 0), min(c + r + 1, n)) for c, r, n in zip(ijk, reach, labels.shape))
    local = labels[box]
    at = tuple(c - b.start for c, b in zip(ijk, box))
    for label in np.unique(local[local > 0]):
        if fill_solid(local == label)[at]:
            return int(label)
    return 0


def threshold_labels(hu, affine, *, threshold_hu, separation_hu=900.0, separation_mm=1.5) -> np.ndarray:
    """The issue-3 method (``method: threshold``): bones above ``threshold_hu``, filled, split by a watershed on −HU."""
    solid = fill_solid(hu >= threshold_hu)
    return separate_bones(hu, solid, voxel_spacing_mm(affine), separation_hu, separation_mm)


WHOLE_BONE_KEYS = (
    "low_hu",
    "smoothing_mm",
    "local_max_mm",
    "local_max_axial_mm",
    "seal_mm",
    "gap_mm",
    "gap_hu",
    "interior_hu",
    "interior_depth_mm",
    "separation_hu",
    "separation_mm",
    "thin_shell_correction",
)


def find_bones(hu: np.ndarray, affine: np.ndarray, s: dict) -> tuple[np.ndarray, int, dict, tuple]:
    """Every bone of the volume as labels (``s`` is a full settings dict); also the count, info and work box."""
    affine = np.asarray(affine, float)
    threshold_hu = s["threshold_hu"]
    bone = hu >= threshold_hu
    if s.get("roi_mm") is not None:
        bone &= roi_box_mask(hu.shape, affine, s["roi_mm"])
    if not bone.any():
        where = " inside segmentation.roi_mm" if s.get("roi_mm") is not None else ""
        raise SegmentationError(
            f"config key segmentation.threshold_hu: no voxel ≥ {threshold_hu} HU{where} "
            f"(volume range {float(hu.min()):.0f}..{float(hu.max()):.0f} HU)"
        )
    # Work in the bounding box of the bone (plus the reach of the filters): a full-field CT is mostly air.
    margin = s["closing_iterations"] + 2
    if s["method"] == "whole_bone":
        margin += int(np.ceil(max(s["local_max_mm"], 5.0) / voxel_spacing_mm(affine).min()))
    box = bounding_box(bone, margin=margin)
    offset = np.eye(4)
    offset[:3, 3] = [b.start for b in box]
    sub = hu[box]
    if s["method"] == "whole_bone":
        sub_labels, info = whole_bone_labels(
            sub, affine, threshold_hu=threshold_hu, **{k: s[k] for k in WHOLE_BONE_KEYS}
        )
    else:
        sub_labels = threshold_labels(
            sub, affine, threshold_hu=threshold_hu, separation_hu=s["separation_hu"], separation_mm=s["separation_mm"]
        )
        info = {}
    if s.get("roi_mm") is not None:
        sub_labels[~roi_box_mask(sub.shape, affine @ offset, s["roi_mm"])] = 0
    labels = np.zeros(hu.shape, np.int32)
    labels[box] = sub_labels
    n = int(len(np.unique(sub_labels[sub_labels > 0])))
    if n == 0:
        raise SegmentationError(f"config key segmentation.threshold_hu: no bone found at {threshold_hu} HU")
    return labels, n, info, box


def segment_bone(hu: np.ndarray, affine: np.ndarray, settings: dict | None = None, **overrides) -> Segmentation:
    """Segment the target bone as a solid mask.

    Parameters
    ----------
    hu : numpy.ndarray
        CT volume ``[i, j, k]`` in HU.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm) affine.
    settings : dict, optional
        The ``segmentation`` block (schema defaults filled; see
        ``config/schemas/segmentation.schema.yaml``); keyword ``overrides``
        replace its keys (e.g. ``threshold_hu=400, seed_mm=[...]``). Keys:
        ``method`` (``whole_bone`` | ``threshold``), ``threshold_hu``, the
        whole-bone levels (:data:`WHOLE_BONE_KEYS`), ``select``, a seed
        (``seed_mm`` LPS, ``seed_ras_mm`` RAS or ``seed_file`` .mrk.json),
        ``roi_mm``, ``min_elongation``, ``distal_end``, ``closing_iterations``, ``opening_iterations``.

    Raises
    ------
    SegmentationError
        Nothing above the threshold, no long bone, a seed outside the volume
        or in soft tissue/air, or an undecidable ``select: auto``.
    """
    s = {**DEFAULT_SETTINGS, **(settings or {}), **overrides}
    affine = np.asarray(affine, float)
    seed, key = resolve_seed(s)
    if seed is not None:
        ijk = np.rint(mm_to_voxel(seed, affine))
        if np.any(ijk < 0) or np.any(ijk >= hu.shape):
            raise SegmentationError(
                f"config key {key}: point {[round(float(x), 2) for x in seed]} mm (LPS) is outside the CT volume"
            )
        s["_seed_hu"] = float(hu[tuple(ijk.astype(int))])
    labels, n, info, box = find_bones(hu, affine, s)
    target, selection = _select_label(labels, affine, s)
    selection.update(info)
    mask = np.zeros(hu.shape, bool)
    mask[box] = target_mask(hu[box], affine, labels[box], target, s, info.get("soft_tissue_hu"))
    if not mask.any():
        raise SegmentationError(
            "config key segmentation.opening_iterations: the opening removed the whole bone; lower it"
        )
    touches = touches_volume_edge(mask)
    if touches:
        log.warning("the segmented bone touches the edge of the CT volume: the model is cut there")
    return Segmentation(mask=mask, n_bones=n, touches_edge=touches, labels=labels, target=target, selection=selection)


def target_mask(
    hu: np.ndarray, affine: np.ndarray, labels: np.ndarray, target: int, s: dict, soft_hu: float | None = None
) -> np.ndarray:
    """The selected bone's final mask: topology clean-up, then (``whole_bone``) its ends placed along the slice axis.

    ``s`` is a full settings dict, ``soft_hu`` the soft-tissue level the whole-bone step measured; see
    :func:`clean_topology` and :func:`place_axial_ends`.
    """
    mask = clean_topology(labels == target, s["closing_iterations"], s["opening_iterations"])
    if s["method"] != "whole_bone" or not mask.any():
        return mask
    others = (labels > 0) & (labels != target)
    placed = place_axial_ends(mask, hu, affine, others, smoothing_mm=s["smoothing_mm"], soft_hu=soft_hu)
    # what the cut left hanging (a rim voxel beside a removed one) is not kept: the largest piece, filled
    return clean_topology(placed, 0, 0)


def touches_volume_edge(mask: np.ndarray) -> bool:
    """True when a mask has a voxel on a face of its volume."""
    return bool(mask[[0, -1], :, :].any() or mask[:, [0, -1], :].any() or mask[:, :, [0, -1]].any())


DEFAULT_SETTINGS = {
    "method": "whole_bone",
    "threshold_hu": 600.0,
    "low_hu": 150.0,
    "smoothing_mm": 0.5,
    "local_max_mm": 2.5,
    "local_max_axial_mm": 1.5,
    "seal_mm": 1.6,
    "gap_mm": 1.5,
    "gap_hu": 200.0,
    "interior_hu": 450.0,
    "interior_depth_mm": 2.0,
    "thin_shell_correction": 0.5,
    "select": "auto",
    "seed_mm": None,
    "seed_ras_mm": None,
    "seed_file": None,
    "roi_mm": None,
    "separation_hu": 900.0,
    "separation_mm": 1.5,
    "min_elongation": 3.0,
    "closing_iterations": 1,
    "opening_iterations": 1,
    "distal_end": "auto",
    "stability_delta_hu": 100.0,
}


def stability_check(hu, affine, settings: dict, seg: Segmentation) -> dict:
    """Re-segment at neighbouring settings and compare the bone's length and volume.

    A bone that merges with a neighbour (the carpals through the radiocarpal
    joint) at one setting and not at the next is the signature of an unstable
    choice: the length or volume jumps. The references are the same method at
    ``threshold_hu + stability_delta_hu`` and, for ``method: threshold``, the
    whole-bone method (which does not depend on a cortical threshold). In each,
    the bone is the one that overlaps the selected mask most.

    Returns
    -------
    dict
        ``length_mm``, ``volume_mm3``, ``references`` (one entry per reference:
        ``setting``, ``length_mm``, ``volume_mm3``) and ``jump`` (a reference's
        length differs by > 5 mm or its volume by > 10 %).
    """
    delta = float(settings.get("stability_delta_hu") or 0.0)
    voxel_mm3 = voxel_volume_mm3(affine)
    length = mask_length_mm(seg.mask, affine)
    volume = float(np.count_nonzero(seg.mask) * voxel_mm3)
    result = {"length_mm": round(length, 2), "volume_mm3": round(volume, 1), "references": [], "jump": False}
    if delta <= 0:
        return result
    references = [
        (f"threshold_hu {settings['threshold_hu'] + delta:g}", {"threshold_hu": settings["threshold_hu"] + delta})
    ]
    if settings["method"] == "threshold":
        references.append(("method whole_bone", {"method": "whole_bone"}))
    # the reference bone overlaps this one: work in its box (grown by 15 mm), not the whole scan
    box = bounding_box(seg.mask, margin=int(np.ceil(15.0 / voxel_spacing_mm(affine).min())))
    offset = np.eye(4)
    offset[:3, 3] = [b.start for b in box]
    hu, mask, affine = hu[box], seg.mask[box], np.asarray(affine, float) @ offset
    for name, change in references:
        entry = {"setting": name}
        try:
            other, _, other_info, _ = find_bones(hu, affine, {**settings, **change})
        except SegmentationError as err:
            entry["error"] = str(err)
            result["references"].append(entry)
            result["jump"] = True
            continue
        overlap = np.bincount(other[mask], minlength=int(other.max()) + 1)
        overlap[0] = 0
        neighbour = target_mask(
            hu, affine, other, int(np.argmax(overlap)), {**settings, **change}, other_info.get("soft_tissue_hu")
        )
        n_length, n_volume = mask_length_mm(neighbour, affine), float(np.count_nonzero(neighbour) * voxel_mm3)
        entry.update(length_mm=round(n_length, 2), volume_mm3=round(n_volume, 1))
        result["references"].append(entry)
        if abs(n_length - length) > 5.0 or abs(n_volume / max(volume, 1e-9) - 1.0) > 0.10:
            result["jump"] = True
    return result


def dice(a: np.ndarray, b: np.ndarray) -> float:
    """Dice coefficient 2|A∩B| / (|A| + |B|) of two boolean masks."""
    a, b = np.asarray(a, bool), np.asarray(b, bool)
    total = np.count_nonzero(a) + np.count_nonzero(b)
    if not total:
        return 1.0
    # the overlap within the first mask's box: on a 512² × 300 CT a whole-volume `a & b` of two masks stored
    # in different orders (NRRD truth, C-order mask) took seconds
    box = bounding_box(a, margin=0) if a.any() else (slice(0, 0),) * a.ndim
    return float(2.0 * np.count_nonzero(a[box] & b[box]) / total)


def segmentation_report(seg: Segmentation, affine: np.ndarray, settings: dict, truth: np.ndarray | None) -> dict:
    """Summary of a segmentation for ``report.json``.

    Returns voxel count, volume (mm³), length along the mask's principal axis
    (mm), the settings used, the number of bones, the edge flag, how the bone
    was chosen and, when a ground-truth mask is given, Dice, the relative
    volume error (segmented / true − 1) and the length error (mm).
    """
    voxel_mm3 = voxel_volume_mm3(affine)
    voxels = int(np.count_nonzero(seg.mask))
    report = {
        "voxels": voxels,
        "volume_mm3": voxels * voxel_mm3,
        "length_mm": mask_length_mm(seg.mask, affine),
        "n_bones_found": seg.n_bones,
        "touches_volume_edge": seg.touches_edge,
        "selection": seg.selection,
        "settings": {k: v for k, v in settings.items() if not k.startswith("_") and k != "seed_file"},
        "neighbour_long_bone": neighbour_at_ends(seg.labels, seg.target, affine, settings["min_elongation"])
        if seg.labels is not None
        else None,
    }
    if truth is not None:
        truth = np.asarray(truth, bool)
        true_voxels = int(np.count_nonzero(truth))
        report["dice"] = dice(seg.mask, truth)
        report["volume_error"] = voxels / true_voxels - 1.0 if true_voxels else None
        if true_voxels:
            _, axis = principal_axis(truth, affine)
            report["length_error_mm"] = mask_length_mm(seg.mask, affine, axis) - mask_length_mm(truth, affine, axis)
    return report


def run_segmentation(
    volume: str | Path,
    mask_out: str | Path,
    report_out: str | Path,
    settings: dict,
    truth: str | Path | None = None,
    user_mask: str | Path | None = None,
    user_label: int | None = None,
    mask_key: str = "mask",
) -> dict:
    """Stage entry point: segment ``volume`` (NRRD), or take the user's label map, and write the mask and report.

    Parameters
    ----------
    volume : path
        HU volume written by the CT stage.
    mask_out, report_out : path
        ``radius_mask.nrrd`` (uint8 0/1, same affine) and ``report.json``.
    settings : dict
        The ``segmentation`` block with dataset overrides applied.
    truth : path, optional
        Ground-truth label volume (1 = radius) for Dice, volume and length error.
    user_mask : path, optional
        A label map (NIfTI or NRRD: 3D Slicer, TotalSegmentator, Mimics) on the CT's grid; label
        ``user_label`` of it replaces the segmentation.
    mask_key : str
        Config key of ``user_mask`` for error messages (``datasets.<name>.mask``).
    """
    from pipeline.ct.volume_io import label_mask, read_label_volume
    from pipeline.mesh.segmentation_qc import end_checks, metal_check

    hu, affine = read_volume(volume)
    s = {**DEFAULT_SETTINGS, **settings}
    if user_mask:
        # every label is kept: the map's other bones (the ulna of a TotalSegmentator map) count as neighbours
        labels = read_label_volume(user_mask, hu.shape, affine, key=mask_key).astype(np.int32)
        mask = label_mask(labels, user_label, Path(user_mask).name, key=mask_key)
        seg = Segmentation(
            mask=mask,
            n_bones=int(np.unique(labels[labels > 0]).size),
            touches_edge=touches_volume_edge(mask),
            labels=labels,
            target=int(user_label),
            selection={"rule": "user label map", "label": int(user_label)},
        )
        if seg.touches_edge:
            log.warning("the given mask touches the edge of the CT volume: the model is cut there")
        stability = None
    else:
        seg = segment_bone(hu, affine, s)
        stability = stability_check(hu, affine, s, seg)
        if stability.get("jump"):
            log.warning(
                "the bone's length/volume jump against a neighbouring setting (%.1f mm, %.0f mm³ here; %s): "
                "a neighbouring bone may be merged or lost; check the QC figure and consider roi_mm or another "
                "threshold_hu",
                stability["length_mm"],
                stability["volume_mm3"],
                "; ".join(
                    f"{r['setting']}: {r.get('length_mm', '-')} mm, {r.get('volume_mm3', '-')} mm³"
                    for r in stability["references"]
                ),
            )
    truth_mask = None
    if truth:
        labels, _ = read_volume(truth)
        truth_mask = labels == 1
    report = segmentation_report(seg, affine, s, truth_mask)
    report["stability"] = stability
    report["end_checks"] = end_checks(seg.mask, hu, affine, seg.labels, low_hu=s["low_hu"])
    for end in report["end_checks"]["ends"]:
        if end["cut_plane"]:
            log.warning(
                "the mask ends in a flat cut at its %s end (cross-section %.0f %% of the median, %.0f %% bone-like "
                "voxels beyond it): part of the bone is probably lost; check the QC figure, lower threshold_hu "
                "or use method whole_bone",
                end["end"],
                100 * end["tip_area_ratio"],
                100 * end["bone_beyond_fraction"],
            )
    report["metal"] = metal = metal_check(seg.mask, hu, affine)
    if metal["found"]:
        log.warning(
            "%.0f mm³ at ≥ %.0f HU (up to %.0f HU) within %.0f mm of the bone, %.0f mm³ of it inside the mask: metal "
            "(an implant?); the material mapping takes what the mask holds for bone, and its streaks change the HU "
            "around it — check the QC figure",
            metal["volume_mm3"],
            metal["metal_hu"],
            metal["max_hu"],
            metal["reach_mm"],
            metal["in_mask_mm3"],
        )
    log.info(
        "segmented %d voxels (%.0f mm³, %.1f mm long), %d bones found",
        report["voxels"],
        report["volume_mm3"],
        report["length_mm"],
        seg.n_bones,
    )
    write_volume(mask_out, seg.mask.astype(np.uint8), affine)
    write_json(report_out, report)
    return report
