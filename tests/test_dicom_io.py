"""DICOM CT series writing and ingest round trips (native and compressed), sorting, determinism."""

import hashlib
import json
import logging
import random

import nrrd
import numpy as np
import pydicom
import pytest
from pydicom.uid import CTImageStorage

from pipeline.ct.dicom_io import ingest_ct, pixel_sha256, write_ct_series
from pipeline.ct.phantom import LABEL_RADIUS, synthetic_patient_tags, write_phantom_dataset
from pipeline.ct.volume_io import VolumeFormatError, read_volume, write_volume

SMALL = dict(length_mm=60, pixel_mm=2.0, slice_mm=3.0, fov_mm=60)
SMALL_J2K = dict(SMALL, fov_mm=64, pixel_mm=1.0)  # openjpeg needs >= 32 pixels a side


def stored_hu(hu):
    """What int16 storage with intercept −1024 HU keeps of a float HU volume."""
    return np.clip(np.rint(hu + 1024.0), -32768, 32767) - 1024.0


def ingest(dicom_dir, out, **kwargs):
    metadata = ingest_ct(dicom_dir, out / "volume.nrrd", out / "metadata.json", **kwargs)
    hu, affine = read_volume(out / "volume.nrrd")
    return hu, affine, metadata


@pytest.fixture(scope="module")
def default_series(tmp_path_factory):
    root = tmp_path_factory.mktemp("default")
    phantom = write_phantom_dataset(root / "dicom", root / "radius_truth.nrrd", seed=0)
    return root, phantom


def test_series_is_a_ct_image_storage_series_with_the_papers_geometry(default_series):
    root, phantom = default_series
    files = sorted((root / "dicom").glob("*.dcm"))
    assert len(files) == phantom.hu.shape[2]
    headers = [pydicom.dcmread(f, stop_before_pixels=True) for f in files]
    first = headers[0]
    assert first.SOPClassUID == CTImageStorage and first.Modality == "CT"
    assert [float(x) for x in first.PixelSpacing] == [0.977, 0.977]
    assert float(first.SliceThickness) == 1.5 and float(first.SpacingBetweenSlices) == 1.5
    assert [float(x) for x in first.ImageOrientationPatient] == [1, 0, 0, 0, 1, 0]
    assert (first.BitsAllocated, first.PixelRepresentation) == (16, 1)
    assert (float(first.RescaleIntercept), float(first.RescaleSlope)) == (-1024.0, 1.0)
    assert len({h.SeriesInstanceUID for h in headers}) == 1
    assert len({h.SOPInstanceUID for h in headers}) == len(headers)
    z = [float(h.ImagePositionPatient[2]) for h in headers]
    assert np.allclose(np.diff(z), 1.5)
    tags = synthetic_patient_tags(0)
    assert str(first.PatientName) == tags["PatientName"] and first.InstitutionName == tags["InstitutionName"]
    assert pydicom.dcmread(files[0]).pixel_array.dtype == np.int16


def test_ingest_reproduces_the_phantom_and_its_truth_grid(default_series, tmp_path):
    root, phantom = default_series
    hu, affine, metadata = ingest(root / "dicom", tmp_path)
    assert hu.dtype == np.float32 and hu.shape == phantom.hu.shape
    assert np.array_equal(hu, stored_hu(phantom.hu))
    assert np.array_equal(affine, phantom.affine)
    truth, truth_affine = read_volume(root / "radius_truth.nrrd")
    assert np.array_equal(truth, (phantom.labels == LABEL_RADIUS).astype(np.uint8))
    assert np.array_equal(truth_affine, affine)
    assert metadata["spacing_mm"] == [0.977, 0.977, 1.5]
    assert metadata["slice_count"] == phantom.hu.shape[2] and metadata["size"] == list(hu.shape)
    assert metadata["modality"] == "CT" and metadata["kvp"] == 120.0
    assert metadata["repaired_slices"] == []
    assert metadata["pixel_sha256"] == pixel_sha256(hu)
    assert json.loads((tmp_path / "metadata.json").read_text()) == metadata


