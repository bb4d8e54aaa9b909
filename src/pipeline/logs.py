"""Logging set-up shared by the workflow scripts."""

from __future__ import annotations

import logging
import re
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
        dataset = getattr(getattr(snakemake, "wildcards", None), "dataset", None)
        entry = (getattr(snakemake, "config", None) or {}).get("datasets", {}).get(dataset) if dataset else None
        message = name_dataset_overrides(str(err), dataset, entry)
        log.error("%s: %s", snakemake.rule, message)
        sys.exit(f"error in rule {snakemake.rule}: {message}")


def name_dataset_overrides(message: str, dataset: str | None, entry: dict | None, block: str = "segmentation") -> str:
    """Name the keys a dataset sets itself as ``datasets.<dataset>.<key>`` in an error message.

    The library names the keys of the stage block it was given (``segmentation.seed_mm``); when the
    dataset's own entry set that key (a per-dataset override, not null), the user must edit the dataset
    entry, so the message says so. Keys the dataset leaves to the block keep the block's name.

    Examples
    --------
    >>> name_dataset_overrides(
    ...     "config key segmentation.seed_mm: not inside any bone (above segmentation.threshold_hu)",
    ...     "forearm_01",
    ...     {"seed_mm": [1.0, 2.0, 3.0], "threshold_hu": 250, "roi_mm": None},
    ... )
    'config key datasets.forearm_01.seed_mm: not inside any bone (above datasets.forearm_01.threshold_hu)'
    >>> name_dataset_overrides("config key segmentation.roi_mm: empty", "phantom", {"roi_mm": None})
    'config key segmentation.roi_mm: empty'
    """
    for key, value in (entry or {}).items():
        if value is not None:
            pattern = rf"(?<![\w.]){re.escape(block)}\.{re.escape(key)}(?!\w)"
            message = re.sub(pattern, f"datasets.{dataset}.{key}", message)
    return message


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
