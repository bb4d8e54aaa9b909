"""Segmentation of the radius from the forearm phantom: accuracy against the phantom's ground truth."""

import json
import logging

import numpy as np
import pytest
from mesh_helpers import segment
from scipy import ndimage as ndi

from pipeline.ct.volume_io import mm_to_voxel, write_volume
from pipeline.mesh.segmentation import (
    SegmentationError,
    _markers,
    _open_to_outside,
    bridge_axial_gaps,
    dice,
    place_axial_ends,
    roi_box_mask,
    run_segmentation,
    with_dataset_overrides,
)


def _voxel_centre_mm(p, mask):
    return np.argwhere(mask).mean(axis=0) @ p.affine[:3, :3].T + p.affine[:3, 3]


@pytest.mark.parametrize("which", ["phantom", "phantom_reversed"])
def test_auto_segmentation_matches_ground_truth(which, request, mesh_config):
    p = request.getfixturevalue(which)
    seg = segment(p, mesh_config) if which == "phantom_reversed" else request.getfixturevalue("phantom_segmentation")
    truth = p.labels == 1
    assert dice(seg.mask, truth) >= 0.95
    assert abs(seg.mask.sum() / truth.sum() - 1) <= 0.03
    # Never merged with the ulna or the carpals that touch it through sub-voxel joint spaces.
    assert np.sum(seg.mask & (p.labels >= 2)) <= 0.01 * truth.sum()
    assert seg.n_bones >= 2 and not seg.touches_edge


def test_seed_selects_the_bone_it_lies_in(phantom, phantom_segmentation, mesh_config):
    ulna = phantom.labels == 2
    seg = segment(phantom, mesh_config, select="seed", seed_mm=_voxel_centre_mm(phantom, ulna).tolist())
    assert dice(seg.mask, ulna) >= 0.9
    # A seed in the radius's marrow canal (filled) gives the automatic result.
    canal = (phantom.labels == 1) & (phantom.hu < 200)
    k_mid = int(np.median(np.argwhere(canal)[:, 2]))
    point = np.argwhere(canal[:, :, k_mid])[0]
    seed_mm = (np.array([*point, k_mid]) @ phantom.affine[:3, :3].T + phantom.affine[:3, 3]).tolist()
    again = segment(phantom, mesh_config, select="seed", seed_mm=seed_mm)
    assert np.array_equal(again.mask, phantom_segmentation.mask)


def test_seed_outside_any_bone_names_the_key(phantom, mesh_config):
    corner_mm = (phantom.affine @ [1, 1, 1, 1])[:3].tolist()
    with pytest.raises(SegmentationError, match="segmentation.seed_mm: .* not inside any bone"):
        segment(phantom, mesh_config, select="seed", seed_mm=corner_mm)
    far_mm = (phantom.affine @ [-50, 1, 1, 1])[:3].tolist()
    with pytest.raises(SegmentationError, match="segmentation.seed_mm: .* outside the CT volume"):
        segment(phantom, mesh_config, select="seed", seed_mm=far_mm)
    with pytest.raises(SegmentationError, match="segmentation.seed_mm: required"):
        segment(phantom, mesh_config, select="seed", seed_mm=None)


def test_threshold_that_finds_nothing_names_the_key(phantom, mesh_config):
    with pytest.raises(SegmentationError, match=r"^config key segmentation.threshold_hu: no voxel ≥ 2900"):
        segment(phantom, mesh_config, threshold_hu=2900)


def test_full_field_of_view_gives_the_same_mask(phantom, phantom_segmentation, mesh_config):
    """A wider field of view (mostly air) is cropped to the bone first: same mask, same place."""
    pad = ((60, 40), (30, 70), (5, 3))
    affine = phantom.affine.copy()
    affine[:3, 3] -= affine[:3, :3] @ [60, 30, 5]
    wide = type(phantom)(
        hu=np.pad(phantom.hu, pad, constant_values=-1000.0), labels=np.pad(phantom.labels, pad), affine=affine
    )
    seg = segment(wide, mesh_config)
    assert np.array_equal(seg.mask[60:-40, 30:-70, 5:-3], phantom_segmentation.mask)
    assert seg.mask.sum() == phantom_segmentation.mask.sum()


