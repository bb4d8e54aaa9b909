"""Bad DICOM input: each case fails with one line naming the dataset, the file (relative to dicom_dir) and the
tag or config key, never the folder's path, and writes nothing; the few hostile-looking inputs that are fine
(no preamble, symlinked folders, a scout, an unreadable KVP) are accepted with correct output."""

import logging
import os
import shutil

import numpy as np
import pydicom
import pytest
from pydicom.dataelem import RawDataElement
from pydicom.tag import Tag

from pipeline.ct.dicom_io import DicomSeriesError, dicom_folder_fingerprint, ingest_ct, write_ct_series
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
    """A fresh, editable copy of the small phantom series, in a folder named like a PACS export's."""
    folder = tmp_path / "SURNAME_NAME_PID0042"
    shutil.copytree(pristine[0], folder)
    return folder


def slice_file(folder, k):
    return folder / f"CT{k + 1:04d}.dcm"  # ascending order: instance k + 1 is slice k


def n_slices(folder):
    return len(list(folder.glob("CT*.dcm")))


def edit(path, change):
    ds = pydicom.dcmread(path)
    change(ds)
    ds.save_as(path)


def set_raw(keyword, stored):
    """An edit storing ``stored`` verbatim in a text tag (pydicom refuses to set malformed numbers itself)."""

    def change(ds):
        tag = Tag(keyword)
        value = stored.encode()
        value += b" " * (len(value) % 2)
        ds._dict[tag] = RawDataElement(tag, pydicom.datadict.dictionary_VR(tag), len(value), value, 0, False, True)

    return change


def fails(folder, tmp_path, match, error=DicomSeriesError, **kwargs):
    out = tmp_path / "out"
    with pytest.raises(error, match=match) as info:
        ingest_ct(folder, out / "volume.nrrd", out / "metadata.json", dataset="mine", **kwargs)
    message = str(info.value)
    assert message.startswith("dataset mine: ") and "\n" not in message
    assert str(tmp_path) not in message and "SURNAME" not in message, "the folder's path is in the message"
    assert not out.exists() or not any(out.iterdir()), "partial output written"
    return message


def ingests(folder, tmp_path, **kwargs):
    out = tmp_path / "ok"
    metadata = ingest_ct(folder, out / "volume.nrrd", out / "metadata.json", dataset="mine", **kwargs)
    hu, affine = read_volume(out / "volume.nrrd")
    return hu, affine, metadata


# ---- the folder ----


def test_missing_empty_and_non_folder(tmp_path):
    fails(
        tmp_path / "nowhere",
        tmp_path,
        r"^dataset mine: dicom_dir: folder not found \(config key datasets\.mine\.dicom_dir\)$",
        error=FileNotFoundError,
    )
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / ".DS_Store").write_text("")
    fails(tmp_path / "empty", tmp_path, r"dicom_dir: folder is empty")
    (tmp_path / "file.dcm").write_text("")
    fails(tmp_path / "file.dcm", tmp_path, r"dicom_dir: is a file, not a folder")


def test_folder_without_dicom(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "a.txt").write_text("hello")
    (tmp_path / "docs" / "b.bin").write_bytes(bytes(range(256)) * 4)
    fails(tmp_path / "docs", tmp_path, r"dicom_dir: no DICOM image files among 2 files")


def test_a_series_in_a_symlinked_folder_is_read_and_a_link_loop_ends(series, tmp_path, pristine):
    elsewhere = tmp_path / "elsewhere"
    series.rename(elsewhere)
    linked = tmp_path / "linked"
    linked.mkdir()
    (linked / "series").symlink_to(elsewhere, target_is_directory=True)
    (elsewhere / "loop").symlink_to(elsewhere, target_is_directory=True)  # a link back up
    (linked / "broken.dcm").symlink_to(tmp_path / "gone.dcm")
    hu, _, metadata = ingests(linked, tmp_path)
    assert metadata["slice_count"] == pristine[1].hu.shape[2]
    assert dicom_folder_fingerprint(linked) != dicom_folder_fingerprint(elsewhere)


def test_files_without_the_dicom_preamble_are_read(series, tmp_path, pristine):
    reference, _, _ = ingests(pristine[0], tmp_path / "reference")
    for path in series.glob("*.dcm"):  # bare datasets: no preamble, no file meta (implicit VR little endian)
        ds = pydicom.dcmread(path)
        del ds.file_meta
        ds.preamble = None
        pydicom.dcmwrite(path, ds, implicit_vr=True, little_endian=True, enforce_file_format=False)
        assert path.read_bytes()[128:132] != b"DICM"
    hu, _, metadata = ingests(series, tmp_path)
    assert np.array_equal(hu, reference) and metadata["skipped_files"] == 0


