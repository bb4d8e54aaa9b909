"""Bad DICOM input: each case fails with one line naming the file, tag or config key, and writes nothing."""

import shutil

import numpy as np
import pydicom
import pytest

from pipeline.ct.dicom_io import DicomSeriesError, ingest_ct, write_ct_series
from pipeline.ct.phantom import synthetic_patient_tags, write_phantom_dataset
from pipeline.ct.volume_io import read_volume

SMALL = dict(length_mm=60, pixel_mm=2.0, slice_mm=3.0, fov_mm=60)


@pytest.fixture(scope="module")
def pristine(tmp_path_factory):
    root = tmp_path_factory.mktemp("pristine")
    phantom = write_phantom_dataset(root / "dicom", root / "truth.nrrd", seed=4, **SMALL)
    return root / "dicom", phantom


@pytest.fixture
def series(pristine, tmp_path):
    """A fresh, editable copy of the small phantom series."""
    shutil.copytree(pristine[0], tmp_path / "dicom")
    return tmp_path / "dicom"


def slice_file(folder, k):
    return folder / f"CT{k + 1:04d}.dcm"  # ascending order: instance k + 1 is slice k


def edit(path, change):
    ds = pydicom.dcmread(path)
    change(ds)
    ds.save_as(path)


def fails(folder, tmp_path, match, error=DicomSeriesError, **kwargs):
    out = tmp_path / "out"
    with pytest.raises(error, match=match) as info:
        ingest_ct(folder, out / "volume.nrrd", out / "metadata.json", dataset="mine", **kwargs)
    message = str(info.value)
    assert "\n" not in message
    assert not out.exists() or not any(out.iterdir()), "partial output written"
    return message


def test_missing_and_empty_folder(tmp_path):
    fails(tmp_path / "nowhere", tmp_path, r"dicom_dir .*nowhere: folder not found", error=FileNotFoundError)
    (tmp_path / "empty").mkdir()
    fails(tmp_path / "empty", tmp_path, r"dicom_dir .*empty: folder is empty")


def test_folder_without_dicom(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "a.txt").write_text("hello")
    (tmp_path / "docs" / "b.bin").write_bytes(bytes(range(256)) * 4)
    fails(tmp_path / "docs", tmp_path, r"dicom_dir .*docs: no DICOM image files among 2 files")


def test_several_series_need_series_uid(series, tmp_path, pristine):
    _, phantom = pristine
    write_ct_series(series / "second", phantom.hu, phantom.affine, synthetic_patient_tags(4), "another series")
    uids = sorted({str(pydicom.dcmread(p, stop_before_pixels=True).SeriesInstanceUID) for p in series.rglob("*.dcm")})
    message = fails(series, tmp_path, r"2 CT series, set config key datasets\.mine\.series_uid to one of")
    assert all(f"{uid} (CT, {phantom.hu.shape[2]} files)" in message for uid in uids)
    fails(series, tmp_path, r"datasets\.mine\.series_uid 1\.2\.3 not found", series_uid="1.2.3")
    metadata = ingest_ct(series, tmp_path / "ok" / "v.nrrd", tmp_path / "ok" / "m.json", series_uid=uids[1])
    assert metadata["slice_count"] == phantom.hu.shape[2]


def test_missing_slice_names_the_gap(series, tmp_path):
    slice_file(series, 7).unlink()
    fails(
        series,
        tmp_path,
        r"missing slice between files .*CT0007\.dcm .* and .*CT0009\.dcm .*gap 6\.000 mm, "
        r"expected 3\.000 mm",
    )


def test_duplicate_slice(series, tmp_path):
    shutil.copy(slice_file(series, 5), series / "copy_of_slice.dcm")
    fails(
        series,
        tmp_path,
        r"CT0006\.dcm.*copy_of_slice\.dcm.*duplicate slice position|"
        r"copy_of_slice\.dcm.*CT0006\.dcm.*duplicate slice position",
    )


@pytest.mark.parametrize(
    "keyword,value,shown",
    [
        ("Rows", 20, "Rows 20 differs from 30"),
        ("Columns", 31, "Columns 31 differs from 30"),
        ("PixelSpacing", ["2.5", "2.5"], r"PixelSpacing \[2\.5, 2\.5\] differs from \[2, 2\]"),
        ("ImageOrientationPatient", ["1", "0", "0", "0", "0", "-1"], "ImageOrientationPatient .* differs"),
    ],
)
def test_inconsistent_geometry_between_files(series, tmp_path, keyword, value, shown):
    edit(slice_file(series, 3), lambda ds: setattr(ds, keyword, value))
    fails(series, tmp_path, rf"file .*CT0004\.dcm: {shown}")


