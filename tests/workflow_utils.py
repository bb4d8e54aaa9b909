"""Run the real Snakemake workflow in a temporary copy of the repository."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
COPIED = ["Snakefile", "config", "workflow", "profiles"]

# The machine's own Slurm configuration as the session found it (None: scontrol's default, /etc/slurm/slurm.conf).
# conftest.py points SLURM_CONF at an empty file for the tests' local Snakemake runs; slurm_env() gives it back.
MACHINE_SLURM_CONF = os.environ.get("SLURM_CONF")


def slurm_env() -> dict[str, str]:
    """This process's environment with the machine's Slurm configuration (for sbatch, squeue, the Slurm run)."""
    env = {k: v for k, v in os.environ.items() if k != "SLURM_CONF"}
    if MACHINE_SLURM_CONF is not None:
        env["SLURM_CONF"] = MACHINE_SLURM_CONF
    return env


def deep_update(base: dict, overrides: dict) -> dict:
    """Recursively merge ``overrides`` into ``base`` (in place) and return it."""
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            deep_update(base[key], value)
        else:
            base[key] = value
    return base


def make_workdir(tmp_path: Path, overrides: dict | None = None, replace: dict | None = None) -> Path:
    """Copy the workflow into ``tmp_path/wf`` and write a config.

    ``overrides`` is deep-merged into the repository's config; ``replace``
    sets whole top-level blocks (e.g. ``{"datasets": {...}}``).
    """
    work = tmp_path / "wf"
    work.mkdir(parents=True, exist_ok=True)
    for name in COPIED:
        src = REPO / name
        if src.is_dir():
            shutil.copytree(src, work / name, dirs_exist_ok=True)
        else:
            shutil.copy2(src, work / name)
    config = yaml.safe_load((REPO / "config" / "config.yaml").read_text()) or {}
    deep_update(config, overrides or {})
    config.update(replace or {})
    (work / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    return work


def run_snakemake(
    work: Path, *args: str, check: bool = True, timeout: float = 900, env: dict | None = None
) -> subprocess.CompletedProcess:
    """Run ``snakemake`` (from this interpreter's environment) in ``work``."""
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--cores", "2", "--nolock", *args]
    env = {**(os.environ if env is None else env), "PYTHONHASHSEED": "0"}
    proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=timeout, env=env)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    return proc
