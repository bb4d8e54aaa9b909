"""Read and write 3-D volumes as NRRD with their voxel → patient (LPS, mm) affine.

Convention (docs/architecture.md): ``array[i, j, k]`` with i = DICOM column,
j = DICOM row, k = slice index sorted along the slice normal, and a 4×4
``affine`` mapping ``(i, j, k, 1)`` to patient LPS millimetres. NRRD keeps
this as ``space: left-posterior-superior``, ``space directions`` (one row per
array axis) and ``space origin``, so ParaView and 3D Slicer place the volume
where the patient was.
"""

from __future__ import annotations

import io
import os
from pathlib import Path

import nrrd
import numpy as np

from pipeline.atomic import atomic_path

SPACE_LPS = "left-posterior-superior"
# 3D Slicer and ITK also write RAS; reading it only needs the x and y axes negated.
_SPACE_SIGN = {
    SPACE_LPS: np.array([1.0, 1.0, 1.0]),
    "right-anterior-superior": np.array([-1.0, -1.0, 1.0]),
}


class VolumeFormatError(ValueError):
    """An NRRD file lacks the geometry needed to place it in patient space."""


def _check_affine(affine: np.ndarray) -> np.ndarray:
    affine = np.asarray(affine, dtype=float)
    if affine.shape != (4, 4) or not np.allclose(affine[3], [0.0, 0.0, 0.0, 1.0]):
        raise ValueError(f"affine must be a 4x4 matrix with last row [0, 0, 0, 1], got {affine.tolist()}")
    if abs(np.linalg.det(affine[:3, :3])) < 1e-12:
        raise ValueError(f"affine is singular: {affine.tolist()}")
    return affine


def voxel_volume_mm3(affine: np.ndarray) -> float:
    """Volume of one voxel (mm³) of a grid with this IJK → patient-mm ``affine``.

    Examples
    --------
    >>> voxel_volume_mm3(np.diag([0.5, 0.5, 2.0, 1.0]))
    0.5
    """
    return float(abs(np.linalg.det(np.asarray(affine, dtype=float)[:3, :3])))


def write_volume(path: str | os.PathLike, array: np.ndarray, affine: np.ndarray) -> None:
    """Write a 3-D volume and its voxel → LPS-mm affine as a gzip NRRD file.

    Parameters
    ----------
    path : str or PathLike
        Target ``.nrrd`` file; written atomically.
    array : numpy.ndarray
        3-D array indexed ``[i, j, k]`` (any numeric dtype; it is kept).
    affine : numpy.ndarray
        4×4 matrix mapping voxel indices ``(i, j, k, 1)`` to patient LPS, mm.

    Notes
    -----
    The file is byte-identical for identical inputs: pynrrd's timestamp
    comment is dropped and gzip is written with a zero mtime.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "v.nrrd"
    >>> write_volume(p, np.zeros((2, 3, 4), np.int16), np.diag([0.5, 0.5, 2.0, 1.0]))
    >>> a, A = read_volume(p)
    >>> a.shape, float(A[2, 2])
    ((2, 3, 4), 2.0)
    """
    array = np.asarray(array)
    if array.ndim != 3:
        raise ValueError(f"{path}: expected a 3-D array, got shape {array.shape}")
    affine = _check_affine(affine)
    header = {
        "space": SPACE_LPS,
        "space directions": affine[:3, :3].T,
        "space origin": affine[:3, 3],
        "kinds": ["domain", "domain", "domain"],
        "encoding": "gzip",
        "endian": "little",
    }
    buffer = io.BytesIO()
    nrrd.write(
        buffer, array.astype(array.dtype.newbyteorder("<"), copy=False), header, compression_level=1, index_order="F"
    )
    lines = buffer.getvalue().split(b"\n", 8)
    # Identical inputs must give identical bytes: drop the "# on <date>" comment.
    lines = [line for line in lines[:-1] if not line.startswith(b"# on ")] + lines[-1:]
    with atomic_path(path) as tmp:
        Path(tmp).write_bytes(b"\n".join(lines))


