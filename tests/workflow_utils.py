"""Run the real Snakemake workflow in a temporary copy of the repository."""

from __future__ import annotations

import importlib
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import traceback
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
COPIED = ["Snakefile", "config", "workflow", "profiles"]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")

# The reduced config of the whole-workflow runs: test_workflow_e2e.py (a clean and an interrupted run),
# test_slurm_e2e.py (a run through Slurm, compared with the clean one) and test_viewer_browser.py (its page).
REDUCED = {
    "fall": {"grid": {"v0_m_s": [1.5], "phi_arm_deg": [0, 15]}, "custom_scenarios": {}},
    "surface": {"target_triangles": 1500},
    "mesh": {"target_elements": 3000},
    "fe": {"phi_arm_deg": [0, 30]},
}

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


def snakemake_command(*args: str) -> list[str]:
    return [str(SNAKEMAKE), "--cores", "2", "--nolock", *args]


def run_snakemake(
    work: Path, *args: str, check: bool = True, timeout: float = 900, env: dict | None = None
) -> subprocess.CompletedProcess:
    """Run ``snakemake`` (from this interpreter's environment) in ``work``."""
    env = {**(os.environ if env is None else env), "PYTHONHASHSEED": "0"}
    proc = subprocess.run(snakemake_command(*args), cwd=work, capture_output=True, text=True, timeout=timeout, env=env)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    return proc


class BackgroundRun:
    """``snakemake`` started in ``work`` without waiting; :meth:`result` waits for it (once) and checks it."""

    def __init__(self, work: Path, *args: str, timeout: float = 900):
        self.work, self.args, self.timeout = work, args, timeout
        self._log = work.parent / "snakemake.log"
        with open(self._log, "w") as log:
            self._proc = subprocess.Popen(
                snakemake_command(*args),
                cwd=work,
                stdout=log,
                stderr=subprocess.STDOUT,
                env={**os.environ, "PYTHONHASHSEED": "0"},
            )

    def result(self) -> Path:
        """The working directory, once the run has finished (AssertionError with its log if it failed)."""
        returncode = self._proc.wait(timeout=self.timeout)
        if returncode != 0:
            raise AssertionError(f"snakemake {' '.join(self.args)} failed:\n{self._log.read_text()[-8000:]}")
        return self.work

    def stop(self) -> None:
        if self._proc.poll() is None:
            self._proc.terminate()
            self._proc.wait(timeout=60)


# What `snakemake` imports before it reads a Snakefile, and what this workflow's Snakefile imports
BATCH_PRELOAD = [
    "snakemake.cli",
    "pipeline.config",
    "pipeline.clean",
    "pipeline.codeversion",
    "pipeline.ct.dicom_io",
    "pipeline.ct.volume_io",
    "pipeline.fall.scenarios",
    "pipeline.fe.cases",
    "pipeline.fe.protocols",
    "pipeline.mesh.segmentation",
    "pipeline.provenance",
]


def run_snakemake_batch(
    jobs: list[tuple[Path, tuple[str, ...]]], parallel: int = 2, timeout: float = 300
) -> list[subprocess.CompletedProcess]:
    """``run_snakemake(work, *args, check=False)`` for each ``(work, args)``, ``parallel`` at a time, from one
    process that has imported Snakemake and the workflow's modules once and forks a child per run.

    Each child is what the ``snakemake`` command is (``snakemake.cli.main`` on its arguments, in ``work``, with
    this environment and PYTHONHASHSEED=0), minus the ~2 s of imports a new interpreter spends before reading
    the Snakefile. Each run has its own ``timeout`` (the child is killed: return code -14, SIGALRM).
    """
    with tempfile.TemporaryDirectory() as tmp:
        spec = {"parallel": parallel, "timeout": int(timeout), "jobs": []}
        for i, (work, args) in enumerate(jobs):
            out, err = Path(tmp) / f"{i}.out", Path(tmp) / f"{i}.err"
            spec["jobs"].append(
                {"cwd": str(work), "argv": snakemake_command(*args), "stdout": str(out), "stderr": str(err)}
            )
        (Path(tmp) / "spec.json").write_text(json.dumps(spec))
        env = {**os.environ, "PYTHONHASHSEED": "0"}
        subprocess.run(
            [sys.executable, __file__, str(Path(tmp) / "spec.json")],
            check=True,
            env=env,
            timeout=timeout * len(jobs) + 60,
        )
        codes = json.loads((Path(tmp) / "codes.json").read_text())
        return [
            subprocess.CompletedProcess(
                job["argv"], code, Path(job["stdout"]).read_text(), Path(job["stderr"]).read_text()
            )
            for job, code in zip(spec["jobs"], codes)
        ]


def _batch_main(spec_path: str) -> None:
    """The process of run_snakemake_batch."""
    spec = json.loads(Path(spec_path).read_text())
    sys.path[0] = str(SNAKEMAKE.parent)  # as for the `snakemake` script (not this folder)
    for module in BATCH_PRELOAD:
        importlib.import_module(module)
    from snakemake.cli import main
    from snakemake.workflow import Workflow

    pending, running, codes = list(enumerate(spec["jobs"])), {}, [None] * len(spec["jobs"])
    while pending or running:
        while pending and len(running) < spec["parallel"]:
            index, job = pending.pop(0)
            pid = os.fork()
            if pid == 0:  # the child: `snakemake <argv>` in job["cwd"]
                code = 1
                try:
                    signal.alarm(spec["timeout"])
                    os.chdir(job["cwd"])
                    Workflow._rundir = os.getcwd()  # Snakemake notes the directory it was started in at import
                    for fd, name in ((1, "stdout"), (2, "stderr")):
                        os.dup2(os.open(job[name], os.O_WRONLY | os.O_CREAT | os.O_TRUNC), fd)
                    sys.argv = job["argv"]
                    main(job["argv"][1:])
                except SystemExit as exit:  # as the interpreter ends on it: sys.exit("message") prints it
                    if exit.code is None or isinstance(exit.code, int):
                        code = exit.code or 0
                    else:
                        print(exit.code, file=sys.stderr)
                except BaseException:
                    traceback.print_exc()
                finally:
                    sys.stdout.flush()
                    sys.stderr.flush()
                    os._exit(code)
            running[pid] = index
        pid, status = os.wait()
        codes[running.pop(pid)] = os.waitstatus_to_exitcode(status)
    Path(spec_path).with_name("codes.json").write_text(json.dumps(codes))


if __name__ == "__main__":
    _batch_main(sys.argv[1])
