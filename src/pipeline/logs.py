"""Logging set-up shared by the workflow scripts."""

from __future__ import annotations

import logging
import sys
import time
from pathlib import Path


def setup_logging(log_file: str | Path | None) -> logging.Logger:
    """Send ``pipeline.*`` log records to ``log_file`` (and stderr) with timestamps.

    Returns the ``pipeline`` logger.
    """
    handlers: list[logging.Handler] = [logging.StreamHandler(sys.stderr)]
    if log_file:
        Path(log_file).parent.mkdir(parents=True, exist_ok=True)
        handlers.append(logging.FileHandler(log_file, mode="w"))
    logging.basicConfig(
        level=logging.INFO,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
        handlers=handlers,
        force=True,
    )
    return logging.getLogger("pipeline")


def run_logged(snakemake, func, **kwargs):
    """Run ``func(**kwargs)`` with logging to the rule's log; exit 1 with one line on error.

    Expected errors (``ValueError``, ``FileNotFoundError``, ``RuntimeError``)
    end with a single line saying what to fix instead of a traceback, and the
    rule's outputs are never written partially because every writer in the
    library goes through :mod:`pipeline.atomic`.
    """
    log = setup_logging(snakemake.log[0] if snakemake.log else None)
    try:
        return func(**kwargs)
    except (ValueError, FileNotFoundError, RuntimeError) as err:
        log.error("%s: %s", snakemake.rule, err)
        sys.exit(f"error in rule {snakemake.rule}: {err}")


class Progress:
    """Log ``label: done/total (percent), elapsed`` to a rule's log while a long loop runs.

    Lines are throttled to one every ``every_s`` seconds (and always the last),
    so a fast loop costs a single line and a slow one shows it is moving.

    Examples
    --------
    >>> progress = Progress("time steps", total=3, every_s=0.0)
    >>> for k in range(1, 4):
    ...     progress.update(k)
    """

    def __init__(self, label: str, total: int, logger: logging.Logger | None = None, every_s: float = 5.0):
        self.label, self.total, self.every_s = label, int(total), every_s
        self.log = logger or logging.getLogger("pipeline")
        self.start = self.last = time.perf_counter()

    def update(self, done: int) -> None:
        now = time.perf_counter()
        if done >= self.total or now - self.last >= self.every_s:
            self.last = now
            self.log.info(
                "%s: %d/%d (%.0f %%), %.1f s elapsed",
                self.label,
                done,
                self.total,
                100.0 * done / max(self.total, 1),
                now - self.start,
            )
