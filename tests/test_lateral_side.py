"""The radius' lateral (scaphoid) side from the ulna at the wrist: ``fe.physiological.lateral`` ulna / auto.

References: the phantom's truth labels (radius 1, ulna 2) and, for the fossae, the whole bone's bow rule
(tests/test_fe_sites.py checks that one on left, right and reversed tubes). A scan of the distal forearm only
(the usual clinical wrist CT) shows no bow; the ulna at the wrist still sets the side.
"""

from __future__ import annotations

import numpy as np
import pytest

from pipeline.fe import sites
from pipeline.fe.errors import FEInputError
from pipeline.mesh.bone_axes import bone_axes, with_distal_neighbour
from pipeline.mesh.segmentation import neighbour_at_ends, segment_bone
from pipeline.tetra import tet_volumes_mm3

WRIST_SCAN_MM = 95.0  # the distal part a wrist CT covers
ARTICULAR_DEPTH_MM = 15.0  # fe.physiological.articular_depth_mm default


def axes_of(points, tets, affine):
    return bone_axes(points[tets].mean(axis=1), tet_volumes_mm3(points, tets), points, affine[:3, 2], "first_slice")


def fossae_of(points, tets, axes, rule):
    faces, normals = sites.boundary_faces(points, tets)
    articular = sites.articular_faces(points, faces, normals, axes, ARTICULAR_DEPTH_MM, 45.0)
    lateral, bow = sites.lateral_direction(points, tets, axes, rule)
    return sites.fossae(points, faces, articular, axes, lateral, bow)


@pytest.fixture(scope="module")
def whole(phantom, phantom_segmentation, phantom_mesh):
    points, tets = phantom_mesh.points_mm[: phantom_mesh.n_corner], phantom_mesh.tet4
    neighbour = neighbour_at_ends(phantom_segmentation.labels, phantom_segmentation.target, phantom.affine)
    return points, tets, with_distal_neighbour(axes_of(points, tets, phantom.affine), neighbour)


def test_the_ulna_found_at_each_end_is_where_the_truth_has_it(phantom, phantom_segmentation):
    found = neighbour_at_ends(phantom_segmentation.labels, phantom_segmentation.target, phantom.affine)
    truth = neighbour_at_ends(phantom.labels.astype(np.int32), 1, phantom.affine)
    for end, true_end in zip(found["ends"], truth["ends"]):
        for key in ("target_centroid_mm", "neighbour_centroid_mm"):
            assert np.linalg.norm(np.subtract(end[key], true_end[key])) < 1.5
        # the phantom is a right forearm with the radius lateral, towards −x, of the ulna
        assert end["target_centroid_mm"][0] - end["neighbour_centroid_mm"][0] < -10.0


def test_on_the_whole_bone_the_ulna_and_the_bow_give_the_same_fossae(whole):
    points, tets, axes = whole
    by_bow, by_ulna = fossae_of(points, tets, axes, "bow"), fossae_of(points, tets, axes, "ulna")
    assert np.array_equal(by_bow["scaphoid"], by_ulna["scaphoid"])
    assert np.array_equal(fossae_of(points, tets, axes, "auto")["scaphoid"], by_ulna["scaphoid"])


def test_a_wrist_scan_has_no_bow_but_the_ulna_sets_the_scaphoid_side(phantom, whole):
    points, tets, axes = whole
    reference = fossae_of(points, tets, axes, "bow")
    s = (points - np.asarray(axes["proximal_point_mm"])) @ np.asarray(axes["long_axis"])
    distal = tets[(s[tets] >= axes["length_mm"] - WRIST_SCAN_MM).all(axis=1)]
    used, tets_cut = np.unique(distal, return_inverse=True)
    points_cut, tets_cut = points[used], tets_cut.reshape(-1, 4)
    # that scan: the slices of the distal 95 mm (the wrist is at the first slice), segmented with a seed in the radius
    k_end = int(np.nonzero((phantom.labels == 1).any(axis=(0, 1)))[0].min() + WRIST_SCAN_MM / phantom.affine[2, 2])
    hu = phantom.hu[:, :, :k_end]
    seed = np.argwhere(phantom.labels[:, :, : k_end - 10] == 1).mean(axis=0)
    scan = segment_bone(hu, phantom.affine, seed_mm=(phantom.affine @ [*seed, 1.0])[:3].tolist())
    assert scan.touches_edge
    neighbour = neighbour_at_ends(scan.labels, scan.target, phantom.affine)
    cut_axes = with_distal_neighbour(axes_of(points_cut, tets_cut, phantom.affine), neighbour)
    assert cut_axes["length_mm"] == pytest.approx(WRIST_SCAN_MM, abs=2.0)
    with pytest.raises(FEInputError, match=r"^config key fe\.physiological\.lateral: the shaft's bow .* ulna"):
        fossae_of(points_cut, tets_cut, cut_axes, "bow")
    for rule in ("ulna", "auto"):
        found = fossae_of(points_cut, tets_cut, cut_axes, rule)
        for name in ("scaphoid", "lunate"):
            assert np.linalg.norm(np.subtract(found[f"{name}_centre_mm"], reference[f"{name}_centre_mm"])) < 2.0
            assert found[f"{name}_area_mm2"] == pytest.approx(reference[f"{name}_area_mm2"], rel=0.05)


def test_a_left_arm_puts_the_scaphoid_on_the_other_side(whole):
    points, tets, axes = whole
    right = fossae_of(points, tets, axes, "ulna")
    mirror = np.array([-1.0, 1.0, 1.0])
    mirrored = {
        key: (np.asarray(value) * mirror).tolist() if key.endswith("_mm") and key != "length_mm" else value
        for key, value in axes.items()
        if key not in ("long_axis", "second_axis", "third_axis")
    }
    mirrored |= {key: (np.asarray(axes[key]) * mirror).tolist() for key in ("long_axis", "second_axis", "third_axis")}
    left = fossae_of(points * mirror, tets[:, [0, 2, 1, 3]], mirrored, "ulna")
    assert right["scaphoid_centre_mm"][0] < right["lunate_centre_mm"][0] - 8.0  # right arm: lateral is −x
    assert left["scaphoid_centre_mm"][0] > left["lunate_centre_mm"][0] + 8.0
    assert left["scaphoid_area_mm2"] == pytest.approx(right["scaphoid_area_mm2"], rel=1e-9)


def test_without_the_ulna_auto_is_the_bow_and_ulna_names_the_key(whole):
    points, tets, axes = whole
    alone = with_distal_neighbour(axes, None)
    assert np.array_equal(
        fossae_of(points, tets, alone, "auto")["scaphoid"], fossae_of(points, tets, axes, "bow")["scaphoid"]
    )
    with pytest.raises(FEInputError, match=r"^config key fe\.physiological\.lateral: ulna, but .* no other long bone"):
        fossae_of(points, tets, alone, "ulna")
    close = {
        **axes,
        "neighbour_distal_band_centroid_mm": (
            np.asarray(axes["distal_band_centroid_mm"]) + 3.0 * np.asarray(axes["second_axis"])
        ).tolist(),
    }
    with pytest.raises(FEInputError, match=r"lies 3\.0 mm from the radius across the long axis"):
        fossae_of(points, tets, close, "ulna")
