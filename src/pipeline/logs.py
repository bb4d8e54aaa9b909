"""Logging set-up shared by the workflow scripts."""

from __future__ import annotations

import logging
import os
import re
import sys
import time
from pathlib import Path


class _RedactingFormatter(logging.Formatter):
    """A formatter that replaces private strings (input folder paths) by labels in every line, tracebacks included."""

    def __init__(self, fmt: str, redact: dict[str, str]):
        super().__init__(fmt)
        self.redact = redact

    def format(self, record: logging.LogRecord) -> str:
        return redact(super().format(record), self.redact)


def private_path_forms(private_paths: dict[str, str | Path] | None) -> dict[str, str]:
    """Every spelling of each private path (as given, absolute, resolved) → ``<label>``, longest first.

    Examples
    --------
    >>> forms = private_path_forms({"datasets.ct1.dicom_dir": "/data/DOE_JANE_0042"})
    >>> forms["/data/DOE_JANE_0042"]
    '<datasets.ct1.dicom_dir>'
    """
    forms = {}
    for label, path in (private_paths or {}).items():
        for form in {str(path), os.path.abspath(path), os.path.realpath(path)}:
            form = form.rstrip("/")
            if len(form) > 1 and form != ".":  # never rewrite "." or "/" everywhere
                forms[form] = f"<{label}>"
    return dict(sorted(forms.items(), key=lambda item: -len(item[0])))


def redact(text: str, forms: dict[str, str]) -> str:
    """``text`` with each key of ``forms`` replaced by its value."""
    for form, label in forms.items():
        text = text.replace(form, label)
    return text


def setup_logging(log_file: str | Path | None, redact_forms: dict[str, str] | None = None) -> logging.Logger:
    """Send ``pipeline.*`` log records to ``log_file`` (and stderr) with timestamps.

    ``redact_forms`` (from :func:`private_path_forms`) are replaced in every
    line. Returns the ``pipeline`` logger.
    """
    handlers: list[logging.Handler] = [logging.StreamHandler(sys.stderr)]
    if log_file:
        Path(log_file).parent.mkdir(parents=True, exist_ok=True)
        handlers.append(logging.FileHandler(log_file, mode="w"))
    formatter = _RedactingFormatter("%(asctime)s %(levelname)s %(name)s: %(message)s", redact_forms or {})
    for handler in handlers:
        handler.setFormatter(formatter)
    logging.basicConfig(level=logging.INFO, handlers=handlers, force=True)
    return logging.getLogger("pipeline")


def run_logged(snakemake, func, *, private_paths: dict[str, str | Path] | None = None, **kwargs):
    """Run ``func(**kwargs)`` with logging to the rule's log; exit 1 with one line on error.

    Expected errors (``ValueError``, ``OSError``, ``RuntimeError``,
    ``MemoryError``) end with a single line saying what to fix instead of a
    traceback, and the rule's outputs are never written partially because
    every writer in the library goes through :mod:`pipeline.atomic`. Any other
    exception is a bug: its traceback goes to the log (so the log is never
    empty) and the job ends with one line pointing there.

    ``private_paths`` (label → path, e.g. ``{"datasets.ct1.dicom_dir":
    "/data/DOE_JANE"}``): input folders whose path may name a patient; every
    spelling of them is replaced by ``<label>`` in the log and the error line.
    """
    forms = private_path_forms(private_paths)
    log_file = snakemake.log[0] if snakemake.log else None
    log = setup_logging(log_file, forms)
    try:
        return func(**kwargs)
    except (ValueError, OSError, RuntimeError, MemoryError) as err:
        dataset = getattr(getattr(snakemake, "wildcards", None), "dataset", None)
        entry = (getattr(snakemake, "config", None) or {}).get("datasets", {}).get(dataset) if dataset else None
        text = f"out of memory ({str(err) or 'MemoryError'})" if isinstance(err, MemoryError) else str(err)
        message = redact(" ".join(name_dataset_overrides(text, dataset, entry).split()), forms)
        log.error("%s: %s", snakemake.rule, message)
        sys.exit(f"error in rule {snakemake.rule}: {message}")
    except Exception as err:
        log.exception("%s: unexpected %s (a bug; please report it with this log)", snakemake.rule, type(err).__name__)
        first = redact((str(err).splitlines() or [""])[0], forms)
        sys.exit(f"error in rule {snakemake.rule}: unexpected {type(err).__name__}: {first} (traceback in {log_file})")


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
