"""Element materials (eq. 6.1): closed-form laws, exact element means, Jensen's inequality, the paper's range."""

import json

import meshio
import numpy as np
import pytest

from pipeline.ct.volume_io import write_volume
from pipeline.mesh.materials import (
    LAW_KEYS,
    LAW_PRESETS,
    bin_materials,
    density_kg_m3,
    element_materials,
    lattice_points,
    modulus_MPa,
    quadrature_points,
    resolve_law,
    run_materials,
)
from pipeline.mesh.tetmesh import write_tet_meshes
from pipeline.tetra import tet_volumes_mm3

AFFINE = np.array([[0.8, 0, 0, -20.0], [0, 0.9, 0, -15.0], [0, 0, 1.5, 40.0], [0, 0, 0, 1]])


def _grid_mm(shape):
    idx = np.indices(shape).reshape(3, -1).T
    return (idx @ AFFINE[:3, :3].T + AFFINE[:3, 3]).reshape(*shape, 3)


def _small_mesh(n=300, seed=1):
    """Random well-shaped tetrahedra well inside the grid below."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform([-5, -3, 55], [5, 6, 75], (n, 1, 3))
    corners = (
        centres
        + 1.5 * np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]) @ np.linalg.qr(rng.normal(size=(3, 3)))[0]
    )
    nodes = corners.reshape(-1, 3)
    tets = np.arange(4 * n).reshape(n, 4)
    flip = tet_volumes_mm3(nodes, tets) < 0
    tets[flip] = tets[flip][:, [0, 2, 1, 3]]
    return nodes, tets


@pytest.fixture()
def settings(mesh_config):
    return dict(mesh_config["materials"])


def test_rho1995_law_is_eq_6_1(settings):
    law = resolve_law(settings)
    hu = np.array([0.0, 500.0, 1500.0])
    rho = density_kg_m3(hu, law)
    assert np.allclose(rho, 1.067 * hu + 131)
    assert np.allclose(modulus_MPa(rho, law), 0.004 * rho**2.01)
    assert modulus_MPa(rho, law)[2] == pytest.approx(0.004 * 1731.5**2.01)  # ≈ 12.4 GPa, the paper's top


def test_presets_at_their_reference_densities(settings):
    morgan = resolve_law({**settings, "law": "morgan2003"})
    keller = resolve_law({**settings, "law": "keller1994"})
    assert modulus_MPa(1000.0, morgan) == pytest.approx(8920.0)  # ρ_app = 1 g/cm³
    assert modulus_MPa(1000.0 / 0.6, keller) == pytest.approx(10500.0)  # ρ_ash = 1 g/cm³
    custom = dict(
        zip(
            LAW_KEYS,
            LAW_PRESETS["rho1995"],
        )
    )
    assert resolve_law({**settings, "law": "custom", "custom_law": custom}) == resolve_law(settings)


def test_sampling_rules_integrate_linear_fields_exactly():
    for bary, w in (lattice_points(8), quadrature_points(5)):
        assert w.sum() == pytest.approx(1.0) and np.all(bary >= 0)
        assert np.allclose(w @ bary, 0.25)  # centroid: exact for any linear field
    assert len(lattice_points(8)[0]) == 35
    with pytest.raises(ValueError, match="materials.lattice_order"):
        lattice_points(3)


@pytest.mark.parametrize("mode", ["mean_hu", "integrate_hu"])
def test_linear_hu_field_gives_the_exact_element_mean(settings, mode):
    gradient = np.array([12.0, -7.0, 20.0])  # HU per mm
    grid = _grid_mm((50, 40, 40))
    volume = (300.0 + (grid - [0, 0, 60]) @ gradient).astype(np.float64)
    nodes, tets = _small_mesh()
    result = element_materials(volume, AFFINE, nodes, tets, {**settings, "mode": mode, "E_min_MPa": 1e-9})
    centroid_hu = 300.0 + (nodes[tets].mean(axis=1) - [0, 0, 60]) @ gradient
    assert np.allclose(result["hu"], centroid_hu, atol=1e-6)
    law = resolve_law(settings)
    assert np.allclose(result["E_MPa"], modulus_MPa(density_kg_m3(centroid_hu, law), law))


def test_modes_obey_jensen_for_the_convex_law(settings):
    grid = _grid_mm((50, 40, 40))
    volume = 800.0 + 600.0 * np.sin(grid[..., 0] / 2.0) * np.cos(grid[..., 2] / 3.0)
    nodes, tets = _small_mesh()
    by_hu = element_materials(volume, AFFINE, nodes, tets, {**settings, "mode": "integrate_hu", "E_min_MPa": 1e-9})
    by_e = element_materials(volume, AFFINE, nodes, tets, {**settings, "mode": "integrate_e", "E_min_MPa": 1e-9})
    assert np.all(by_e["E_MPa"] >= by_hu["E_MPa"] * (1 - 1e-12))
    assert np.mean(by_e["E_MPa"] / by_hu["E_MPa"]) > 1.001  # strictly larger where HU varies in the element
    assert np.allclose(by_e["hu"], by_hu["hu"]) and np.allclose(by_e["density_kg_m3"], by_hu["density_kg_m3"])
    # A concave law (exponent < 1) reverses the inequality.
    concave = {
        **settings,
        "law": "custom",
        "E_min_MPa": 1e-9,
        "custom_law": {**resolve_law(settings), "modulus_exponent": 0.5},
    }
    c_hu = element_materials(volume, AFFINE, nodes, tets, {**concave, "mode": "integrate_hu"})
    c_e = element_materials(volume, AFFINE, nodes, tets, {**concave, "mode": "integrate_e"})
    assert np.all(c_e["E_MPa"] <= c_hu["E_MPa"] * (1 + 1e-12))


def test_clamps_and_binning(settings):
    modulus = np.array([50.0, 100.0, 150.0, 900.0, 1000.0])
    binned = bin_materials(modulus, modulus * 2, 2)
    assert np.array_equal(binned["material_id"], [1, 1, 1, 2, 2])
    assert np.allclose(binned["E_MPa"], [100, 100, 100, 950, 950])
    grid = _grid_mm((50, 40, 40))
    nodes, tets = _small_mesh()
    volume = np.where(grid[..., 0] > 0, 2500.0, -500.0)
    out = element_materials(
        volume, AFFINE, nodes, tets, {**settings, "E_min_MPa": 200.0, "E_max_MPa": 9000.0, "n_bins": 4}
    )
    assert out["E_MPa"].min() >= 200.0 and out["E_MPa"].max() <= 9000.0
    assert len(np.unique(out["E_MPa"])) <= 4 and out["material_id"].max() <= 4


def test_phantom_moduli_span_the_papers_range(phantom, phantom_mesh, settings):
    corners = phantom_mesh.points_mm[: phantom_mesh.n_corner]
    out = element_materials(phantom.hu, phantom.affine, corners, phantom_mesh.tet4, settings)
    e = out["E_MPa"]
    # Paper (Fig 11): 600–12000 MPa. The phantom's marrow canal gives softer elements below 600.
    assert e.min() <= 600 and 12000 <= e.max() <= 18000
    assert 600 < np.median(e) < 12000
    assert np.all(out["nu"] == 0.3)


def test_stage_writes_vtu_inp_and_figure(tmp_path, phantom, phantom_mesh, settings):
    write_volume(tmp_path / "ct.nrrd", phantom.hu, phantom.affine)
    write_tet_meshes(phantom_mesh, tmp_path / "g4.vtu", tmp_path / "g10.vtu")
    axes = {
        "centroid_mm": [0, 0, 0],
        "long_axis": [0, 0, 1],
        "second_axis": [1, 0, 0],
        "third_axis": [0, 1, 0],
        "proximal_point_mm": [0, 0, -700],
    }
    (tmp_path / "axes.json").write_text(json.dumps(axes))
    out = {name: tmp_path / name for name in ("radius.vtu", "radius_tet10.vtu", "radius.inp", "m.json", "f.png")}
    summary = run_materials(
        tmp_path / "g4.vtu", tmp_path / "g10.vtu", tmp_path / "ct.nrrd", tmp_path / "axes.json", settings, *out.values()
    )
    for name in ("radius.vtu", "radius_tet10.vtu"):
        mesh = meshio.read(out[name])
        assert {"hu", "density_kg_m3", "E_MPa", "nu"} <= set(mesh.cell_data)
        assert np.allclose(mesh.cell_data["E_MPa"][0].min(), summary["E_MPa"]["min"])
    inp = out["radius.inp"].read_text()
    assert "*ELASTIC" in inp.upper() and inp.upper().count("C3D4") >= 1
    assert out["f.png"].stat().st_size > 10000
