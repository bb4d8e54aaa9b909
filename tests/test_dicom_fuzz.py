"""Property: whatever a hostile header says, ingest succeeds with finite, plausible output or fails with one line.

Hypothesis mutates header fields of a small series (8 × 8 pixels × 6 slices) at random — numbers made NaN,
infinite, unparsable, huge, zero or negative, the wrong count of values, pixel-format and geometry tags,
UIDs, modality, transfer syntax, or a tag deleted — in one file or in every file. Each run must either
succeed with finite numbers everywhere (metadata strict JSON, HU within the plausible range, a proper
affine) or raise :class:`DicomSeriesError` with one line naming the dataset, a file and a tag — never
another exception (a traceback in the workflow) and never a NaN in an output. A fixed seed
(``derandomize``) and a bounded number of examples keep it deterministic and quick (≈ 10 s).
"""

import json
import math
import re
import shutil
import tempfile
import warnings
from pathlib import Path

import numpy as np
import pydicom
import pytest
from hypothesis import HealthCheck, event, given, reject, settings
from hypothesis import strategies as st
from pydicom.datadict import dictionary_VR
from pydicom.dataelem import DataElement, RawDataElement
from pydicom.tag import Tag

from pipeline.ct.dicom_header import stored_text
from pipeline.ct.dicom_io import DicomSeriesError, ingest_ct, write_ct_series
from pipeline.ct.volume_io import read_volume

SHAPE = (8, 8, 6)
PLAUSIBLE_HU = (-3100.0, 31000.0)  # the ct.plausible_hu_range default
FILE = re.compile(r"\bCT000[1-6]\.dcm\b")
TAG = re.compile(r"\b[A-Za-z]+ \([0-9A-F]{4},[0-9A-F]{4}\)")

NASTY_NUMBERS = [
    "nan", "NaN", "inf", "-inf", "Infinity", "1e999", "-1e999", "abc", "-1024,0", "1,5", "", " ", "0", "-0",
    "-1", "1e38", "-1e38", "1e-300", "3", "0.5", "2", "-1000", "65535", "1_0", "0x10", "1e", ".", "+", "1.2.3",
]  # fmt: skip
TEXT_NUMBER_TAGS = {  # keyword -> number of values
    "RescaleSlope": 1,
    "RescaleIntercept": 1,
    "ImagePositionPatient": 3,
    "ImageOrientationPatient": 6,
    "PixelSpacing": 2,
    "SliceThickness": 1,
    "GantryDetectorTilt": 1,
    "KVP": 1,
    "NumberOfFrames": 1,
    "SpacingBetweenSlices": 1,
    "SliceLocation": 1,
    "InstanceNumber": 1,
}
BINARY_TAGS = ["Rows", "Columns", "BitsAllocated", "BitsStored", "HighBit", "PixelRepresentation", "SamplesPerPixel"]
TEXT_TAGS = {
    "Modality": ["CT", "MR", "", "ct", "OT"],
    "PhotometricInterpretation": ["MONOCHROME2", "MONOCHROME1", "RGB", "PALETTE COLOR", ""],
    "SeriesInstanceUID": ["1.2.3.4", "", "abc"],
    "SOPClassUID": ["1.2.840.10008.5.1.4.1.1.2.1", "1.2.840.10008.5.1.4.1.1.2", "1.2.3", ""],
    "ImageType": ["ORIGINAL\\PRIMARY\\LOCALIZER", "DERIVED\\SECONDARY", ""],
}
TRANSFER_SYNTAXES = ["1.2.840.10008.1.2", "1.2.840.10008.1.2.1", "1.2.3", "abc"]  # ones pydicom can write


@pytest.fixture(scope="module")
def pristine(tmp_path_factory):
    """A smooth little forearm-like volume: air, soft tissue, a bone; no noise, so nothing looks blanked."""
    i, j = np.meshgrid(np.arange(SHAPE[0]), np.arange(SHAPE[1]), indexing="ij")
    section = np.where((i - 3.5) ** 2 + (j - 3.5) ** 2 < 9, 40.0, -1000.0)
    section[(i - 3) ** 2 + (j - 4) ** 2 < 2] = 1200.0
    hu = np.repeat(section[:, :, None], SHAPE[2], axis=2)
    affine = np.array([[2.0, 0, 0, -8], [0, 2.0, 0, 12], [0, 0, 3.0, -600], [0, 0, 0, 1]])
    folder = tmp_path_factory.mktemp("fuzz") / "dicom"
    write_ct_series(folder, hu, affine, {"KVP": "120"}, "fuzz")
    return folder