@pytest.mark.parametrize(
    "start,stop,found",
    [
        (140, 148, r"no SOPClassUID \(0008,0016\)"),  # the file meta's first element
        (300, 340, "a CT image"),  # the dataset's start
        (600, 700, "a CT image"),  # its middle: series and image tags lost
    ],
)
@pytest.mark.filterwarnings("ignore:Expected explicit VR")
def test_a_damaged_dicom_file_is_named_not_skipped(series, tmp_path, start, stop, found):
    path = slice_file(series, 6)
    data = bytearray(path.read_bytes())
    data[start:stop] = b"\xab" * (stop - start)
    path.write_bytes(bytes(data))
    fails(
        series,
        tmp_path,
        rf"^dataset mine: file CT0007\.dcm: a damaged DICOM file \(DICM marker, {found}, but no SeriesInstanceUID",
    )


# ---- the series ----


def test_several_series_need_series_uid(series, tmp_path, pristine):
    _, phantom = pristine
    write_ct_series(series / "second", phantom.hu, phantom.affine, synthetic_patient_tags(4), "another series")
    uids = sorted({str(pydicom.dcmread(p, stop_before_pixels=True).SeriesInstanceUID) for p in series.rglob("*.dcm")})
    message = fails(
        series,
        tmp_path,
        r"dicom_dir: 2 CT series \(SeriesInstanceUID \(0020,000E\)\), set config key datasets\.mine\.series_uid",
    )
    n = phantom.hu.shape[2]
    assert f"{uids[0]} (CT, {n} files, e.g. " in message and f"{uids[1]} (CT, {n} files, e.g. " in message
    assert "e.g. CT0001.dcm" in message and "e.g. second/CT0001.dcm" in message
    fails(series, tmp_path, r"config key datasets\.mine\.series_uid 1\.2\.3 not found", series_uid="1.2.3")
    _, _, metadata = ingests(series, tmp_path, series_uid=uids[1])
    assert metadata["slice_count"] == n


def test_non_ct_modality(series, tmp_path):
    edit(slice_file(series, 3), lambda ds: setattr(ds, "Modality", "MR"))
    fails(series, tmp_path, r"file CT0004\.dcm: Modality \(0008,0060\) is 'MR', not 'CT'")
    for path in series.glob("*.dcm"):
        edit(path, lambda ds: setattr(ds, "Modality", "MR"))
    fails(series, tmp_path, r"no CT series \(Modality \(0008,0060\) found: [0-9.]+ \(MR, \d+ files, e\.g\. CT0001")
    uid = str(pydicom.dcmread(slice_file(series, 0)).SeriesInstanceUID)
    fails(series, tmp_path, r"file CT0001\.dcm: Modality \(0008,0060\) is 'MR', not 'CT'", series_uid=uid)


def test_localizer_in_the_series_is_skipped(series, tmp_path):
    scout = series / "scout.dcm"
    shutil.copy(slice_file(series, 0), scout)

    def make_scout(ds):
        ds.ImageType = ["ORIGINAL", "PRIMARY", "LOCALIZER"]
        ds.ImageOrientationPatient = ["1", "0", "0", "0", "0", "-1"]

    edit(scout, make_scout)
    _, _, metadata = ingests(series, tmp_path)
    assert metadata["skipped_files"] == 1


def test_multi_frame_and_enhanced_ct_are_named_as_such(series, tmp_path):
    edit(slice_file(series, 4), lambda ds: setattr(ds, "NumberOfFrames", 2))
    fails(series, tmp_path, r"file CT0005\.dcm: NumberOfFrames \(0028,0008\) is 2; multi-frame images")

    def enhanced(ds):  # an Enhanced CT file keeps PixelSpacing etc. in functional groups, not at the top level
        ds.SOPClassUID = "1.2.840.10008.5.1.4.1.1.2.1"
        ds.NumberOfFrames = 40
        del ds.PixelSpacing, ds.ImageOrientationPatient, ds.ImagePositionPatient

    edit(slice_file(series, 4), enhanced)
    fails(
        series,
        tmp_path,
        r"file CT0005\.dcm: SOPClassUID \(0008,0016\) is Enhanced CT Image Storage, a multi-frame image with 40 "
        r"frames .*export the series as single-frame CT Image Storage files",
    )


