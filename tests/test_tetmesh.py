"""Tetrahedral meshes: closed-form quality measures, the paper's element count, volume, tet10 layout."""

import json

import meshio
import numpy as np
import pytest
from mesh_helpers import sphere_mask

from pipeline.mesh.surface import bone_surface, signed_volume_mm3
from pipeline.mesh.tetmesh import (
    VTK_TET10_EDGES,
    dihedral_angles_deg,
    quality_report,
    radius_ratios,
    read_tet_meshes,
    tet_volumes_mm3,
    tetrahedralize,
    write_tet_meshes,
)

REGULAR = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float)
CORNER = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)


def test_quality_measures_of_known_tetrahedra():
    tet = np.array([[0, 1, 2, 3]])
    assert np.allclose(dihedral_angles_deg(REGULAR, tet), np.degrees(np.arccos(1 / 3)))
    assert np.allclose(radius_ratios(REGULAR, tet), 1.0)
    corner = np.sort(dihedral_angles_deg(CORNER, tet)[0])
    assert np.allclose(corner, [np.degrees(np.arccos(1 / np.sqrt(3)))] * 3 + [90.0] * 3)
    assert tet_volumes_mm3(CORNER, tet)[0] == pytest.approx(1 / 6)
    # Right-corner tetrahedron: r_in = 1/(3+√3), R = √3/2, ratio 3 r_in / R.
    assert radius_ratios(CORNER, tet)[0] == pytest.approx(3 / (3 + np.sqrt(3)) / (np.sqrt(3) / 2))


@pytest.fixture(scope="module")
def sphere_surface(mesh_config):
    mask, affine = sphere_mask(9.0, shape=(24, 24, 24))
    verts, faces, _ = bone_surface(mask, affine, {**mesh_config["surface"], "target_triangles": 800})
    return verts, faces


@pytest.mark.parametrize("algorithm", ["delaunay", "hxt"])
def test_sphere_mesh_fills_the_surface_exactly(sphere_surface, algorithm):
    verts, faces = sphere_surface
    mesh = tetrahedralize(verts, faces, target_elements=4000, algorithm=algorithm, optimize_netgen=True)
    report = quality_report(mesh)
    assert report["inverted_elements"] == 0
    assert abs(report["elements"] / 4000 - 1) <= 0.05
    # The boundary is the given surface unchanged, so the volumes agree to rounding (divergence theorem).
    assert report["volume_mm3"] == pytest.approx(signed_volume_mm3(verts, faces), rel=1e-9)
    assert report["min_dihedral_deg"] > 10


def test_tetrahedralize_is_deterministic(sphere_surface):
    verts, faces = sphere_surface
    a = tetrahedralize(verts, faces, target_elements=None)
    b = tetrahedralize(verts, faces, target_elements=None)
    assert np.array_equal(a.tet10, b.tet10) and np.array_equal(a.points_mm, b.points_mm)


def test_phantom_mesh_matches_the_paper_and_the_mask(phantom_mesh, phantom_surface):
    report = quality_report(phantom_mesh, phantom_surface[2]["mask_volume_mm3"])
    assert abs(report["elements"] / 15751 - 1) <= 0.05
    assert report["inverted_elements"] == 0
    assert abs(report["volume_error_vs_mask"]) <= 0.02
    assert report["min_dihedral_deg"] > 15 and report["p1_min_dihedral_deg"] > 25
    assert report["median_radius_ratio"] > 0.8


def test_tet10_midnodes_sit_on_the_vtk_edges(phantom_mesh):
    p, t10 = phantom_mesh.points_mm, phantom_mesh.tet10
    for slot, (a, b) in enumerate(VTK_TET10_EDGES, start=4):
        assert np.allclose(p[t10[:, slot]], 0.5 * (p[t10[:, a]] + p[t10[:, b]]), atol=1e-9)
    assert np.array_equal(t10[:, :4], phantom_mesh.tet4)
    assert phantom_mesh.tet4.max() < phantom_mesh.n_corner <= t10[:, 4:].min()


def test_vtu_round_trip_with_cell_data(tmp_path, phantom_mesh):
    hu = np.arange(len(phantom_mesh.tet4), dtype=float)
    write_tet_meshes(phantom_mesh, tmp_path / "a.vtu", tmp_path / "b.vtu", {"hu": hu})
    back = read_tet_meshes(tmp_path / "a.vtu", tmp_path / "b.vtu")
    assert np.array_equal(back.tet10, phantom_mesh.tet10) and np.allclose(back.points_mm, phantom_mesh.points_mm)
    assert np.array_equal(meshio.read(tmp_path / "b.vtu").cell_data["hu"][0], hu)
    json.dumps(quality_report(back))  # plain JSON types only