def test_slices_are_sorted_by_position_not_file_name_or_instance_number(tmp_path):
    write_phantom_dataset(tmp_path / "asc", tmp_path / "t1.nrrd", seed=2, **SMALL)
    write_phantom_dataset(tmp_path / "desc", tmp_path / "t2.nrrd", seed=2, slice_order="descending", **SMALL)
    files = sorted((tmp_path / "desc").glob("*.dcm"))
    first_instance = pydicom.dcmread(files[0], stop_before_pixels=True)
    assert first_instance.InstanceNumber == 1 and float(first_instance.ImagePositionPatient[2]) > -600
    # scramble file names and nesting
    names = [f"img_{n:03d}" for n in range(len(files))]
    random.Random(0).shuffle(names)
    for n, (path, name) in enumerate(zip(files, names)):
        target = tmp_path / "desc" / f"sub{n % 3}" / name
        target.parent.mkdir(exist_ok=True)
        path.rename(target)
    hu_asc, affine_asc, _ = ingest(tmp_path / "asc", tmp_path / "out_asc")
    hu_desc, affine_desc, _ = ingest(tmp_path / "desc", tmp_path / "out_desc")
    assert np.array_equal(hu_asc, hu_desc) and np.array_equal(affine_asc, affine_desc)


@pytest.mark.parametrize(
    "syntax,name",
    [
        ("rle_lossless", "RLE Lossless"),
        ("jpeg2000_lossless", "JPEG 2000 Image Compression (Lossless Only)"),
        ("jpegls_lossless", "JPEG-LS Lossless Image Compression"),
    ],
)
def test_compressed_series_round_trip_losslessly(tmp_path, syntax, name):
    phantom = write_phantom_dataset(
        tmp_path / "dicom", tmp_path / "t.nrrd", seed=1, transfer_syntax=syntax, **SMALL_J2K
    )
    header = pydicom.dcmread(next((tmp_path / "dicom").glob("*.dcm")), stop_before_pixels=True)
    assert header.file_meta.TransferSyntaxUID.name == name
    hu, affine, metadata = ingest(tmp_path / "dicom", tmp_path / "out")
    assert np.array_equal(hu, stored_hu(phantom.hu)) and np.array_equal(affine, phantom.affine)
    assert metadata["transfer_syntaxes"] == [name]


def test_jpeg2000_on_too_small_slices_is_refused_before_writing(tmp_path):
    with pytest.raises(ValueError, match="at least 32 x 32"):
        write_phantom_dataset(tmp_path / "dicom", tmp_path / "t.nrrd", transfer_syntax="jpeg2000_lossless", **SMALL)
    assert not (tmp_path / "dicom").exists()


def test_outputs_are_byte_identical_for_identical_inputs(tmp_path):
    for run in ("a", "b"):
        write_phantom_dataset(tmp_path / run / "dicom", tmp_path / run / "t.nrrd", seed=5, **SMALL)
        ingest(tmp_path / run / "dicom", tmp_path / run / "ct")

    def digests(folder):
        return {
            p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*"))
            if p.is_file()
        }

    assert digests(tmp_path / "a") == digests(tmp_path / "b")
    assert len(digests(tmp_path / "a")) == len(list((tmp_path / "a" / "dicom").glob("*.dcm"))) + 3


def test_non_dicom_files_are_skipped_with_a_warning(tmp_path, caplog):
    write_phantom_dataset(tmp_path / "dicom", tmp_path / "t.nrrd", seed=0, **SMALL)
    (tmp_path / "dicom" / "notes.txt").write_text("scan protocol")
    (tmp_path / "dicom" / "extra").mkdir()
    (tmp_path / "dicom" / "extra" / "README").write_bytes(b"\x00" * 200)
    with caplog.at_level(logging.WARNING, logger="pipeline.ct.dicom_io"):
        _, _, metadata = ingest(tmp_path / "dicom", tmp_path / "out")
    assert metadata["skipped_files"] == 2
    warned = " ".join(r.getMessage() for r in caplog.records)
    assert "notes.txt" in warned and "README" in warned


