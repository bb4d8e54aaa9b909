"""DICOM CT series: write one from a volume, and ingest a folder into an HU volume.

Ingest reads a folder recursively, picks one CT series, orders its slices by
position along the slice normal, checks that the geometry is a regular grid,
decodes (possibly compressed) pixel data through pydicom's plugins, rescales to
HU, and writes ``volume.nrrd`` (with the voxel → patient LPS affine) and a
``metadata.json`` of geometry and acquisition facts only.

De-identification is by allow-list: nothing from a DICOM header reaches the
outputs unless it is one of the geometry/acquisition facts built in
:func:`_acquisition_facts`. UIDs, names, IDs, dates, times and institutions
are never copied, and file names (which can carry a patient's name) are kept
out of the outputs too. Messages and log lines name files relative to the
dicom_dir (PACS exports name folders after the patient) and never the folder.

Nothing in a header is trusted: every number is parsed by
:mod:`pipeline.ct.dicom_header` (finite, right count), the pixel format,
orientation and rescale are checked before any large allocation, and the HU of
every slice must lie in a plausible range. Every refusal is one line naming
the file and the tag or config key (docs/ct.md lists them).
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import math
import os
import shutil
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pydicom
from pydicom.dataset import FileMetaDataset
from pydicom.uid import (
    PYDICOM_IMPLEMENTATION_UID,
    UID,
    CTImageStorage,
    EnhancedCTImageStorage,
    ExplicitVRBigEndian,
    ExplicitVRLittleEndian,
    ImplicitVRLittleEndian,
    JPEG2000Lossless,
    JPEGLSLossless,
    LegacyConvertedEnhancedCTImageStorage,
    RLELossless,
    generate_uid,
)
from scipy import ndimage

from pipeline.atomic import atomic_path
from pipeline.ct.dicom_header import DicomSeriesError, number, numbers, shown, stored_text, tag_label, text, unsigned
from pipeline.ct.volume_io import write_volume
from pipeline.io import write_json

log = logging.getLogger(__name__)

TRANSFER_SYNTAXES = {
    "explicit_vr_little_endian": ExplicitVRLittleEndian,
    "rle_lossless": RLELossless,
    "jpeg2000_lossless": JPEG2000Lossless,
    "jpegls_lossless": JPEGLSLossless,
}
RESCALE_INTERCEPT_HU = -1024.0
# DICOM decimal strings carry ~6 significant decimals of a mm; rounding the
# affine there makes the same grid compare equal however it was written.
_AFFINE_DECIMALS = 6
# A gantry-tilted series needs resampling onto a sheared grid, which this
# stage does not do; tolerate only the drift that decimal rounding produces.
_MAX_TILT_DEG = 0.05
# ImageOrientationPatient: two unit vectors, orthogonal, within what 4-6 written decimals allow
_ORTHONORMAL_TOLERANCE = 1e-3
_PREAMBLE_BYTES = 128
_ENHANCED_CT = {
    EnhancedCTImageStorage: "Enhanced CT",
    LegacyConvertedEnhancedCTImageStorage: "Legacy Converted Enhanced CT",
}
# Multi-valued facts listed in one message line at most this many times ("and N more")
_LISTED = 4


@dataclass(frozen=True)
class _SliceHeader:
    """One DICOM file: where to read it (``path``, never shown) and how to name it (``name``, relative to dicom_dir)."""

    path: Path
    name: str
    header: pydicom.Dataset
    forced: bool = False  # read without the DICM preamble (pydicom force=True)

    @property
    def where(self) -> str:
        return f"file {self.name}"


@dataclass(frozen=True)
class _SliceFacts:
    """The checked numbers of one slice header."""

    rows: int
    columns: int
    pixel_format: dict  # keyword -> value of the tags that must agree between slices
    pixel_spacing: np.ndarray  # (row spacing, column spacing), mm
    orientation: np.ndarray  # row direction (3), column direction (3)
    position: np.ndarray  # mm, LPS
    slope: float
    intercept: float


@contextlib.contextmanager
def _atomic_directory(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary directory beside ``path`` and move it onto ``path`` on success."""
    target = Path(path)
    with atomic_path(target) as tmp:
        tmp.mkdir()
        yield tmp
        if target.exists():
            shutil.rmtree(target)


def _ds(value: float) -> str:
    """Decimal string (DICOM DS, ≤ 16 characters) with at most 6 decimals."""
    text = f"{value:.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def _grid_geometry(affine: np.ndarray) -> tuple[list[float], list[float], float, np.ndarray]:
    """Split a voxel → LPS affine into DICOM orientation, pixel spacing, slice spacing and slice normal."""
    affine = np.asarray(affine, dtype=float)
    col_step, row_step, slice_step = affine[:3, 0], affine[:3, 1], affine[:3, 2]
    di, dj, dk = (float(np.linalg.norm(x)) for x in (col_step, row_step, slice_step))
    row_dir, col_dir = col_step / di, row_step / dj
    normal = np.cross(row_dir, col_dir)
    if abs(float(np.dot(row_dir, col_dir))) > 1e-6 or abs(float(np.dot(normal, slice_step / dk)) - 1.0) > 1e-6:
        raise ValueError(f"affine is not an orthogonal, right-handed slice stack: {affine.tolist()}")
    return [*row_dir, *col_dir], [dj, di], dk, normal


