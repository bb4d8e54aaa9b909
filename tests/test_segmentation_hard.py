"""Whole-bone segmentation on the hard phantom variants (issue 9): ends kept, bones separated, right bone chosen.

Ground truth is each phantom's label volume (voxels more than half inside the bone). Targets of the
issue on every variant: Dice ≥ 0.95, volume within 3 %, bone length within 2 mm (both ends present);
the length is the extent of the voxel centres along the truth's principal axis, for the mask and the
truth alike. Where an end of the bone lies exactly on a slice centre (the forearm variants' 240 mm radius
is 160 slices of 1.5 mm), the truth's length is a knife edge: 1 % of a slice either way adds a slice at one
end (tests/test_phantom.py), so there it is known to one slice and the mask is held to 2 mm of either
reading (``length_error_mm``). On the thin end plates the image does not decide that slice either
(docs/mesh.md): the mask keeps a fringe of it, held to a small part of the face, and against the length
the phantom was built with it is within 2 mm.
With the slice grid shifted by a quarter, a half and three quarters of a slice there is no tie.
"""

from __future__ import annotations

import logging
import re
from functools import cache

import numpy as np
import pytest
from scipy import ndimage as ndi

from pipeline.ct.phantom import (
    LABEL_CARPAL,
    PHANTOM_VARIANTS,
    PhantomOptions,
    ends_on_slice_centres,
    forearm_phantom,
)
from pipeline.mesh.segmentation import (
    DEFAULT_SETTINGS,
    SegmentationError,
    _select_label,
    dice,
    long_bones_of,
    mask_length_mm,
    neighbour_at_ends,
    principal_axis,
    segment_bone,
)
from pipeline.mesh.segmentation_qc import end_checks

# Test-size versions: the forearm variants at full size (1–3 s each); the lower leg shortened to 240 mm.
VARIANTS = {
    "default": {},
    "thin_ends": {},
    "narrow_joints": {},
    "blurred_noisy": {},
    "partial_volume": {"length_mm": 160.0},
    "big_ulna": {},
    "oblique": {},
    "lower_leg": {"length_mm": 240.0, "fov_mm": 120.0},
}
# Variants with both ends of the radius on slice centres (the truth's end slices ties)
ENDS_ON_SLICE_CENTRES = [
    name
    for name in VARIANTS
    if all(ends_on_slice_centres(PhantomOptions(**{**PHANTOM_VARIANTS[name], **VARIANTS[name]})))
]


@cache
def variant(name: str):
    return forearm_phantom(0, variant=name, **VARIANTS[name])


def centre_seed(p, label=1):
    """A point inside the bone of ``label``: its voxel nearest the centroid, in patient LPS mm."""
    idx = np.argwhere(p.labels == label)
    nearest = idx[np.argmin(np.linalg.norm(idx - idx.mean(axis=0), axis=1))]
    return (p.affine @ [*nearest, 1.0])[:3].tolist()


@cache
def segmented(name: str, method: str = "whole_bone"):
    p = variant(name)
    seed = centre_seed(p) if name == "lower_leg" or method == "threshold" else None
    return segment_bone(p.hu, p.affine, method=method, seed_mm=seed)


def length_error_mm(mask, p):
    """Mask length minus the truth's (mm); at an end on a slice centre the truth may hold its tie slice or not,
    and the error is to the nearer of its readings."""
    _, axis = principal_axis(p.labels == 1, p.affine)
    error = mask_length_mm(mask, p.affine, axis) - mask_length_mm(p.labels == 1, p.affine, axis)
    tie_slices_mm = sum(ends_on_slice_centres(p.options)) * p.options.slice_mm
    return error - float(np.clip(error, 0.0, tie_slices_mm))


def assert_meets_the_targets(mask, p):
    """The issue's targets against the phantom's truth: Dice ≥ 0.95, volume within 3 %, length within 2 mm."""
    truth = p.labels == 1
    assert dice(mask, truth) >= 0.95
    assert abs(mask.sum() / truth.sum() - 1) <= 0.03
    assert abs(length_error_mm(mask, p)) <= 2.0


