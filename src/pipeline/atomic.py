"""Write outputs so that a killed job never leaves a file that looks complete."""

from __future__ import annotations

import contextlib
import os
import shutil
from collections.abc import Iterator
from pathlib import Path


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path (not yet existing) beside ``path``; rename it onto ``path`` on success.

    The temporary file keeps the target's suffix so that writers which infer
    the format from the name (meshio, matplotlib, pandas) still work. On any
    exception the temporary file is removed and ``path`` is left untouched.
    Its name is fixed (``.<stem>.partial<suffixes>``), not random: a job killed
    mid-write (SIGKILL runs no clean-up) leaves one that the re-run overwrites
    and renames, so ``--rerun-incomplete`` leaves nothing behind. Each output
    has one writing job, so two writers never share it.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> _ = (d / ".x.partial.txt").write_text("half")  # what a killed job left
    >>> with atomic_path(d / "x.txt") as tmp:
    ...     _ = tmp.write_text("done")
    >>> (d / "x.txt").read_text(), sorted(p.name for p in d.iterdir())
    ('done', ['x.txt'])
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(f".{target.stem}.partial{''.join(target.suffixes) or '.tmp'}")
    _remove(tmp)
    try:
        yield tmp
        os.replace(tmp, target)
    finally:
        _remove(tmp)


def _remove(path: Path) -> None:
    """Delete a file or a directory tree (a callers' temporary may be either), if there."""
    if path.is_dir() and not path.is_symlink():
        shutil.rmtree(path)
    else:
        path.unlink(missing_ok=True)


def write_text(path: str | os.PathLike, text: str) -> None:
    """Atomically write ``text`` to ``path``."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)
