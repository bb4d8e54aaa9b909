"""Checks and pictures of a bone segmentation, to catch a mask that lost part of the bone.

Three checks go into ``segmentation/report.json`` (and a one-line warning in the log):

- **cut-plane signature**: at an end, the mask's cross-section is still large
  (≥ ``tip_ratio`` of the median section) and beyond it the CT is still
  bone-like (≥ ``low_hu`` after light smoothing, in ≥ ``beyond_fraction`` of the
  voxels 1–4 voxel sizes (``beyond_mm`` after the first voxel) past the end that belong to no other bone) — the mask
  stops where the bone does not, as a 600 HU threshold does across a
  trabecular metaphysis;
- **volume edge**: the mask touches a face of the CT volume (computed in
  :mod:`pipeline.mesh.segmentation`).
- **metal**: voxels at metal HU in the mask or within 10 mm of it (:func:`metal_check`): an implant (a plate,
  screws) that the material mapping would take for bone, with its streaks around it.

The QC figure shows three orthogonal planes through the bone and six axial
slices along it with the mask's contour over the CT, the cross-section area
along the bone, and the surface mesh.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from scipy import ndimage as ndi

from pipeline.ct.volume_io import read_volume, voxel_spacing_mm, voxel_volume_mm3
from pipeline.io import save_figure


def area_profile(mask: np.ndarray, affine: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Cross-section area (mm²) of a mask along its principal axis.

    Returns
    -------
    s_mm : numpy.ndarray
        Bin centres along the axis (mm from the centroid), bins of the largest voxel size.
    area_mm2 : numpy.ndarray
        Voxel volume in each bin / bin width.
    centroid, axis : numpy.ndarray
        The mask's centroid (LPS mm) and unit long axis.
    """
    from pipeline.mesh.segmentation import mask_points_mm

    points = mask_points_mm(mask, affine)
    centroid = points.mean(axis=0)
    axis = np.linalg.eigh(np.cov((points - centroid).T))[1][:, -1]
    s = (points - centroid) @ axis
    bin_mm = float(voxel_spacing_mm(affine).max())
    index = np.floor((s - s.min()) / bin_mm).astype(int)
    counts = np.bincount(index)
    s_mm = s.min() + (np.arange(counts.size) + 0.5) * bin_mm
    return s_mm, counts * voxel_volume_mm3(affine) / bin_mm, centroid, axis


