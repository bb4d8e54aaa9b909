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
ONLY_FE = ("--allowed-rules", "fe_protocol", "fe_sensitivity", "fe_table3")


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    work = make_workdir(
        tmp_path_factory.mktemp("fe_wf"),
        overrides={"fe": {"phi_arm_deg": [0, 30], "dt_s": 0.002}},
        replace={"datasets": {"phantom": {"phantom": {"seed": 0}}}},
    )
    points, tets, axes = geometry.radius_like(size_mm=6.0)  # head, neck, bowed shaft, distal flare: every protocol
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


PROTOCOLS = ("radial_neck", "physiological", "distal_articular")
CASES = [f"{protocol}_phi{phi}" for protocol in PROTOCOLS for phi in (0, 30)]


def test_rules_write_table3_per_protocol_figures_and_paraview_cases(workdir):
    table = pd.read_csv(workdir / TABLE)
    assert list(table["phi_arm_deg"]) == [0, 30]
    assert set(table["load_protocol"]) == {"radial_neck"}  # table3.csv: the paper-literal protocol
    assert table["peak_grf_N"].iloc[0] == pytest.approx(2400.0, rel=1e-6)
    columns = list(table.columns)
    for protocol in ("physiological", "distal_articular"):
        other = pd.read_csv(workdir / f"results/phantom/tables/table3_{protocol}.csv")
        assert set(other["load_protocol"]) == {protocol}
        assert [c for c in other.columns if not c.startswith("site_")] == [
            c for c in columns if not c.startswith("site_")
        ]
        for name in (f"fig12_von_mises_{protocol}.png", f"fig13_equiv_strain_{protocol}.png"):
            assert (workdir / "results/phantom/fe/figures" / name).stat().st_size > 10_000
    for name in ("fig12_von_mises.png", "fig13_equiv_strain.png"):
        assert (workdir / "results/phantom/fe/figures" / name).stat().st_size > 10_000
    for case in CASES:
        assert (workdir / f"results/phantom/fe/{case}/series.pvd").exists()
    for protocol in PROTOCOLS:  # one job per protocol solved every case of it
        assert (workdir / f"logs/phantom/fe_protocol_{protocol}.log").exists()
    md = (workdir / "results/phantom/tables/table3.md").read_text()
    assert "## Side by side" in md and "## Sensitivity of the radial-neck protocol" in md
    sensitivity = pd.read_csv(workdir / "results/phantom/tables/radial_neck_sensitivity.csv")
    assert {(o, n) for o, n in zip(sensitivity["offset_mm"], sensitivity["band_length_mm"])} == {
        (-5.0, 10.0),
        (0.0, 10.0),
        (5.0, 10.0),
        (0.0, 5.0),
        (0.0, 20.0),
    }
    # the unshifted band of the table is that of the case
    base = sensitivity[(sensitivity["offset_mm"] == 0) & (sensitivity["band_length_mm"] == 10)]
    assert base["max_von_mises_MPa"].to_numpy() == pytest.approx(table["static_max_von_mises_MPa"], rel=1e-9)


def test_changing_the_fe_config_reruns_exactly_the_fe_cases(workdir):
    assert "Nothing to be done" in run_snakemake(workdir, TABLE, *ONLY_FE, "-n").stdout
    config_path = workdir / "config/config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["fe"]["load_length_mm"] = 6.0
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    dry = run_snakemake(workdir, TABLE, *ONLY_FE, "-n").stdout
    assert "fe_protocol" in dry and "fe_table3" in dry


def test_bad_fe_config_is_one_line_naming_the_key(workdir):
    config_path = workdir / "config/config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["fe"]["dt_s"] = 0.05
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    # --keep-going: every protocol's job runs (and fails) however the scheduler orders them
    proc = run_snakemake(workdir, TABLE, *ONLY_FE, "--keep-going", check=False)
    assert proc.returncode != 0
    assert "config key fe.dt_s: 0.05 s gives 2 steps" in proc.stdout + proc.stderr
    for case in CASES:  # no stale or partial output of any case
        assert not (workdir / f"results/phantom/fe/{case}/summary.json").exists()


def test_per_scenario_protocol_loads_each_case_with_its_own_scenario(workdir):
    config_path = workdir / "config/config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["fe"]["protocol"] = "per_scenario"
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    dry = run_snakemake(workdir, TABLE, *ONLY_FE, "-n").stdout
    assert "results/phantom/fe/radial_neck_v1.5_phi30/summary.json" in dry
    assert "results/fall/v1.5_phi30/grf.csv" in dry


def test_a_fall_grid_without_the_fe_scenario_stops_before_the_dag_with_one_line(workdir):
    config_path = workdir / "config/config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["fe"]["protocol"] = "paper"
    config["fall"]["grid"] = {"v0_m_s": [1.0], "phi_arm_deg": [0, 30]}
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    proc = run_snakemake(workdir, TABLE, *ONLY_FE, "-n", check=False)
    assert proc.returncode != 0
    lines = [line for line in (proc.stdout + proc.stderr).splitlines() if "config key" in line]
    assert len(lines) == 1 and "config key fe.paper_scenario: fall scenario 'v1.5_phi15'" in lines[0]
    assert "fall.grid has v0_m_s [1.0]" in lines[0] and "Traceback" not in proc.stdout + proc.stderr