def _set_text(ds, keyword, stored):
    tag = Tag(keyword)
    value = stored.encode("latin-1")
    value += (b"\0" if dictionary_VR(tag) == "UI" else b" ") * (len(value) % 2)
    ds._dict[tag] = RawDataElement(tag, dictionary_VR(tag), len(value), value, 0, False, True)


number_values = st.one_of(
    st.sampled_from(NASTY_NUMBERS),
    st.floats(allow_nan=True, allow_infinity=True).map(lambda x: repr(x)[:16]),
    st.text(alphabet=st.characters(codec="latin-1", exclude_characters="\\"), max_size=12),
)
mutation = st.one_of(
    st.tuples(
        st.just("text_number"),
        st.sampled_from(sorted(TEXT_NUMBER_TAGS)),
        st.lists(number_values, min_size=1, max_size=7),
        st.booleans(),  # keep the right count: replace one component of an otherwise valid value
    ),
    st.tuples(st.just("binary"), st.sampled_from(BINARY_TAGS), st.integers(0, 65535), st.just(None)),
    st.sampled_from(sorted(TEXT_TAGS)).flatmap(
        lambda k: st.tuples(st.just("text"), st.just(k), st.sampled_from(TEXT_TAGS[k]), st.just(None))
    ),
    st.tuples(st.just("syntax"), st.just("TransferSyntaxUID"), st.sampled_from(TRANSFER_SYNTAXES), st.just(None)),
    st.tuples(
        st.just("delete"),
        st.sampled_from(sorted(TEXT_NUMBER_TAGS) + BINARY_TAGS + sorted(TEXT_TAGS) + ["PixelData"]),
        st.just(None),
        st.just(None),
    ),
)
edits = st.lists(st.tuples(mutation, st.one_of(st.integers(0, SHAPE[2] - 1), st.just("all"))), min_size=1, max_size=3)


def apply(ds, kind, keyword, value, keep_count):
    if kind == "text_number":
        parts = stored_text(ds, keyword)  # as stored, also after an earlier edit made it malformed
        if keep_count and parts:
            parts[len(value[0]) % len(parts)] = value[0]
            value = parts
        _set_text(ds, keyword, "\\".join(value))
    elif kind == "binary":
        ds[Tag(keyword)] = DataElement(Tag(keyword), "US", value)
    elif kind == "text":
        _set_text(ds, keyword, value)
    elif kind == "syntax":
        ds.file_meta.TransferSyntaxUID = value
    elif keyword in ds:
        del ds[keyword]


def finite_everywhere(value) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, dict):
        return all(finite_everywhere(v) for v in value.values())
    if isinstance(value, list):
        return all(finite_everywhere(v) for v in value)
    return True


def refuse_constant(name):
    raise AssertionError(f"{name} in metadata.json")


@settings(
    derandomize=True,
    max_examples=150,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(edits=edits)
def test_any_header_mutation_gives_a_plausible_volume_or_one_line_naming_file_and_tag(pristine, edits):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "SURNAME_NAME_PID0001"
        shutil.copytree(pristine, folder)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # pydicom warns about every invalid value it meets
            for (kind, keyword, value, keep_count), target in edits:
                for k in range(SHAPE[2]) if target == "all" else [target]:
                    path = folder / f"CT{k + 1:04d}.dcm"
                    ds = pydicom.dcmread(path)
                    apply(ds, kind, keyword, value, keep_count)
                    try:
                        ds.save_as(path)
                    except Exception:  # pydicom cannot write this combination (e.g. IS "inf" re-encoded): no input
                        reject()
            out = Path(tmp) / "out"
            try:
                metadata = ingest_ct(folder, out / "volume.nrrd", out / "metadata.json", dataset="fuzz")
            except DicomSeriesError as err:
                message = str(err)
                assert message.startswith("dataset fuzz: ") and "\n" not in message, message
                assert FILE.search(message), f"no file named: {message}"
                assert TAG.search(message), f"no tag named: {message}"
                assert tmp not in message and "SURNAME" not in message
                assert not out.exists() or not any(out.iterdir()), "partial output"
                event(f"refused: {TAG.search(message).group()}")  # --hypothesis-show-statistics lists them
                return
        event("accepted")
        written = json.loads((out / "metadata.json").read_text(), parse_constant=refuse_constant)
        assert written == metadata and finite_everywhere(written)
        hu, affine = read_volume(out / "volume.nrrd")
        assert hu.shape[:2] == SHAPE[:2] and hu.shape[2] >= 2 and np.all(np.isfinite(hu))
        assert PLAUSIBLE_HU[0] <= hu.min() and hu.max() <= PLAUSIBLE_HU[1]
        assert np.all(np.isfinite(affine)) and all(s > 0 for s in written["spacing_mm"])
        assert abs(abs(np.linalg.det(affine[:3, :3])) - np.prod(written["spacing_mm"])) < 1e-3
