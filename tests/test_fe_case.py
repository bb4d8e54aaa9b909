"""One FE case from files to files, Table 3 and the fracture assessment, on a small radius-like tube."""

from __future__ import annotations

import json
from pathlib import Path

import meshio
import numpy as np
import pandas as pd
import pytest
from test_fe_inputs import grf_table

from pipeline.config import validate_config
from pipeline.fe import geometry
from pipeline.fe.case import CASE_OUTPUTS, run_protocol
from pipeline.fe.cases import job_memory_mb
from pipeline.fe.errors import FEInputError
from pipeline.fe.table3 import PAPER_TABLE3, markdown, table3, table_row, verdict, write_table3

FE_SCHEMA = "config/schemas/fe.schema.yaml"
OUTPUTS = ("summary.json", "history.csv", "static.vtu", "peaks.vtu", "series.pvd")


def settings(**overrides):
    return validate_config(overrides, Path(__file__).resolve().parents[1] / FE_SCHEMA)


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    root = tmp_path_factory.mktemp("fe_inputs")
    points, tets, axes = geometry.curved_tube(
        outer_radius_mm=10.0, inner_radius_mm=5.0, length_mm=200.0, bow_mm=8.0, size_mm=5.0
    )
    n = len(tets)
    rng = np.random.default_rng(1)
    cell_data = {
        "E_MPa": rng.uniform(600.0, 12000.0, n),
        "nu": np.full(n, 0.3),
        "density_kg_m3": rng.uniform(1000.0, 1900.0, n),
        "hu": np.zeros(n),
    }
    meshio.write(
        root / "radius.vtu", meshio.Mesh(points, [("tetra", tets)], cell_data={k: [v] for k, v in cell_data.items()})
    )
    (root / "bone_axes.json").write_text(json.dumps(axes))
    grf_table(contact_row=5, n=300).to_csv(root / "grf.csv", index=False)
    return root


def run(inputs, outs, phis, cfg, mesh="radius.vtu", scenario="v1.5_phi15"):
    """Cases at each of ``phis`` from one solved model, case k's files in ``outs[k]``."""
    files = dict(zip(CASE_OUTPUTS, ("summary.json", "history.csv", *OUTPUTS[2:], "frames", "model.inp"), strict=True))
    return run_protocol(
        str(inputs / mesh),
        str(inputs / "bone_axes.json"),
        cfg,
        "distal_articular",  # the tube has no radial head: loaded on its distal end
        [{"name": f"distal_articular_phi{phi:g}", "scenario": scenario, "phi_arm_deg": phi} for phi in phis],
        [str(inputs / "grf.csv")] * len(phis),
        {key: [str(out / name) for out in outs] for key, name in files.items()},
        str(outs[0] / "solved.npz"),
    )


@pytest.fixture(scope="module")
def cases(inputs, tmp_path_factory):
    cfg = settings(dt_s=0.002, load_protocols=["distal_articular"])
    phis = (0.0, 30.0)
    directories = [tmp_path_factory.mktemp(f"phi{phi:g}") for phi in phis]
    summaries = run(inputs, directories, phis, cfg)
    return cfg, {phi: (d, summary) for phi, d, summary in zip(phis, directories, summaries, strict=True)}


def test_case_writes_every_output_and_a_paraview_series(cases):
    _, out = cases
    directory, summary = out[30.0]
    for name in OUTPUTS:
        assert (directory / name).stat().st_size > 0
    pvd = (directory / "series.pvd").read_text()
    frames = sorted((directory / "frames").glob("step_*.vtu"))
    assert len(frames) == pvd.count("<DataSet") == summary["n_steps"] // 10 + 1
    frame = meshio.read(frames[-1])
    assert {"von_mises_MPa", "equiv_strain", "max_principal_strain", "min_principal_strain"} <= set(frame.cell_data)
    assert frame.point_data["displacement_mm"].shape == (len(frame.points), 3)
    history = pd.read_csv(directory / "history.csv")
    assert len(history) == summary["n_steps"] + 1
    assert history["max_von_mises_MPa"].max() == pytest.approx(summary["von_mises"]["value"], rel=1e-8)
    deck = (directory / "model.inp").read_text()
    assert "*DYNAMIC" in deck.upper() and "C3D10" in deck.upper()


