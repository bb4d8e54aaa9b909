"""The workflow through ``profiles/slurm`` on a real one-node Slurm cluster.

``scripts/slurm-single-node.sh start`` configures and starts munged, slurmctld and slurmd on this
machine (Debian slurm-wlm + munge, installed by ``install.sh``; needs root). The reduced end-to-end
config then runs with ``snakemake --workflow-profile profiles/slurm`` and
snakemake-executor-plugin-slurm, i.e. every job is an ``sbatch`` submission. The test checks that
Slurm itself ran every job (squeue, the job-completion log and the per-job Slurm logs), and that the
results are byte-identical to a local run of the same config (conftest.py's ``reduced_run``, which
test_workflow_e2e.py checks too; started in the background beside the Slurm run if no test ran it yet).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest
from test_workflow_e2e import csv_files
from workflow_utils import REDUCED, REPO, make_workdir, run_snakemake, slurm_env

pytestmark = pytest.mark.e2e

SCRIPT = REPO / "scripts" / "slurm-single-node.sh"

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


def _slurm(*args: str) -> str:
    return subprocess.run(args, capture_output=True, text=True, check=True, timeout=30, env=slurm_env()).stdout


@pytest.fixture(scope="module")
def slurm_cluster():
    """A running one-node Slurm; stopped afterwards if this fixture started it."""
    if os.geteuid() != 0:
        pytest.fail("the Slurm e2e test must run as root: scripts/slurm-single-node.sh starts munged/slurmctld/slurmd")
    missing = [exe for exe in ("munged", "slurmctld", "slurmd", "sbatch", "squeue") if shutil.which(exe) is None]
    if missing:
        pytest.fail(
            f"Slurm is not installed ({', '.join(missing)} missing): ./install.sh apt-installs slurm-wlm, munge"
        )
    was_up = subprocess.run([str(SCRIPT), "status"], capture_output=True, env=slurm_env()).returncode == 0
    proc = subprocess.run([str(SCRIPT), "start"], capture_output=True, text=True, timeout=120, env=slurm_env())
    if proc.returncode != 0:
        pytest.fail(f"could not start the one-node Slurm cluster:\n{proc.stdout}\n{proc.stderr}")
    config = _slurm("scontrol", "show", "config")
    jobcomp = re.search(r"^JobCompLoc\s*=\s*(\S+)", config, re.MULTILINE).group(1)
    yield {"node": _slurm("sinfo", "-h", "-o", "%N").strip(), "jobcomp_log": Path(jobcomp)}
    if not was_up:
        subprocess.run([str(SCRIPT), "stop"], capture_output=True, timeout=60, env=slurm_env())


@pytest.fixture(scope="module")
def runs(reduced_run_started, slurm_cluster, tmp_path_factory):
    """The reduced config run through Slurm and locally (the reference: the session's clean run, which, if not
    done yet, runs meanwhile and mostly fills the gaps while Slurm jobs start and are polled)."""
    on_slurm = make_workdir(tmp_path_factory.mktemp("slurm"), REDUCED)
    proc = run_snakemake(
        on_slurm, "--workflow-profile", "profiles/slurm", *SINGLE_NODE_OVERRIDES, timeout=600, env=slurm_env()
    )
    local = reduced_run_started.result()
    return {"local": local, "slurm": on_slurm, "log": proc.stdout + proc.stderr, **slurm_cluster}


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
