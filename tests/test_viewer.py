"""The viewer's data (pipeline.viewer): encoding, surfaces, FE frames, CT crop, fall thinning, the page text."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from test_fe_inputs import grf_table

from pipeline.ct.volume_io import write_volume
from pipeline.fe import export, geometry
from pipeline.viewer import data as viewer_data
from pipeline.viewer.encode import pack, quantise, unpack
from pipeline.viewer.page import CSP, render_page

SUMMARY_PEAK = {
    "value": 12.0,
    "t_s": 0.02,
    "site_pct": 50.0,
    "region": "diaphysis",
    "robust_value": 10.0,
    "robust_t_s": 0.02,
    "robust_site_pct": 40.0,
    "robust_region": "diaphysis",
}


@pytest.fixture(scope="module")
def bar():
    """A 10 × 10 × 100 mm bar of tets with its bone axes (long axis +z)."""
    return geometry.box((10.0, 10.0, 100.0), size_mm=5.0)


def test_pack_round_trips_every_dtype():
    rng = np.random.default_rng(0)
    for dtype, values in (
        ("uint8", rng.integers(0, 256, (4, 5))),
        ("int16", rng.integers(-32767, 32768, 7)),
        ("uint16", rng.integers(0, 65536, 9)),
        ("uint32", rng.integers(0, 2**32, 3)),
        ("float32", rng.normal(size=(2, 3, 4))),
    ):
        packed = pack(values, dtype)
        assert packed["shape"] == list(np.shape(values))
        np.testing.assert_array_equal(unpack(packed), np.asarray(values).astype(dtype))


def test_pack_is_deterministic():
    assert pack(np.arange(1000.0), "float32") == pack(np.arange(1000.0), "float32")


@pytest.mark.parametrize("signed", [False, True])
def test_quantisation_error_is_half_a_step(signed):
    values = np.random.default_rng(1).normal(size=1000) * 37.0
    if not signed:
        values = np.abs(values)
    q, scale = quantise(values, signed=signed)
    assert np.max(np.abs(q * scale - values)) <= 0.5 * scale * (1 + 1e-9)
    assert np.max(np.abs(q)) == (32767 if signed else 65535)


def test_quantise_all_zero():
    q, scale = quantise(np.zeros(4))
    assert q.tolist() == [0, 0, 0, 0] and scale == 1.0


def test_boundary_is_closed_and_outward(bar):
    points, tets, _ = bar
    faces, owner = viewer_data.outward_boundary(points, tets)
    # closed: every edge is shared by exactly two triangles, once in each direction
    edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    directed = {tuple(e) for e in edges.tolist()}
    assert len(directed) == len(edges) and all((b, a) in directed for a, b in directed)
    # outward: the divergence theorem gives the bar's volume with a positive sign
    p0, p1, p2 = (points[faces[:, k]] for k in range(3))
    volume = np.einsum("ij,ij->i", p0, np.cross(p1, p2)).sum() / 6.0
    assert volume == pytest.approx(10.0 * 10.0 * 100.0, rel=1e-9)
    assert owner.max() < len(tets)


def _fe_case_files(tmp_path, points, tets, n_frames=4):
    """Frames, peaks, history and summary of a case as pipeline.fe.case writes them (fields ∝ load)."""
    z = points[:, 2]
    centroid_z = points[tets].mean(axis=1)[:, 2]
    frames = []
    for k in range(n_frames):
        load = k / (n_frames - 1)
        u = np.zeros_like(points)
        u[:, 0] = load * (z / 100.0) ** 2
        fields = {
            "von_mises_MPa": load * (100.0 - centroid_z),
            "equiv_strain": load * 1e-3 * centroid_z,
            "max_principal_strain": np.zeros(len(tets)),
            "min_principal_strain": np.zeros(len(tets)),
        }
        name = f"step_{10 * k:05d}.vtu"
        export.write_vtu(tmp_path / "frames" / name, points, tets, {"displacement_mm": u}, fields)
        frames.append((0.01 * k, f"frames/{name}"))
    export.write_pvd(tmp_path / "series.pvd", frames)
    excluded = (centroid_z < 10.0) | (centroid_z > 95.0)
    export.write_vtu(
        tmp_path / "peaks.vtu",
        points,
        tets,
        {"displacement_mm": u},
        {**fields, "E_MPa": np.full(len(tets), 8000.0), "excluded_from_robust": excluded.astype(np.uint8)},
    )
    pd.DataFrame({"t_s": [0.0, 0.01, 0.02, 0.03], "grf_N": [0.0, 800.0, 1600.0, 2400.0]}).to_csv(
        tmp_path / "history.csv", index=False
    )
    summary = {
        "phi_arm_deg": 15.0,
        "peak_grf_N": 2400.0,
        "natural_frequencies_Hz": [80.0],
        "von_mises": SUMMARY_PEAK,
        "equiv_strain": {**SUMMARY_PEAK, "robust_value": None},
    }
    return summary, excluded


def test_fe_case_view_reads_frames_on_the_surface(tmp_path, bar):
    points, tets, axes = bar
    summary, excluded = _fe_case_files(tmp_path, points, tets)
    view = viewer_data.fe_case_view(
        "p_phi15",
        summary,
        tmp_path / "history.csv",
        tmp_path / "series.pvd",
        tmp_path / "peaks.vtu",
        axes,
        {"load_plane": "second_axis", "fixed_length_mm": 10.0, "load_length_mm": 5.0},
    )
    assert view["name"] == "p_phi15" and view["phi_arm_deg"] == 15.0
    np.testing.assert_allclose(unpack(view["t_s"]), [0.0, 0.01, 0.02, 0.03], atol=1e-7)
    vertices = unpack(view["surface"]["vertices_mm"])
    triangles = unpack(view["surface"]["triangles"])
    n_vertices, n_triangles = len(vertices), len(triangles)
    # bone frame: x along the bone from the proximal end (the bar's z), within 0…length
    assert vertices[:, 0].min() == pytest.approx(0.0, abs=1e-5) and vertices[:, 0].max() == pytest.approx(100.0)
    u = unpack(view["displacement"]["q"]) * view["displacement"]["scale"]
    assert u.shape == (4, n_vertices, 3)
    # the patient x displacement is the bone frame's y (second axis = patient x)
    np.testing.assert_allclose(u[-1, :, 1], (vertices[:, 0] / 100.0) ** 2, atol=1e-4)
    vm = unpack(view["fields"]["von_mises_MPa"]["q"]) * view["fields"]["von_mises_MPa"]["scale"]
    assert vm.shape == (4, n_triangles) and np.all(vm[0] == 0.0)
    assert vm[-1].max() == pytest.approx(100.0 - points[tets].mean(axis=1)[:, 2].min(), rel=1e-4)
    # robust peak site: the worst element not excluded; ε_eq has no robust value, so the raw one is shown
    vm_peak, eq_peak = view["peaks"]["von_mises_MPa"], view["peaks"]["equiv_strain"]
    assert vm_peak["robust"] and vm_peak["value"] == 10.0 and vm_peak["site_pct"] == 40.0
    eligible_z = points[tets].mean(axis=1)[~excluded, 2]
    assert vm_peak["site_mm"][0] == pytest.approx(eligible_z.min())
    assert eq_peak["site_mm"][0] == pytest.approx(eligible_z.max())
    assert not eq_peak["robust"] and eq_peak["value"] == 12.0
    assert unpack(vm_peak["displacement_mm"]).shape == (4, 3)
    # GRF tilted 15° from −long axis toward the second axis, in the bone frame
    np.testing.assert_allclose(view["load_direction"], [-np.cos(np.radians(15)), -np.sin(np.radians(15)), 0.0])
    assert view["fixed_mm"] == [0.0, 10.0] and view["load_mm"] == [95.0, 100.0]
    json.dumps(view, allow_nan=False)


def test_ct_view_crops_around_the_mask_and_windows(tmp_path):
    affine = np.diag([0.5, 0.5, 1.0, 1.0])
    hu = np.full((40, 30, 20), -1000.0, dtype=np.float32)
    hu[10:20, 10:15, 5:15] = 1600.0
    mask = (hu > 0).astype(np.uint8)
    write_volume(tmp_path / "ct.nrrd", hu, affine)
    write_volume(tmp_path / "mask.nrrd", mask, affine)
    view = viewer_data.ct_view(tmp_path / "ct.nrrd", tmp_path / "mask.nrrd", margin_mm=2.0)
    # 2 mm margin: 4 voxels in-plane, 2 along k
    assert view["shape"] == [18, 13, 14] and view["offset_voxels"] == [6, 6, 3] and view["step"] == 1
    grey = unpack(view["grey"])
    assert grey.shape == (14, 13, 18)  # [k, j, i]
    assert grey.max() == 255 and grey.min() == 0
    assert unpack(view["mask"]).sum() == mask.sum()
    assert view["letters"] == [["R", "L"], ["A", "P"], ["I", "S"]]
    small = viewer_data.ct_view(tmp_path / "ct.nrrd", tmp_path / "mask.nrrd", margin_mm=2.0, max_voxels=500)
    assert small["step"] == 2 and np.prod(small["shape"]) <= 500
    assert small["spacing_mm"] == [1.0, 1.0, 2.0]


def test_ct_view_refuses_a_mask_on_another_grid(tmp_path):
    write_volume(tmp_path / "ct.nrrd", np.zeros((4, 4, 4), np.float32), np.eye(4))
    write_volume(tmp_path / "mask.nrrd", np.zeros((4, 4, 5), np.uint8), np.eye(4))
    with pytest.raises(ValueError, match="differs from the CT"):
        viewer_data.ct_view(tmp_path / "ct.nrrd", tmp_path / "mask.nrrd")


def test_fall_view_keeps_contact_and_peak(tmp_path):
    table = grf_table(contact_row=50, n=400)
    table.to_csv(tmp_path / "grf.csv", index=False)
    view = viewer_data.fall_view(
        {"a": tmp_path / "grf.csv"}, {"l1_m": 1.4, "l2_m": 0.53}, 2400.0, default="missing", contact_step=7
    )
    assert view["default"] == "a" and view["l1_m"] == 1.4 and view["threshold_N"] == 2400.0
    scenario = view["scenarios"][0]
    t = unpack(scenario["t_s"])
    grf = unpack(scenario["grf_per_hand_N"])
    assert scenario["t_contact_s"] == pytest.approx(0.05)
    assert np.any(np.isclose(t, 0.05)) and grf.max() == pytest.approx(table["grf_per_hand_N"].max())
    assert len(t) < len(table) / 4 and np.all(np.diff(t) > 0)


def test_case_regions_from_the_summary_or_the_config():
    assert viewer_data.case_regions_mm({"load_site": {"fixed_to_mm": 10.0}}, {"load_length_mm": 5.0}, 100.0) == (
        [0.0, 10.0],
        [95.0, 100.0],
    )


def test_page_inlines_data_and_code_safely():
    text = render_page({"dataset": "x", "note": "</script><b>"}, "console.log(1);")
    assert text.count("</script>") == 2  # the data block's and the bundle's own
    assert "<\\/script><b>" in text and CSP in text
    with pytest.raises(ValueError, match="</script"):
        render_page({"dataset": "x"}, "var a = '</script>';")