def test_a_single_slice_is_not_a_volume(series, tmp_path):
    for path in sorted(series.glob("*.dcm"))[2:]:
        path.unlink()
    edit(slice_file(series, 1), lambda ds: setattr(ds, "ImageType", ["ORIGINAL", "PRIMARY", "LOCALIZER"]))
    fails(
        series,
        tmp_path,
        r"file CT0001\.dcm: the series has a single slice; a volume needs at least 2; files skipped: 1 localizer "
        r"\(scout\) images by ImageType \(0008,0008\) \(e\.g\. CT0002\.dcm\)$",
    )
    slice_file(series, 1).unlink()
    fails(series, tmp_path, r"file CT0001\.dcm: the series has a single slice; a volume needs at least 2$")


# ---- slice positions ----


def test_missing_slice_names_the_gap(series, tmp_path):
    slice_file(series, 7).unlink()
    fails(
        series,
        tmp_path,
        r"missing slice between files CT0007\.dcm .* and CT0009\.dcm .* by ImagePositionPatient \(0020,0032\): "
        r"gap 6\.000 mm, expected 3\.000 mm$",
    )


def test_missing_slice_names_a_damaged_file_that_may_be_it(series, tmp_path):
    path = slice_file(series, 7)
    path.write_bytes(path.read_bytes()[:100])  # cut before the DICM marker: no longer recognisable as DICOM
    fails(
        series,
        tmp_path,
        r"missing slice between files CT0007\.dcm .* and CT0009\.dcm .*; files skipped: 1 not DICOM "
        r"\(e\.g\. CT0008\.dcm\)$",
    )


def test_duplicate_slice(series, tmp_path):
    shutil.copy(slice_file(series, 5), series / "copy_of_slice.dcm")
    fails(series, tmp_path, r"files (CT0006|copy_of_slice)\.dcm and (copy_of_slice|CT0006)\.dcm: duplicate slice")


def test_uneven_spacing(series, tmp_path):
    edit(slice_file(series, 5), lambda ds: ds.ImagePositionPatient.__setitem__(2, str(ds.ImagePositionPatient[2] + 1)))
    fails(
        series, tmp_path, r"uneven slice spacing between files CT0005\.dcm and CT0006\.dcm .*ct\.spacing_tolerance_mm"
    )


def test_gantry_tilt(series, tmp_path):
    edit(slice_file(series, 2), lambda ds: setattr(ds, "GantryDetectorTilt", "15"))
    fails(series, tmp_path, r"file CT0003\.dcm: GantryDetectorTilt \(0018,1120\) is 15 deg")
    edit(slice_file(series, 2), lambda ds: setattr(ds, "GantryDetectorTilt", "0"))
    for k in range(n_slices(series)):  # positions that shear sideways with z
        edit(slice_file(series, k), lambda ds, k=k: ds.ImagePositionPatient.__setitem__(1, str(-20 + 0.5 * k)))
    fails(series, tmp_path, r"ImagePositionPatient \(0020,0032\) drifts .* deg off the slice normal \(gantry tilt\)")


def test_a_non_orthonormal_orientation_is_not_called_tilt(series, tmp_path):
    for path in series.glob("*.dcm"):
        edit(path, lambda ds: setattr(ds, "ImageOrientationPatient", ["1", "0", "0", "0", "0.8", "0.2"]))
    fails(
        series,
        tmp_path,
        r"file CT0001\.dcm: ImageOrientationPatient \(0020,0037\) \[1, 0, 0, 0, 0\.8, 0\.2\] is not two orthogonal "
        r"unit vectors \(\|row\| 1, \|column\| 0\.8246",
    )


# ---- header values ----


@pytest.mark.parametrize(
    "keyword,value,shown",
    [
        ("Rows", 20, r"Rows \(0028,0010\) 20 differs from 30 in file CT0001\.dcm"),
        ("Columns", 31, r"Columns \(0028,0011\) 31 differs from 30"),
        ("PixelSpacing", ["2.5", "2.5"], r"PixelSpacing \(0028,0030\) \[2\.5, 2\.5\] differs from \[2, 2\]"),
        (
            "ImageOrientationPatient",
            ["1", "0", "0", "0", "0", "-1"],
            r"ImageOrientationPatient \(0020,0037\) .* differs",
        ),
        ("PixelRepresentation", 0, r"PixelRepresentation \(0028,0103\) 0 differs from 1 in file CT0001\.dcm"),
        ("BitsStored", 12, r"BitsStored \(0028,0101\) 12 differs from 16"),
    ],
)
def test_inconsistent_geometry_or_pixel_format_between_files(series, tmp_path, keyword, value, shown):
    edit(slice_file(series, 3), lambda ds: setattr(ds, keyword, value))
    fails(series, tmp_path, rf"file CT0004\.dcm: {shown}")