@pytest.mark.parametrize("name", list(VARIANTS))
def test_whole_bone_matches_the_ground_truth_on_every_variant(name):
    p, seg = variant(name), segmented(name)
    truth = p.labels == 1
    assert_meets_the_targets(seg.mask, p)
    # touching bones stay separated: < 1 % of the mask belongs to another bone
    assert np.sum(seg.mask & (p.labels >= 2)) <= 0.01 * truth.sum()
    assert not any(end["cut_plane"] for end in end_checks(seg.mask, p.hu, p.affine, seg.labels)["ends"])


@pytest.mark.parametrize("name", ENDS_ON_SLICE_CENTRES)
def test_at_a_tie_only_a_fringe_of_the_half_bone_slice_stays(name):
    """Both ends on slice centres: nothing of the mask lies beyond the tie slice, and of the tie slice less than a
    quarter of the face's area stays (before the end faces were median-placed, a neighbour's cortex across the 0.2 mm
    joint left 2–8 voxels one slice further out)."""
    p, mask = variant(name), segmented(name).mask
    truth = p.labels == 1
    k_truth, k_mask = (np.flatnonzero(m.any(axis=(0, 1))) for m in (truth, mask))
    assert k_truth[0] - 1 <= k_mask[0] and k_mask[-1] <= k_truth[-1] + 1
    for tie, face in ((k_truth[0] - 1, k_truth[0]), (k_truth[-1] + 1, k_truth[-1])):
        assert mask[:, :, tie].sum() < 0.25 * truth[:, :, face].sum()


# The slice grid moved by a fraction of a slice: the ends off the slice centres; partial_volume at full size here
# (the 160 mm test forearm at ½ and ¾ of a slice is the test after this one).
SHIFTED = {**VARIANTS, "partial_volume": {}}


@pytest.mark.parametrize("phase", [0.25, 0.5, 0.75])
@pytest.mark.parametrize("name", list(SHIFTED))
def test_every_variant_meets_the_targets_with_the_ends_off_the_slice_centres(name, phase):
    slice_mm = {**PHANTOM_VARIANTS[name], **SHIFTED[name]}.get("slice_mm", 1.5)
    p = forearm_phantom(0, variant=name, **SHIFTED[name], axial_shift_mm=phase * slice_mm)
    assert_meets_the_targets(segment_bone(p.hu, p.affine, seed_mm=centre_seed(p)).mask, p)


@pytest.mark.parametrize("phase", [0.5, 0.75])
def test_a_short_forearms_small_carpals_keep_their_own_label(phase):
    """The 160 mm forearm's carpals are two-thirds size: their trabecular interior, 3 mm thick, is a valley narrower
    than the joint-gap top-hat. Cut out as a gap it left them no marker, and the radius flooded 370–760 of their
    1080 voxels (+7 to +9 mm at the wrist); kept as the interior it is (sealed by the cortex), none."""
    p = forearm_phantom(0, variant="partial_volume", length_mm=160.0, axial_shift_mm=phase * 1.5)
    mask = segment_bone(p.hu, p.affine, seed_mm=centre_seed(p)).mask
    assert np.sum(mask & (p.labels == LABEL_CARPAL)) <= 0.01 * np.sum(p.labels == LABEL_CARPAL)
    assert_meets_the_targets(mask, p)


def test_radius_and_ulna_stay_apart_through_the_blurred_radioulnar_joint_on_another_noise_seed():
    """blurred_noisy drawn with noise seed 2: a chain of voxels one voxel wide through the blurred distal radioulnar
    joint passed the interior tests and joined the two bones' markers (Dice 0.68, +88 % volume: the ulna in the mask)
    until markers were split where one erosion breaks them."""
    p = forearm_phantom(2, variant="blurred_noisy")
    mask = segment_bone(p.hu, p.affine, seed_mm=centre_seed(p)).mask
    assert_meets_the_targets(mask, p)
    assert np.sum(mask & (p.labels >= 2)) <= 0.01 * np.sum(p.labels == 1)