def test_equivalent_strain_is_von_mises_over_E_and_principal_strains_bracket_it(cases):
    directory, _ = cases[1][30.0]
    peaks = meshio.read(directory / "static.vtu")
    vm, eq = peaks.cell_data["von_mises_MPa"][0], peaks.cell_data["equiv_strain"][0]
    E = meshio.read(directory / "peaks.vtu").cell_data["E_MPa"][0]
    assert np.allclose(eq, vm / E, rtol=1e-12)
    emax, emin = peaks.cell_data["max_principal_strain"][0], peaks.cell_data["min_principal_strain"][0]
    # uniaxial-like states: ε_eq = (ε1 − ε3)/(1 + ν) exactly when ε2 lies midway; always within these bounds
    assert np.all(eq <= (emax - emin) / 1.3 * (1 + 1e-9))
    assert np.all(eq >= (emax - emin) / 1.3 * np.sqrt(3.0) / 2.0 * (1 - 1e-9))


def test_slow_fall_pulse_is_quasi_static_and_bending_raises_stress(cases):
    _, out = cases
    axial, bent = out[0.0][1], out[30.0][1]
    # first bending mode ≫ 1 / (0.1 s pulse): the transient peak is the static one at the GRF peak
    assert bent["natural_frequencies_Hz"][0] > 50.0
    assert bent["dynamic_amplification_displacement"] == pytest.approx(1.0, abs=0.01)
    assert bent["von_mises"]["robust_value"] == pytest.approx(bent["static"]["robust_von_mises_MPa"], rel=0.01)
    assert bent["von_mises"]["robust_t_s"] == pytest.approx(bent["t_peak_grf_s"], abs=2 * bent["dt_s"])
    assert bent["von_mises"]["robust_value"] > 3.0 * axial["von_mises"]["robust_value"]  # the paper's φ trend
    assert bent["von_mises"]["robust_value"] <= bent["von_mises"]["value"]


def test_table3_rows_fracture_assessment_and_figures(inputs, cases, tmp_path):
    cfg, out = cases
    dirs = [out[phi][0] for phi in (30.0, 0.0)]  # out of order on purpose
    tables = write_table3(
        [str(d / "summary.json") for d in dirs],
        [str(d / "peaks.vtu") for d in dirs],
        str(inputs / "bone_axes.json"),
        cfg,
        2400.0,
        [str(tmp_path / "table3_distal_articular.csv")],
        str(tmp_path / "table3.md"),
        [str(tmp_path / "fig12.png")],
        [str(tmp_path / "fig13.png")],
    )
    csv = pd.read_csv(tmp_path / "table3_distal_articular.csv")
    assert list(csv["phi_arm_deg"]) == [0.0, 30.0]
    assert list(csv.columns[:6]) == [
        "phi_arm_deg",
        "peak_grf_N",
        "max_von_mises_MPa",
        "t_max_von_mises_s",
        "max_equiv_strain",
        "t_max_equiv_strain_s",
    ]
    assert np.allclose(csv["force_factor_of_risk"], csv["peak_grf_N"] / 2400.0)
    for _, row in csv.iterrows():
        # strain factor of risk ≥ 1 exactly when more than 2 % of the volume exceeds the yield strain
        assert (row["strain_factor_of_risk"] >= 1.0) == (row["volume_fraction_above_0.007"] > 0.02)
        assert row["robust_von_mises_region"] in ("distal", "diaphysis", "proximal")
        assert row["same_region"] == (row["robust_von_mises_region"] == row["robust_equiv_strain_region"])
        # failure load by linear scaling: the applied peak over the strain factor of risk
        assert row["failure_load_N"] == pytest.approx(row["peak_grf_N"] / row["strain_factor_of_risk"], rel=1e-9)
        assert row["load_protocol"] == "distal_articular" and row["grf_scenario"] == "v1.5_phi15"
    md = (tmp_path / "table3.md").read_text()
    assert f"{PAPER_TABLE3[30.0][0]:g}" in md and "Fracture assessment" in md
    assert (tmp_path / "fig12.png").stat().st_size > 10_000 and len(tables["distal_articular"]) == 2


def test_validity_is_recorded_and_flags_the_rows_beyond_the_linear_range(cases):
    cfg, out = cases
    limits = cfg["validity"]
    for _, summary in out.values():
        validity = summary["validity"]
        assert 200.0 <= validity["modelled_length_mm"] <= 204.0  # the bowed tube's end faces are tilted
        assert validity["displacement_fraction_of_length"] == pytest.approx(
            summary["max_displacement_mm"] / validity["modelled_length_mm"], rel=1e-12
        )
        beyond = (
            validity["displacement_fraction_of_length"] > limits["max_displacement_fraction"]
            or summary["equiv_strain"]["robust_value"] > limits["max_strain"]
        )
        assert validity["linear"] == (not beyond) and bool(validity["reasons"]) == beyond
    # the 30° case bends a 20 cm tube: the robust strain ≫ 1 %, and the table marks its verdict
    assert not out[30.0][1]["validity"]["linear"]
    row = table_row(out[30.0][1], 2400.0)
    assert row["linear_range_exceeded"] and "beyond the elastic range" in row["validity_note"]
    assert "extrapolated" in verdict(row["strain_criterion_fracture"], row)