def test_read_volume_converts_ras_nrrd_to_lps(tmp_path):
    data = np.arange(24, dtype=np.int16).reshape(2, 3, 4)
    header = {
        "space": "right-anterior-superior",
        "space directions": np.diag([0.5, 0.7, 2.0]),
        "space origin": np.array([10.0, -20.0, 30.0]),
    }
    nrrd.write(str(tmp_path / "ras.nrrd"), data, header)
    array, affine = read_volume(tmp_path / "ras.nrrd")
    assert np.array_equal(array, data)
    assert np.allclose(affine, [[-0.5, 0, 0, -10], [0, -0.7, 0, 20], [0, 0, 2, 30], [0, 0, 0, 1]])

    nrrd.write(str(tmp_path / "nospace.nrrd"), data)
    with pytest.raises(VolumeFormatError, match="nospace.nrrd: NRRD field 'space'"):
        read_volume(tmp_path / "nospace.nrrd")
    with pytest.raises(ValueError, match="4x4"):
        write_volume(tmp_path / "bad.nrrd", data, np.eye(3))
    assert not (tmp_path / "bad.nrrd").exists()


def test_datasets_and_ct_config_blocks():
    from pipeline.config import ConfigError, validate_config

    config = validate_config({"datasets": {"p": {"phantom": {"seed": 3}}, "d": {"dicom_dir": "/ct"}}})
    phantom, dicom = config["datasets"]["p"], config["datasets"]["d"]
    assert "phantom" not in dicom and "dicom_dir" not in phantom
    assert phantom["phantom"]["pixel_mm"] == 0.977 and phantom["phantom"]["slice_mm"] == 1.5
    assert dicom["series_uid"] is None and dicom["seed_mm"] is None and dicom["distal_end"] is None
    assert config["ct"]["repair_blanked_slices"] is False
    for bad, key in [
        ({"datasets": {"x": {"dicom_dir": "/ct", "phantom": {}}}}, "datasets.x"),
        ({"datasets": {"x": {"series_uid": "1.2"}}}, "datasets.x"),
        ({"datasets": {"x/y": {"dicom_dir": "/ct"}}}, "datasets"),
        ({"datasets": {"x": {"dicom_dir": "/ct", "roi_mm": [[0, 1], [0, 1]]}}}, "datasets.x.roi_mm"),
        ({"datasets": {"x": {"phantom": {"lenght_mm": 9}}}}, "datasets.x.phantom.lenght_mm"),
        ({"ct": {"blank_air_hu": 10}}, "ct.blank_air_hu"),
    ]:
        with pytest.raises(ConfigError, match=rf"^config key {key}[ :]"):
            validate_config(bad)


def test_oblique_series_keeps_its_affine(tmp_path):
    """Any orthonormal orientation: coronal-like rows/columns, slices stacked along −x, rotated 20° in-plane."""
    rng = np.random.default_rng(0)
    hu = rng.normal(0.0, 300.0, (12, 10, 6)).astype(np.float32)
    c, s = np.cos(np.radians(20)), np.sin(np.radians(20))
    row_dir, col_dir = np.array([0.0, c, s]), np.array([0.0, -s, c])
    normal = np.cross(row_dir, col_dir)
    affine = np.eye(4)
    affine[:3, 0], affine[:3, 1], affine[:3, 2] = 0.8 * row_dir, 0.6 * col_dir, 2.5 * normal
    affine[:3, 3] = [12.5, -40.25, 300.0]
    write_ct_series(tmp_path / "dicom", hu, affine, {}, "oblique", descending=True)
    volume, ingested_affine, metadata = ingest(tmp_path / "dicom", tmp_path / "out")
    assert np.array_equal(volume, stored_hu(hu))
    assert np.allclose(ingested_affine, affine, atol=1e-5)
    assert metadata["spacing_mm"] == pytest.approx([0.8, 0.6, 2.5], abs=1e-5)  # DS strings: 6 decimals