def read_volume(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a 3-D NRRD volume and its voxel → patient LPS-mm affine.

    Parameters
    ----------
    path : str or PathLike
        ``.nrrd`` (or ``.nhdr``) file with ``space`` LPS or RAS,
        ``space directions`` and ``space origin``.

    Returns
    -------
    array : numpy.ndarray
        The volume indexed ``[i, j, k]``.
    affine : numpy.ndarray
        4×4 affine from ``(i, j, k, 1)`` to LPS, mm.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist.
    VolumeFormatError
        If the file is not 3-D or lacks a supported ``space`` or its geometry.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: volume file not found")
    try:
        array, header = nrrd.read(str(path), index_order="F")
    except nrrd.NRRDError as err:
        raise VolumeFormatError(f"{path}: not a readable NRRD file ({err})") from err
    if array.ndim != 3:
        raise VolumeFormatError(f"{path}: expected a 3-D volume, got {array.ndim} dimensions")
    space = str(header.get("space", "")).lower()
    if space not in _SPACE_SIGN:
        raise VolumeFormatError(
            f"{path}: NRRD field 'space' is {space or 'missing'!r}; expected {SPACE_LPS!r} or 'right-anterior-superior'"
        )
    for field in ("space directions", "space origin"):
        if field not in header:
            raise VolumeFormatError(f"{path}: NRRD field {field!r} is missing")
    directions = np.asarray(header["space directions"], dtype=float)
    if directions.shape != (3, 3) or not np.all(np.isfinite(directions)):
        raise VolumeFormatError(f"{path}: NRRD field 'space directions' must give 3 vectors of 3 numbers")
    sign = _SPACE_SIGN[space]
    affine = np.eye(4)
    affine[:3, :3] = (directions * sign).T
    affine[:3, 3] = np.asarray(header["space origin"], dtype=float) * sign
    return array, affine


def voxel_spacing_mm(affine: np.ndarray) -> np.ndarray:
    """Voxel edge lengths (mm) along i, j, k from a 4×4 IJK→LPS affine."""
    return np.linalg.norm(np.asarray(affine, float)[:3, :3], axis=0)


def mm_to_voxel(points_mm: np.ndarray, affine: np.ndarray) -> np.ndarray:
    """Map patient points (mm, ``(..., 3)``) to fractional voxel indices ``(..., 3)``."""
    inverse = np.linalg.inv(np.asarray(affine, float))
    points = np.asarray(points_mm, float)
    return points @ inverse[:3, :3].T + inverse[:3, 3]


# ---- User volumes and label maps (NIfTI or NRRD, e.g. 3D Slicer, TotalSegmentator or Mimics exports) ----

_NIFTI_SUFFIXES = (".nii", ".nii.gz")
_NRRD_SUFFIXES = (".nrrd", ".nhdr")
#: LPS = diag(−1, −1, 1) · RAS: NIfTI's world frame is RAS.
_RAS_TO_LPS = np.diag([-1.0, -1.0, 1.0, 1.0])


def _kind(path: Path) -> str:
    name = path.name.lower()
    if name.endswith(_NIFTI_SUFFIXES):
        return "nifti"
    if name.endswith(_NRRD_SUFFIXES):
        return "nrrd"
    return ""


def read_user_volume(path: str | os.PathLike, key: str = "volume") -> tuple[np.ndarray, np.ndarray]:
    """Read a 3-D NIfTI (nibabel) or NRRD (pynrrd) image and its voxel → patient LPS-mm affine.

    Parameters
    ----------
    path : str or PathLike
        ``.nii``, ``.nii.gz``, ``.nrrd`` or ``.nhdr``.
    key : str
        Config key naming the file in error messages (e.g. ``datasets.leg_01.volume``).

    Returns
    -------
    array : numpy.ndarray
        The image ``[i, j, k]`` (a 4-D file with one volume is squeezed); NIfTI scaling applied.
    affine : numpy.ndarray
        4×4 IJK → LPS (mm); a NIfTI's RAS affine (sform, else qform) is converted.

    Raises
    ------
    VolumeFormatError
        Unknown suffix, unreadable file, not 3-D, or no orientation (NIfTI with qform_code and
        sform_code 0; NRRD without ``space``).
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"config key {key}: file {path.name} not found")
    kind = _kind(path)
    if kind == "nrrd":
        try:
            return read_volume(path)
        except VolumeFormatError as err:
            raise VolumeFormatError(f"config key {key}: {str(err).replace(str(path), path.name)}") from err
    if kind != "nifti":
        raise VolumeFormatError(f"config key {key}: {path.name}: expected a .nii, .nii.gz, .nrrd or .nhdr file")
    import nibabel

    try:
        image = nibabel.load(str(path))
        header = image.header
        qform_code, sform_code = int(header["qform_code"]), int(header["sform_code"])
    except Exception as err:  # nibabel raises several types for a damaged file
        raise VolumeFormatError(f"config key {key}: {path.name} is not a readable NIfTI file ({err})") from err
    if qform_code == 0 and sform_code == 0:
        raise VolumeFormatError(
            f"config key {key}: {path.name} has no orientation (NIfTI qform_code and sform_code are 0), "
            "so it cannot be placed in patient space; export it again with its geometry"
        )
    affine = image.get_sform() if sform_code > 0 else image.get_qform()
    array = np.asarray(image.dataobj)
    if array.ndim == 4 and array.shape[3] == 1:
        array = array[..., 0]
    if array.ndim != 3:
        raise VolumeFormatError(f"config key {key}: {path.name}: expected a 3-D image, got shape {list(array.shape)}")
    slope, intercept = header.get_slope_inter()
    if slope not in (None, 1.0) or intercept not in (None, 0.0):
        array = array * (1.0 if slope is None else slope) + (0.0 if intercept is None else intercept)
    return array, _check_affine(_RAS_TO_LPS @ np.asarray(affine, float))


def _grid_difference(shape_a, affine_a, shape_b, affine_b) -> str:
    """How two voxel grids differ, in words (empty when they are the same within 1e-3 mm)."""
    if tuple(shape_a) != tuple(shape_b):
        return f"size {list(shape_b)} voxels, the CT's is {list(shape_a)}"
    spacing_a, spacing_b = voxel_spacing_mm(affine_a), voxel_spacing_mm(affine_b)
    if not np.allclose(spacing_a, spacing_b, atol=1e-3):
        return f"voxel size {np.round(spacing_b, 4).tolist()} mm, the CT's is {np.round(spacing_a, 4).tolist()} mm"
    if not np.allclose(affine_a[:3, :3] / spacing_a, affine_b[:3, :3] / spacing_b, atol=1e-4):
        return "a different orientation of the voxel axes than the CT's"
    shift = float(np.linalg.norm(affine_a[:3, 3] - affine_b[:3, 3]))
    if shift > 1e-3:
        return f"its origin {shift:.3f} mm away from the CT's"
    return ""


def _reorient_to(array: np.ndarray, affine: np.ndarray, shape, target_affine: np.ndarray) -> np.ndarray | None:
    """``array`` on ``target_affine``'s grid when the two grids are the same up to flipped/permuted axes."""
    mapping = np.linalg.inv(target_affine) @ affine  # this image's (i, j, k) -> target (i, j, k)
    rot = mapping[:3, :3]
    if not np.allclose(np.abs(rot).sum(axis=0), 1.0, atol=1e-4) or not np.allclose(np.abs(rot), np.rint(np.abs(rot))):
        return None
    perm = np.argmax(np.abs(rot), axis=0)  # source axis a -> target axis perm[a]
    if sorted(perm.tolist()) != [0, 1, 2]:
        return None
    out = np.transpose(array, np.argsort(perm))
    for target_axis in range(3):
        source_axis = int(np.flatnonzero(perm == target_axis)[0])
        if rot[target_axis, source_axis] < 0:
            out = np.flip(out, axis=target_axis)
    if tuple(out.shape) != tuple(shape):
        return None
    corner = mapping @ np.array([*(np.where(rot.sum(axis=0) < 0, np.array(array.shape) - 1, 0)), 1.0])
    if not np.allclose(corner[:3], 0.0, atol=1e-3):
        return None
    return np.ascontiguousarray(out)


def read_label_volume(path: str | os.PathLike, shape, affine: np.ndarray, key: str = "mask") -> np.ndarray:
    """A user's label map (every label) as integers on the CT grid.

    The label map must lie on the CT's voxel grid: the same size, voxel size,
    orientation and origin (within 1e-3 mm), or the same grid stored with
    flipped or permuted axes (as a NIfTI export of the same series may be).

    Raises
    ------
    VolumeFormatError
        The grid differs (the message says how).
    """
    path = Path(path)
    array, mask_affine = read_user_volume(path, key)
    affine = np.asarray(affine, float)
    difference = _grid_difference(shape, affine, array.shape, mask_affine)
    if difference:
        reoriented = _reorient_to(array, mask_affine, shape, affine)
        if reoriented is None:
            raise VolumeFormatError(f"config key {key}: {path.name} is not on the CT's voxel grid: it has {difference}")
        array = reoriented
    return np.rint(array).astype(np.int64)


def label_mask(values: np.ndarray, label: int, name: str, key: str = "mask") -> np.ndarray:
    """``values == label``, refused naming ``<key>.label`` and the labels present when ``label`` is absent."""
    mask = values == int(label)
    if not mask.any():
        present = [int(v) for v in np.unique(values) if v != 0]
        listed = ", ".join(map(str, present[:20])) + (" …" if len(present) > 20 else "")
        raise VolumeFormatError(
            f"config key {key.rsplit('.', 1)[0]}.label: label {label} is absent from {name} "
            f"(labels present: {listed or 'none'})"
        )
    return mask


def import_volume(
    path: str | os.PathLike, volume_path: str | os.PathLike, metadata_path: str | os.PathLike, dataset: str = ""
) -> dict:
    """Ingest a user's NIfTI/NRRD CT (HU) into ``volume.nrrd`` and de-identified ``metadata.json``.

    The metadata holds geometry, the HU range and the pixel checksum only (no
    header text, file name or folder: NIfTI ``descrip`` and NRRD comments may carry identifiers).
    """
    import hashlib

    from pipeline.io import write_json

    key = f"datasets.{dataset}.volume" if dataset else "volume"
    hu, affine = read_user_volume(path, key)
    hu = np.asarray(hu, dtype=np.float32)
    if not np.all(np.isfinite(hu)):
        raise VolumeFormatError(f"config key {key}: the image holds NaN or infinite values")
    if float(hu.min()) > -500.0:
        raise VolumeFormatError(
            f"config key {key}: the image's minimum is {float(hu.min()):.0f}; a CT in Hounsfield units has air "
            "near −1000 HU (is it stored without its rescale intercept?)"
        )
    metadata = {
        "source_format": _kind(Path(path)),
        "size": list(hu.shape),
        "spacing_mm": voxel_spacing_mm(affine).tolist(),
        "affine": affine.tolist(),
        "hu_range": [float(hu.min()), float(hu.max())],
        "pixel_sha256": hashlib.sha256(np.asarray(hu, dtype="<f4").tobytes(order="F")).hexdigest(),
    }
    write_volume(volume_path, hu, affine)
    write_json(metadata_path, metadata)
    return metadata


def file_fingerprint(path: str | os.PathLike | None) -> str:
    """SHA-256 of a file's size and modification time (a Snakemake param in place of a private input path).

    Never raises: an absent file gives ``"missing"`` (the stage then reports it); no path gives ``""``.

    Examples
    --------
    >>> file_fingerprint("/no/such/file.nii.gz"), file_fingerprint(None)
    ('missing', '')
    """
    import hashlib

    if not path:
        return ""
    try:
        stat = Path(path).stat()
    except OSError:
        return "missing"
    return hashlib.sha256(f"{stat.st_size}:{stat.st_mtime_ns}".encode()).hexdigest()