def test_bone_cut_by_the_volume_edge_warns(phantom, mesh_config, caplog):
    radius_k = np.argwhere(phantom.labels == 1)[:, 2]
    k_cut = int(np.percentile(radius_k, 80))
    cut = type(phantom)(hu=phantom.hu[:, :, :k_cut], labels=phantom.labels[:, :, :k_cut], affine=phantom.affine)
    with caplog.at_level(logging.WARNING, logger="pipeline.mesh.segmentation"):
        seg = segment(cut, mesh_config)
    assert seg.touches_edge
    assert "touches the edge" in caplog.text


def test_roi_box_in_patient_mm():
    affine = np.array([[2.0, 0, 0, -10], [0, 1.0, 0, 5], [0, 0, 3.0, 100], [0, 0, 0, 1]])
    roi = [[-10, -4.5], [5, 9], [100, 106]]  # i 0..2, j 0..4, k 0..2 → 3 × 5 × 3 voxel centres
    mask = roi_box_mask((10, 10, 10), affine, roi)
    assert mask.sum() == 3 * 5 * 3
    assert mask[2, 4, 2] and not mask[3, 4, 2]
    assert np.allclose(mm_to_voxel([-4, 9, 106], affine), [3, 4, 2])


def test_roi_excluding_the_radius_finds_no_long_bone_there(phantom, mesh_config):
    ulna_box = np.argwhere(phantom.labels == 2)
    lo_mm, hi_mm = (
        np.array(b) @ phantom.affine[:3, :3].T + phantom.affine[:3, 3] for b in (ulna_box.min(0), ulna_box.max(0))
    )
    roi = np.sort(np.stack([lo_mm, hi_mm], axis=1), axis=1).tolist()
    seg = segment(phantom, mesh_config, roi_mm=roi)
    assert dice(seg.mask, phantom.labels == 2) > 0.8  # inside the ulna's box, the ulna is the largest long bone


def test_dataset_overrides_replace_only_their_keys(mesh_config):
    block = mesh_config["segmentation"]
    merged = with_dataset_overrides(
        block, {"threshold_hu": 300, "seed_mm": None, "dicom_dir": "x", "distal_end": "last_slice"}
    )
    assert merged["threshold_hu"] == 300 and merged["distal_end"] == "last_slice"
    assert merged["seed_mm"] is None and "dicom_dir" not in merged
    assert block["threshold_hu"] == 600


def test_stage_writes_mask_and_report_and_nothing_on_error(tmp_path, phantom, mesh_config):
    write_volume(tmp_path / "ct.nrrd", phantom.hu, phantom.affine)
    write_volume(tmp_path / "truth.nrrd", (phantom.labels == 1).astype(np.uint8), phantom.affine)
    bad = {**mesh_config["segmentation"], "threshold_hu": 2900}
    with pytest.raises(SegmentationError):
        run_segmentation(tmp_path / "ct.nrrd", tmp_path / "bad" / "m.nrrd", tmp_path / "bad" / "r.json", bad)
    assert not (tmp_path / "bad").exists() or not any((tmp_path / "bad").iterdir())
    report = run_segmentation(
        tmp_path / "ct.nrrd",
        tmp_path / "m.nrrd",
        tmp_path / "r.json",
        mesh_config["segmentation"],
        tmp_path / "truth.nrrd",
    )
    on_disk = json.loads((tmp_path / "r.json").read_text())
    assert on_disk == json.loads(json.dumps(report))
    assert on_disk["dice"] >= 0.95 and abs(on_disk["volume_error"]) <= 0.03
    voxel_mm3 = abs(np.linalg.det(phantom.affine[:3, :3]))
    assert on_disk["volume_mm3"] == pytest.approx(on_disk["voxels"] * voxel_mm3)