def write_ct_series(
    folder: str | os.PathLike,
    hu: np.ndarray,
    affine: np.ndarray,
    tags: dict[str, str],
    uid_entropy: str,
    transfer_syntax: str = "explicit_vr_little_endian",
    descending: bool = False,
) -> list[Path]:
    """Write a volume as a DICOM CT Image Storage series, one file per slice.

    Parameters
    ----------
    folder : str or PathLike
        Output directory; replaced atomically (written beside it, then renamed).
    hu : numpy.ndarray
        ``[i, j, k]`` CT numbers, HU; stored as int16 with RescaleIntercept
        −1024 HU and RescaleSlope 1.
    affine : numpy.ndarray
        4×4 voxel → patient LPS (mm); must describe an untilted slice stack.
    tags : dict
        Extra top-level attributes by keyword (patient, study, equipment tags).
    uid_entropy : str
        Source of the deterministic UIDs (study, series, frame of reference,
        instances): the same string gives the same UIDs.
    transfer_syntax : str
        A key of :data:`TRANSFER_SYNTAXES` (native, RLE, JPEG 2000 or JPEG-LS lossless).
    descending : bool
        Number files and instances from the last slice down, as scanners that
        image head-first do; positions are unchanged.

    Returns
    -------
    list of Path
        Written files in instance order.
    """
    if transfer_syntax not in TRANSFER_SYNTAXES:
        raise ValueError(f"transfer_syntax {transfer_syntax!r}: expected one of {sorted(TRANSFER_SYNTAXES)}")
    syntax = TRANSFER_SYNTAXES[transfer_syntax]
    hu = np.asarray(hu)
    if hu.ndim != 3:
        raise ValueError(f"expected a 3-D [i, j, k] volume, got shape {hu.shape}")
    if syntax == JPEG2000Lossless and min(hu.shape[:2]) < 32:
        # openjpeg's encoder uses 6 resolution levels, which need 2**5 pixels per side
        raise ValueError(
            f"transfer_syntax jpeg2000_lossless needs slices of at least 32 x 32 pixels, got {hu.shape[:2]}"
        )
    orientation, pixel_spacing, slice_mm, normal = _grid_geometry(affine)
    stored = np.clip(np.rint(hu - RESCALE_INTERCEPT_HU), -32768, 32767).astype(np.int16)
    study_uid, series_uid, frame_uid = (
        generate_uid(entropy_srcs=[uid_entropy, part]) for part in ("study", "series", "frame-of-reference")
    )
    order = range(hu.shape[2] - 1, -1, -1) if descending else range(hu.shape[2])
    folder = Path(folder)
    written = []
    with _atomic_directory(folder) as tmp:
        for instance, k in enumerate(order, start=1):
            position = np.asarray(affine, dtype=float) @ np.array([0.0, 0.0, k, 1.0])
            sop_uid = generate_uid(entropy_srcs=[uid_entropy, "instance", str(k)])
            ds = pydicom.Dataset()
            ds.file_meta = FileMetaDataset()
            ds.file_meta.MediaStorageSOPClassUID = CTImageStorage
            ds.file_meta.MediaStorageSOPInstanceUID = sop_uid
            ds.file_meta.TransferSyntaxUID = ExplicitVRLittleEndian
            ds.file_meta.ImplementationClassUID = PYDICOM_IMPLEMENTATION_UID
            ds.SOPClassUID = CTImageStorage
            ds.SOPInstanceUID = sop_uid
            ds.StudyInstanceUID, ds.SeriesInstanceUID, ds.FrameOfReferenceUID = study_uid, series_uid, frame_uid
            ds.Modality = "CT"
            ds.ImageType = ["ORIGINAL", "PRIMARY", "AXIAL"]
            for keyword, value in tags.items():
                setattr(ds, keyword, value)
            ds.SeriesNumber, ds.AcquisitionNumber = 2, 1
            ds.InstanceNumber = instance
            ds.PositionReferenceIndicator = ""
            ds.ImagePositionPatient = [_ds(x) for x in position[:3]]
            ds.ImageOrientationPatient = [_ds(x) for x in orientation]
            ds.SliceLocation = _ds(float(np.dot(position[:3], normal)))
            ds.PixelSpacing = [_ds(x) for x in pixel_spacing]
            ds.SliceThickness = _ds(slice_mm)
            ds.SpacingBetweenSlices = _ds(slice_mm)
            ds.GantryDetectorTilt = "0"
            ds.RescaleIntercept = _ds(RESCALE_INTERCEPT_HU)
            ds.RescaleSlope = "1"
            ds.RescaleType = "HU"
            ds.WindowCenter, ds.WindowWidth = "500", "2500"
            ds.SamplesPerPixel = 1
            ds.PhotometricInterpretation = "MONOCHROME2"
            ds.Rows, ds.Columns = int(hu.shape[1]), int(hu.shape[0])
            ds.BitsAllocated, ds.BitsStored, ds.HighBit, ds.PixelRepresentation = 16, 16, 15, 1
            pixels = np.ascontiguousarray(stored[:, :, k].T)
            ds.PixelData = pixels.tobytes()
            if syntax != ExplicitVRLittleEndian:
                # keep the deterministic SOP Instance UID: pydicom would draw a random one
                ds.compress(syntax, pixels, generate_instance_uid=False)
            name = f"CT{instance:04d}.dcm"
            ds.save_as(tmp / name, enforce_file_format=True)
            written.append(folder / name)
    return written


def _listing(entries: list[str], limit: int = _LISTED) -> str:
    """At most ``limit`` entries joined with ``; `` and how many more there are."""
    more = len(entries) - limit
    return "; ".join(entries[:limit]) + (f"; and {more} more" if more > 0 else "")


def _reason(err: BaseException, path: Path, name: str) -> str:
    """First line of an exception's message with the file's full path replaced by its relative name."""
    lines = str(err).strip().splitlines()
    reason = lines[0] if lines else type(err).__name__
    return reason.replace(str(path), name).replace(os.fspath(path.parent), "<dicom_dir>")


def _candidate_files(folder: Path, warn: bool = True) -> list[tuple[Path, str]]:
    """Files under ``folder`` with their names relative to it, sorted by name.

    Symlinked folders are followed, each real folder once (a link back up does
    not loop). Hidden files and folders (``.DS_Store``, Snakemake's timestamp)
    are not candidates.
    """
    found = []
    seen = set()

    def unreadable(err: OSError) -> None:
        if warn:
            where = os.path.relpath(err.filename, folder) if err.filename else "a folder"
            log.warning("skipping folder %s: %s", where, err.strerror)

    for root, dirs, files in os.walk(folder, followlinks=True, onerror=unreadable):
        try:
            stat = os.stat(root)
        except OSError:
            dirs[:] = []
            continue
        if (stat.st_dev, stat.st_ino) in seen:
            dirs[:] = []  # a symlink loop or a second link to a folder already read
            continue
        seen.add((stat.st_dev, stat.st_ino))
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        for file_name in files:
            path = Path(root) / file_name
            name = path.relative_to(folder).as_posix()
            if file_name.startswith("."):
                continue
            if path.is_file():
                found.append((name, path))
            elif warn:
                log.warning("skipping %s: not a regular file (a broken link?)", name)
    return [(path, name) for name, path in sorted(found)]


