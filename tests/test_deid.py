"""No patient identifier, date, institution or UID from the DICOM series reaches results/.

Runs the real workflow (phantom rule + ingest) in a temporary copy and scans every file it
wrote under results/ (gzip payloads of NRRD files included) for the phantom's fake patient
tags. Later stages can reuse :func:`identifying_values` and :func:`files_containing` after
running their own targets.
"""

import gzip
import json
import shutil
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pydicom
import pytest
from pydicom.dataelem import RawDataElement
from pydicom.tag import Tag
from workflow_utils import make_workdir, run_snakemake

from pipeline.ct.phantom import synthetic_patient_tags, write_phantom_dataset
from pipeline.ct.volume_io import read_volume
from pipeline.logs import run_logged

SEED = 7
DATASET = "deid_phantom"
USER_DATASET = "user_ct"
IDENTIFYING = [
    "PatientName",
    "PatientID",
    "PatientBirthDate",
    "OtherPatientIDs",
    "InstitutionName",
    "InstitutionAddress",
    "ReferringPhysicianName",
    "OperatorsName",
    "StationName",
    "AccessionNumber",
    "StudyID",
    "StudyDate",
    "StudyTime",
    "SeriesTime",
]
UID_KEYWORDS = ["StudyInstanceUID", "SeriesInstanceUID", "FrameOfReferenceUID", "SOPInstanceUID"]
ALLOWED_METADATA = {
    "modality",
    "manufacturer",
    "manufacturer_model",
    "kvp",
    "convolution_kernel",
    "slice_thickness_mm",
    "slice_count",
    "size",
    "spacing_mm",
    "orientation",
    "affine",
    "transfer_syntaxes",
    "hu_range",
    "repaired_slices",
    "skipped_files",
    "pixel_sha256",
}


def identifying_values(dicom_dir: Path, seed: int) -> set[bytes]:
    """Byte strings that must never appear in results: tag values, their name parts, ISO dates, UIDs."""
    tags = synthetic_patient_tags(seed)
    values = {tags[k] for k in IDENTIFYING}
    names = ("PatientName", "ReferringPhysicianName", "OperatorsName")
    values |= {part for k in names for part in tags[k].split("^") if len(part) > 6}
    for key in ("PatientBirthDate", "StudyDate"):
        date = tags[key]
        values.add(f"{date[:4]}-{date[4:6]}-{date[6:]}")
    for path in sorted(dicom_dir.glob("*.dcm"))[:3]:
        header = pydicom.dcmread(path, stop_before_pixels=True)
        values |= {str(header[k].value) for k in UID_KEYWORDS}
    return {v.encode() for v in values}


def _searchable(path: Path) -> list[bytes]:
    data = path.read_bytes()
    chunks = [data]
    header_end = data.find(b"\n\n")
    if path.suffix == ".nrrd" and data[header_end + 2 : header_end + 4] == b"\x1f\x8b":
        chunks.append(gzip.decompress(data[header_end + 2 :]))
    return chunks


def files_containing(root: Path, values: set[bytes]) -> dict[str, list[str]]:
    """Files under ``root`` holding any of ``values`` (case-insensitive), with what they hold."""
    found = {}
    lowered = {v.lower() for v in values}
    for path in sorted(p for p in root.rglob("*") if p.is_file()):
        chunks = [chunk.lower() for chunk in _searchable(path)]
        hits = sorted(v.decode() for v in lowered if any(v in chunk for chunk in chunks))
        if hits:
            found[str(path.relative_to(root))] = hits
    return found


# PACS exports name folders after the patient: these names must not reach results/, logs/ or .snakemake/
USER_FOLDER = "SYNTHETIC-DOE_JANE_PID0007"
BAD_DATASET, BAD_FOLDER = "bad_ct", "SYNTHETIC-ROE_RICHARD_PID0008"