def test_localizer_in_the_series_is_skipped_and_multi_frame_refused(series, tmp_path):
    scout = series / "scout.dcm"
    shutil.copy(slice_file(series, 0), scout)

    def make_scout(ds):
        ds.ImageType = ["ORIGINAL", "PRIMARY", "LOCALIZER"]
        ds.ImageOrientationPatient = ["1", "0", "0", "0", "0", "-1"]

    edit(scout, make_scout)
    metadata = ingest_ct(series, tmp_path / "ok" / "v.nrrd", tmp_path / "ok" / "m.json")
    assert metadata["skipped_files"] == 1
    scout.unlink()
    edit(slice_file(series, 4), lambda ds: setattr(ds, "NumberOfFrames", 2))
    fails(series, tmp_path, r"file .*CT0005\.dcm: NumberOfFrames \(0028,0008\) is 2; multi-frame")


def test_gantry_tilt(series, tmp_path):
    edit(slice_file(series, 2), lambda ds: setattr(ds, "GantryDetectorTilt", "15"))
    fails(series, tmp_path, r"CT0003\.dcm: GantryDetectorTilt \(0018,1120\) is 15 deg")
    edit(slice_file(series, 2), lambda ds: setattr(ds, "GantryDetectorTilt", "0"))
    for k in range(len(list(series.glob("*.dcm")))):  # positions that shear sideways with z
        edit(slice_file(series, k), lambda ds, k=k: ds.ImagePositionPatient.__setitem__(1, str(-20 + 0.5 * k)))
    fails(series, tmp_path, r"ImagePositionPatient drifts .* deg off the slice normal \(gantry tilt\)")


def test_non_ct_modality(series, tmp_path):
    for path in series.glob("*.dcm"):
        edit(path, lambda ds: setattr(ds, "Modality", "MR"))
    fails(series, tmp_path, r"no CT series \(Modality \(0008,0060\) found: [0-9.]+ \(MR, \d+ files\)\)")
    uid = str(pydicom.dcmread(slice_file(series, 0)).SeriesInstanceUID)
    fails(series, tmp_path, r"file .*: Modality \(0008,0060\) is 'MR', not 'CT'", series_uid=uid)


@pytest.mark.parametrize("keyword,tag", [("RescaleIntercept", "0028,1052"), ("RescaleSlope", "0028,1053")])
def test_missing_rescale_tags(series, tmp_path, keyword, tag):
    edit(slice_file(series, 9), lambda ds: delattr(ds, keyword))
    fails(series, tmp_path, rf"file .*CT0010\.dcm: missing tag {keyword} \({tag}\)")


@pytest.mark.filterwarnings("ignore:End of file reached before delimiter")
def test_truncated_pixel_data(series, tmp_path, pristine):
    path = slice_file(series, 11)
    path.write_bytes(path.read_bytes()[:-300])
    fails(series, tmp_path, r"file .*CT0012\.dcm: PixelData \(7FE0,0010\) is truncated: 1500 bytes, expected 1800")

    _, phantom = pristine
    rle = tmp_path / "rle"
    write_ct_series(rle, phantom.hu, phantom.affine, {}, "rle", transfer_syntax="rle_lossless")
    path = slice_file(rle, 11)
    path.write_bytes(path.read_bytes()[:-300])
    fails(rle, tmp_path, r"file .*CT0012\.dcm: PixelData \(7FE0,0010\) is missing or truncated")


def blank(path, rows, cols):
    """Replace part of a slice by air (stored 24 = −1000 HU), as a failed reconstruction or export does."""

    def change(ds):
        pixels = ds.pixel_array.copy()
        pixels[rows, cols] = 24
        ds.PixelData = pixels.tobytes()

    edit(path, change)


def test_partly_blanked_slice_is_an_error_unless_repair_is_allowed(series, tmp_path):
    untouched = ingest_ct(series, tmp_path / "ref" / "v.nrrd", tmp_path / "ref" / "m.json")
    assert untouched["repaired_slices"] == []
    reference, _ = read_volume(tmp_path / "ref" / "v.nrrd")
    k, rows, cols = 12, slice(8, 20), slice(5, 17)  # j rows, i columns: across radius, ulna and muscle
    blank(slice_file(series, k), rows, cols)
    fails(
        series,
        tmp_path,
        rf"partly blanked slices: slice {k} \(file .*CT0013\.dcm, \d+ mm² of air where its "
        r"neighbours have tissue\); set config key ct\.repair_blanked_slices: true",
    )

    out = tmp_path / "repaired"
    metadata = ingest_ct(series, out / "v.nrrd", out / "m.json", repair_blanked_slices=True)
    assert [entry["index"] for entry in metadata["repaired_slices"]] == [k]
    repaired, _ = read_volume(out / "v.nrrd")
    region = (cols, rows, k)
    tissue = reference[region] > -900
    assert tissue.mean() > 0.9
    error = np.abs(repaired[region] - reference[region])[tissue]
    blank_error = np.abs(-1000.0 - reference[region])[tissue]
    # interpolating two noisy neighbours: ≈ noise level (σ 20 HU) in soft tissue, more at moving bone edges
    assert np.median(error) < 35 and error.mean() < 50
    assert blank_error.mean() > 900
    assert np.array_equal(np.delete(repaired, k, axis=2), np.delete(reference, k, axis=2))
