"""Bring your own image or segmentation, seeds in Slicer's frames, the QC figure (issue 9)."""

from __future__ import annotations

import json

import nibabel
import numpy as np
import pytest

from pipeline.ct.phantom import forearm_phantom
from pipeline.ct.volume_io import (
    VolumeFormatError,
    import_volume,
    label_mask,
    read_label_volume,
    read_user_volume,
    read_volume,
    write_volume,
)
from pipeline.mesh.segmentation import (
    DEFAULT_SETTINGS,
    SegmentationError,
    neighbour_at_ends,
    read_slicer_point,
    resolve_seed,
    run_segmentation,
    with_dataset_overrides,
)
from pipeline.mesh.segmentation_qc import run_segmentation_qc

LPS_TO_RAS = np.diag([-1.0, -1.0, 1.0, 1.0])


@pytest.fixture(scope="module")
def small():
    """A small forearm (80 mm radius at 2 mm × 3 mm voxels) and its ground truth, for file round trips."""
    return forearm_phantom(0, length_mm=80, pixel_mm=1.5, slice_mm=2.0, fov_mm=72)


def nifti(path, array, affine_lps, qform_code=1, sform_code=1):
    image = nibabel.Nifti1Image(array, LPS_TO_RAS @ affine_lps)
    image.set_qform(LPS_TO_RAS @ affine_lps, qform_code)
    image.set_sform(LPS_TO_RAS @ affine_lps, sform_code)
    if qform_code == 0 and sform_code == 0:
        image.header["qform_code"] = image.header["sform_code"] = 0
    nibabel.save(image, str(path))
    return path


def test_nifti_volume_is_placed_in_lps_and_imported_without_identifiers(tmp_path, small):
    path = nifti(tmp_path / "DOE_JANE_ct.nii.gz", small.hu, small.affine)
    hu, affine = read_user_volume(path)
    assert np.allclose(affine, small.affine, atol=1e-5) and np.allclose(hu, small.hu)
    metadata = import_volume(path, tmp_path / "out" / "volume.nrrd", tmp_path / "out" / "metadata.json", "ct1")
    again, again_affine = read_volume(tmp_path / "out" / "volume.nrrd")
    assert np.array_equal(again, small.hu.astype(np.float32)) and np.allclose(again_affine, small.affine, atol=1e-5)
    text = (tmp_path / "out" / "metadata.json").read_text()
    assert "DOE" not in text and str(tmp_path) not in text and metadata["source_format"] == "nifti"