def _read_header(path: Path, name: str) -> tuple[pydicom.Dataset | None, bool]:
    """Read a file's header: ``(header, read_without_preamble)``, or ``(None, False)`` if it is not DICOM.

    A file with the ``DICM`` marker whose header cannot be parsed is a damaged
    DICOM file and an error; a file without it is tried with pydicom's
    ``force=True`` (some exporters write bare datasets) and is not DICOM if
    that fails or yields no image of a series.
    """
    try:
        with open(path, "rb") as stream:
            start = stream.read(_PREAMBLE_BYTES + 4)
    except OSError as err:
        raise DicomSeriesError(f"file {name}: cannot be read ({err.strerror or type(err).__name__})") from err
    if start[_PREAMBLE_BYTES:] == b"DICM":
        try:
            return pydicom.dcmread(path, stop_before_pixels=True), False
        except Exception as err:  # pydicom raises many types on a damaged header
            raise DicomSeriesError(
                f"file {name}: a DICOM file (DICM marker) whose header cannot be read: {_reason(err, path, name)}"
            ) from err
    try:
        header = pydicom.dcmread(path, stop_before_pixels=True, force=True)
        return (header, True) if "SeriesInstanceUID" in header and "Rows" in header else (None, False)
    except Exception:  # not DICOM: anything may go wrong while parsing it as such
        return None, False


def _refuse_damaged(header: pydicom.Dataset, name: str) -> None:
    """A DICOM file without series or image tags is a DICOMDIR, report etc. (skipped) unless it is a damaged image.

    pydicom parses a damaged header leniently into a few stray elements; such a
    file, or a CT image whose series/image tags are gone, is an error rather
    than a file to skip (skipped, it would look like a missing slice).
    """
    meta = getattr(header, "file_meta", None)
    sop_class = text(header, "SOPClassUID") or (text(meta, "MediaStorageSOPClassUID") if meta is not None else None)
    if sop_class is None or sop_class in (CTImageStorage, *_ENHANCED_CT):
        found = "a CT image" if sop_class else f"no {tag_label('SOPClassUID')}"
        raise DicomSeriesError(
            f"file {name}: a damaged DICOM file (DICM marker, {found}, but no {tag_label('SeriesInstanceUID')} "
            f"or {tag_label('Rows')}); replace it from the original export or remove it"
        )


@dataclass(frozen=True)
class _Scan:
    series: dict[str, list[_SliceHeader]]
    files: int
    skipped: dict[str, list[str]]  # why -> names of the files skipped for it


def _skipped_summary(skipped: dict[str, list[str]]) -> str:
    """``2 not DICOM (e.g. a.txt), 1 localizer … (e.g. CT0001.dcm)``: what was skipped and why, one line."""
    return ", ".join(f"{len(names)} {reason} (e.g. {names[0]})" for reason, names in skipped.items())


def scan_dicom_folder(folder: str | os.PathLike) -> _Scan:
    """Read every DICOM header under ``folder`` (recursively) and group them by SeriesInstanceUID.

    Files that are not DICOM are skipped with a warning, as are DICOM files
    without a series or image (DICOMDIR, reports) and localizer (scout) images.
    Messages name files relative to ``folder`` and never ``folder`` itself.

    Raises
    ------
    FileNotFoundError
        ``folder`` does not exist.
    DicomSeriesError
        ``folder`` is not a folder, holds no files or no DICOM image files,
        or holds a damaged DICOM file.
    """
    folder = Path(folder)
    if not folder.exists():
        raise FileNotFoundError("dicom_dir: folder not found")
    if not folder.is_dir():
        raise DicomSeriesError("dicom_dir: is a file, not a folder")
    files = _candidate_files(folder)
    if not files:
        raise DicomSeriesError("dicom_dir: folder is empty (hidden files aside)")
    series: dict[str, list[_SliceHeader]] = {}
    skipped: dict[str, list[str]] = {}  # reason -> file names
    for path, name in files:
        header, forced = _read_header(path, name)
        if header is None:
            log.warning("skipping %s: not a DICOM file", name)
            skipped.setdefault("not DICOM", []).append(name)
            continue
        uid = text(header, "SeriesInstanceUID")
        if uid is None or "Rows" not in header:
            _refuse_damaged(header, name)
            log.warning("skipping DICOM file %s: not an image of a series", name)
            reason = f"without {tag_label('SeriesInstanceUID')} or {tag_label('Rows')} (DICOMDIR, reports)"
            skipped.setdefault(reason, []).append(name)
            continue
        if "LOCALIZER" in (stored_text(header, "ImageType") or []):
            # scanners often store the scout in the axial series; it is not part of the volume
            log.warning("skipping localizer (scout) image %s", name)
            skipped.setdefault(f"localizer (scout) images by {tag_label('ImageType')}", []).append(name)
            continue
        if forced:
            log.info("%s has no DICOM preamble; read as a bare dataset", name)
        series.setdefault(uid, []).append(_SliceHeader(path, name, header, forced))
    if not series:
        raise DicomSeriesError(f"dicom_dir: no DICOM image files among {len(files)} files: {_skipped_summary(skipped)}")
    return _Scan(series, len(files), skipped)


def _describe_series(uid: str, items: list[_SliceHeader]) -> str:
    modalities = sorted({text(item.header, "Modality") or "?" for item in items})
    count = f"{len(items)} file" + ("s" if len(items) != 1 else "")
    return f"{uid} ({'/'.join(modalities)}, {count}, e.g. {items[0].name})"