def _bone_end_phantom(end_mm, slice_mm, neighbour):
    """A cylinder (8 mm radius) along k with a 0.5 mm end plate at ``end_mm``, blurred before slice sampling.

    Trabecular 200 HU, plate 1300 HU, soft tissue 50 HU, a 1600 HU shaft cortex up to 10 mm from the end,
    1 mm FWHM blur on a grid 10 times finer than the slices (so the slices sample a blurred object, as a
    scanner does). ``neighbour``: a 0.5 mm cartilage joint (100 HU), then another bone's 1 mm cortex.
    Returns HU, the truth (voxel centres inside the bone), the neighbour's voxels and the affine.
    """
    fine = slice_mm / 10
    z = np.arange(0.0, 48.0, fine) + fine / 2
    profile = np.select([z < end_mm - 0.5, z < end_mm], [200.0, 1300.0], 50.0)
    if neighbour:
        profile = np.select([z < end_mm, z < end_mm + 0.5, z < end_mm + 1.5], [profile, 100.0, 1300.0], 250.0)
    i, j = np.meshgrid(np.arange(24), np.arange(24), indexing="ij")
    r = np.hypot(i - 11.5, j - 11.5)
    dense = np.where((r <= 8)[..., None], profile, 50.0)
    dense[((r > 6) & (r <= 8))[..., None] & (z < end_mm - 10)] = 1600.0
    dense = ndi.gaussian_filter1d(dense, 1.0 / 2.355 / fine, axis=2)
    nk = int(48 / slice_mm)
    hu = dense[:, :, : nk * 10].reshape(24, 24, nk, 10).mean(axis=3).astype(np.float32)
    centre = (np.arange(nk) + 0.5) * slice_mm
    truth = (r <= 8)[..., None] & (centre < end_mm) & (centre > 5.0)
    others = (r <= 8)[..., None] & (centre > end_mm + 0.5) if neighbour else None
    return hu, truth, others, np.diag([1.0, 1.0, slice_mm, 1.0])