def test_a_real_scanners_slices_ingest_exactly_and_leave_its_identifiers_behind(tmp_path, caplog):
    """pydicom's CT_small.dcm, a slice from a real GE scanner with its real header (patient, institution, dates,
    UIDs, private tags), stacked as four slices 5 mm apart in a folder named like a hospital export: the HU are
    pydicom's rescaled pixels exactly, the affine is the header's, and no identifier — nor the folder's name —
    reaches the outputs or the log."""
    from pydicom.data import get_testdata_file
    from pydicom.uid import generate_uid

    path = get_testdata_file("CT_small.dcm")
    source = pydicom.dcmread(path)
    folder = tmp_path / "DOE^JANE_19400101_MRN4711"
    folder.mkdir()
    series_uid, instance_uids = generate_uid(), []
    for k in range(4):
        ds = pydicom.dcmread(path)
        ds.SeriesInstanceUID, ds.SOPInstanceUID = series_uid, generate_uid()
        ds.file_meta.MediaStorageSOPInstanceUID = ds.SOPInstanceUID
        ds.InstanceNumber = k + 1
        x, y, z = (float(v) for v in source.ImagePositionPatient)
        ds.ImagePositionPatient = [x, y, z + 5.0 * k]
        ds.SliceLocation = z + 5.0 * k
        ds.save_as(folder / f"IM{3 - k:04d}")  # file names against the slice order
        instance_uids.append(str(ds.SOPInstanceUID))
    out = tmp_path / "results"
    with caplog.at_level(logging.DEBUG):
        ingest_ct(folder, out / "volume.nrrd", out / "metadata.json", dataset="real")
    hu, affine = read_volume(out / "volume.nrrd")
    expected = source.pixel_array.astype(np.float64) * float(source.RescaleSlope) + float(source.RescaleIntercept)
    assert hu.shape == (128, 128, 4)
    for k in range(4):
        assert np.array_equal(hu[:, :, k], expected.T)  # [i, j] = (column, row)
    spacing = float(source.PixelSpacing[0])
    assert np.allclose(affine[:3, :3], np.diag([spacing, spacing, 5.0]))
    assert np.allclose(affine[:3, 3], [float(v) for v in source.ImagePositionPatient])
    identifiers = [
        str(source.PatientName),
        str(source.PatientID),
        str(source.InstitutionName),
        str(source.StudyDate),
        str(source.StudyInstanceUID),
        str(series_uid),
        *instance_uids,
        "DOE",
        "MRN4711",
        "19400101",
    ]
    outputs = [p.read_bytes().decode("latin-1") for p in out.rglob("*") if p.is_file()] + [caplog.text]
    assert "ingested 4 slices" in caplog.text  # the log is there, and checked with the files
    leaked = [value for value in identifiers for text in outputs if value in text]
    assert not leaked


def test_a_real_encoders_12_bit_lossy_jpeg_stream_is_read(tmp_path):
    """JPEG Extended (process 2 and 4, 12-bit lossy: older PACS exports) from a real encoder — the stream of pydicom's
    JPGExtended.dcm, given a CT header (orientation, positions, rescale) on three slices: ingest decodes it as
    pydicom does, 12 stored bits in 16."""
    from pydicom.data import get_testdata_file
    from pydicom.uid import JPEGExtended12Bit, generate_uid

    path = get_testdata_file("JPGExtended.dcm")
    source = pydicom.dcmread(path)
    assert source.file_meta.TransferSyntaxUID == JPEGExtended12Bit and source.BitsStored == 12
    folder, series_uid = tmp_path / "series", generate_uid()
    folder.mkdir()
    for k in range(3):
        ds = pydicom.dcmread(path)
        ds.SOPClassUID = ds.file_meta.MediaStorageSOPClassUID = CTImageStorage
        ds.SOPInstanceUID = ds.file_meta.MediaStorageSOPInstanceUID = generate_uid()
        ds.Modality, ds.SeriesInstanceUID, ds.InstanceNumber = "CT", series_uid, k + 1
        ds.ImageOrientationPatient, ds.ImagePositionPatient = [1, 0, 0, 0, 1, 0], [0.0, 0.0, 2.0 * k]
        ds.SliceThickness, ds.RescaleSlope, ds.RescaleIntercept = 2.0, 1, -1024
        ds.save_as(folder / f"slice{k}.dcm")
    ingest_ct(folder, tmp_path / "volume.nrrd", tmp_path / "metadata.json", dataset="jpeg")
    hu, _ = read_volume(tmp_path / "volume.nrrd")
    expected = source.pixel_array.astype(np.float64) - 1024.0
    assert hu.shape == (256, 1024, 3) and expected.max() > expected.min()
    for k in range(3):
        assert np.array_equal(hu[:, :, k], expected.T)