def select_series(
    series: dict[str, list[_SliceHeader]], series_uid: str | None = None, config_key: str = "series_uid"
) -> list[_SliceHeader]:
    """Pick the series named by ``series_uid``, else the only CT series.

    A series counts as CT if any of its files says so; every file of the
    chosen series must then have Modality CT.

    Raises
    ------
    DicomSeriesError
        The named series is absent; no CT series; several CT series and none
        named (the message lists them with file counts and a file of each); a
        file of the chosen series that is not CT.
    """
    uid_tag, modality_tag = tag_label("SeriesInstanceUID"), tag_label("Modality")

    def describe_all(uids):
        return ", ".join(_describe_series(u, series[u]) for u in uids)

    if series_uid:
        if series_uid not in series:
            raise DicomSeriesError(
                f"{config_key} {series_uid} not found; series ({uid_tag}) present: {describe_all(sorted(series))}"
            )
        chosen = series[series_uid]
    else:
        ct = sorted(uid for uid, items in series.items() if any(text(i.header, "Modality") == "CT" for i in items))
        if not ct:
            raise DicomSeriesError(f"dicom_dir: no CT series ({modality_tag} found: {describe_all(sorted(series))})")
        if len(ct) > 1:
            raise DicomSeriesError(
                f"dicom_dir: {len(ct)} CT series ({uid_tag}), set {config_key} to one of: {describe_all(ct)}"
            )
        chosen = series[ct[0]]
    for item in chosen:
        modality = text(item.header, "Modality")
        if modality != "CT":
            raise DicomSeriesError(f"{item.where}: {modality_tag} is {modality or 'missing'!r}, not 'CT'")
    return chosen


def _refuse_multi_frame(item: _SliceHeader) -> None:
    """Enhanced CT and any multi-frame file: one file holds the whole series, which this reader does not take."""
    sop_class = text(item.header, "SOPClassUID")
    frames = number(item.header, "NumberOfFrames", item.where, required=False)
    advice = "export the series as single-frame CT Image Storage files"
    if sop_class in _ENHANCED_CT:
        count = f" with {frames:g} frames" if frames is not None else ""
        raise DicomSeriesError(
            f"{item.where}: {tag_label('SOPClassUID')} is {_ENHANCED_CT[sop_class]} Image Storage, a multi-frame "
            f"image{count} ({tag_label('NumberOfFrames')}); {advice}"
        )
    if frames is not None and frames != 1:
        raise DicomSeriesError(
            f"{item.where}: {tag_label('NumberOfFrames')} is {frames:g}; multi-frame images are not supported, {advice}"
        )


def _transfer_syntax(header: pydicom.Dataset, where: str) -> UID:
    """The file's transfer syntax; a bare dataset (no file meta) is read as little-endian, as pydicom read it."""
    meta = getattr(header, "file_meta", None)
    value = text(meta, "TransferSyntaxUID") if meta is not None else None
    if value is None:
        implicit, little = getattr(header, "original_encoding", (True, True))
        if not little:
            return ExplicitVRBigEndian
        return ImplicitVRLittleEndian if implicit in (True, None) else ExplicitVRLittleEndian
    syntax = UID(value)
    if not syntax.is_transfer_syntax:
        raise DicomSeriesError(f"{where}: {tag_label('TransferSyntaxUID')} {shown([value])} is not a transfer syntax")
    return syntax


def _check_orientation(orientation: np.ndarray, where: str) -> None:
    row_dir, col_dir = orientation[:3], orientation[3:]
    norms = np.linalg.norm(row_dir), np.linalg.norm(col_dir)
    dot = float(np.dot(row_dir, col_dir))
    if max(abs(norms[0] - 1), abs(norms[1] - 1), abs(dot)) > _ORTHONORMAL_TOLERANCE:
        raise DicomSeriesError(
            f"{where}: {tag_label('ImageOrientationPatient')} [{', '.join(f'{x:g}' for x in orientation)}] is not two "
            f"orthogonal unit vectors (|row| {norms[0]:.4g}, |column| {norms[1]:.4g}, row · column {dot:.4g})"
        )


def _check_pixel_format(item: _SliceHeader) -> dict:
    """Grayscale, 8/16/32 bits, signed or unsigned: the tags pydicom decodes by; they must agree between slices."""
    h, where = item.header, item.where
    samples = unsigned(h, "SamplesPerPixel", where)
    if samples != 1:
        raise DicomSeriesError(f"{where}: {tag_label('SamplesPerPixel')} is {samples}; a CT image has 1 (grayscale)")
    photometric = text(h, "PhotometricInterpretation")
    if photometric != "MONOCHROME2":
        shown_value = "missing" if photometric is None else shown([photometric])
        raise DicomSeriesError(
            f"{where}: {tag_label('PhotometricInterpretation')} is {shown_value}; CT images are MONOCHROME2"
        )
    bits = unsigned(h, "BitsAllocated", where)
    if bits not in (8, 16, 32):
        raise DicomSeriesError(f"{where}: {tag_label('BitsAllocated')} is {bits}; expected 8, 16 or 32")
    stored = unsigned(h, "BitsStored", where)
    if not 1 <= stored <= bits:
        raise DicomSeriesError(f"{where}: {tag_label('BitsStored')} is {stored}; expected 1 to BitsAllocated ({bits})")
    representation = unsigned(h, "PixelRepresentation", where)
    if representation not in (0, 1):
        raise DicomSeriesError(
            f"{where}: {tag_label('PixelRepresentation')} is {representation}; expected 0 (unsigned) or 1 (signed)"
        )
    return {
        "SamplesPerPixel": samples,
        "BitsAllocated": bits,
        "BitsStored": stored,
        "PixelRepresentation": representation,
    }


def _check_pixel_data_size(item: _SliceHeader, rows: int, columns: int, bits: int) -> None:
    """Uncompressed pixel data cannot be larger than its file: refuse a lying Rows/Columns before allocating."""
    if _transfer_syntax(item.header, item.where).is_compressed:
        return
    needed = rows * columns * bits // 8
    size = item.path.stat().st_size
    if size < needed:
        raise DicomSeriesError(
            f"{item.where}: {tag_label('Rows')} x {tag_label('Columns')} = {rows} x {columns} at {bits} bits needs "
            f"{needed} bytes of PixelData (7FE0,0010), but the whole file has {size} bytes"
        )


