"""Run CalculiX ``ccx`` on a deck and read its ``.dat`` results back as numpy arrays (tests and benchmarks only)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pipeline.atomic import atomic_path

#: ``ccx`` prints e.g. ``displacements (vx,vy,vz) for set NALL and time  0.1000000E-04``.
HEADER = re.compile(
    r"^ *(?P<name>[a-z][a-z .]*?) \((?P<cols>[^)]*)\) for set (?P<set>\S+) and time +(?P<time>\S+)", re.MULTILINE
)
#: The table body: after the header line and blank line(s), every line up to the next blank line.
BODY = re.compile(r"[ \t]*\n(?:[ \t]*\n)*(?P<body>.*?)(?:\n[ \t]*\n|\Z)", re.DOTALL)
EIGEN_HEADER = "E I G E N V A L U E   O U T P U T"
#: Fortran drops the ``E`` of three-digit exponents (``1.234567-100``).
BARE_EXPONENT = re.compile(r"(?<=\d)([+-]\d{3})\b")
TAIL_LINES = 15


class CcxNotFoundError(FileNotFoundError):
    """``ccx`` is not installed or not on PATH."""


class CcxError(RuntimeError):
    """``ccx`` stopped with an error; the message names the deck and ends with its output."""


@dataclass
class DatBlock:
    """One table of a ``.dat`` file.

    Attributes
    ----------
    name : str
        e.g. ``"displacements"``, ``"stresses"``, ``"total force"``.
    set_name : str
        Node or element set it was printed for (upper case).
    time_s : float
        Total analysis time of the increment, s.
    ids : ndarray of int
        Node or element numbers (1-based, as in the deck); empty for totals.
    values : ndarray
        One row per table line, without the id columns.
    ip : ndarray of int
        Integration point number per row (1-based) for element tables, else empty.
    """

    name: str
    set_name: str
    time_s: float
    ids: np.ndarray
    values: np.ndarray
    ip: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))


def _numbers(text: str) -> np.ndarray:
    try:
        return np.array(text.split(), dtype=float)
    except ValueError:
        return np.array(BARE_EXPONENT.sub(r"E\1", text).split(), dtype=float)


def parse_dat(path: str | os.PathLike) -> list[DatBlock]:
    """Parse every table of a ``ccx`` ``.dat`` file, in file order.

    Node tables have one id column, element tables (stresses, strains) an
    element and an integration-point column, ``TOTALS=ONLY`` tables none.
    """
    text = Path(path).read_text()
    heads = list(HEADER.finditer(text))
    blocks = []
    for head in heads:
        body = BODY.match(text, head.end())["body"]
        n_cols = len(head["cols"].split(","))
        rows = _numbers(body)
        name = head["name"].strip()
        # element tables list "elem, integ.pnt." before the components; totals list none.
        n_ids = 2 if head["cols"].startswith("elem") else (0 if name.startswith("total") else 1)
        width = n_cols if n_ids != 1 else n_cols + 1
        if rows.size % width:
            raise CcxError(f"{path}: cannot read the '{name}' table at time {head['time']}")
        rows = rows.reshape(-1, width)
        ids = rows[:, 0].astype(np.int64) if n_ids else np.zeros(0, dtype=np.int64)
        ip = rows[:, 1].astype(np.int64) if n_ids == 2 else np.zeros(0, dtype=np.int64)
        blocks.append(DatBlock(name, head["set"], float(head["time"]), ids, rows[:, n_ids:], ip))
    return blocks


def natural_frequencies_Hz(path: str | os.PathLike) -> np.ndarray:
    """Natural frequencies (Hz) from the eigenvalue table of a ``*FREQUENCY`` step in a ``.dat`` file.

    Each table row is: mode, eigenvalue (rad²/s²), ω (rad/s), f (Hz), imaginary part.
    """
    text = Path(path).read_text()
    at = text.find(EIGEN_HEADER)
    if at < 0:
        raise CcxError(f"{path}: no eigenvalue output (the deck has no *FREQUENCY step)")
    end = text.find("P A R T I C I P A T I O N", at)
    rows = [line.split() for line in text[at : end if end > 0 else len(text)].splitlines()[1:]]
    table = [r for r in rows if len(r) == 5 and r[0].isdigit()]
    return _numbers(" ".join(r[3] for r in table))


def nodal_history(
    blocks: list[DatBlock], name: str = "displacements", set_name: str = "NALL", n_nodes: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Stack a nodal table over time.

    Returns
    -------
    time_s : ndarray, shape (t,)
        Total time of each printed increment, s.
    values : ndarray, shape (t, n_nodes, c)
        Values indexed by 0-based node (rows of nodes not printed stay NaN).
    """
    chosen = [b for b in blocks if b.name == name and b.set_name == set_name.upper()]
    if not chosen:
        raise CcxError(f"no '{name}' table for set {set_name} in the ccx results")
    n = n_nodes or max(int(b.ids.max()) for b in chosen)
    out = np.full((len(chosen), n, chosen[0].values.shape[1]), np.nan)
    for k, b in enumerate(chosen):
        out[k, b.ids - 1] = b.values
    return np.array([b.time_s for b in chosen]), out