@pytest.mark.parametrize("name", ENDS_ON_SLICE_CENTRES)
def test_tie_masks_are_within_2_mm_of_the_design_length_where_the_voxel_truth_falls_short(name):
    """At a tie the voxel truth leaves the half-bone slice out at both ends: it is 1.4 mm short of the length the
    phantom was built with, while the mask's occupied extent (centres' extent + one slice) is within 2 mm of it."""
    p, mask = variant(name), segmented(name).mask
    _, axis = principal_axis(p.labels == 1, p.affine)
    slice_mm = float(np.linalg.norm(p.affine[:3, 2]))
    assert abs(axis @ p.affine[:3, 2] / slice_mm) > 0.999  # the bone runs along the slices: one slice per voxel
    truth_mm, mask_mm = (mask_length_mm(m, p.affine, axis) + slice_mm for m in (p.labels == 1, mask))
    assert truth_mm - p.options.length_mm == pytest.approx(-1.4, abs=0.1)
    assert abs(mask_mm - p.options.length_mm) <= 2.0


@pytest.mark.parametrize("name", ["thin_ends", "narrow_joints"])
def test_length_within_2_mm_when_the_ends_are_off_the_slice_centres(name):
    """1.25 mm slices put both ends of the 240 mm radius at 0.8 of a slice: no tie, and the targets hold."""
    p = forearm_phantom(0, variant=name, slice_mm=1.25)
    assert_meets_the_targets(segment_bone(p.hu, p.affine).mask, p)


def test_the_oblique_forearm_at_1_mm_slices_keeps_its_tilted_ends():
    """At 1.0 mm slices the 2.5 mm ball of the local maximum reached two slices along the axis, and at the tilted
    ends the neighbouring bones' brighter cortex (the ulna beside the radial head) set the edge level: the thin
    end shells fell below it, the ends were left unsealed and 1340 and 1520 truth voxels were lost (volume −4.6 %,
    length −3.1 mm on this draw). Reaching no further than 1.5 mm along the slice axis, the targets hold."""
    p = forearm_phantom(1, variant="oblique", slice_mm=1.0, axial_shift_mm=0.3)
    mask = segment_bone(p.hu, p.affine, seed_mm=centre_seed(p)).mask
    assert_meets_the_targets(mask, p)
    old = segment_bone(p.hu, p.affine, seed_mm=centre_seed(p), local_max_axial_mm=2.5).mask  # the whole ball
    assert old.sum() / np.sum(p.labels == 1) - 1 < -0.04


@pytest.mark.parametrize(
    ("name", "scale"),
    [("narrow_joints", 0.4), ("lower_leg", 0.4), ("lower_leg", 0.5)],
    ids=["wrist", "leg0.4", "leg0.5"],
)
def test_osteoporotic_trabecular_ends_are_kept(name, scale):
    """Trabecular bone at 0.4–0.5 of the variants' density (the wrist's 80–150 HU, the tibial plateau's 70–120 HU,
    the low end of real CT): the thin end shell is closed in most slices but broken by the noise in one or two,
    whose interiors the filling left open, and the ends were cut (narrow_joints −22.7 % volume, length −19.6 mm; the
    lower leg −7.5 and −6.4 %) until interiors open in one or two slices between filled ones were bridged."""
    options = {**VARIANTS[name], "trabecular_hu_scale": scale}
    p = forearm_phantom(0, variant=name, **options)
    assert_meets_the_targets(segment_bone(p.hu, p.affine, seed_mm=centre_seed(p)).mask, p)


@pytest.mark.parametrize("phase", [0.1, 0.15])
def test_a_carpals_facing_cortex_across_a_0_2_mm_joint_stays_off_the_radius(phase):
    """narrow_joints with the ends a tenth of a slice off the centres: the distal end is at most one slice long (the
    carpal's cortex voxels the flooding gave the radius made it two slices long before they stopped counting as its
    plate)."""
    p = forearm_phantom(0, variant="narrow_joints", axial_shift_mm=phase * 1.5)
    mask = segment_bone(p.hu, p.affine).mask
    distal_k = [np.flatnonzero(m.any(axis=(0, 1)))[0] for m in (mask, p.labels == 1)]  # distal end on the first slice
    assert distal_k[0] >= distal_k[1] - 1
    assert abs(length_error_mm(mask, p)) <= 2.0