def _slice_facts(item: _SliceHeader) -> _SliceFacts:
    """Parse and check the header of one slice; every number finite, every count and range right."""
    h, where = item.header, item.where
    _refuse_multi_frame(item)
    rows, columns = unsigned(h, "Rows", where), unsigned(h, "Columns", where)
    for keyword, value in (("Rows", rows), ("Columns", columns)):
        if value < 1:
            raise DicomSeriesError(f"{where}: {tag_label(keyword)} is {value}; an image has at least 1")
    pixel_format = _check_pixel_format(item)
    _check_pixel_data_size(item, rows, columns, pixel_format["BitsAllocated"])
    spacing = np.array(numbers(h, "PixelSpacing", where, count=2))
    if np.any(spacing <= 0):
        raise DicomSeriesError(f"{where}: {tag_label('PixelSpacing')} is {_show(spacing)} mm; both must be > 0")
    orientation = np.array(numbers(h, "ImageOrientationPatient", where, count=6))
    _check_orientation(orientation, where)
    position = np.array(numbers(h, "ImagePositionPatient", where, count=3))
    tilt = number(h, "GantryDetectorTilt", where, required=False) or 0.0
    if abs(tilt) > _MAX_TILT_DEG:
        raise DicomSeriesError(
            f"{where}: {tag_label('GantryDetectorTilt')} is {tilt:g} deg; "
            "tilted series are not supported (resample to an untilted grid first)"
        )
    slope = number(h, "RescaleSlope", where)
    if slope <= 0:
        raise DicomSeriesError(
            f"{where}: {tag_label('RescaleSlope')} is {slope:g}; it must be > 0 (HU = slope x stored value + intercept)"
        )
    intercept = number(h, "RescaleIntercept", where)
    return _SliceFacts(rows, columns, pixel_format, spacing, orientation, position, slope, intercept)


def _show(values) -> str:
    return "[" + ", ".join(f"{float(x):g}" for x in values) + "]"


def _check_consistent(items: list[_SliceHeader], facts: list[_SliceFacts]) -> None:
    """Rows, Columns, pixel format, PixelSpacing and orientation must be those of the first file."""
    first, ref = items[0], facts[0]
    for item, fact in zip(items[1:], facts[1:]):
        pairs = [
            ("Rows", fact.rows, ref.rows),
            ("Columns", fact.columns, ref.columns),
            *((k, fact.pixel_format[k], ref.pixel_format[k]) for k in ref.pixel_format),
        ]
        for keyword, value, expected in pairs:
            if value != expected:
                raise DicomSeriesError(
                    f"{item.where}: {tag_label(keyword)} {value} differs from {expected} in file {first.name}"
                )
        for keyword, value, expected in (
            ("PixelSpacing", fact.pixel_spacing, ref.pixel_spacing),
            ("ImageOrientationPatient", fact.orientation, ref.orientation),
        ):
            if not np.allclose(value, expected, atol=1e-4):
                raise DicomSeriesError(
                    f"{item.where}: {tag_label(keyword)} {_show(value)} differs from {_show(expected)} "
                    f"in file {first.name}"
                )


def sort_slices(
    slices: list[_SliceHeader], spacing_tolerance_mm: float = 0.01, skipped: dict[str, list[str]] | None = None
) -> tuple[list[_SliceHeader], list[_SliceFacts], np.ndarray]:
    """Order slices along the slice normal and check that they form one regular grid.

    Parameters
    ----------
    slices : list
        Headers of one series.
    spacing_tolerance_mm : float
        Allowed deviation of each slice gap from the series' median gap, mm.
    skipped : dict, optional
        Why → names of the files the folder scan skipped; a missing-slice or
        single-slice message lists them (a damaged slice file, a slice
        marked as a localizer, looks like a missing slice).

    Returns
    -------
    ordered : list
        Slices sorted by position along the normal (not by file name or InstanceNumber).
    facts : list
        Their checked header numbers, in the same order.
    affine : numpy.ndarray
        4×4 voxel ``(i, j, k)`` → patient LPS (mm).

    Raises
    ------
    DicomSeriesError
        Any header problem of :func:`_slice_facts`; Rows/Columns/pixel
        format/PixelSpacing/orientation differing between files; a single
        slice; duplicate positions; a missing slice (naming the gap) or
        otherwise uneven spacing; positions drifting off the normal (tilt).
    """
    facts = [_slice_facts(item) for item in slices]
    _check_consistent(slices, facts)
    hint = f"; files skipped: {_skipped_summary(skipped)}" if skipped else ""
    if len(slices) < 2:
        raise DicomSeriesError(f"{slices[0].where}: the series has a single slice; a volume needs at least 2{hint}")
    orientation = facts[0].orientation
    row_dir, col_dir = orientation[:3], orientation[3:]
    normal = np.cross(row_dir, col_dir)
    normal = normal / np.linalg.norm(normal)
    positions = np.array([f.position for f in facts])
    along = positions @ normal
    order = np.argsort(along, kind="stable")
    ordered = [slices[i] for i in order]
    facts = [facts[i] for i in order]
    along, positions = along[order], positions[order]
    position_tag = tag_label("ImagePositionPatient")
    gaps = np.diff(along)
    for n, gap in enumerate(gaps):
        if gap < spacing_tolerance_mm:
            raise DicomSeriesError(
                f"files {ordered[n].name} and {ordered[n + 1].name}: duplicate slice position ({position_tag}) "
                f"{along[n]:.3f} mm along the slice normal"
            )
    spacing = float(np.median(gaps))
    for n, gap in enumerate(gaps):
        if gap > 1.5 * spacing:
            raise DicomSeriesError(
                f"missing slice between files {ordered[n].name} ({along[n]:.3f} mm) and {ordered[n + 1].name} "
                f"({along[n + 1]:.3f} mm) by {position_tag}: gap {gap:.3f} mm, expected {spacing:.3f} mm{hint}"
            )
        if abs(gap - spacing) > spacing_tolerance_mm:
            raise DicomSeriesError(
                f"uneven slice spacing between files {ordered[n].name} and {ordered[n + 1].name} ({position_tag}): "
                f"gap {gap:.4f} mm, median {spacing:.4f} mm "
                f"(tolerance config key ct.spacing_tolerance_mm = {spacing_tolerance_mm} mm)"
            )
    span = positions[-1] - positions[0]
    lateral = span - np.dot(span, normal) * normal
    tilt_deg = np.degrees(np.arctan2(np.linalg.norm(lateral), np.dot(span, normal)))
    if tilt_deg > _MAX_TILT_DEG:
        raise DicomSeriesError(
            f"{ordered[-1].where}: {position_tag} drifts {tilt_deg:.2f} deg off the "
            "slice normal (gantry tilt); tilted series are not supported"
        )
    pixel_spacing = facts[0].pixel_spacing
    affine = np.eye(4)
    affine[:3, 0] = row_dir * pixel_spacing[1]
    affine[:3, 1] = col_dir * pixel_spacing[0]
    affine[:3, 2] = normal * (along[-1] - along[0]) / (len(ordered) - 1)
    affine[:3, 3] = positions[0]
    return ordered, facts, np.round(affine, _AFFINE_DECIMALS) + 0.0


