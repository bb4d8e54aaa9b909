"""Writers of the files between stages: JSON, CSV, PNG, NPZ, all through :mod:`pipeline.atomic`.

One format per kind, so that every stage's outputs look alike and stay byte-identical across runs:
JSON with sorted keys and a final newline, CSV with ``"\\n"`` line ends and a fixed number of
significant digits, PNG at one resolution without the matplotlib version in its metadata.
"""

from __future__ import annotations

import json
import os
import zipfile
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.atomic import atomic_path, write_text

#: Significant digits of floats in CSV outputs: round-trips a float64 GRF to ≈1e-10 relative.
CSV_FLOAT_FORMAT = "%.10g"
#: PNG resolution of every figure, dots per inch.
FIGURE_DPI = 120
#: Time stamp of every member of an NPZ file: ``np.savez`` stamps the wall clock, so equal arrays gave unequal files.
NPZ_DATE_TIME = (1980, 1, 1, 0, 0, 0)


def write_json(path: str | os.PathLike, data: dict) -> None:
    """Atomically write ``data`` as indented JSON with sorted keys.

    Non-finite floats are refused (``NaN`` is not JSON), so a NaN never reaches an output.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "a.json"
    >>> write_json(p, {"b": 1, "a": 0.5})
    >>> p.read_text()
    '{\\n  "a": 0.5,\\n  "b": 1\\n}\\n'
    """
    write_text(path, json.dumps(data, indent=2, sort_keys=True, allow_nan=False) + "\n")


def write_csv(path: str | os.PathLike, table: pd.DataFrame) -> None:
    """Atomically write ``table`` as CSV (no index, :data:`CSV_FLOAT_FORMAT`, ``\\n`` line ends).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "t.csv"
    >>> write_csv(p, pd.DataFrame({"t_s": [0.0, 1 / 3]}))
    >>> p.read_text()
    't_s\\n0\\n0.3333333333\\n'
    """
    with atomic_path(path) as tmp:
        table.to_csv(tmp, index=False, float_format=CSV_FLOAT_FORMAT, lineterminator="\n")


def save_figure(fig, path: str | os.PathLike) -> None:
    """Atomically save a matplotlib figure as PNG at :data:`FIGURE_DPI` and close it."""
    import matplotlib.pyplot as plt

    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=FIGURE_DPI, metadata={"Software": None})
    finally:
        plt.close(fig)


def write_npz(path: str | os.PathLike, arrays: dict[str, np.ndarray]) -> None:
    """Atomically write arrays as an uncompressed ``.npz`` (readable by ``np.load``) that is byte-identical for
    equal arrays.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> write_npz(d / "a.npz", {"x": np.arange(3.0)}); write_npz(d / "b.npz", {"x": np.arange(3.0)})
    >>> (d / "a.npz").read_bytes() == (d / "b.npz").read_bytes(), np.load(d / "a.npz")["x"].tolist()
    (True, [0.0, 1.0, 2.0])
    """
    with atomic_path(path) as tmp, zipfile.ZipFile(tmp, "w", zipfile.ZIP_STORED, allowZip64=True) as archive:
        for name in sorted(arrays):
            info = zipfile.ZipInfo(f"{name}.npy", date_time=NPZ_DATE_TIME)
            with archive.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, np.asarray(arrays[name]), allow_pickle=False)


def read_npz(path: str | os.PathLike, names: Iterable[str]) -> dict[str, np.ndarray]:
    """The arrays ``names`` of an ``.npz`` file; a missing file or array is an error naming it."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path}: file not found")
    with np.load(path, allow_pickle=False) as archive:
        missing = [name for name in names if name not in archive.files]
        if missing:
            raise ValueError(f"{path}: array {missing[0]!r} missing")
        return {name: archive[name] for name in names}
