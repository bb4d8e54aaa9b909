"""No patient identifier, date, institution or UID from the DICOM series reaches results/.

Runs the real workflow (phantom rule + ingest) in a temporary copy and scans every file it
wrote under results/ (gzip payloads of NRRD files included) for the phantom's fake patient
tags. Later stages can reuse :func:`identifying_values` and :func:`files_containing` after
running their own targets.
"""

import gzip
import json
from pathlib import Path

import numpy as np
import pydicom
import pytest
from workflow_utils import make_workdir, run_snakemake

from pipeline.ct.phantom import synthetic_patient_tags, write_phantom_dataset
from pipeline.ct.volume_io import read_volume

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


@pytest.fixture(scope="module")
def workflow_run(tmp_path_factory):
    """The phantom dataset plus a user dataset (an RLE series in descending order) in one workflow run."""
    root = tmp_path_factory.mktemp("deid")
    write_phantom_dataset(
        root / "user_ct",
        root / "user_truth.nrrd",
        seed=SEED,
        transfer_syntax="rle_lossless",
        slice_order="descending",
        length_mm=60,
        pixel_mm=2.0,
        slice_mm=3.0,
        fov_mm=60,
    )
    datasets = {DATASET: {"phantom": {"seed": SEED}}, USER_DATASET: {"dicom_dir": str(root / "user_ct")}}
    work = make_workdir(root, replace={"datasets": datasets})
    run_snakemake(
        work, *[f"results/{name}/ct/{leaf}" for name in datasets for leaf in ("volume.nrrd", "metadata.json")]
    )
    return work


def test_phantom_series_carries_the_fake_identifiers(workflow_run):
    """Positive control: the scan finds the values where they are meant to be."""
    dicom_dir = workflow_run / "resources" / "phantom" / DATASET / "dicom"
    values = identifying_values(dicom_dir, SEED)
    found = files_containing(dicom_dir, values)
    assert len(found) == len(list(dicom_dir.glob("*.dcm")))
    assert b"SYN-0007-RAD7731" in values and "syn-0007-rad7731" in found["CT0001.dcm"]


def test_no_identifier_reaches_results(workflow_run):
    values = identifying_values(workflow_run / "resources" / "phantom" / DATASET / "dicom", SEED) | identifying_values(
        workflow_run.parent / "user_ct", SEED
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