def _read_hu_slice(item: _SliceHeader, fact: _SliceFacts, plausible_hu: tuple[float, float]) -> tuple[np.ndarray, str]:
    """Decode one slice (any transfer syntax pydicom's plugins handle) to HU ``[i, j]``; return it and its syntax."""
    where, path = item.where, item.path
    try:
        ds = pydicom.dcmread(path, force=item.forced)
    except Exception as err:  # the header was read a moment ago; the rest of the file is damaged
        raise DicomSeriesError(f"{where}: cannot read PixelData (7FE0,0010): {_reason(err, path, item.name)}") from err
    if "PixelData" not in ds:
        # pydicom returns an empty dataset when encapsulated pixel data runs past the end of the file
        raise DicomSeriesError(f"{where}: PixelData (7FE0,0010) is missing or truncated (the file ends early)")
    syntax = _transfer_syntax(ds, where)
    if item.forced and "TransferSyntaxUID" not in getattr(ds, "file_meta", {}):
        ds.file_meta = FileMetaDataset()
        ds.file_meta.TransferSyntaxUID = syntax
    rows, columns, bits = fact.rows, fact.columns, fact.pixel_format["BitsAllocated"]
    if not syntax.is_compressed:
        expected = rows * columns * bits // 8
        if len(ds.PixelData) < expected:
            raise DicomSeriesError(
                f"{where}: PixelData (7FE0,0010) is truncated: {len(ds.PixelData)} bytes, expected {expected}"
            )
        if len(ds.PixelData) > expected + expected % 2:  # one pad byte makes an odd length even
            raise DicomSeriesError(
                f"{where}: PixelData (7FE0,0010) holds {len(ds.PixelData)} bytes, more than {tag_label('Rows')} x "
                f"{tag_label('Columns')} = {rows} x {columns} at {bits} bits ({expected}): the size tags do not "
                "describe the data"
            )
    try:
        pixels = ds.pixel_array
    except Exception as err:  # pydicom and its plugins raise many types; all mean "cannot decode"
        raise DicomSeriesError(
            f"{where}: cannot decode PixelData (7FE0,0010) in {syntax.name}: {_reason(err, path, item.name)}"
        ) from err
    if pixels.shape != (rows, columns):
        raise DicomSeriesError(
            f"{where}: PixelData (7FE0,0010) decodes to shape {pixels.shape}, expected Rows x Columns = "
            f"{rows} x {columns}"
        )
    # float64 first: a slope or intercept beyond float32 must not turn into inf or nan unnoticed
    hu = pixels.astype(np.float64) * fact.slope + fact.intercept
    low, high = float(hu.min()), float(hu.max())
    if not (math.isfinite(low) and math.isfinite(high) and plausible_hu[0] <= low and high <= plausible_hu[1]):
        raise DicomSeriesError(
            f"{where}: HU after rescale span {low:g} to {high:g}, outside the plausible CT range "
            f"{plausible_hu[0]:g} to {plausible_hu[1]:g} (config key ct.plausible_hu_range); check "
            f"{tag_label('RescaleSlope')} = {fact.slope:g}, {tag_label('RescaleIntercept')} = {fact.intercept:g} and "
            f"{tag_label('PixelRepresentation')} = {fact.pixel_format['PixelRepresentation']}"
        )
    return hu.astype(np.float32).T, syntax.name