@pytest.mark.parametrize(
    "keyword,stored,message",
    [
        ("RescaleSlope", "nan", r"RescaleSlope \(0028,1053\) is 'nan': not a finite number"),
        ("RescaleSlope", "1e999", r"RescaleSlope \(0028,1053\) is '1e999': not a finite number"),
        ("RescaleIntercept", "-1024,0", r"RescaleIntercept \(0028,1052\) is '-1024,0': not a decimal number"),
        ("RescaleIntercept", "abc", r"RescaleIntercept \(0028,1052\) is 'abc': not a decimal number"),
        (
            "ImagePositionPatient",
            "-30\\nan\\-600",
            r"ImagePositionPatient \(0020,0032\) is '-30\\\\nan\\\\-600': not a",
        ),
        ("ImagePositionPatient", "-30\\-20", r"ImagePositionPatient \(0020,0032\) is .*: 2 values, expected 3"),
        ("PixelSpacing", "inf\\2", r"PixelSpacing \(0028,0030\) is 'inf\\\\2': not a finite number"),
        ("PixelSpacing", "0\\2", r"PixelSpacing \(0028,0030\) is \[0, 2\] mm; both must be > 0"),
        ("ImageOrientationPatient", "1\\0\\0\\0\\1", r"ImageOrientationPatient \(0020,0037\) is .*: 5 values"),
        ("GantryDetectorTilt", "NaN", r"GantryDetectorTilt \(0018,1120\) is 'NaN': not a finite number"),
        ("NumberOfFrames", "one", r"NumberOfFrames \(0028,0008\) is 'one': not an integer"),
        ("RescaleSlope", "0", r"RescaleSlope \(0028,1053\) is 0; it must be > 0"),
        ("RescaleSlope", "1e38", r"HU after rescale span -3\.1e\+39 to 2\.\d+e\+41, outside the plausible CT range"),
        ("RescaleIntercept", "1" * 50 + "x", r"RescaleIntercept \(0028,1052\) is '1{39}…': not a decimal number"),
    ],
)
def test_malformed_or_non_finite_numbers_are_named(series, tmp_path, keyword, stored, message):
    edit(slice_file(series, 6), set_raw(keyword, stored))
    fails(series, tmp_path, rf"^dataset mine: file CT0007\.dcm: {message}")


@pytest.mark.parametrize(
    "keyword,value,message",
    [
        ("Rows", 0, r"Rows \(0028,0010\) is 0; an image has at least 1"),
        ("SamplesPerPixel", 3, r"SamplesPerPixel \(0028,0002\) is 3; a CT image has 1"),
        ("PhotometricInterpretation", "MONOCHROME1", r"PhotometricInterpretation \(0028,0004\) is 'MONOCHROME1'"),
        ("BitsAllocated", 12, r"BitsAllocated \(0028,0100\) is 12; expected 8, 16 or 32"),
        ("PixelRepresentation", 2, r"PixelRepresentation \(0028,0103\) is 2; expected 0"),
    ],
)
def test_impossible_pixel_format(series, tmp_path, keyword, value, message):
    edit(slice_file(series, 0), lambda ds: setattr(ds, keyword, value))
    fails(series, tmp_path, rf"file CT0001\.dcm: {message}")


@pytest.mark.parametrize("keyword,tag", [("RescaleIntercept", "0028,1052"), ("RescaleSlope", "0028,1053")])
def test_missing_rescale_tags(series, tmp_path, keyword, tag):
    edit(slice_file(series, 9), lambda ds: delattr(ds, keyword))
    fails(series, tmp_path, rf"file CT0010\.dcm: missing tag {keyword} \({tag}\)")


def test_missing_position(series, tmp_path):
    edit(slice_file(series, 2), lambda ds: delattr(ds, "ImagePositionPatient"))
    fails(series, tmp_path, r"file CT0003\.dcm: missing tag ImagePositionPatient \(0020,0032\)")


