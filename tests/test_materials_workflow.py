"""The mesh stage through Snakemake on the phantom: outputs, contracts, de-identification, re-run scope."""

from __future__ import annotations

import json

import meshio
import numpy as np
import pytest
import yaml
from test_deid import files_containing, identifying_values
from workflow_utils import make_workdir, run_snakemake

pytestmark = pytest.mark.e2e

SMALL = {"surface": {"target_triangles": 1500}, "mesh": {"target_elements": 4000}}
MESH = "results/phantom/mesh"
TARGETS = [
    f"{MESH}/radius.vtu",
    f"{MESH}/radius_tet10.vtu",
    f"{MESH}/radius.inp",
    f"{MESH}/bone_axes.json",
    f"{MESH}/figures/materials.png",
    f"{MESH}/mesh_quality.json",
    "results/phantom/segmentation/report.json",
]


@pytest.fixture(scope="module")
def mesh_run(tmp_path_factory):
    work = make_workdir(tmp_path_factory.mktemp("mesh"), SMALL)
    run_snakemake(work, *TARGETS)
    return work


def test_outputs_follow_the_contract(mesh_run):
    report = json.loads((mesh_run / "results/phantom/segmentation/report.json").read_text())
    assert report["dice"] >= 0.95 and abs(report["volume_error"]) <= 0.03
    quality = json.loads((mesh_run / f"{MESH}/mesh_quality.json").read_text())
    assert quality["inverted_elements"] == 0 and abs(quality["volume_error_vs_mask"]) <= 0.02
    assert abs(quality["elements"] / 4000 - 1) <= 0.05
    tet4, tet10 = meshio.read(mesh_run / f"{MESH}/radius.vtu"), meshio.read(mesh_run / f"{MESH}/radius_tet10.vtu")
    assert [c.type for c in tet4.cells] == ["tetra"] and [c.type for c in tet10.cells] == ["tetra10"]
    for key in ("hu", "density_kg_m3", "E_MPa", "nu"):
        assert np.array_equal(tet4.cell_data[key][0], tet10.cell_data[key][0])
    assert len(tet4.cells[0].data) == quality["elements"]
    axes = json.loads((mesh_run / f"{MESH}/bone_axes.json").read_text())
    assert axes["distal_end"] == "first_slice" and axes["length_mm"] == pytest.approx(240, rel=0.05)
    inp = (mesh_run / f"{MESH}/radius.inp").read_text().upper()
    assert "*NODE" in inp and "C3D4" in inp


def test_no_patient_identifier_reaches_the_mesh_outputs(mesh_run):
    values = identifying_values(mesh_run / "resources/phantom/phantom/dicom", seed=0)
    assert files_containing(mesh_run / "results/phantom/segmentation", values) == {}
    assert files_containing(mesh_run / MESH, values) == {}


def _dry_run_with(work, block, key, value):
    path = work / "config" / "config.yaml"
    original = path.read_text()
    config = yaml.safe_load(original)
    config[block][key] = value
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    try:
        return run_snakemake(work, "-n", *TARGETS).stdout
    finally:
        path.write_text(original)


def test_config_changes_rerun_only_the_affected_rules(mesh_run):
    assert "Nothing to be done" in run_snakemake(mesh_run, "-n", *TARGETS).stdout
    dry = _dry_run_with(mesh_run, "materials", "law", "morgan2003")
    assert "mesh_materials" in dry and "mesh_volume" not in dry and "mesh_segment" not in dry
    dry = _dry_run_with(mesh_run, "segmentation", "threshold_hu", 550)
    assert all(rule in dry for rule in ("mesh_segment", "mesh_surface", "mesh_volume", "mesh_materials"))
    assert "ct_ingest" not in dry