def test_nifti_without_orientation_is_refused_naming_the_key(tmp_path, small):
    path = nifti(tmp_path / "ct.nii", small.hu, small.affine, qform_code=0, sform_code=0)
    with pytest.raises(VolumeFormatError, match=r"^config key datasets.ct1.volume: ct.nii has no orientation"):
        import_volume(path, tmp_path / "out" / "volume.nrrd", tmp_path / "out" / "m.json", "ct1")
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_label_map_on_the_ct_grid_replaces_the_segmentation(tmp_path, small):
    write_volume(tmp_path / "ct.nrrd", small.hu, small.affine)
    labels = np.where(small.labels == 1, 7, np.where(small.labels == 2, 3, 0)).astype(np.uint8)
    # stored with the first axis flipped and the last two swapped, as a NIfTI export may be: same voxels
    flip = np.array([[-1.0, 0, 0, labels.shape[0] - 1], [0, 0, 1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])
    stored = np.ascontiguousarray(np.transpose(labels[::-1], (0, 2, 1)))
    path = nifti(tmp_path / "seg.nii.gz", stored, small.affine @ flip)
    report = run_segmentation(
        tmp_path / "ct.nrrd", tmp_path / "m.nrrd", tmp_path / "r.json", DEFAULT_SETTINGS, user_mask=path, user_label=7
    )
    mask, _ = read_volume(tmp_path / "m.nrrd")
    assert np.array_equal(mask > 0, small.labels == 1)
    assert report["selection"] == {"rule": "user label map", "label": 7} and report["voxels"] == (labels == 7).sum()
    # the map's other bone (3, the ulna) is the neighbour whose side at the wrist sets the lateral one
    truth = neighbour_at_ends(small.labels.astype(np.int32), 1, small.affine)
    assert report["n_bones_found"] == 2
    for end, true_end in zip(report["neighbour_long_bone"]["ends"], truth["ends"]):
        assert np.allclose(end["neighbour_centroid_mm"], true_end["neighbour_centroid_mm"], atol=1e-9)


def test_label_map_errors_say_what_differs(tmp_path, small):
    shape, affine = small.hu.shape, small.affine
    labels = (small.labels == 1).astype(np.uint8)
    shifted = affine.copy()
    shifted[:3, 3] += [0.5, 0.0, 0.0]
    cases = [
        (nifti(tmp_path / "a.nii.gz", labels, shifted), 1, r"not on the CT's voxel grid: it has its origin 0.500 mm"),
        (nifti(tmp_path / "b.nii.gz", labels[:, :, 1:], affine), 1, r"size \[\d+, \d+, \d+\] voxels, the CT's is"),
        (nifti(tmp_path / "c.nii.gz", labels, affine @ np.diag([1, 1, 2.0, 1])), 1, r"voxel size \[1.5, 1.5, 4.0\]"),
        (
            nifti(tmp_path / "d.nii.gz", labels * 4, affine),
            2,
            r"^config key datasets.ct1.label: label 2 is absent .*4\)",
        ),
    ]
    for path, label, message in cases:
        with pytest.raises(VolumeFormatError, match=message):
            # as run_segmentation reads a user map: the whole volume on the CT grid, then the label
            label_mask(
                read_label_volume(path, shape, affine, key="datasets.ct1.mask"),
                label,
                path.name,
                key="datasets.ct1.mask",
            )
    write_volume(tmp_path / "ct.nrrd", small.hu, affine)
    with pytest.raises(VolumeFormatError):
        run_segmentation(
            tmp_path / "ct.nrrd",
            tmp_path / "res" / "m.nrrd",
            tmp_path / "res" / "r.json",
            DEFAULT_SETTINGS,
            user_mask=cases[0][0],
            user_label=1,
        )
    assert not (tmp_path / "res").exists() or not any((tmp_path / "res").iterdir())


def test_seed_frames_ras_lps_and_slicer_point_lists(tmp_path):
    point_lps = np.array([-185.0, 30.0, -480.0])
    for system, stored in (("LPS", point_lps), ("RAS", point_lps * [-1, -1, 1])):
        doc = {
            "markups": [{"type": "Fiducial", "coordinateSystem": system, "controlPoints": [{"position": list(stored)}]}]
        }
        (tmp_path / f"{system}.mrk.json").write_text(json.dumps(doc))
        assert np.allclose(read_slicer_point(tmp_path / f"{system}.mrk.json"), point_lps)
    ras = {**DEFAULT_SETTINGS, "seed_ras_mm": [185.0, -30.0, -480.0]}
    assert np.allclose(resolve_seed(ras)[0], point_lps)
    # a dataset's seed (any kind) replaces the block's, and errors name the dataset's key
    merged = with_dataset_overrides({**DEFAULT_SETTINGS, "seed_mm": [1.0, 2.0, 3.0]}, {"seed_ras_mm": [1, 2, 3]}, "ct1")
    assert merged["seed_mm"] is None and merged["seed_key"] == "datasets.ct1.seed_ras_mm"
    two = {"markups": [{"controlPoints": [{"position": [0, 0, 0]}, {"position": [1, 1, 1]}]}]}
    (tmp_path / "two.mrk.json").write_text(json.dumps(two))
    with pytest.raises(SegmentationError, match="two.mrk.json holds 2 control points"):
        read_slicer_point(tmp_path / "two.mrk.json", "datasets.ct1.seed_file")
    with pytest.raises(SegmentationError, match=r"^config key segmentation.seed_ras_mm: give one of"):
        resolve_seed({**DEFAULT_SETTINGS, "seed_mm": [0, 0, 0], "seed_ras_mm": [0, 0, 0]})


def test_ras_seed_selects_the_same_bone_as_its_lps_twin(small):
    from pipeline.mesh.segmentation import segment_bone

    idx = np.argwhere(small.labels == 2)
    lps = (small.affine @ [*idx[np.argmin(np.linalg.norm(idx - idx.mean(0), axis=1))], 1.0])[:3]
    by_lps = segment_bone(small.hu, small.affine, seed_mm=lps.tolist())
    by_ras = segment_bone(small.hu, small.affine, seed_ras_mm=(lps * [-1, -1, 1]).tolist())
    assert np.array_equal(by_lps.mask, by_ras.mask) and by_ras.selection["seed_key"] == "segmentation.seed_ras_mm"


def test_qc_figure_and_report_checks_are_written(tmp_path, small):
    write_volume(tmp_path / "ct.nrrd", small.hu, small.affine)
    write_volume(tmp_path / "truth.nrrd", (small.labels == 1).astype(np.uint8), small.affine)
    # at 1.5 mm × 2 mm voxels the carpals merge, so auto is told where the wrist is (the phantom's first slice)
    settings = {**DEFAULT_SETTINGS, "distal_end": "first_slice"}
    report = run_segmentation(
        tmp_path / "ct.nrrd", tmp_path / "m.nrrd", tmp_path / "r.json", settings, tmp_path / "truth.nrrd"
    )
    assert report["selection"]["wrist_from"] == "distal_end first_slice" and report["dice"] >= 0.9
    assert {e["end"] for e in report["end_checks"]["ends"]} == {"first_slice end", "last_slice end"}
    assert report["touches_volume_edge"] is False and "jump" in report["stability"]
    run_segmentation_qc(tmp_path / "ct.nrrd", tmp_path / "m.nrrd", tmp_path / "r.json", tmp_path / "qc.png")
    png = (tmp_path / "qc.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 50_000
