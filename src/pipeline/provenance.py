"""Provenance record of a workflow run: what code, which config, which data."""

from __future__ import annotations

import hashlib
import json
import subprocess
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

from pipeline.io import write_json

#: Distributions whose versions decide the numbers in ``results/``.
TRACKED_PACKAGES = (
    "radius-fall-fe",
    "numpy",
    "scipy",
    "sympy",
    "pandas",
    "matplotlib",
    "pydicom",
    "pylibjpeg",
    "scikit-image",
    "meshio",
    "scikit-fem",
    "gmsh",
    "pynrrd",
    "snakemake",
    "jsonschema",
    "scikit-sparse",
)


def config_checksum(config: dict) -> str:
    """SHA-256 of the validated config, independent of key order."""
    canonical = json.dumps(config, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(canonical.encode()).hexdigest()


def package_versions(names=TRACKED_PACKAGES) -> dict[str, str]:
    """Installed version of each distribution (``"not installed"`` if absent)."""
    versions = {}
    for name in names:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def git_commit(repo_dir: str | Path) -> str:
    """The checked-out commit of ``repo_dir`` (``+dirty`` if it has uncommitted changes)."""

    def git(*args):
        return subprocess.run(["git", *args], cwd=repo_dir, capture_output=True, text=True, check=True).stdout

    try:
        commit = git("rev-parse", "HEAD").strip()
        dirty = bool(git("status", "--porcelain", "--untracked-files=no").strip())
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"
    return commit + ("+dirty" if dirty else "")


def write_provenance(
    output: str | Path, config_sha256: str, ct_metadata_files: dict[str, str], repo_dir: str | Path
) -> dict:
    """Write ``provenance.json`` and return its content.

    Parameters
    ----------
    output : path
        Where to write the JSON.
    config_sha256 : str
        :func:`config_checksum` of the validated workflow config (the checksum, not the config, is what
        Snakemake stores as the rule's param: a config names input folders, which may name the patient).
    ct_metadata_files : dict
        Dataset name -> path of its de-identified ``metadata.json``, whose
        ``pixel_sha256`` (a checksum of the pixel data only, never of patient
        tags) identifies the input scan.
    repo_dir : path
        The workflow's checkout, for the git commit.
    """
    datasets = {}
    for name, path in sorted(ct_metadata_files.items()):
        meta = json.loads(Path(path).read_text())
        datasets[name] = {"pixel_sha256": meta["pixel_sha256"]}
    record = {
        "created_utc": datetime.now(UTC).isoformat(timespec="seconds"),
        "git_commit": git_commit(repo_dir),
        "config_sha256": config_sha256,
        "packages": package_versions(),
        "datasets": datasets,
    }
    write_json(output, record)
    return record
