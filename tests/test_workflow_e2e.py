"""The whole workflow, as a user runs it, on a reduced config.

One clean run (conftest.py's ``reduced_run``, shared with test_slurm_e2e.py and test_viewer_browser.py), then
a second run that is killed during the FE stage and resumed with ``--rerun-incomplete``: every CSV of the two
must be byte-identical, every declared output must exist, and the stages must agree with each other.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pandas as pd
import pytest
from test_deid import files_containing, identifying_values
from workflow_utils import REDUCED, SNAKEMAKE, make_workdir, run_snakemake

pytestmark = pytest.mark.e2e


def csv_files(work: Path) -> dict[str, bytes]:
    return {str(p.relative_to(work)): p.read_bytes() for p in sorted((work / "results").rglob("*.csv"))}


def declared_outputs(work: Path) -> list[Path]:
    """Every file Snakemake's --summary lists for the default target."""
    proc = run_snakemake(work, "--summary")
    rows = [line.split("\t") for line in proc.stdout.splitlines()[1:] if line.strip()]
    return [work / row[0] for row in rows]


@pytest.fixture(scope="module")
def clean_run(reduced_run):
    return reduced_run


@pytest.fixture(scope="module")
def interrupted_run(tmp_path_factory):
    """A run killed (SIGKILL, no clean-up) while an FE job is running, then resumed."""
    work = make_workdir(tmp_path_factory.mktemp("interrupted"), REDUCED)
    proc = subprocess.Popen(
        [str(SNAKEMAKE), "--cores", "2"],
        cwd=work,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env={**os.environ, "PYTHONHASHSEED": "0"},
    )
    deadline = time.monotonic() + 600
    fe_logs = work / "logs" / "phantom"
    while time.monotonic() < deadline and proc.poll() is None:
        if any(fe_logs.glob("fe_protocol_*.log")):
            time.sleep(1.0)
            break
        time.sleep(0.2)
    assert proc.poll() is None, "the workflow finished before an FE job could be interrupted"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert not (work / "results" / "phantom" / "tables" / "table3.csv").exists()
    run_snakemake(work, "--rerun-incomplete")
    return work


def test_every_declared_output_exists(clean_run):
    outputs = declared_outputs(clean_run)
    assert len(outputs) > 20
    missing = [str(p) for p in outputs if not p.exists()]
    assert not missing, missing


def test_nothing_left_to_do_after_a_run(clean_run):
    proc = run_snakemake(clean_run, "--dry-run")
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_table3_rows_and_cross_stage_consistency(clean_run):
    table3 = pd.read_csv(clean_run / "results/phantom/tables/table3.csv")
    assert table3["phi_arm_deg"].tolist() == [0, 30]
    summary = pd.read_csv(clean_run / "results/fall/summary.csv").set_index("scenario")
    # protocol "paper": every case carries the v0 = 1.5 m/s, φ = 15° fall's per-hand peak
    assert table3["peak_grf_N"].to_numpy() == pytest.approx(summary.loc["v1.5_phi15", "grf_peak_per_hand_N"], rel=1e-6)
    # §6.3: an oblique load bends the bone, so stress and strain grow with φ_arm
    assert table3["max_von_mises_MPa"].iloc[1] > 1.5 * table3["max_von_mises_MPa"].iloc[0]
    assert table3["max_equiv_strain"].iloc[1] > 1.5 * table3["max_equiv_strain"].iloc[0]


def test_provenance_records_the_pixel_checksum(clean_run):
    provenance = json.loads((clean_run / "results/provenance.json").read_text())
    metadata = json.loads((clean_run / "results/phantom/ct/metadata.json").read_text())
    assert provenance["datasets"]["phantom"]["pixel_sha256"] == metadata["pixel_sha256"]
    assert len(provenance["config_sha256"]) == 64
    assert provenance["packages"]["numpy"] != "not installed"


def test_no_patient_identifier_in_any_output_of_the_whole_pipeline(clean_run):
    values = identifying_values(clean_run / "resources" / "phantom" / "phantom" / "dicom", seed=0)
    assert files_containing(clean_run / "resources" / "phantom" / "phantom" / "dicom", values)  # the input has them
    assert files_containing(clean_run / "results", values) == {}
    assert files_containing(clean_run / "logs", values) == {}


def test_two_runs_give_byte_identical_tables(clean_run, interrupted_run):
    first, second = csv_files(clean_run), csv_files(interrupted_run)
    assert first.keys() == second.keys()
    differing = [name for name in first if first[name] != second[name]]
    assert not differing, differing


def test_two_datasets_run_as_independent_chains(tmp_path):
    work = make_workdir(
        tmp_path, REDUCED, replace={"datasets": {"left": {"phantom": {"seed": 1}}, "right": {"phantom": {"seed": 2}}}}
    )
    proc = run_snakemake(work, "--dry-run", "--quiet", "rules")
    counts = {}
    for line in (proc.stdout + proc.stderr).splitlines():  # job stats go to stderr
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit():
            counts[parts[0]] = int(parts[1])
    per_dataset = ["ct_phantom", "ct_ingest", "mesh_segment", "mesh_volume", "mesh_materials", "fe_table3"]
    assert all(counts[rule] == 2 for rule in per_dataset), counts
    assert counts["fall_simulate"] == 1  # the fall model is shared by every dataset