def element_history(
    blocks: list[DatBlock], n_elements: int, name: str = "stresses", set_name: str = "EALL"
) -> tuple[np.ndarray, np.ndarray]:
    """Stack an integration-point table over time.

    Returns
    -------
    time_s : ndarray, shape (t,)
        Total time of each printed increment, s.
    values : ndarray, shape (t, n_elements, n_ip, c)
        Values by 0-based element and integration point (ccx's order). For
        ``stresses`` c = 6: σxx, σyy, σzz, σxy, σxz, σyz in MPa.
    """
    chosen = [b for b in blocks if b.name == name and b.set_name == set_name.upper()]
    if not chosen:
        raise CcxError(f"no '{name}' table for set {set_name} in the ccx results")
    n_ip = int(chosen[0].ip.max())
    out = np.full((len(chosen), n_elements, n_ip, chosen[0].values.shape[1]), np.nan)
    for k, b in enumerate(chosen):
        out[k, b.ids - 1, b.ip - 1] = b.values
    return np.array([b.time_s for b in chosen]), out


#: ccx/Abaqus order (xx, yy, zz, xy, xz, yz) → pipeline.fe order (xx, yy, zz, yz, xz, xy).
CCX_TO_FE_ORDER = [0, 1, 2, 5, 4, 3]


def ccx_to_fe_order(stress_MPa: np.ndarray) -> np.ndarray:
    """Reorder ccx stress components (xx, yy, zz, xy, xz, yz) to pipeline.fe's (xx, yy, zz, yz, xz, xy)."""
    return np.asarray(stress_MPa, dtype=float)[..., CCX_TO_FE_ORDER]


@dataclass
class CcxRun:
    """What :func:`run_ccx` returns.

    Attributes
    ----------
    blocks : list of DatBlock
        Every table of the ``.dat`` file.
    frequencies_Hz : ndarray
        Natural frequencies of a ``*FREQUENCY`` step (empty without one).
    wall_s : float
        Wall-clock time of the ``ccx`` process, s.
    output : str
        ``ccx``'s standard output and error.
    """

    blocks: list[DatBlock]
    frequencies_Hz: np.ndarray
    wall_s: float
    output: str


def run_ccx(
    inp_path: str | os.PathLike,
    *,
    threads: int = 1,
    timeout_s: float | None = None,
    keep_dir: str | os.PathLike | None = None,
) -> CcxRun:
    """Run ``ccx -i job`` on a copy of ``inp_path`` in a temporary directory and parse ``job.dat``.

    Parameters
    ----------
    inp_path : path
        Deck to run (unchanged; ccx's many side files stay out of its folder).
    threads : int
        ``OMP_NUM_THREADS`` / ``CCX_NPROC_*`` for ccx.
    timeout_s : float, optional
        Kill ccx after this many seconds (raises :class:`CcxError`).
    keep_dir : path, optional
        Copy ``job.dat``, ``job.frd`` and ``job.sta`` there (e.g. for cgx).

    Raises
    ------
    CcxNotFoundError
        ``ccx`` is not on PATH.
    CcxError
        ccx exits non-zero or prints ``*ERROR`` (it sometimes exits 0 on error);
        the one-line message names ``inp_path`` and ends with ccx's last non-blank
        lines joined by `` | ``.
    """
    exe = shutil.which("ccx")
    if exe is None:
        raise CcxNotFoundError(
            f"ccx (CalculiX) not found on PATH, needed to run {inp_path}: install it, e.g. apt-get install calculix-ccx"
        )
    inp_path = Path(inp_path)
    if not inp_path.is_file():
        raise FileNotFoundError(f"{inp_path}: deck not found")
    env = {
        **os.environ,
        "OMP_NUM_THREADS": str(threads),
        "CCX_NPROC_STIFFNESS": str(threads),
        "CCX_NPROC_EQUATION_SOLVER": str(threads),
        "CCX_NPROC_RESULTS": str(threads),
    }
    with tempfile.TemporaryDirectory(prefix="ccx-") as work:
        shutil.copyfile(inp_path, Path(work) / "job.inp")
        start = time.perf_counter()
        try:
            proc = subprocess.run(
                [exe, "-i", "job"], cwd=work, env=env, capture_output=True, text=True, timeout=timeout_s
            )
        except subprocess.TimeoutExpired as err:
            raise CcxError(f"ccx on {inp_path} did not finish within {timeout_s} s") from err
        wall_s = time.perf_counter() - start
        output = proc.stdout + proc.stderr
        if proc.returncode != 0 or "*ERROR" in output:
            # one line (the workflow's error convention) that still quotes ccx's own words
            tail = " | ".join(line.strip() for line in output.splitlines() if line.strip())
            tail = " | ".join(tail.split(" | ")[-TAIL_LINES:])
            raise CcxError(f"ccx failed on {inp_path} (exit code {proc.returncode}); its last lines: {tail}")
        if keep_dir is not None:
            for suffix in (".dat", ".frd", ".sta"):
                if (Path(work) / f"job{suffix}").exists():
                    with atomic_path(Path(keep_dir) / f"{inp_path.stem}{suffix}") as tmp:
                        shutil.copyfile(Path(work) / f"job{suffix}", tmp)
        dat = Path(work) / "job.dat"
        blocks = parse_dat(dat)
        frequencies = natural_frequencies_Hz(dat) if EIGEN_HEADER in dat.read_text() else np.zeros(0)
    return CcxRun(blocks, frequencies, wall_s, output)
