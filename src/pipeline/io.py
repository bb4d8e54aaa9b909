"""Writers of the files between stages: JSON, CSV, PNG, all through :mod:`pipeline.atomic`.

One format per kind, so that every stage's outputs look alike and stay byte-identical across runs:
JSON with sorted keys and a final newline, CSV with ``"\\n"`` line ends and a fixed number of
significant digits, PNG at one resolution without the matplotlib version in its metadata.
"""

from __future__ import annotations

import json
import os

import pandas as pd

from pipeline.atomic import atomic_path, write_text

#: Significant digits of floats in CSV outputs: round-trips a float64 GRF to ≈1e-10 relative.
CSV_FLOAT_FORMAT = "%.10g"
#: PNG resolution of every figure, dots per inch.
FIGURE_DPI = 120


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
