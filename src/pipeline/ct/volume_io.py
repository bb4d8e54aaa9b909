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
