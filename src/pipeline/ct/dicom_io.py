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
out of the outputs too.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import os
import shutil
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pydicom
from pydicom.dataset import FileMetaDataset
from pydicom.errors import InvalidDicomError
from pydicom.multival import MultiValue
from pydicom.uid import (
    PYDICOM_IMPLEMENTATION_UID,
    CTImageStorage,
    ExplicitVRLittleEndian,
    JPEG2000Lossless,
    JPEGLSLossless,
    RLELossless,
    generate_uid,
)
from scipy import ndimage

from pipeline.atomic import atomic_path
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


class DicomSeriesError(ValueError):
    """The DICOM input cannot be turned into one regular CT volume; the message names the file or tag."""


@dataclass(frozen=True)
class _SliceHeader:
    path: Path
    header: pydicom.Dataset


@contextlib.contextmanager
def _atomic_directory(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary directory beside ``path`` and move it onto ``path`` on success."""
    target = Path(path)
    with atomic_path(target) as tmp:
        tmp.unlink()
        tmp.mkdir()
        try:
            yield tmp
            if target.exists():
                shutil.rmtree(target)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise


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


def _require(header: pydicom.Dataset, keyword: str, path: Path):
    if keyword not in header or header[keyword].value in (None, ""):
        tag = pydicom.datadict.tag_for_keyword(keyword)
        raise DicomSeriesError(f"file {path}: missing tag {keyword} ({tag >> 16:04X},{tag & 0xFFFF:04X})")
    return header[keyword].value


def _show(value) -> str:
    """A tag value as text: multi-valued as a list of numbers."""
    if isinstance(value, (list, tuple, MultiValue)):
        return "[" + ", ".join(f"{float(x):g}" for x in value) + "]"
    return str(value)


def _candidate_files(folder: Path) -> list[Path]:
    """Files under ``folder``, sorted; hidden files (``.DS_Store``, Snakemake's timestamp) are not candidates."""
    return sorted(p for p in folder.rglob("*") if p.is_file() and not p.name.startswith("."))


def scan_dicom_folder(folder: str | os.PathLike) -> dict[str, list[_SliceHeader]]:
    """Read every DICOM header under ``folder`` (recursively) and group them by SeriesInstanceUID.

    Files that are not DICOM are skipped with a warning, as are DICOM files
    without a series or image (DICOMDIR, reports) and localizer (scout) images.

    Raises
    ------
    FileNotFoundError
        ``folder`` does not exist.
    DicomSeriesError
        ``folder`` holds no files, or no DICOM image files.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise FileNotFoundError(f"dicom_dir {folder}: folder not found")
    files = _candidate_files(folder)
    if not files:
        raise DicomSeriesError(f"dicom_dir {folder}: folder is empty")
    series: dict[str, list[_SliceHeader]] = {}
    for path in files:
        try:
            header = pydicom.dcmread(path, stop_before_pixels=True)
        except (InvalidDicomError, EOFError, OSError) as err:
            log.warning("skipping non-DICOM file %s (%s)", path, err)
            continue
        if "SeriesInstanceUID" not in header or "Rows" not in header:
            log.warning("skipping DICOM file %s: not an image of a series", path)
            continue
        if "LOCALIZER" in (header.get("ImageType") or []):
            # scanners often store the scout in the axial series; it is not part of the volume
            log.warning("skipping localizer (scout) image %s", path)
            continue
        series.setdefault(str(header.SeriesInstanceUID), []).append(_SliceHeader(path, header))
    if not series:
        raise DicomSeriesError(f"dicom_dir {folder}: no DICOM image files among {len(files)} files")
    return series


def select_series(
    series: dict[str, list[_SliceHeader]], folder, series_uid: str | None = None, config_key: str = "series_uid"
) -> list[_SliceHeader]:
    """Pick the series named by ``series_uid``, else the only CT series.

    Raises
    ------
    DicomSeriesError
        The named series is absent or not CT; no CT series; or several CT
        series and none named (the message lists them, with slice counts).
    """

    def describe(uid):
        first = series[uid][0].header
        return f"{uid} ({first.get('Modality', '?')}, {len(series[uid])} files)"

    if series_uid:
        if series_uid not in series:
            raise DicomSeriesError(
                f"dicom_dir {folder}: {config_key} {series_uid} not found; "
                f"series present: {', '.join(describe(u) for u in sorted(series))}"
            )
        chosen = series[series_uid]
    else:
        ct = sorted(uid for uid, items in series.items() if items[0].header.get("Modality") == "CT")
        if not ct:
            raise DicomSeriesError(
                f"dicom_dir {folder}: no CT series (Modality (0008,0060) found: "
                f"{', '.join(describe(u) for u in sorted(series))})"
            )
        if len(ct) > 1:
            raise DicomSeriesError(
                f"dicom_dir {folder}: {len(ct)} CT series, set {config_key} to one of: "
                f"{', '.join(describe(u) for u in ct)}"
            )
        chosen = series[ct[0]]
    for item in chosen:
        modality = item.header.get("Modality", "")
        if modality != "CT":
            raise DicomSeriesError(f"file {item.path}: Modality (0008,0060) is {modality or 'missing'!r}, not 'CT'")
    return chosen


def sort_slices(
    slices: list[_SliceHeader], spacing_tolerance_mm: float = 0.01
) -> tuple[list[_SliceHeader], np.ndarray]:
    """Order slices along the slice normal and check that they form one regular grid.

    Parameters
    ----------
    slices : list
        Headers of one series.
    spacing_tolerance_mm : float
        Allowed deviation of each slice gap from the series' median gap, mm.

    Returns
    -------
    ordered : list
        Slices sorted by position along the normal (not by file name or InstanceNumber).
    affine : numpy.ndarray
        4×4 voxel ``(i, j, k)`` → patient LPS (mm).

    Raises
    ------
    DicomSeriesError
        Missing geometry tags; Rows/Columns/PixelSpacing/orientation differing
        between files; gantry tilt; duplicate positions; a missing slice
        (naming the gap) or otherwise uneven spacing.
    """
    first = slices[0]
    reference = {}
    for keyword in ("Rows", "Columns", "PixelSpacing", "ImageOrientationPatient"):
        reference[keyword] = _require(first.header, keyword, first.path)
    orientation = np.array(reference["ImageOrientationPatient"], dtype=float)
    positions = []
    for item in slices:
        frames = int(item.header.get("NumberOfFrames") or 1)
        if frames > 1:
            raise DicomSeriesError(
                f"file {item.path}: NumberOfFrames (0028,0008) is {frames}; multi-frame (Enhanced "
                "CT) images are not supported, export the series as single-frame CT images"
            )
        for keyword, expected in reference.items():
            value = _require(item.header, keyword, item.path)
            same = np.allclose(np.array(value, dtype=float), np.array(expected, dtype=float), atol=1e-4)
            if not same:
                raise DicomSeriesError(
                    f"file {item.path}: {keyword} {_show(value)} differs from {_show(expected)} in file {first.path}"
                )
        tilt = item.header.get("GantryDetectorTilt", 0) or 0
        if abs(float(tilt)) > _MAX_TILT_DEG:
            raise DicomSeriesError(
                f"file {item.path}: GantryDetectorTilt (0018,1120) is {float(tilt):g} deg; "
                "tilted series are not supported (resample to an untilted grid first)"
            )
        positions.append(np.array(_require(item.header, "ImagePositionPatient", item.path), dtype=float))
    if len(slices) < 2:
        raise DicomSeriesError(f"file {first.path}: the series has a single slice; a volume needs at least 2")
    row_dir, col_dir = orientation[:3], orientation[3:]
    normal = np.cross(row_dir, col_dir)
    positions = np.array(positions)
    along = positions @ normal
    order = np.argsort(along, kind="stable")
    ordered = [slices[i] for i in order]
    along, positions = along[order], positions[order]
    gaps = np.diff(along)
    for n, gap in enumerate(gaps):
        if gap < spacing_tolerance_mm:
            raise DicomSeriesError(
                f"files {ordered[n].path} and {ordered[n + 1].path}: duplicate slice position "
                f"{along[n]:.3f} mm along the slice normal"
            )
    spacing = float(np.median(gaps))
    for n, gap in enumerate(gaps):
        if gap > 1.5 * spacing:
            raise DicomSeriesError(
                f"missing slice between files {ordered[n].path} ({along[n]:.3f} mm) and {ordered[n + 1].path} "
                f"({along[n + 1]:.3f} mm): gap {gap:.3f} mm, expected {spacing:.3f} mm"
            )
        if abs(gap - spacing) > spacing_tolerance_mm:
            raise DicomSeriesError(
                f"uneven slice spacing between files {ordered[n].path} and {ordered[n + 1].path}: gap {gap:.4f} mm, "
                f"median {spacing:.4f} mm (tolerance ct.spacing_tolerance_mm = {spacing_tolerance_mm} mm)"
            )
    span = positions[-1] - positions[0]
    lateral = span - np.dot(span, normal) * normal
    tilt_deg = np.degrees(np.arctan2(np.linalg.norm(lateral), np.dot(span, normal)))
    if tilt_deg > _MAX_TILT_DEG:
        raise DicomSeriesError(
            f"file {ordered[-1].path}: ImagePositionPatient drifts {tilt_deg:.2f} deg off the "
            "slice normal (gantry tilt); tilted series are not supported"
        )
    pixel_spacing = np.array(reference["PixelSpacing"], dtype=float)
    affine = np.eye(4)
    affine[:3, 0] = row_dir * pixel_spacing[1]
    affine[:3, 1] = col_dir * pixel_spacing[0]
    affine[:3, 2] = normal * (along[-1] - along[0]) / (len(ordered) - 1)
    affine[:3, 3] = positions[0]
    return ordered, np.round(affine, _AFFINE_DECIMALS) + 0.0


def _read_hu_slice(path: Path, rows: int, columns: int) -> tuple[np.ndarray, str]:
    """Decode one slice (any transfer syntax pydicom's plugins handle) to HU ``[i, j]``; return it and its syntax."""
    ds = pydicom.dcmread(path)
    if "PixelData" not in ds:
        # pydicom returns an empty dataset when encapsulated pixel data runs past the end of the file
        raise DicomSeriesError(f"file {path}: PixelData (7FE0,0010) is missing or truncated (the file ends early)")
    slope = float(_require(ds, "RescaleSlope", path))
    intercept = float(_require(ds, "RescaleIntercept", path))
    syntax = ds.file_meta.TransferSyntaxUID
    if not syntax.is_compressed:
        expected = rows * columns * int(ds.get("BitsAllocated", 16)) // 8 * int(ds.get("SamplesPerPixel", 1))
        if len(ds.PixelData) < expected:
            raise DicomSeriesError(
                f"file {path}: PixelData (7FE0,0010) is truncated: {len(ds.PixelData)} bytes, expected {expected}"
            )
    try:
        pixels = ds.pixel_array
    except Exception as err:  # pydicom and its plugins raise many types; all mean "cannot decode"
        raise DicomSeriesError(
            f"file {path}: cannot decode PixelData (7FE0,0010) in {syntax.name}: {str(err).splitlines()[0]}"
        ) from err
    if pixels.shape != (rows, columns):
        raise DicomSeriesError(
            f"file {path}: PixelData decodes to shape {pixels.shape}, expected Rows x Columns = {rows} x {columns}"
        )
    return (pixels.astype(np.float32) * np.float32(slope) + np.float32(intercept)).T, syntax.name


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


def _acquisition_facts(header: pydicom.Dataset) -> dict:
    """The allow-listed, non-identifying acquisition facts of a series (None when absent)."""

    def number(keyword):
        value = header.get(keyword)
        return None if value in (None, "") else float(value)

    def text(keyword):
        value = header.get(keyword)
        return None if value in (None, "") else str(value)

    return {
        "modality": text("Modality"),
        "manufacturer": text("Manufacturer"),
        "manufacturer_model": text("ManufacturerModelName"),
        "kvp": number("KVP"),
        "convolution_kernel": text("ConvolutionKernel"),
        "slice_thickness_mm": number("SliceThickness"),
    }


def pixel_sha256(hu: np.ndarray) -> str:
    """SHA-256 of an HU volume as little-endian float32 in NRRD order (i fastest)."""
    return hashlib.sha256(np.asarray(hu, dtype="<f4").tobytes(order="F")).hexdigest()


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
) -> dict:
    """Ingest one CT series from a DICOM folder into an HU volume and de-identified metadata.

    Parameters
    ----------
    dicom_dir : str or PathLike
        Folder searched recursively.
    volume_path : str or PathLike
        Output NRRD: float32 HU ``[i, j, k]`` with the voxel → LPS (mm) affine.
    metadata_path : str or PathLike
        Output JSON of geometry and acquisition facts (no identifiers).
    series_uid : str, optional
        SeriesInstanceUID to take; default: the only CT series.
    dataset : str
        Dataset name, used to name config keys in error messages.
    repair_blanked_slices : bool
        Interpolate partly blanked slices from their neighbours instead of failing.
    blank_air_hu, blank_contrast_hu, blank_min_area_mm2 : float
        Detection thresholds of :func:`find_blanked_slices` (HU, HU, mm²).
    spacing_tolerance_mm : float
        Allowed deviation of each slice gap from the median gap, mm.

    Returns
    -------
    dict
        The metadata written.

    Raises
    ------
    FileNotFoundError, DicomSeriesError
        With a one-line message naming the folder, file, tag or config key;
        nothing is written then.
    """
    prefix = f"datasets.{dataset}." if dataset else ""
    folder = Path(dicom_dir)
    series = scan_dicom_folder(folder)
    skipped = len(_candidate_files(folder)) - sum(len(v) for v in series.values())
    chosen = select_series(series, folder, series_uid, config_key=f"config key {prefix}series_uid")
    ordered, affine = sort_slices(chosen, spacing_tolerance_mm)
    rows, columns = int(ordered[0].header.Rows), int(ordered[0].header.Columns)
    # Fortran order: each slice is one contiguous block, as NRRD (i fastest) stores it
    hu = np.empty((columns, rows, len(ordered)), dtype=np.float32, order="F")
    syntaxes = set()
    for k, item in enumerate(ordered):
        hu[:, :, k], syntax = _read_hu_slice(item.path, rows, columns)
        syntaxes.add(syntax)
    pixel_area = float(np.linalg.norm(affine[:3, 0]) * np.linalg.norm(affine[:3, 1]))
    flagged = find_blanked_slices(hu, pixel_area, blank_air_hu, blank_contrast_hu, blank_min_area_mm2)
    if flagged:
        found = "; ".join(
            f"slice {k} (file {ordered[k].path}, {mask.sum() * pixel_area:.0f} mm² of air where its "
            "neighbours have tissue)"
            for k, mask in sorted(flagged.items())
        )
        if not repair_blanked_slices:
            raise DicomSeriesError(
                f"partly blanked slices: {found}; set config key ct.repair_blanked_slices: true "
                "to interpolate them from their neighbours"
            )
        log.warning("repairing partly blanked slices by interpolation: %s", found)
        _repair(hu, flagged)
    metadata = {
        **_acquisition_facts(ordered[0].header),
        "slice_count": len(ordered),
        "size": list(hu.shape),
        "spacing_mm": [float(np.linalg.norm(affine[:3, c])) for c in range(3)],
        "orientation": [float(x) for x in np.array(ordered[0].header.ImageOrientationPatient, dtype=float)],
        "affine": affine.tolist(),
        "transfer_syntaxes": sorted(syntaxes),
        "hu_range": [float(hu.min()), float(hu.max())],
        "repaired_slices": [
            {"index": k, "area_mm2": round(float(mask.sum() * pixel_area), 3)} for k, mask in sorted(flagged.items())
        ],
        "skipped_files": skipped,
        "pixel_sha256": pixel_sha256(hu),
    }
    log.info("ingested %d slices %s from %s", len(ordered), list(hu.shape), folder)
    write_volume(volume_path, hu, affine)
    write_json(metadata_path, metadata)
    return metadata