def test_old_threshold_method_cuts_the_thin_ends_and_the_check_flags_it():
    """The issue's failure, reproduced: 600 HU ends the mask in flat cuts across both metaphyses."""
    p = variant("thin_ends")
    old, new = segmented("thin_ends", "threshold"), segmented("thin_ends")
    truth = p.labels == 1
    assert old.mask.sum() / truth.sum() - 1 < -0.25 and length_error_mm(old.mask, p) < -30.0
    flags = [end["cut_plane"] for end in end_checks(old.mask, p.hu, p.affine, old.labels)["ends"]]
    assert flags == [True, True]
    assert abs(length_error_mm(new.mask, p)) <= 2.0  # the new method keeps both ends


def test_auto_finds_the_radius_by_anatomy_not_size():
    p, seg = variant("big_ulna"), segmented("big_ulna")
    assert (p.labels == 2).sum() > 1.3 * (p.labels == 1).sum()  # the ulna is the larger bone
    assert dice(seg.mask, p.labels == 1) >= 0.95
    assert seg.selection["rule"] == "wider at the wrist"


def test_auto_that_cannot_decide_lists_the_candidates_centroids():
    """On the lower leg the wider bone (tibia) is wider at both ends: no forearm anatomy, so stop."""
    p = variant("lower_leg")
    with pytest.raises(SegmentationError, match=r"^config key segmentation.select: auto cannot tell") as err:
        segment_bone(p.hu, p.affine)
    assert "\n" not in str(err.value)
    centroids = [list(map(float, c)) for c in re.findall(r"\[(-?[\d.]+), (-?[\d.]+), (-?[\d.]+)\]", str(err.value))]
    true_centroid = np.argwhere(p.labels == 1).mean(axis=0) @ p.affine[:3, :3].T + p.affine[:3, 3]
    assert min(np.linalg.norm(np.array(c) - true_centroid) for c in centroids) < 3.0
    # pasting that centroid into seed_mm selects the tibia (the bones found do not depend on the seed)
    tibia = segmented("lower_leg")
    pasted = min(centroids, key=lambda c: np.linalg.norm(c - true_centroid))
    assert _select_label(tibia.labels, p.affine, {**DEFAULT_SETTINGS, "seed_mm": pasted})[0] == tibia.target
    assert dice(tibia.mask, p.labels == 1) >= 0.95


def test_seed_in_soft_tissue_names_the_key_and_the_hu_there():
    p = variant("default")
    soft = np.argwhere((p.labels == 0) & (p.hu > 20) & (p.hu < 80))[0]
    seed = (p.affine @ [*soft, 1.0])[:3].tolist()
    with pytest.raises(SegmentationError, match=r"^config key datasets.ct1.seed_mm: .* not inside any bone \(\d+ HU"):
        segment_bone(p.hu, p.affine, seed_mm=seed, seed_key="datasets.ct1.seed_mm")


def test_seed_in_the_marrow_canal_or_a_trabecular_end_is_inside_the_bone():
    p = variant("thin_ends")
    whole = segmented("thin_ends").mask
    for region in ((p.labels == 1) & (p.hu < -20), (p.labels == 1) & (p.hu > 100) & (p.hu < 250)):
        point = np.argwhere(region & whole)[0]
        seg = segment_bone(p.hu, p.affine, seed_mm=(p.affine @ [*point, 1.0])[:3].tolist())
        assert np.array_equal(seg.mask, whole)


