"""Outputs of a previous configuration that the current one no longer asks for.

Snakemake only knows the files of the current DAG: after the fall grid, the FE protocol or the datasets
change, the folders of scenarios, FE cases and datasets that are no longer configured stay in ``results/``
beside the new ones (``snakemake --delete-all-output`` does not see them either). :func:`stale_outputs`
lists them; the ``clean_stale`` rule removes them.
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path

log = logging.getLogger(__name__)

# Sub-folders of results/<dataset>/ the workflow writes; a folder of results/ holding one of them is a dataset's.
DATASET_PARTS = ("ct", "segmentation", "mesh", "fe", "tables")
# Folders of results/ that are not datasets.
NOT_DATASETS = {"fall", "benchmarks", "sensitivity"}
# A folder of results/fall/ is a scenario's, one of results/<dataset>/fe/ an FE case's, only if it holds one of
# the files the fall_simulate / fe_protocol rules write there: anything else (figures/, a later stage's folder) stays.
SCENARIO_FILES = ("grf.csv",)
CASE_FILES = ("summary.json", "history.csv", "static.vtu", "peaks.vtu", "series.pvd", "frames", "model.inp")


def _subdirs(folder: Path, holding: tuple[str, ...] | None = None) -> list[Path]:
    if not folder.is_dir():
        return []
    found = sorted(p for p in folder.iterdir() if p.is_dir())
    return [p for p in found if any((p / name).exists() for name in holding)] if holding else found


def _matching(folder: Path, prefix: str, suffix: str, keep: set[str]) -> list[Path]:
    """Files ``<prefix><name><suffix>`` in ``folder`` whose ``name`` is not in ``keep``."""
    if not folder.is_dir():
        return []
    found = []
    for path in sorted(folder.glob(f"{prefix}*{suffix}")):
        name = path.name[len(prefix) : len(path.name) - len(suffix)]
        if name not in keep:
            found.append(path)
    return found


def stale_outputs(
    root: str | Path,
    *,
    fall_scenarios: list[str],
    datasets: list[str],
    phantom_datasets: list[str],
    fe_cases: list[str],
    fe_protocols: list[str] = (),
    subjects: list[str] = (),
) -> list[Path]:
    """Files and folders under ``root`` written for scenarios, FE cases or datasets no longer configured.

    Parameters
    ----------
    root : path
        The workflow's working directory (holding ``results/``, ``logs/``, ``resources/``).
    fall_scenarios, datasets, phantom_datasets, fe_cases, fe_protocols : list of str
        What the current configuration asks for (``FALL_SCENARIOS``, ``DATASETS``, ``PHANTOM_DATASETS``, the
        case names of ``FE_CASES`` and ``FE_LOAD_PROTOCOLS`` in ``workflow/rules/common.smk``). Logs and
        benchmarks of the one-job-per-case FE rule of earlier versions (``fe_case_*``) are always stale.
    subjects : list of str
        The people of the top-level ``subjects`` list (``PERSONS``): ``results/subjects/<name>/`` of anyone else,
        with their log and benchmark, and the scenario folders of a configured person no longer in the grid.

    Returns
    -------
    list of Path
        Sorted; empty when ``results/`` holds only what the configuration asks for.

    Examples
    --------
    >>> import tempfile
    >>> root = Path(tempfile.mkdtemp())
    >>> for name in ("v1_phi0", "v2_phi0", "figures"):
    ...     (root / "results/fall" / name).mkdir(parents=True)
    ...     (root / "results/fall" / name / ("fig6.png" if name == "figures" else "grf.csv")).touch()
    >>> [p.relative_to(root).as_posix() for p in stale_outputs(
    ...     root, fall_scenarios=["v1_phi0"], datasets=[], phantom_datasets=[], fe_cases=[])]
    ['results/fall/v2_phi0']
    >>> (root / "results/subjects/ann/v2_phi0").mkdir(parents=True)
    >>> (root / "results/subjects/ann/v2_phi0/grf.csv").touch()
    >>> [p.relative_to(root).as_posix() for p in stale_outputs(
    ...     root, fall_scenarios=["v1_phi0", "v2_phi0"], datasets=[], phantom_datasets=[], fe_cases=[], subjects=[])]
    ['results/subjects/ann']
    """
    root = Path(root)
    results, logs, benchmarks = root / "results", root / "logs", root / "results" / "benchmarks"
    scenarios, keep_datasets, cases, protocols = set(fall_scenarios), set(datasets), set(fe_cases), set(fe_protocols)
    stale = [p for p in _subdirs(results / "fall", SCENARIO_FILES) if p.name not in scenarios]
    for folder in _subdirs(results):
        if folder.name in NOT_DATASETS or folder.name in keep_datasets:
            continue
        if any((folder / part).is_dir() for part in DATASET_PARTS):
            stale.append(folder)
            stale += [p for p in (logs / folder.name, benchmarks / folder.name) if p.is_dir()]
    for dataset in datasets:
        stale += [p for p in _subdirs(results / dataset / "fe", CASE_FILES) if p.name not in cases]
        stale += _matching(results / dataset / "fe" / "solved", "", ".npz", protocols)
        for folder, suffix in ((logs / dataset, ".log"), (benchmarks / dataset, ".tsv")):
            stale += _matching(folder, "fe_case_", suffix, set())
            stale += _matching(folder, "fe_protocol_", suffix, protocols)
    people = set(subjects)
    for folder in _subdirs(results / "subjects"):
        if folder.name in people:
            stale += [p for p in _subdirs(folder, SCENARIO_FILES) if p.name not in scenarios]
        else:
            stale.append(folder)
    stale += _matching(logs / "subjects", "", ".log", people) + _matching(benchmarks / "subjects", "", ".tsv", people)
    stale += [p for p in _subdirs(root / "resources" / "phantom") if p.name not in set(phantom_datasets)]
    return sorted(set(stale))


def remove_stale(root: str | Path, **current) -> list[str]:
    """Delete :func:`stale_outputs` (same keywords) and return their paths relative to ``root``."""
    root = Path(root)
    removed = []
    for path in stale_outputs(root, **current):
        if path.is_dir():
            shutil.rmtree(path)
        else:
            path.unlink()
        removed.append(path.relative_to(root).as_posix())
        log.info("removed %s", removed[-1])
    log.info("%d stale output(s) removed", len(removed))
    return removed