@pytest.mark.parametrize("slice_mm", [1.5, 1.0, 0.625])
@pytest.mark.parametrize("neighbour", [False, True], ids=["soft-tissue", "joint"])
def test_end_is_placed_at_the_plate_with_sub_slice_resolution(slice_mm, neighbour):
    """A mask two slices too long (the plate's partial volume, cartilage, a neighbour's plate) is cut back at the end.

    Wherever the end lies within its slice, the kept slices are those whose centre is inside the bone;
    across a 0.5 mm joint at 1.5 mm slices one slice of the joint may stay (it is a third bone, a third
    the neighbour's cortex).
    """
    errors = []
    for fraction in (0.1, 0.3, 0.7, 0.9):
        hu, truth, others, affine = _bone_end_phantom((40 // slice_mm + fraction) * slice_mm, slice_mm, neighbour)
        last = np.flatnonzero(truth.any(axis=(0, 1)))[-1]
        too_long = truth.copy()
        too_long[:, :, last + 1 : last + 3] = truth[:, :, last, None]
        placed = place_axial_ends(too_long, hu, affine, others, soft_hu=50.0)
        near_end = np.s_[:, :, last - 8 : last + 1]  # (the mask's other end is a cut through the shaft)
        assert np.array_equal(placed[near_end], truth[near_end])  # nothing inside the end is lost
        errors.append(int(np.flatnonzero(placed.any(axis=(0, 1)))[-1] - last))
    assert errors == [0, 0, 0, 0] if not (neighbour and slice_mm == 1.5) else max(errors) <= 1


def test_a_joint_gap_is_open_to_the_outside_and_a_thin_bones_interior_is_not():
    """Two blocks across a 1-voxel slot (a joint gap: a fifth of it touches the outside), and a block whose 2-voxel-thin
    interior is sealed by a 1-voxel cortex but for a pinhole (1 of its 128 voxels touches the outside)."""
    solid = np.zeros((14, 14, 30), bool)
    solid[1:13, 1:13, 1:29] = True
    valley = np.zeros_like(solid)
    valley[1:13, 1:13, 10] = True  # the slot between the two blocks, across the whole section
    valley[3:11, 3:11, 20:22] = True  # the interior of the upper block
    solid[3, 2, 20] = False  # the pinhole: its cortex voxel is missing
    is_open = _open_to_outside(valley, solid)
    assert is_open[:, :, 10].sum() == 144 and not is_open[:, :, 20:22].any()
    solid[3:11, 2, 20:22] = False  # a side without its cortex: 16 of the 128 voxels touch the outside
    assert _open_to_outside(valley, solid)[3:11, 3:11, 20:22].all()


def test_a_one_voxel_chain_between_two_interiors_is_cut_and_a_bones_own_marker_kept_whole():
    """Two 6×6×20-voxel interiors joined by a chain one voxel wide (as through a blurred joint) give two markers;
    a single interior with a one-voxel spur, and a 2×2×2 small bone's interior (nothing survives its erosion), one
    each."""
    seeds = np.zeros((30, 12, 24), bool)
    seeds[2:8, 3:9, 2:22] = seeds[12:18, 3:9, 2:22] = True
    seeds[8:12, 6, 11] = True  # the chain
    seeds[22:28, 3:9, 2:22] = True
    seeds[28, 6, 11] = True  # a spur of the third interior
    seeds[20:22, 0:2, 0:2] = True  # the small bone
    markers, n = _markers(seeds, min_voxels=4)
    assert n == 4
    blocks = [markers[2:8, 3:9, 2:22], markers[12:18, 3:9, 2:22], markers[22:28, 3:9, 2:22], markers[20:22, 0:2, 0:2]]
    firsts = [int(block.max()) for block in blocks]
    assert len(set(firsts)) == 4 and all(np.isin(block, [0, first]).all() for block, first in zip(blocks, firsts))
    assert markers[28, 6, 11] == firsts[2] and (blocks[3] == firsts[3]).all()  # unsplit: kept whole
    assert not markers[9:11, 6, 11].any()  # the chain is no marker


@pytest.mark.parametrize("open_slices", [1, 2, 3])
def test_an_interior_open_in_one_or_two_slices_is_bridged_and_a_joint_between_two_interiors_is_not(open_slices):
    """A tube (ring = edge) filled in every slice but one to three middle ones: one or two are filled, three stay
    open. Two bones along the axis, interiors apart by both end plates (edge) and the joint space: nothing added."""
    ring = np.zeros((7, 7, 9), bool)
    ring[[0, -1], :, :] = ring[:, [0, -1], :] = True
    full = ring.copy()
    full[1:-1, 1:-1, :] = True
    solid = full.copy()
    solid[1:-1, 1:-1, 3 : 3 + open_slices] = False
    assert (bridge_axial_gaps(solid, ring) == (full if open_slices <= 2 else solid)).all()
    plates = np.zeros_like(ring)
    plates[:, :, [3, 5]] = True  # end plates facing across the joint space at slice 4
    edge = ring.copy()
    edge[:, :, 4] = False
    edge |= plates
    bones = edge.copy()
    bones[1:-1, 1:-1, :3] = bones[1:-1, 1:-1, 6:] = True
    assert (bridge_axial_gaps(bones, edge, slices=3) == bones).all()


def test_metal_beside_the_bone_is_reported_and_warned(tmp_path, phantom, mesh_config, caplog):
    """A 1-voxel plate at 6000 HU on one side of the distal radius (as a volar plate lies): the report gives its
    volume, the log warns in one line; the phantom without it reads no metal (its cortex tops out near 1700 HU)."""
    radius = phantom.labels == 1
    k = np.arange(phantom.hu.shape[2])
    centre_j = np.argwhere(radius)[:, 1].mean()
    side = (np.arange(phantom.hu.shape[1]) > centre_j)[None, :, None]
    plate = ndi.binary_dilation(radius, ndi.generate_binary_structure(3, 1)) & ~radius & ~(phantom.labels > 1)
    plate &= side & ((k >= 20) & (k < 47))[None, None, :]  # 40 mm of the distal shaft and metaphysis
    hu = phantom.hu.copy()
    hu[plate] = 6000.0
    plate_mm3 = plate.sum() * float(np.prod(np.diag(phantom.affine)[:3]))
    write_volume(tmp_path / "plain.nrrd", phantom.hu, phantom.affine)
    write_volume(tmp_path / "plated.nrrd", hu, phantom.affine)
    settings = mesh_config["segmentation"]
    plain = run_segmentation(tmp_path / "plain.nrrd", tmp_path / "m0.nrrd", tmp_path / "r0.json", settings)
    assert plain["metal"]["volume_mm3"] == 0.0 and not plain["metal"]["found"]
    with caplog.at_level(logging.WARNING, logger="pipeline.mesh.segmentation"):
        report = run_segmentation(tmp_path / "plated.nrrd", tmp_path / "m.nrrd", tmp_path / "r.json", settings)
    metal = json.loads((tmp_path / "r.json").read_text())["metal"]
    assert metal["found"] and metal["max_hu"] == pytest.approx(6000.0, abs=1.0)
    assert metal["volume_mm3"] == pytest.approx(plate_mm3, rel=1e-9)  # all of it lies within 10 mm of the mask
    warnings = [r.getMessage() for r in caplog.records if "metal" in r.getMessage()]
    assert len(warnings) == 1 and "\n" not in warnings[0] and f"{plate_mm3:.0f} mm³ at ≥ 3000 HU" in warnings[0]
    assert report["metal"] == metal