def test_threshold_neighbour_jump_is_the_carpal_merge_signature(tmp_path, caplog):
    """Issue 15: the threshold method at 250 HU merges the carpals into the radius (249 mm instead of 241)."""
    from pipeline.ct.volume_io import write_volume
    from pipeline.mesh.segmentation import run_segmentation

    p = variant("default")
    write_volume(tmp_path / "ct.nrrd", p.hu, p.affine)
    settings = {**DEFAULT_SETTINGS, "method": "threshold", "threshold_hu": 250.0, "seed_mm": centre_seed(p)}
    with caplog.at_level(logging.WARNING, logger="pipeline.mesh.segmentation"):
        report = run_segmentation(tmp_path / "ct.nrrd", tmp_path / "m.nrrd", tmp_path / "r.json", settings)
    stability = report["stability"]
    references = {r["setting"]: r for r in stability["references"]}
    assert stability["jump"] and set(references) == {"threshold_hu 350", "method whole_bone"}
    # the carpals stay merged at 350 HU too; the whole-bone radius is ≥ 5 mm shorter
    assert stability["length_mm"] - references["method whole_bone"]["length_mm"] > 5.0
    assert "jump against a neighbouring setting" in caplog.text
    # the default method on the same phantom is stable
    report = run_segmentation(tmp_path / "ct.nrrd", tmp_path / "m2.nrrd", tmp_path / "r2.json", DEFAULT_SETTINGS)
    assert not report["stability"]["jump"]


@pytest.mark.parametrize("slices", [50, 80])
@pytest.mark.parametrize("reversed_order", [False, True])
def test_auto_finds_the_radius_on_a_wrist_scan(phantom, phantom_reversed, slices, reversed_order):
    """The distal 75–120 mm of the forearm (no elbow): both bones cut at the volume's edge, the wrist decides."""
    p = phantom_reversed if reversed_order else phantom
    n_k = p.hu.shape[2]
    start = n_k - slices if reversed_order else 0  # the wrist is at the last slice of the reversed phantom
    shift = np.eye(4)
    shift[2, 3] = start
    crop = slice(start, start + slices)
    seg = segment_bone(p.hu[:, :, crop], p.affine @ shift)
    assert seg.selection["rule"] == "wider at the wrist"
    assert seg.selection["elbow"] == "outside the volume (both bones cut there)"
    assert dice(seg.mask, p.labels[:, :, crop] == 1) >= 0.98