@pytest.fixture(scope="module")
def workflow_run(tmp_path_factory):
    """The phantom dataset plus a user dataset (an RLE series in descending order) in one workflow run.

    The config also holds a user dataset with a malformed slice; :func:`failed_run` asks for it.
    """
    root = tmp_path_factory.mktemp("deid")
    write_phantom_dataset(
        root / USER_FOLDER,
        root / "user_truth.nrrd",
        seed=SEED,
        transfer_syntax="rle_lossless",
        slice_order="descending",
        length_mm=60,
        pixel_mm=2.0,
        slice_mm=3.0,
        fov_mm=60,
    )
    shutil.copytree(root / USER_FOLDER, root / BAD_FOLDER)
    bad_slice = pydicom.dcmread(root / BAD_FOLDER / "CT0003.dcm")
    tag = Tag("RescaleSlope")  # stored verbatim, as a broken exporter writes it (pydicom refuses to set it)
    bad_slice._dict[tag] = RawDataElement(tag, "DS", 4, b"abc ", 0, False, True)
    bad_slice.save_as(root / BAD_FOLDER / "CT0003.dcm")
    datasets = {
        DATASET: {"phantom": {"seed": SEED}},
        USER_DATASET: {"dicom_dir": str(root / USER_FOLDER)},
        BAD_DATASET: {"dicom_dir": str(root / BAD_FOLDER)},
    }
    work = make_workdir(root, replace={"datasets": datasets})
    good = [name for name in datasets if name != BAD_DATASET]
    run_snakemake(work, *[f"results/{name}/ct/{leaf}" for name in good for leaf in ("volume.nrrd", "metadata.json")])
    return work


@pytest.fixture(scope="module")
def failed_run(workflow_run):
    """Ingest of the dataset whose slice CT0003.dcm has RescaleSlope 'abc'."""
    return run_snakemake(workflow_run, f"results/{BAD_DATASET}/ct/metadata.json", check=False)


def test_phantom_series_carries_the_fake_identifiers(workflow_run):
    """Positive control: the scan finds the values where they are meant to be."""
    dicom_dir = workflow_run / "resources" / "phantom" / DATASET / "dicom"
    values = identifying_values(dicom_dir, SEED)
    found = files_containing(dicom_dir, values)
    assert len(found) == len(list(dicom_dir.glob("*.dcm")))
    assert b"SYN-0007-RAD7731" in values and "syn-0007-rad7731" in found["CT0001.dcm"]


def test_no_identifier_reaches_results(workflow_run):
    values = identifying_values(workflow_run / "resources" / "phantom" / DATASET / "dicom", SEED) | identifying_values(
        workflow_run.parent / USER_FOLDER, SEED
    )
    results = workflow_run / "results"
    written = sorted(p.relative_to(results).as_posix() for p in results.rglob("*") if p.is_file())
    timings = [name for name in written if name.startswith("benchmarks/")]  # Snakemake's per-job timing files
    assert [name for name in written if name not in timings] == [
        f"{name}/ct/{leaf}" for name in (DATASET, USER_DATASET) for leaf in ("metadata.json", "volume.nrrd")
    ]
    assert len(timings) == 3  # scanned below like every other output
    assert files_containing(results, values) == {}
    for name in (DATASET, USER_DATASET):
        assert files_containing(workflow_run / "logs" / name, values) == {}


def test_metadata_holds_only_geometry_and_acquisition_facts(workflow_run):
    metadata = json.loads((workflow_run / "results" / DATASET / "ct" / "metadata.json").read_text())
    assert set(metadata) <= ALLOWED_METADATA
    assert metadata["spacing_mm"] == [0.977, 0.977, 1.5] and metadata["kvp"] == 120.0


def test_a_user_dicom_dataset_needs_only_a_config_entry(workflow_run):
    metadata = json.loads((workflow_run / "results" / USER_DATASET / "ct" / "metadata.json").read_text())
    assert metadata["spacing_mm"] == [2.0, 2.0, 3.0] and metadata["transfer_syntaxes"] == ["RLE Lossless"]
    hu, affine = read_volume(workflow_run / "results" / USER_DATASET / "ct" / "volume.nrrd")
    truth, truth_affine = read_volume(workflow_run.parent / "user_truth.nrrd")
    assert hu.shape == truth.shape and np.array_equal(affine, truth_affine)
    assert np.median(hu[truth == 1]) > 300 > np.median(hu[truth == 0])