def end_checks(
    mask: np.ndarray,
    hu: np.ndarray,
    affine: np.ndarray,
    labels: np.ndarray | None = None,
    *,
    low_hu: float = 150.0,
    tip_ratio: float = 0.5,
    beyond_fraction: float = 0.3,
    beyond_mm: float = 3.0,
    joint_mm: float = 3.0,
) -> dict:
    """The cut-plane check at both ends of a mask (see the module docstring).

    Parameters
    ----------
    mask : numpy.ndarray of bool
        The bone.
    hu : numpy.ndarray
        The CT volume, HU.
    affine : numpy.ndarray
        4×4 IJK→LPS (mm).
    labels : numpy.ndarray, optional
        Every bone found; voxels of other bones beyond an end (a joint) do not count as lost bone.
    low_hu, tip_ratio, beyond_fraction, beyond_mm : float
        Bone-like HU, the section ratio and the bone-like fraction that flag a cut, and how far past
        the end the CT is looked at (mm).
    joint_mm : float
        Voxels this close to another bone (a joint space) are not looked at, mm.

    Returns
    -------
    dict
        ``ends``: for the end towards the first and the last slice, ``tip_area_ratio``,
        ``bone_beyond_fraction`` and ``cut_plane``; ``median_area_mm2``.
    """
    affine = np.asarray(affine, float)
    if not mask.any():
        return {"ends": [], "median_area_mm2": 0.0}
    s_mm, area, centroid, axis = area_profile(mask, affine)
    median = float(np.median(area[area > 0]))
    spacing = voxel_spacing_mm(affine)
    bin_mm = float(spacing.max())
    slice_dir = affine[:3, 2] / np.linalg.norm(affine[:3, 2])
    ends = []
    for sign, tip in ((-1, area[:2]), (1, area[-2:])):
        s_end = s_mm[0] - 0.5 * bin_mm if sign < 0 else s_mm[-1] + 0.5 * bin_mm
        # the voxels of the last bin: the end cap, and the CT within beyond_mm past it
        ball = int(np.ceil((beyond_mm + bin_mm) / spacing.min()))
        cap_box = _cap_box(mask, affine, centroid, axis, s_end, sign, bin_mm, ball)
        sub_mask, sub_hu = mask[cap_box], hu[cap_box]
        # other bones only within the cap's box (on a whole 512² × 300 CT this comparison alone took a second)
        sub_others = np.zeros(sub_mask.shape, bool) if labels is None else (labels[cap_box] > 0) & ~sub_mask
        origin = affine @ np.array([b.start for b in cap_box] + [1.0])
        pts = np.indices(sub_mask.shape).reshape(3, -1).T @ affine[:3, :3].T + origin[:3]
        s = ((pts - centroid) @ axis).reshape(sub_mask.shape)
        cap = sub_mask & (sign * (s - s_end) >= -bin_mm)
        # skip the first voxel past the end (the blur of a natural end) and look at the beyond_mm after it
        distance = ndi.distance_transform_edt(~cap, sampling=spacing)
        beyond = (distance > bin_mm) & (distance <= bin_mm + beyond_mm) & ~sub_mask & (sign * (s - s_end) > 0)
        if sub_others.any():  # a joint: what lies against the other bone is joint space, not lost bone
            beyond &= ndi.distance_transform_edt(~sub_others, sampling=spacing) > joint_mm
        smoothed = ndi.gaussian_filter(sub_hu.astype(np.float32), 0.5 / spacing)
        fraction = float((smoothed[beyond] >= low_hu).mean()) if beyond.any() else 0.0
        ratio = float(tip.max() / median)
        end_name = "last_slice" if (sign > 0) == (float(axis @ slice_dir) > 0) else "first_slice"
        ends.append(
            {
                "end": f"{end_name} end",
                "tip_area_ratio": round(ratio, 3),
                "bone_beyond_fraction": round(fraction, 3),
                "cut_plane": bool(ratio >= tip_ratio and fraction >= beyond_fraction),
            }
        )
    return {"ends": ends, "median_area_mm2": round(median, 1)}


#: Least CT number of metal, HU: above any bone (adult cortex ≤ 2000–2200 HU; the real tibia's shell 90th percentile
#: ≤ 1670 HU), below titanium (≈ 3000 HU and up, saturating at 3071 on a 12-bit scale) and steel.
METAL_HU = 3000.0
#: Metal volume below which nothing is reported, mm³ (a hot voxel or two of noise or a calcification is no implant).
METAL_MIN_MM3 = 5.0


def metal_check(
    mask: np.ndarray, hu: np.ndarray, affine: np.ndarray, *, metal_hu: float = METAL_HU, reach_mm: float = 10.0
) -> dict:
    """Metal in or beside the bone: voxels of at least ``metal_hu`` within ``reach_mm`` of the mask.

    A plate on the bone's surface may be segmented with the bone, as a bone of its own, or not at all, and it
    can take the bone beside it out of the mask (the edge levels follow the local maximum, and the plate's
    valley to the bone reads as a joint): the reach is wide enough to find it then. The material mapping
    (eq. 6.1) would give what the mask holds of it a modulus far beyond any bone's, and its streaks change the
    HU of the bone around it.

    Returns
    -------
    dict
        ``metal_hu``, ``reach_mm``, ``volume_mm3`` (metal within reach), ``in_mask_mm3`` (metal inside the mask),
        ``max_hu`` (None without metal) and ``found`` (``volume_mm3`` ≥ :data:`METAL_MIN_MM3`).

    Examples
    --------
    >>> hu = np.zeros((20, 20, 20), np.float32)
    >>> mask = np.zeros(hu.shape, bool)
    >>> mask[5:10, 5:10, 2:18] = True
    >>> hu[10, 5:10, 4:16] = 6000.0  # a plate on the bone's surface
    >>> check = metal_check(mask, hu, np.eye(4))
    >>> check["found"], check["volume_mm3"], check["in_mask_mm3"]
    (True, 60.0, 0.0)
    """
    from pipeline.mesh.segmentation import bounding_box

    spacing = voxel_spacing_mm(affine)
    margin = int(np.ceil(reach_mm / spacing.min()))
    box = bounding_box(mask, margin=margin) if mask.any() else (slice(0, 0),) * 3
    near = ndi.distance_transform_edt(~mask[box], sampling=spacing) <= reach_mm
    metal = (hu[box] >= metal_hu) & near
    voxel_mm3 = voxel_volume_mm3(affine)
    volume = float(np.count_nonzero(metal) * voxel_mm3)
    return {
        "metal_hu": float(metal_hu),
        "reach_mm": float(reach_mm),
        "volume_mm3": volume,
        "in_mask_mm3": float(np.count_nonzero(metal & mask[box]) * voxel_mm3),
        "max_hu": float(hu[box][metal].max()) if metal.any() else None,
        "found": volume >= METAL_MIN_MM3,
    }