def test_an_elbow_in_view_is_no_wrist_and_stays_off_the_radius():
    """The capitulum over the radial head: one bone beyond the elbow, larger than the three carpals together.

    Weighing the bones beyond each end took the elbow for the wrist (no end clearly heavier); counting them
    finds the wrist. The joint is kept (< 1 % of the mask is the capitulum's). With 1.5 mm slices both ends
    are ties again (the tests above); at 1.25 mm slices every target holds.
    """
    p = forearm_phantom(0, variant="elbow")
    capitulum = (p.labels == 3) & (np.arange(p.hu.shape[2]) > p.hu.shape[2] // 2)[None, None, :]
    carpals = (p.labels == 3) & ~capitulum
    assert capitulum.sum() > carpals.sum()  # the elbow's one bone outweighs the wrist's three
    seg = segment_bone(p.hu, p.affine)
    assert seg.selection["wrist_from"].startswith("more separate bones (carpals) beyond that end (3 against 1)")
    truth = p.labels == 1
    assert dice(seg.mask, truth) >= 0.95 and np.sum(seg.mask & capitulum) <= 0.01 * truth.sum()
    fine = forearm_phantom(0, variant="elbow", slice_mm=1.25)
    fine_seg = segment_bone(fine.hu, fine.affine)
    mask = fine_seg.mask
    assert_meets_the_targets(mask, fine)
    assert not any(end["cut_plane"] for end in end_checks(mask, fine.hu, fine.affine, fine_seg.labels)["ends"])


def test_auto_finds_the_radius_with_the_hand_in_view():
    """A forearm CT reaching into the hand: metacarpals lie side by side as the forearm's bones do.

    Before, each pair of neighbouring metacarpals counted as one more forearm and ``auto`` stopped with "found 2
    forearms"; a pair of less than half the heaviest pair's volume is no forearm, and the metacarpals count with
    the carpals beyond the wrist. At 1.25 mm slices (no tie) every target holds.
    """
    p = forearm_phantom(0, variant="hand", slice_mm=1.25)
    seg = segment_bone(p.hu, p.affine)
    lengths = [length for length, _ in long_bones_of(seg.labels, p.affine)]
    assert sum(length < 0.25 * lengths[0] for length in lengths) >= 2  # metacarpals found as long bones
    assert seg.selection["rule"] == "wider at the wrist"
    truth = p.labels == 1
    assert_meets_the_targets(seg.mask, p)
    assert np.sum(seg.mask & (p.labels >= 2)) <= 0.01 * truth.sum()
    assert not any(end["cut_plane"] for end in end_checks(seg.mask, p.hu, p.affine, seg.labels)["ends"])


@pytest.mark.parametrize("slices", [80, 100])
def test_auto_finds_the_radius_on_a_wrist_scan_with_the_hand(slices):
    """The hand and the distal 56 / 86 mm of the radius: metacarpals as long as half the forearm bones in view
    (47 mm against 58 / 88 mm), so only their weight tells them from a forearm (1 against 19–23 cm³)."""
    p = forearm_phantom(0, variant="hand")
    crop = slice(0, slices)  # the hand is at the first slice
    seg = segment_bone(p.hu[:, :, crop], p.affine)
    long_bones = long_bones_of(seg.labels, p.affine)
    assert sum(length >= 0.5 * long_bones[0][0] for length, _ in long_bones) >= 4  # radius, ulna, metacarpals
    assert seg.selection["rule"] == "wider at the wrist"
    assert dice(seg.mask, p.labels[:, :, crop] == 1) >= 0.98


def test_both_forearms_in_view_list_each_radius_and_a_pasted_one_is_segmented(phantom):
    """A right forearm beside its mirror image (a left one): two pairs of long bones side by side.

    Before, the two longest bones (the ulnas) were taken as one forearm and their centroids offered as the
    radius's; now each forearm's radius is listed, and pasting either into seed_mm selects that radius.
    """
    n = phantom.hu.shape[0]
    hu = np.concatenate([phantom.hu[::-1], phantom.hu], axis=0)
    truth = np.concatenate([phantom.labels[::-1], phantom.labels], axis=0) == 1
    affine = phantom.affine.copy()
    affine[0, 3] -= n * affine[0, 0]
    with pytest.raises(SegmentationError, match=r"^config key segmentation.select: auto found 2 forearms") as err:
        segment_bone(hu, affine)
    assert "\n" not in str(err.value)
    centroids = re.findall(r"\[(-?[\d.]+), (-?[\d.]+), (-?[\d.]+)\]", str(err.value))
    assert len(centroids) == 2
    segs = [segment_bone(hu, affine, seed_mm=[float(x) for x in c]) for c in centroids]
    left, right = np.zeros_like(truth), np.zeros_like(truth)
    left[:n], right[n:] = truth[:n], truth[n:]
    assert dice(segs[0].mask, left) >= 0.98 and dice(segs[1].mask, right) >= 0.98
    # each radius' neighbour is its own arm's ulna, on its side of the boundary between the two halves
    boundary_x = affine[0, 3] + (n - 0.5) * affine[0, 0]
    for seg, on_left in zip(segs, (True, False)):
        for end in neighbour_at_ends(seg.labels, seg.target, affine)["ends"]:
            assert (end["neighbour_centroid_mm"][0] < boundary_x) == on_left


def test_a_cast_around_the_forearm_is_left_out_and_the_radius_found(caplog):
    """A 4 mm shell at 700 HU (plaster) 2 mm outside the skin: before, auto took it for a long bone and stopped,
    and with a seed its filled inside cost the radius 15 % of its volume (Dice 0.917)."""
    p = forearm_phantom(0, fov_mm=130.0)
    spacing = np.array([p.affine[0, 0], p.affine[1, 1], p.affine[2, 2]])
    outside = ndi.distance_transform_edt(~ndi.binary_fill_holes(p.hu > -500), sampling=spacing)
    shell = (outside > 2.0) & (outside <= 6.0)
    hu = p.hu.copy()
    hu[shell] = 700.0 + np.random.default_rng(0).normal(0.0, 20.0, shell.sum())
    with caplog.at_level(logging.WARNING, logger="pipeline.mesh.segmentation"):
        seg = segment_bone(hu, p.affine)
    assert "left out 1 bright shell(s) enclosing the bones" in caplog.text
    assert seg.selection["rule"] == "wider at the wrist"
    assert dice(seg.mask, p.labels == 1) >= 0.99
