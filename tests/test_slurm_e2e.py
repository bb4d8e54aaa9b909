"""The workflow through ``profiles/slurm`` on a real one-node Slurm cluster.

``scripts/slurm-single-node.sh start`` configures and starts munged, slurmctld and slurmd on this
machine (Debian slurm-wlm + munge, installed by ``install.sh``; needs root). The reduced end-to-end
config then runs with ``snakemake --workflow-profile profiles/slurm`` and
snakemake-executor-plugin-slurm, i.e. every job is an ``sbatch`` submission. The test checks that
Slurm itself ran every job (squeue, the job-completion log and the per-job Slurm logs), and that the
results are byte-identical to a local run of the same config (conftest.py's ``reduced_run``, which
test_workflow_e2e.py checks too).

The cluster start and the Slurm run (:class:`SlurmRun`) take minutes that are mostly waiting (sbatch,
the two Snakemake starts inside each job, status polls), so conftest.py starts them in a background
thread at the beginning of a session that selects this module, beside the local run; the tests here
wait for both and check them.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import threading
from pathlib import Path

import pytest
from test_workflow_e2e import csv_files
from workflow_utils import REPO, run_snakemake, slurm_env, snakemake_command

pytestmark = pytest.mark.e2e

SCRIPT = REPO / "scripts" / "slurm-single-node.sh"
# the first line of the slurm.conf the script writes
MARKER = "# written by radius-fall-fe scripts/slurm-single-node.sh"

# What the one-node test cluster needs on top of profiles/slurm. It has no slurmdbd, so job states
# come from squeue (its MinJobAge keeps finished jobs listed); it has no accounts, so none is given
# (the plugin's account guess fails and it submits without -A); its jobs take seconds, so the first
# status check comes after 3 s instead of 40 s; the Slurm log of every job is kept for the test.
SINGLE_NODE_OVERRIDES = [
    "--slurm-status-command",
    "squeue",
    "--slurm-init-seconds-before-status-checks",
    "3",
    "--slurm-keep-successful-logs",
]


def _slurm(*args: str, env: dict | None = None) -> str:
    return subprocess.run(args, capture_output=True, text=True, check=True, timeout=30, env=env or slurm_env()).stdout


class SlurmRun:
    """A running one-node Slurm (stopped by :meth:`stop` if this started it) and the run of ``work``'s config
    through it, both in a background thread started at construction; :meth:`result` waits and checks."""

    def __init__(self, work: Path, timeout: float = 900):
        self.work, self.timeout = work, timeout
        # this session's environment as it is now (tests change os.environ later), with the machine's Slurm config
        self.env = {**slurm_env(), "PYTHONHASHSEED": "0"}
        self.failure: str | None = None  # why the test fails (not root, no Slurm, no node)
        self.error: BaseException | None = None
        self.cluster: dict | None = None
        self.proc: subprocess.CompletedProcess | None = None
        self._stop_cluster = False
        self._popen: subprocess.Popen | None = None
        self._lock = threading.Lock()
        self._stopping = False
        self._thread = threading.Thread(target=self._run, name="slurm-e2e", daemon=True)
        self._thread.start()

    def _start_cluster(self) -> str | None:
        if os.geteuid() != 0:
            return "the Slurm e2e test must run as root: scripts/slurm-single-node.sh starts munged/slurmctld/slurmd"
        missing = [exe for exe in ("munged", "slurmctld", "slurmd", "sbatch", "squeue") if shutil.which(exe) is None]
        if missing:
            return f"Slurm is not installed ({', '.join(missing)} missing): ./install.sh apt-installs slurm-wlm, munge"
        was_up = subprocess.run([str(SCRIPT), "status"], capture_output=True, env=self.env).returncode == 0
        proc = subprocess.run([str(SCRIPT), "start"], capture_output=True, text=True, timeout=120, env=self.env)
        if proc.returncode != 0:
            return f"could not start the one-node Slurm cluster:\n{proc.stdout}\n{proc.stderr}"
        self._stop_cluster = not was_up
        config = _slurm("scontrol", "show", "config", env=self.env)
        jobcomp = re.search(r"^JobCompLoc\s*=\s*(\S+)", config, re.MULTILINE).group(1)
        self.cluster = {"node": _slurm("sinfo", "-h", "-o", "%N", env=self.env).strip(), "jobcomp_log": Path(jobcomp)}
        return None

    def _run(self) -> None:
        try:
            self.failure = self._start_cluster()
            if self.failure is not None:
                return
            args = snakemake_command("--workflow-profile", "profiles/slurm", *SINGLE_NODE_OVERRIDES)
            with self._lock:
                if self._stopping:
                    return
                self._popen = subprocess.Popen(
                    args, cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=self.env
                )
            try:
                stdout, stderr = self._popen.communicate(timeout=self.timeout)
            except subprocess.TimeoutExpired:
                self._popen.kill()
                stdout, stderr = self._popen.communicate()
                raise AssertionError(
                    f"the Slurm run took over {self.timeout} s:\n{stdout[-4000:]}\n{stderr[-4000:]}"
                ) from None
            self.proc = subprocess.CompletedProcess(args, self._popen.returncode, stdout, stderr)
        except BaseException as error:  # re-raised in the test by result()
            self.error = error

    def result(self) -> dict:
        """{"slurm": the working directory, "log": Snakemake's output, "node", "jobcomp_log"} once the run is done."""
        self._thread.join(self.timeout + 300)
        assert not self._thread.is_alive(), "the Slurm run did not finish"
        if self.failure is not None:
            pytest.fail(self.failure)
        if self.error is not None:
            raise self.error
        proc = self.proc
        if proc.returncode != 0:
            raise AssertionError(
                f"snakemake {' '.join(proc.args[1:])} failed:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}"
            )
        return {"slurm": self.work, "log": proc.stdout + proc.stderr, **self.cluster}

    @property
    def started_cluster(self) -> bool:
        """Whether this run started the cluster (it was not up before), and so stops it."""
        return self._stop_cluster

    def stop(self) -> None:
        """End a run still going (the session stopped early) and stop the cluster if this started it."""
        with self._lock:
            self._stopping = True
            if self._popen is not None and self._popen.poll() is None:
                self._popen.terminate()  # Snakemake cancels its Slurm jobs
        self._thread.join(120)
        if self._stop_cluster:
            subprocess.run([str(SCRIPT), "stop"], capture_output=True, timeout=60, env=self.env)


@pytest.fixture(scope="module")
def runs(slurm_run_started, reduced_run):
    """The reduced config run through Slurm (conftest.py's ``slurm_run_started``) and locally (the reference)."""
    return {"local": reduced_run, **slurm_run_started.result()}


def _submitted(log: str) -> tuple[str, dict[str, str]]:
    """The plugin's run ID (the Slurm job name of all its jobs) and {Slurm job id: Snakemake log path}."""
    run_id = re.search(r"SLURM run ID: (\S+)", log).group(1)
    jobs = dict(re.findall(r"has been submitted with SLURM jobid (\d+) \(log: (\S+)\)\.", log))
    return run_id, jobs


def _scheduled(log: str) -> dict[str, dict]:
    """{Snakemake jobid: rule, threads, mem_mb, runtime} of every job Snakemake sent out (not "localrule" ones)."""
    jobs, current = {}, None
    for line in log.splitlines():
        if match := re.match(r"rule (\w+):$", line):
            current = {"rule": match.group(1), "threads": "1"}  # Snakemake prints threads only when > 1
        elif current is not None and line.startswith(" "):
            if match := re.match(r"\s+jobid: (\d+)$", line):
                jobs[match.group(1)] = current
            elif match := re.match(r"\s+threads: (\d+)$", line):
                current["threads"] = match.group(1)
            elif line.strip().startswith("resources:"):
                current.update(re.findall(r"(mem_mb|runtime)=(\d+)", line))
        else:
            current = None
    return jobs


def _minutes(limit: str) -> int:
    """Slurm's [days-]hours:minutes:seconds time limit in minutes."""
    days, _, hms = limit.rpartition("-")
    parts = [int(x) for x in hms.split(":")]
    while len(parts) < 3:
        parts.insert(0, 0)
    return int(days or 0) * 1440 + parts[0] * 60 + parts[1] + (parts[2] > 0)


def test_every_job_was_a_slurm_job_that_completed(runs):
    run_id, jobs = _submitted(runs["log"])
    # every job Snakemake scheduled, by rule; "localrule" jobs (rule all) run in the Snakemake process itself
    scheduled = [job["rule"] for job in _scheduled(runs["log"]).values()]
    assert {"ct_phantom", "mesh_materials", "fe_protocol", "fe_risk_map", "fe_table3"} <= set(scheduled), runs["log"][
        -3000:
    ]
    assert len(jobs) == len(scheduled)
    # squeue (MinJobAge keeps finished jobs): state, node and the plugin's comment "rule_<name>[_wildcards_...]"
    rows = _slurm("squeue", "--states=all", "--noheader", "--name", run_id, "--format=%i|%T|%N|%k").split()
    squeue = {row.split("|")[0]: row.split("|")[1:] for row in rows}
    assert squeue.keys() == jobs.keys()
    assert {state for state, _, _ in squeue.values()} == {"COMPLETED"}
    assert {node for _, node, _ in squeue.values()} == {runs["node"]}
    rule_of = {i: re.match(r"rule_(.+?)(_wildcards_.*)?$", comment).group(1) for i, (_, _, comment) in squeue.items()}
    assert sorted(rule_of.values()) == sorted(scheduled)
    # slurmctld's job-completion log (jobcomp/filetxt): one COMPLETED record per job, exit code 0
    records = [line for line in runs["jobcomp_log"].read_text().splitlines() if f" Name={run_id} " in line]
    completed = {re.search(r"JobId=(\d+) ", line).group(1) for line in records if "JobState=COMPLETED" in line}
    assert completed == jobs.keys()
    assert all(" ExitCode=0:0 " in line for line in records)
    # each job's Slurm output (kept): the job-side Snakemake ran that rule inside the allocation
    for slurm_id, log_path in jobs.items():
        text = Path(log_path).read_text()
        assert f"Finished jobid: 0 (Rule: {rule_of[slurm_id]})" in text, text[-2000:]


def test_each_rules_resources_became_its_sbatch_request(runs):
    run_id, _ = _submitted(runs["log"])
    snakemake_job = dict(re.findall(r"Job (\d+) has been submitted with SLURM jobid (\d+) ", runs["log"]))
    scheduled = _scheduled(runs["log"])
    rows = _slurm("squeue", "--states=all", "--noheader", "--name", run_id, "--format=%i|%m|%l|%C").split()
    requested = {row.split("|")[0]: row.split("|")[1:] for row in rows}
    for job, slurm_id in snakemake_job.items():
        mem, limit, cpus = requested[slurm_id]
        assert mem == f"{scheduled[job]['mem_mb']}M", (scheduled[job], mem)
        assert _minutes(limit) == int(scheduled[job]["runtime"]), (scheduled[job], limit)
        assert cpus == scheduled[job]["threads"], (scheduled[job], cpus)


def test_results_match_a_local_run(runs):
    local, on_slurm = csv_files(runs["local"]), csv_files(runs["slurm"])
    assert "results/phantom/tables/table3.csv" in local
    assert local.keys() == on_slurm.keys()
    differing = [name for name in local if local[name] != on_slurm[name]]
    assert not differing, differing


def test_nothing_left_to_do_after_the_slurm_run(runs):
    proc = run_snakemake(runs["slurm"], "--dry-run")
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_stopping_the_cluster_it_started_leaves_no_client_configuration(slurm_run_started, runs):
    """Last in the module: with the daemons gone, a slurm.conf of ours would make every scontrol — and so every
    Snakemake start, through the plugin's probe at import — wait for a controller that is not there (docs/cluster.md).
    A cluster that was up before the session (someone else's) is left as it was."""
    conf = Path("/etc/slurm/slurm.conf")
    started_here = slurm_run_started.started_cluster
    slurm_run_started.stop()
    status = subprocess.run([str(SCRIPT), "status"], capture_output=True, env=slurm_env(), timeout=60)
    if started_here:
        assert status.returncode != 0
        assert not conf.exists() or MARKER not in conf.read_text()
    else:
        assert status.returncode == 0