def _neighbour_reference(hu: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """What slice ``k`` should look like from its neighbours, and how much the neighbours disagree, HU.

    Inner slices use the mean of both neighbours; an end slice uses its one
    neighbour, checked against the next slice in.
    """
    n = hu.shape[2]
    if k in (0, n - 1):
        near, far = (1, 2) if k == 0 else (n - 2, n - 3)
        return hu[:, :, near], np.abs(hu[:, :, near] - hu[:, :, far])
    return 0.5 * (hu[:, :, k - 1] + hu[:, :, k + 1]), np.abs(hu[:, :, k - 1] - hu[:, :, k + 1])


def find_blanked_slices(
    hu: np.ndarray,
    pixel_area_mm2: float,
    air_hu: float = -900.0,
    contrast_hu: float = 300.0,
    min_area_mm2: float = 20.0,
) -> dict[int, np.ndarray]:
    """Find slices where part of the image was replaced by air although both neighbours agree it is not air.

    Parameters
    ----------
    hu : numpy.ndarray
        ``[i, j, k]`` volume, HU.
    pixel_area_mm2 : float
        In-plane area of one pixel, mm².
    air_hu : float
        Values below this count as air (blanked), HU.
    contrast_hu : float
        The neighbours' mean must exceed ``air_hu`` by this much, and the two
        neighbours must agree within it, HU.
    min_area_mm2 : float
        Smallest inconsistent area that flags a slice, mm².

    Returns
    -------
    dict
        Slice index → boolean ``[i, j]`` mask of the blanked pixels: every
        air pixel connected to the inconsistent ones where the neighbours are
        not air (bone edges that move between slices included).
    """
    flagged = {}
    if hu.shape[2] < 3:
        return flagged
    for k in range(hu.shape[2]):
        reference, disagreement = _neighbour_reference(hu, k)
        air_here = hu[:, :, k] < air_hu
        inconsistent = air_here & (reference > air_hu + contrast_hu) & (disagreement < contrast_hu)
        if inconsistent.sum() * pixel_area_mm2 < min_area_mm2:
            continue
        regions, _ = ndimage.label(air_here & (reference > air_hu))
        flagged[k] = np.isin(regions, np.unique(regions[inconsistent]))
    return flagged


def _repair(hu: np.ndarray, flagged: dict[int, np.ndarray]) -> None:
    """Replace the flagged pixels by what the neighbouring slices say (see :func:`_neighbour_reference`)."""
    for k, mask in sorted(flagged.items()):
        reference, _ = _neighbour_reference(hu, k)
        hu[:, :, k][mask] = reference[mask]


def _acquisition_facts(item: _SliceHeader) -> dict:
    """The allow-listed, non-identifying acquisition facts of a series (None when absent or unreadable)."""

    def optional_number(keyword):
        try:
            return number(item.header, keyword, item.where, required=False)
        except DicomSeriesError as err:
            log.warning("%s; not recorded in metadata.json", err)
            return None

    return {
        "modality": text(item.header, "Modality"),
        "manufacturer": text(item.header, "Manufacturer"),
        "manufacturer_model": text(item.header, "ManufacturerModelName"),
        "kvp": optional_number("KVP"),
        "convolution_kernel": text(item.header, "ConvolutionKernel"),
        "slice_thickness_mm": optional_number("SliceThickness"),
    }


def pixel_sha256(hu: np.ndarray) -> str:
    """SHA-256 of an HU volume as little-endian float32 in NRRD order (i fastest)."""
    return hashlib.sha256(np.asarray(hu, dtype="<f4").tobytes(order="F")).hexdigest()


def dicom_folder_fingerprint(folder: str | os.PathLike) -> str:
    """SHA-256 of what ingest would read under ``folder``: relative names, sizes, modification times.

    A Snakemake param of the ingest rule (in place of the folder as an input,
    whose path Snakemake would record): it changes when a file is added,
    removed, replaced or rewritten, and it reveals neither path nor name.
    Never raises (it runs while Snakemake builds its DAG); an absent folder
    gives ``"missing"`` and ingest then reports it.

    Examples
    --------
    >>> dicom_folder_fingerprint("/no/such/folder")
    'missing'
    """
    folder = Path(folder)
    if not folder.is_dir():
        return "missing"
    digest = hashlib.sha256()
    for path, name in _candidate_files(folder, warn=False):
        try:
            stat = path.stat()
        except OSError:
            continue
        digest.update(os.fsencode(name) + f"\0{stat.st_size}\0{stat.st_mtime_ns}\n".encode())
    return digest.hexdigest()


def _check_options(
    spacing_tolerance_mm: float,
    plausible_hu_range,
    max_volume_mb: float,
    max_blanked_fraction: float,
    **thresholds: float,
) -> tuple[float, float]:
    """The ``ct`` options as numbers ingest can use (the schema checks them too; library callers may not)."""
    values = {
        "spacing_tolerance_mm": spacing_tolerance_mm,
        "max_volume_mb": max_volume_mb,
        "max_blanked_fraction": max_blanked_fraction,
        **thresholds,
    }
    for name, value in values.items():
        if not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ValueError(f"config key ct.{name}: {value!r} is not a finite number")
    for name in ("spacing_tolerance_mm", "max_volume_mb"):
        if values[name] <= 0:
            raise ValueError(f"config key ct.{name}: {values[name]!r} must be > 0")
    if not 0 <= max_blanked_fraction <= 1:
        raise ValueError(f"config key ct.max_blanked_fraction: {max_blanked_fraction!r} must be within 0 to 1")
    try:
        low, high = (float(x) for x in plausible_hu_range)
    except (TypeError, ValueError):
        raise ValueError(f"config key ct.plausible_hu_range: {plausible_hu_range!r} is not two numbers") from None
    if not (math.isfinite(low) and math.isfinite(high) and low < high):
        raise ValueError(f"config key ct.plausible_hu_range: {plausible_hu_range!r} is not [low, high] with low < high")
    return low, high


def _check_blanked(
    flagged: dict[int, np.ndarray],
    ordered: list[_SliceHeader],
    pixel_area: float,
    repair: bool,
    max_fraction: float,
) -> None:
    """Refuse partly blanked slices unless repair is on, and too many of them always (noise is not blanking)."""
    if not flagged:
        return
    found = _listing(
        [
            f"slice {k} (file {ordered[k].name}, {mask.sum() * pixel_area:.0f} mm² of air where its "
            "neighbours have tissue)"
            for k, mask in sorted(flagged.items())
        ]
    )
    allowed = max(1, math.floor(max_fraction * len(ordered)))
    if len(flagged) > allowed:
        raise DicomSeriesError(
            f"{len(flagged)} of {len(ordered)} slices look partly blanked in PixelData (7FE0,0010): {found}; more "
            f"than config key ct.max_blanked_fraction = {max_fraction:g} allows, so they are not a few damaged "
            "slices to repair (is the series noise, or not an image of anatomy?)"
        )
    if not repair:
        raise DicomSeriesError(
            f"partly blanked slices in PixelData (7FE0,0010): {found}; set config key ct.repair_blanked_slices: "
            "true to interpolate them from their neighbours"
        )
    log.warning("repairing partly blanked slices by interpolation: %s", found)


def ingest_ct(
    dicom_dir: str | os.PathLike,
    volume_path: str | os.PathLike,
    metadata_path: str | os.PathLike,
    *,
    series_uid: str | None = None,
    dataset: str = "",
    repair_blanked_slices: bool = False,
    blank_air_hu: float = -900.0,
    blank_contrast_hu: float = 300.0,
    blank_min_area_mm2: float = 20.0,
    spacing_tolerance_mm: float = 0.01,
    plausible_hu_range: tuple[float, float] = (-3100.0, 31000.0),
    max_volume_mb: float = 2000.0,
    max_blanked_fraction: float = 0.1,
) -> dict:
    """Ingest one CT series from a DICOM folder into an HU volume and de-identified metadata.

    Parameters
    ----------
    dicom_dir : str or PathLike
        Folder searched recursively (symlinked folders followed, each once).
    volume_path : str or PathLike
        Output NRRD: float32 HU ``[i, j, k]`` with the voxel → LPS (mm) affine.
    metadata_path : str or PathLike
        Output JSON of geometry and acquisition facts (no identifiers).
    series_uid : str, optional
        SeriesInstanceUID to take; default: the only CT series.
    dataset : str
        Dataset name: it starts every error message (``dataset <name>: …``)
        and names config keys (``datasets.<name>.series_uid``).
    repair_blanked_slices : bool
        Interpolate partly blanked slices from their neighbours instead of failing.
    blank_air_hu, blank_contrast_hu, blank_min_area_mm2 : float
        Detection thresholds of :func:`find_blanked_slices` (HU, HU, mm²).
    spacing_tolerance_mm : float
        Allowed deviation of each slice gap from the median gap, mm.
    plausible_hu_range : (float, float)
        Every slice's HU after rescale must lie within this, HU (padding
        values of −3024 HU included by default).
    max_volume_mb : float
        Largest float32 HU volume to allocate, MB; checked from the headers
        before any pixel data is read.
    max_blanked_fraction : float
        More partly blanked slices than this fraction of the series (and
        more than one) is an error even with repair on.

    Returns
    -------
    dict
        The metadata written.

    Raises
    ------
    FileNotFoundError, DicomSeriesError, ValueError
        With a one-line message naming the dataset, the file (relative to
        ``dicom_dir``) and the tag, or the config key; never the folder's
        path. Nothing is written then.
    """
    prefix = f"dataset {dataset}: " if dataset else ""
    try:
        plausible_hu = _check_options(
            spacing_tolerance_mm,
            plausible_hu_range,
            max_volume_mb,
            max_blanked_fraction,
            blank_air_hu=blank_air_hu,
            blank_contrast_hu=blank_contrast_hu,
            blank_min_area_mm2=blank_min_area_mm2,
        )
        return _ingest(
            Path(dicom_dir),
            volume_path,
            metadata_path,
            series_uid=series_uid,
            config_key=f"config key datasets.{dataset}.series_uid" if dataset else "series_uid",
            repair=repair_blanked_slices,
            blank=(blank_air_hu, blank_contrast_hu, blank_min_area_mm2),
            spacing_tolerance_mm=spacing_tolerance_mm,
            plausible_hu=plausible_hu,
            max_volume_mb=max_volume_mb,
            max_blanked_fraction=max_blanked_fraction,
        )
    except FileNotFoundError as err:
        key = f" (config key datasets.{dataset}.dicom_dir)" if dataset else ""
        raise FileNotFoundError(f"{prefix}{err}{key}") from None
    except ValueError as err:  # DicomSeriesError and option errors: one line, the dataset first
        raise type(err)(prefix + " ".join(str(err).split())) from err


def _ingest(
    folder: Path,
    volume_path,
    metadata_path,
    *,
    series_uid,
    config_key,
    repair,
    blank,
    spacing_tolerance_mm,
    plausible_hu,
    max_volume_mb,
    max_blanked_fraction,
) -> dict:
    scan = scan_dicom_folder(folder)
    skipped = scan.files - sum(len(v) for v in scan.series.values())
    chosen = select_series(scan.series, series_uid, config_key=config_key)
    ordered, facts, affine = sort_slices(chosen, spacing_tolerance_mm, scan.skipped)
    rows, columns = facts[0].rows, facts[0].columns
    volume_mb = columns * rows * len(ordered) * 4 / 1e6
    if volume_mb > max_volume_mb:
        raise DicomSeriesError(
            f"{ordered[0].where}: {tag_label('Rows')} x {tag_label('Columns')} x slices = {rows} x {columns} x "
            f"{len(ordered)} make a {volume_mb:.0f} MB HU volume, more than config key ct.max_volume_mb = "
            f"{max_volume_mb:g}"
        )
    # Fortran order: each slice is one contiguous block, as NRRD (i fastest) stores it
    hu = np.empty((columns, rows, len(ordered)), dtype=np.float32, order="F")
    syntaxes = set()
    for k, (item, fact) in enumerate(zip(ordered, facts)):
        hu[:, :, k], syntax = _read_hu_slice(item, fact, plausible_hu)
        syntaxes.add(syntax)
    pixel_area = float(np.linalg.norm(affine[:3, 0]) * np.linalg.norm(affine[:3, 1]))
    flagged = find_blanked_slices(hu, pixel_area, *blank)
    _check_blanked(flagged, ordered, pixel_area, repair, max_blanked_fraction)
    _repair(hu, flagged)
    metadata = {
        **_acquisition_facts(ordered[0]),
        "slice_count": len(ordered),
        "size": list(hu.shape),
        "spacing_mm": [float(np.linalg.norm(affine[:3, c])) for c in range(3)],
        "orientation": [float(x) for x in facts[0].orientation],
        "affine": affine.tolist(),
        "transfer_syntaxes": sorted(syntaxes),
        "hu_range": [float(hu.min()), float(hu.max())],
        "repaired_slices": [
            {"index": k, "area_mm2": round(float(mask.sum() * pixel_area), 3)} for k, mask in sorted(flagged.items())
        ],
        "skipped_files": skipped,
        "pixel_sha256": pixel_sha256(hu),
    }
    log.info("ingested %d slices %s, %s", len(ordered), list(hu.shape), ", ".join(sorted(syntaxes)))
    write_volume(volume_path, hu, affine)
    write_json(metadata_path, metadata)
    return metadata
