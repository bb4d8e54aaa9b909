"""Typed arrays for the page: little-endian bytes, gzip (mtime 0, so identical inputs give identical pages), base64.

The page decodes them with the browser's ``DecompressionStream("gzip")``: no library, no network.
"""

from __future__ import annotations

import base64
import gzip

import numpy as np

#: dtype name in the page → numpy dtype (the JavaScript side has the matching typed arrays).
DTYPES = {
    "uint8": np.uint8,
    "int16": np.int16,
    "uint16": np.uint16,
    "uint32": np.uint32,
    "float32": np.float32,
}


def pack(array: np.ndarray, dtype: str) -> dict:
    """Encode an array as ``{"dtype", "shape", "gz"}`` (C order, little endian, gzip, base64).

    Parameters
    ----------
    array : ndarray
        Values; cast to ``dtype`` (no rounding or clipping: quantise first with :func:`quantise`).
    dtype : str
        One of :data:`DTYPES`.

    Examples
    --------
    >>> packed = pack(np.arange(4), "uint16")
    >>> packed["dtype"], packed["shape"]
    ('uint16', [4])
    >>> unpack(packed).tolist()
    [0, 1, 2, 3]
    """
    values = np.ascontiguousarray(np.asarray(array).astype(np.dtype(DTYPES[dtype]).newbyteorder("<")))
    raw = gzip.compress(values.tobytes(), compresslevel=9, mtime=0)
    return {"dtype": dtype, "shape": list(values.shape), "gz": base64.b64encode(raw).decode("ascii")}


def unpack(packed: dict) -> np.ndarray:
    """Inverse of :func:`pack` (used by the tests)."""
    raw = gzip.decompress(base64.b64decode(packed["gz"]))
    dtype = np.dtype(DTYPES[packed["dtype"]]).newbyteorder("<")
    return np.frombuffer(raw, dtype=dtype).reshape(packed["shape"])


def quantise(values: np.ndarray, signed: bool = False) -> tuple[np.ndarray, float]:
    """16-bit integers and the scale that maps them back (``value ≈ q * scale``).

    Unsigned values use 0…65535 over 0…max (negative values are clipped to 0), signed ones
    −32767…32767 over ±max|value|; the rounding error is at most ``scale / 2`` (1.5e-5 of the
    largest value for a field, 3e-5 for a displacement).

    Examples
    --------
    >>> q, scale = quantise(np.array([0.0, 0.5, 1.0]))
    >>> q.tolist(), float(scale * q[-1])
    ([0, 32768, 65535], 1.0)
    >>> quantise(np.array([-2.0, 1.0]), signed=True)[0].tolist()
    [-32767, 16384]
    """
    values = np.asarray(values, dtype=float)
    top = 32767 if signed else 65535
    largest = float(np.max(np.abs(values))) if values.size else 0.0
    scale = largest / top if largest > 0 else 1.0
    low = -top if signed else 0
    q = np.clip(np.rint(values / scale), low, top)
    return q.astype(np.int16 if signed else np.uint16), scale