def test_changing_the_ct_block_reruns_ingest_only(workflow_run):
    """Params carry the config: a ct option re-runs ingest of every dataset, not the phantom rule."""
    import yaml

    config_path = workflow_run / "config" / "config.yaml"
    original = config_path.read_text()
    config = yaml.safe_load(original)
    config["ct"]["blank_contrast_hu"] = 350.0
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    try:
        targets = [f"results/{name}/ct/volume.nrrd" for name in (DATASET, USER_DATASET)]
        dry = run_snakemake(workflow_run, "-n", *targets).stdout
    finally:
        config_path.write_text(original)
    assert "ct_ingest" in dry and "ct_phantom" not in dry
    assert all(f"results/{name}/ct/volume.nrrd" in dry for name in (DATASET, USER_DATASET))


def test_a_bad_slice_fails_with_one_line_naming_dataset_file_and_tag(workflow_run, failed_run):
    assert failed_run.returncode != 0
    line = f"dataset {BAD_DATASET}: file CT0003.dcm: RescaleSlope (0028,1053) is 'abc': not a decimal number"
    log = (workflow_run / "logs" / BAD_DATASET / "ct_ingest.log").read_text()
    assert log.count("\n") == 1 and log.endswith(f"ERROR pipeline: ct_ingest: {line}\n")
    assert f"error in rule ct_ingest: {line}" in failed_run.stderr
    assert not [p for p in (workflow_run / "results" / BAD_DATASET).rglob("*") if p.is_file()]


def test_no_patient_named_folder_reaches_results_logs_or_snakemake_metadata(workflow_run, failed_run):
    """The dicom_dir paths are in the config only: logs name files relative to them, Snakemake never sees them."""
    folders = {USER_FOLDER.encode(), BAD_FOLDER.encode()}
    for tree in ("results", "logs", ".snakemake"):
        assert files_containing(workflow_run / tree, folders) == {}, tree
    assert list((workflow_run / ".snakemake" / "metadata").iterdir())  # Snakemake did record these jobs
    for stream in (failed_run.stdout, failed_run.stderr):
        assert USER_FOLDER not in stream and BAD_FOLDER not in stream


def test_changing_a_user_dicom_file_reruns_its_ingest(workflow_run):
    """Without the folder as an input, the fingerprint param is what notices a changed series."""
    target = f"results/{USER_DATASET}/ct/metadata.json"
    assert "Nothing to be done" in run_snakemake(workflow_run, "-n", target).stdout
    path = workflow_run.parent / USER_FOLDER / "CT0002.dcm"
    data = path.read_bytes()
    path.write_bytes(data + b"\0\0")
    try:
        dry = run_snakemake(workflow_run, "-n", target).stdout
    finally:
        path.write_bytes(data)
    assert "ct_ingest" in dry and "params" in dry.lower()


def _fake_snakemake(log_file):
    return SimpleNamespace(log=[str(log_file)], rule="ct_ingest", wildcards=SimpleNamespace(dataset="x"), config={})


@pytest.mark.parametrize(
    "error,line,logged",
    [
        (PermissionError(13, "Permission denied"), "[Errno 13] Permission denied", "[Errno 13] Permission denied"),
        (MemoryError(), "out of memory (MemoryError)", "out of memory (MemoryError)"),
        (KeyError("oops"), "unexpected KeyError: 'oops' (traceback in", "KeyError: 'oops'"),
    ],
)
def test_run_logged_ends_every_error_with_one_line_and_redacts_private_paths(tmp_path, error, line, logged):
    private = tmp_path / "DOE_JANE_PID0042"
    if isinstance(error, OSError):
        error.filename = str(private / "CT0001.dcm")

    def fail():
        raise error

    log_file = tmp_path / "logs" / "x.log"
    with pytest.raises(SystemExit) as info:
        run_logged(_fake_snakemake(log_file), fail, private_paths={"datasets.x.dicom_dir": private})
    message = str(info.value)
    assert message.startswith(f"error in rule ct_ingest: {line}") and "\n" not in message
    written = log_file.read_text()
    assert logged in written
    assert "DOE_JANE" not in message + written
    if isinstance(error, OSError):
        assert "<datasets.x.dicom_dir>/CT0001.dcm" in message
    if isinstance(error, KeyError):
        assert "Traceback (most recent call last)" in written  # a bug leaves its traceback in the log