def _cap_box(mask, affine, centroid, axis, s_end, sign, bin_mm, margin):
    """Index box around the mask voxels of the end bin, grown by ``margin`` voxels."""
    from pipeline.mesh.segmentation import bounding_box

    box = bounding_box(mask, margin=0)
    idx = np.argwhere(mask[box]) + [b.start for b in box]
    s = (idx @ affine[:3, :3].T + affine[:3, 3] - centroid) @ axis
    near = idx[sign * (s - s_end) >= -2 * bin_mm]
    lo = np.maximum(near.min(axis=0) - margin, 0)
    hi = np.minimum(near.max(axis=0) + margin + 1, mask.shape)
    return tuple(slice(int(a), int(b)) for a, b in zip(lo, hi))


def qc_figure(hu: np.ndarray, mask: np.ndarray, affine: np.ndarray, surface=None, report: dict | None = None):
    """The QC figure: 3 orthogonal planes, 6 axial slices along the bone, the area profile and the surface.

    Parameters
    ----------
    hu, mask, affine
        CT (HU), bone mask and IJK→LPS affine.
    surface : tuple of (vertices mm, faces), optional
        The bone surface mesh, drawn in 3-D.
    report : dict, optional
        ``segmentation/report.json``: its checks are printed on the figure.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    spacing = voxel_spacing_mm(affine)
    idx = np.argwhere(mask)
    centre = np.rint(idx.mean(axis=0)).astype(int)
    lo, hi = idx.min(axis=0), idx.max(axis=0)
    pad = np.ceil(10.0 / spacing).astype(int)
    box_lo, box_hi = np.maximum(lo - pad, 0), np.minimum(hi + pad + 1, mask.shape)
    fig = plt.figure(figsize=(16, 11))
    grid = fig.add_gridspec(3, 4)

    def show(ax, image, contour, aspect, title):
        ax.imshow(image.T, cmap="gray", vmin=-300, vmax=1500, origin="lower", aspect=aspect, interpolation="nearest")
        if contour.any():
            ax.contour(contour.T.astype(float), levels=[0.5], colors="tab:red", linewidths=0.8)
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])

    i0, i1, j0, j1, k0, k1 = box_lo[0], box_hi[0], box_lo[1], box_hi[1], box_lo[2], box_hi[2]
    show(
        fig.add_subplot(grid[0, 0]),
        hu[i0:i1, j0:j1, centre[2]],
        mask[i0:i1, j0:j1, centre[2]],
        spacing[1] / spacing[0],
        f"axial, slice {centre[2]}",
    )
    show(
        fig.add_subplot(grid[0, 1]),
        hu[i0:i1, centre[1], k0:k1],
        mask[i0:i1, centre[1], k0:k1],
        spacing[2] / spacing[0],
        f"coronal (i–k), row {centre[1]}",
    )
    show(
        fig.add_subplot(grid[0, 2]),
        hu[centre[0], j0:j1, k0:k1],
        mask[centre[0], j0:j1, k0:k1],
        spacing[2] / spacing[1],
        f"sagittal (j–k), column {centre[0]}",
    )
    ks = np.flatnonzero(mask.any(axis=(0, 1)))
    # near both ends (where a cut shows) and along the shaft
    picks = (ks[0] + np.array([0.03, 0.1, 0.3, 0.7, 0.9, 0.97]) * (ks[-1] - ks[0])).round().astype(int)
    cells = [grid[1, 0], grid[1, 1], grid[1, 2], grid[2, 0], grid[2, 1], grid[2, 2]]
    for cell, k in zip(cells, picks):
        show(
            fig.add_subplot(cell),
            hu[i0:i1, j0:j1, k],
            mask[i0:i1, j0:j1, k],
            spacing[1] / spacing[0],
            f"axial slice {k} ({100 * (k - ks[0]) / max(ks[-1] - ks[0], 1):.0f} % along)",
        )
    ax = fig.add_subplot(grid[1, 3])
    s_mm, area, _, _ = area_profile(mask, affine)
    ax.plot(s_mm, area, color="tab:red")
    ax.set_xlabel("position along the bone's axis [mm]")
    ax.set_ylabel("cross-section area [mm²]")
    ax.set_title("mask cross-section along the bone", fontsize=9)
    ax.grid(alpha=0.3)
    if surface is not None:
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        verts, faces = surface
        ax3 = fig.add_subplot(grid[0, 3], projection="3d")
        step = max(1, len(faces) // 4000)
        ax3.add_collection3d(
            Poly3DCollection(verts[faces[::step]], facecolor="wheat", edgecolor="none", linewidths=0, alpha=1.0)
        )
        mins, maxs = verts.min(axis=0), verts.max(axis=0)
        half = 0.5 * float((maxs - mins).max())
        mid = 0.5 * (mins + maxs)
        for setter, c in zip((ax3.set_xlim, ax3.set_ylim, ax3.set_zlim), mid):
            setter(c - half, c + half)
        ax3.set_title(f"surface mesh ({len(faces)} triangles)", fontsize=9)
        ax3.set_axis_off()
    ax = fig.add_subplot(grid[2, 3])
    ax.set_axis_off()
    if report:
        lines = [
            f"volume {report.get('volume_mm3', 0) / 1000:.1f} cm³, length {report.get('length_mm', 0):.1f} mm",
            f"bones found: {report.get('n_bones_found')}, chosen by: {report.get('selection', {}).get('rule')}",
            f"touches the volume edge: {report.get('touches_volume_edge')}",
        ]
        for end in (report.get("end_checks") or {}).get("ends", []):
            lines.append(
                f"{end['end']}: section {100 * end['tip_area_ratio']:.0f} % of median, "
                f"{100 * end['bone_beyond_fraction']:.0f} % bone-like beyond"
                + (" — CUT PLANE" if end["cut_plane"] else "")
            )
        stability = report.get("stability") or {}
        if "neighbour_threshold_hu" in stability:
            lines.append(
                f"at {stability['neighbour_threshold_hu']:g} HU: {stability.get('neighbour_length_mm')} mm"
                + (" — JUMP" if stability.get("jump") else "")
            )
        if "dice" in report:
            lines.append(f"vs ground truth: Dice {report['dice']:.3f}, volume {100 * report['volume_error']:+.1f} %")
        ax.text(0.0, 1.0, "\n".join(lines), va="top", ha="left", fontsize=9, family="monospace", wrap=True)
    fig.suptitle("Segmentation QC: the red contour is the bone mask", fontsize=11)
    fig.tight_layout()
    return fig


def run_segmentation_qc(
    volume: str | Path,
    mask: str | Path,
    report: str | Path,
    figure_out: str | Path,
    surface: str | Path | None = None,
) -> None:
    """Stage entry point: write the QC figure of one dataset's segmentation."""
    hu, affine = read_volume(volume)
    bone, _ = read_volume(mask)
    mesh = None
    if surface:
        import trimesh

        loaded = trimesh.load(str(surface), force="mesh")
        mesh = (np.asarray(loaded.vertices), np.asarray(loaded.faces))
    fig = qc_figure(hu, bone > 0, affine, mesh, json.loads(Path(report).read_text()))
    save_figure(fig, figure_out)