def test_table3_md_shows_the_papers_numbers_only_beside_rows_with_the_papers_load(cases):
    cfg, out = cases
    summaries = [out[0.0][1], {**out[30.0][1], "grf_scenario": "v3_phi30"}]
    md = markdown({"distal_articular": table3(summaries, 2400.0)}, cfg, 2400.0)
    assert f"{PAPER_TABLE3[0.0][0]:g}" in md
    assert f"{PAPER_TABLE3[30.0][0]:g}" not in md  # the 30° row carries another fall's GRF


def test_same_inputs_give_byte_identical_outputs(inputs, cases, tmp_path):
    cfg, out = cases
    run(inputs, [tmp_path], [30.0], cfg)
    for name in ("summary.json", "history.csv", "peaks.vtu", "frames/step_00010.vtu"):
        assert (tmp_path / name).read_bytes() == (out[30.0][0] / name).read_bytes()


def test_bad_mesh_fails_before_writing_anything(inputs, tmp_path):
    mesh = meshio.read(inputs / "radius.vtu")
    mesh.cell_data["E_MPa"][0][10] = -1.0
    meshio.write(inputs / "bad.vtu", mesh)
    with pytest.raises(FEInputError, match="bad.vtu: cell data E_MPa"):
        run(inputs, [tmp_path / "out"], [0.0], settings(dt_s=0.002), mesh="bad.vtu")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("tets, peak_mb", [(16_423, 996), (51_232, 2_821), (206_187, 4_158)])
def test_fe_job_memory_request_covers_the_measured_peak_without_asking_far_more(tets, peak_mb):
    """Peak RSS of one case with its files by benchmarks/bench_fe.py (CHOLMOD at 16k and 51k, two-level at 206k):
    each job asks for it with a margin, and not much more, since a cluster job asking for more memory than a node
    has never runs (the earlier rule asked for 17 GB at 206k tets)."""
    assert 1.4 * peak_mb <= job_memory_mb(tets) <= 1.6 * peak_mb
    assert job_memory_mb(None) == 8000  # mesh.target_elements null: the count is known only after meshing


def test_the_bone_moved_rigidly_in_the_scanner_gives_the_same_figures(inputs, cases, tmp_path):
    """The FE works in the bone's frame (bone_axes.json): the tube rotated and shifted in the scanner frame, its
    axes and points moved alike, gives the same peaks, times and sites to round-off — no step may use the
    scanner's axes (a forearm lies at any angle to them)."""
    from scipy.spatial.transform import Rotation

    cfg, by_phi = cases
    rotation = Rotation.from_euler("zyx", [35.0, -20.0, 50.0], degrees=True).as_matrix()
    shift = np.array([-180.0, 40.0, -600.0])
    mesh = meshio.read(inputs / "radius.vtu")
    moved = tmp_path / "moved"
    moved.mkdir()
    meshio.write(
        moved / "radius.vtu", meshio.Mesh(mesh.points @ rotation.T + shift, mesh.cells, cell_data=mesh.cell_data)
    )
    axes = json.loads((inputs / "bone_axes.json").read_text())
    for key in ("long_axis", "second_axis", "third_axis"):
        axes[key] = (rotation @ np.array(axes[key])).tolist()
    for key in ("centroid_mm", "proximal_point_mm", "distal_point_mm"):
        axes[key] = (rotation @ np.array(axes[key]) + shift).tolist()
    (moved / "bone_axes.json").write_text(json.dumps(axes))
    (moved / "grf.csv").write_bytes((inputs / "grf.csv").read_bytes())
    phis = sorted(by_phi)
    summaries = run(moved, [tmp_path / f"out{k}" for k in range(len(phis))], phis, cfg)
    for phi, summary in zip(phis, summaries, strict=True):
        reference = by_phi[phi][1]
        for field in ("von_mises", "equiv_strain"):
            for key in ("value", "robust_value", "site_pct"):
                assert summary[field][key] == pytest.approx(reference[field][key], rel=1e-8), (phi, field, key)
            assert summary[field]["t_s"] == reference[field]["t_s"]