def test_rescale_slope_minus_one_on_every_file(series, tmp_path):
    for path in series.glob("*.dcm"):
        edit(path, set_raw("RescaleSlope", "-1"))
    fails(series, tmp_path, r"file CT0001\.dcm: RescaleSlope \(0028,1053\) is -1; it must be > 0")


def test_an_unreadable_descriptive_number_is_left_out_of_the_metadata(series, tmp_path, caplog):
    edit(slice_file(series, 0), set_raw("KVP", "120kV"))
    with caplog.at_level(logging.WARNING, logger="pipeline.ct.dicom_io"):
        _, _, metadata = ingests(series, tmp_path)
    assert metadata["kvp"] is None and metadata["slice_thickness_mm"] == 3.0
    assert "file CT0001.dcm: KVP (0018,0060) is '120kV': not a decimal number" in caplog.text
    assert str(tmp_path) not in caplog.text


def test_transfer_syntax_that_is_not_one(series, tmp_path):
    edit(slice_file(series, 1), lambda ds: setattr(ds.file_meta, "TransferSyntaxUID", "1.2.3.4"))
    fails(series, tmp_path, r"file CT0002\.dcm: TransferSyntaxUID \(0002,0010\) '1\.2\.3\.4' is not a transfer syntax")


# ---- sizes: checked before anything large is allocated ----


def test_huge_rows_and_columns_over_small_pixel_data_are_refused_before_allocating(series, tmp_path):
    def huge(ds):
        ds.Rows = ds.Columns = 65535

    for path in series.glob("*.dcm"):
        edit(path, huge)
    fails(
        series,
        tmp_path,
        r"file CT0001\.dcm: Rows \(0028,0010\) x Columns \(0028,0011\) = 65535 x 65535 at 16 bits needs 8589672450 "
        r"bytes of PixelData \(7FE0,0010\), but the whole file has \d+ bytes",
    )


def test_a_volume_larger_than_allowed_is_refused_before_allocating(tmp_path, pristine):
    _, phantom = pristine
    folder = tmp_path / "rle"
    write_ct_series(folder, phantom.hu, phantom.affine, {}, "rle", transfer_syntax="rle_lossless")
    for path in folder.glob("*.dcm"):  # compressed: the file size says nothing about the decoded size
        edit(path, lambda ds: setattr(ds, "Rows", 65535) or setattr(ds, "Columns", 65535))
    fails(folder, tmp_path, r"file CT0001\.dcm: Rows .* x slices = 65535 x 65535 x \d+ make a \d+ MB HU volume, more")
    fails(folder, tmp_path, r"more than config key ct\.max_volume_mb = 0\.01$", max_volume_mb=0.01)


@pytest.mark.parametrize("keyword,value", [("Rows", 20), ("Columns", 5), ("BitsAllocated", 8)])
def test_size_tags_smaller_than_the_pixel_data_in_every_file(series, tmp_path, keyword, value):
    """Consistent between files but wrong: pydicom would decode the first bytes into a garbled image."""

    def change(ds):
        setattr(ds, keyword, value)
        ds.BitsStored = min(ds.BitsStored, ds.BitsAllocated)

    for path in series.glob("*.dcm"):
        edit(path, change)
    fails(
        series, tmp_path, r"file CT0001\.dcm: PixelData \(7FE0,0010\) holds 1800 bytes, more than Rows .* the size tags"
    )


@pytest.mark.filterwarnings("ignore:End of file reached before delimiter")
def test_truncated_pixel_data(series, tmp_path, pristine):
    path = slice_file(series, 11)
    path.write_bytes(path.read_bytes()[:-300])
    fails(series, tmp_path, r"file CT0012\.dcm: PixelData \(7FE0,0010\) is truncated: 1500 bytes, expected 1800")

    _, phantom = pristine
    rle = tmp_path / "rle"
    write_ct_series(rle, phantom.hu, phantom.affine, {}, "rle", transfer_syntax="rle_lossless")
    path = slice_file(rle, 11)
    path.write_bytes(path.read_bytes()[:-300])
    fails(rle, tmp_path, r"file CT0012\.dcm: PixelData \(7FE0,0010\) is missing or truncated")


# ---- HU ----


