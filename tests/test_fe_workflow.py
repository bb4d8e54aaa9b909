"""The FE rules in the real Snakemake workflow, fed with a test mesh and GRF in place of the upstream stages."""

from __future__ import annotations

import json

import meshio
import numpy as np
import pandas as pd
import pytest
import yaml
from test_fe_inputs import grf_table
from workflow_utils import make_workdir, run_snakemake

from pipeline.fe import geometry

pytestmark = pytest.mark.e2e
TABLE = "results/phantom/tables/table3.csv"
ONLY_FE = ("--allowed-rules", "fe_case", "fe_table3")


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    work = make_workdir(
        tmp_path_factory.mktemp("fe_wf"),
        overrides={"fe": {"phi_arm_deg": [0, 30], "dt_s": 0.002}},
        replace={"datasets": {"phantom": {"phantom": {"seed": 0}}}},
    )
    points, tets, axes = geometry.curved_tube(
        outer_radius_mm=10.0, inner_radius_mm=5.0, length_mm=200.0, bow_mm=8.0, size_mm=6.0
    )
    n = len(tets)
    mesh_dir = work / "results/phantom/mesh"
    mesh_dir.mkdir(parents=True)
    cell_data = {
        "E_MPa": np.full(n, 8000.0),
        "nu": np.full(n, 0.3),
        "density_kg_m3": np.full(n, 1500.0),
        "hu": np.zeros(n),
    }
    meshio.write(
        mesh_dir / "radius.vtu",
        meshio.Mesh(points, [("tetra", tets)], cell_data={k: [v] for k, v in cell_data.items()}),
    )
    (mesh_dir / "bone_axes.json").write_text(json.dumps(axes))
    for scenario in ("v1.5_phi15", "v1.5_phi0", "v1.5_phi30"):
        grf_dir = work / "results/fall" / scenario
        grf_dir.mkdir(parents=True)
        grf_table(contact_row=5, n=300).to_csv(grf_dir / "grf.csv", index=False)
    run_snakemake(work, TABLE, *ONLY_FE)
    return work


def test_rules_write_table3_figures_and_paraview_cases(workdir):
    table = pd.read_csv(workdir / TABLE)
    assert list(table["phi_arm_deg"]) == [0, 30]
    assert table["peak_grf_N"].iloc[0] == pytest.approx(2400.0, rel=1e-6)
    for name in ("fig12_von_mises.png", "fig13_equiv_strain.png"):
        assert (workdir / "results/phantom/fe/figures" / name).stat().st_size > 10_000
    for case in ("phi0", "phi30"):
        assert (workdir / f"results/phantom/fe/{case}/series.pvd").exists()
        assert (workdir / f"logs/phantom/fe_case_{case}.log").exists()


def test_changing_the_fe_config_reruns_exactly_the_fe_cases(workdir):
    assert "Nothing to be done" in run_snakemake(workdir, TABLE, *ONLY_FE, "-n").stdout
    config_path = workdir / "config/config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["fe"]["load_length_mm"] = 6.0
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    dry = run_snakemake(workdir, TABLE, *ONLY_FE, "-n").stdout
    assert "fe_case" in dry and "fe_table3" in dry


def test_bad_fe_config_is_one_line_naming_the_key(workdir):
    config_path = workdir / "config/config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["fe"]["dt_s"] = 0.05
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    # --keep-going: every case job runs (and fails) however the scheduler orders them
    proc = run_snakemake(workdir, TABLE, *ONLY_FE, "--keep-going", check=False)
    assert proc.returncode != 0
    assert "config key fe.dt_s: 0.05 s gives 2 steps" in proc.stdout + proc.stderr
    for case in ("phi0", "phi30"):  # no stale or partial output of any case
        assert not (workdir / f"results/phantom/fe/{case}/summary.json").exists()


def test_per_scenario_protocol_loads_each_case_with_its_own_scenario(workdir):
    config_path = workdir / "config/config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["fe"]["protocol"] = "per_scenario"
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    dry = run_snakemake(workdir, TABLE, *ONLY_FE, "-n").stdout
    assert "results/phantom/fe/v1.5_phi30/summary.json" in dry
    assert "results/fall/v1.5_phi30/grf.csv" in dry