def test_pixel_representation_flipped_gives_impossible_hu(tmp_path):
    hu = np.full((12, 10, 5), -3024.0)  # padding outside the reconstruction circle, as GE scanners store it
    hu[3:9, 3:7] = 40.0
    affine = np.diag([2.0, 2.0, 3.0, 1.0])
    folder = tmp_path / "dicom"
    write_ct_series(folder, hu, affine, {}, "padded")
    assert ingests(folder, tmp_path)[2]["hu_range"] == [-3024.0, 40.0]
    for path in folder.glob("*.dcm"):
        edit(path, lambda ds: setattr(ds, "PixelRepresentation", 0))
    fails(
        folder,
        tmp_path,
        r"file CT0001\.dcm: HU after rescale span 40 to 62512, outside the plausible CT range -3100 to 31000 "
        r"\(config key ct\.plausible_hu_range\); check RescaleSlope .* and PixelRepresentation \(0028,0103\) = 0$",
    )


def test_an_absurd_intercept_on_one_slice(series, tmp_path):
    edit(slice_file(series, 8), set_raw("RescaleIntercept", "-100000"))
    fails(series, tmp_path, r"file CT0009\.dcm: HU after rescale span -100\d\d\d to .*plausible_hu_range")


def blank(path, rows, cols):
    """Replace part of a slice by air (stored 24 = −1000 HU), as a failed reconstruction or export does."""

    def change(ds):
        pixels = ds.pixel_array.copy()
        pixels[rows, cols] = 24
        ds.PixelData = pixels.tobytes()

    edit(path, change)


def test_partly_blanked_slice_is_an_error_unless_repair_is_allowed(series, tmp_path):
    reference, _, untouched = ingests(series, tmp_path / "ref")
    assert untouched["repaired_slices"] == []
    k, rows, cols = 12, slice(8, 20), slice(5, 17)  # j rows, i columns: across radius, ulna and muscle
    blank(slice_file(series, k), rows, cols)
    fails(
        series,
        tmp_path,
        rf"partly blanked slices in PixelData \(7FE0,0010\): slice {k} \(file CT0013\.dcm, \d+ mm² of air where "
        r"its neighbours have tissue\); set config key ct\.repair_blanked_slices: true",
    )
    repaired, _, metadata = ingests(series, tmp_path, repair_blanked_slices=True)
    assert [entry["index"] for entry in metadata["repaired_slices"]] == [k]
    region = (cols, rows, k)
    tissue = reference[region] > -900
    assert tissue.mean() > 0.9
    error = np.abs(repaired[region] - reference[region])[tissue]
    blank_error = np.abs(-1000.0 - reference[region])[tissue]
    # interpolating two noisy neighbours: ≈ noise level (σ 20 HU) in soft tissue, more at moving bone edges
    assert np.median(error) < 35 and error.mean() < 50
    assert blank_error.mean() > 900
    assert np.array_equal(np.delete(repaired, k, axis=2), np.delete(reference, k, axis=2))


def test_a_noise_only_series_is_not_repaired_slice_by_slice(tmp_path):
    noise = np.random.default_rng(0).uniform(-1000, 2000, (40, 40, 20))
    write_ct_series(tmp_path / "noise", noise, np.diag([2.0, 2.0, 3.0, 1.0]), {}, "noise")
    for repair in (False, True):
        fails(
            tmp_path / "noise",
            tmp_path,
            r"^dataset mine: \d\d of 20 slices look partly blanked in PixelData \(7FE0,0010\): slice 0 \(file "
            r"CT0001\.dcm, .*; and \d+ more; more than config key ct\.max_blanked_fraction = 0\.1 allows",
            repair_blanked_slices=repair,
        )


# ---- options ----


@pytest.mark.parametrize(
    "options,message",
    [
        ({"spacing_tolerance_mm": float("nan")}, r"config key ct\.spacing_tolerance_mm: nan is not a finite number"),
        ({"blank_air_hu": float("inf")}, r"config key ct\.blank_air_hu: inf is not a finite number"),
        ({"plausible_hu_range": (100, -100)}, r"config key ct\.plausible_hu_range: .* low < high"),
        ({"max_blanked_fraction": 2}, r"config key ct\.max_blanked_fraction: 2 must be within 0 to 1"),
    ],
)
def test_bad_options_from_a_library_caller(series, tmp_path, options, message):
    fails(series, tmp_path, message, error=ValueError, **options)


def test_the_folder_fingerprint_follows_the_files(series):
    before = dicom_folder_fingerprint(series)
    assert dicom_folder_fingerprint(series) == before and len(before) == 64
    os.utime(slice_file(series, 0), ns=(0, 0))
    assert dicom_folder_fingerprint(series) != before
