"""Bone surface: closed, outward, volume-preserving, uniformly remeshed."""

import numpy as np
import pytest
from mesh_helpers import sphere_mask

from pipeline.ct.volume_io import write_volume
from pipeline.mesh.surface import bone_surface, marching_cubes_mm, run_surface, signed_volume_mm3, surface_quality
from pipeline.mesh.tetmesh import read_surface


def _outward_fraction(verts, faces, centre):
    a, b, c = (verts[faces[:, n]] for n in range(3))
    normals = np.cross(b - a, c - a)
    return np.mean(np.einsum("ij,ij->i", normals, (a + b + c) / 3 - centre) > 0)


@pytest.mark.parametrize("flip_i", [False, True])
def test_marching_cubes_faces_point_outward_for_either_handedness(flip_i):
    mask, affine = sphere_mask(10.0, shape=(30, 30, 30))
    if flip_i:  # a left-handed voxel frame (det < 0) must not turn the surface inside out
        affine = affine @ np.diag([-1.0, 1, 1, 1])
    verts, faces = marching_cubes_mm(mask, affine, 0.5)
    centre = (affine @ [14.5, 14.5, 14.5, 1])[:3]
    assert signed_volume_mm3(verts, faces) > 0
    assert _outward_fraction(verts, faces, centre) == 1.0


def test_sphere_surface_is_closed_uniform_and_keeps_the_volume(mesh_config):
    radius_mm = 12.0
    mask, affine = sphere_mask(radius_mm, spacing_mm=(0.8, 0.8, 1.2), shape=(40, 40, 30))
    settings = {**mesh_config["surface"], "target_triangles": 1500}
    verts, faces, report = bone_surface(mask, affine, settings)
    assert report["watertight"] and report["winding_consistent"] and report["euler_number"] == 2
    assert abs(report["triangles"] / 1500 - 1) < 0.05
    # Smoothing and remeshing keep the mask's volume; the voxelised ball itself is within 1 % of 4/3 π r³.
    assert report["volume_mm3"] == pytest.approx(report["mask_volume_mm3"], rel=2e-3)
    assert report["volume_mm3"] == pytest.approx(4 / 3 * np.pi * radius_mm**3, rel=0.01)
    # Round, not a staircase: the raw marching-cubes surface of this ball scatters 1.7 % in radius.
    radii = np.linalg.norm(verts - verts.mean(axis=0), axis=1)
    assert radii.std() / radii.mean() < 0.012
    assert report["p1_min_angle_deg"] > 35 and report["min_angle_deg"] > 20


def test_phantom_surface_meets_the_paper_size(phantom_surface):
    verts, faces, report = phantom_surface
    assert report["watertight"] and report["euler_number"] == 2
    assert abs(report["triangles"] / 3444 - 1) < 0.05
    assert abs(report["volume_mm3"] / report["mask_volume_mm3"] - 1) < 0.005
    assert report["min_angle_deg"] > 20
    assert surface_quality(verts, faces)["area_mm2"] == pytest.approx(report["area_mm2"])


def test_stl_output_round_trips_and_is_deterministic(tmp_path, phantom, phantom_segmentation, mesh_config):
    write_volume(tmp_path / "mask.nrrd", phantom_segmentation.mask.astype(np.uint8), phantom.affine)
    for name in ("a", "b"):
        run_surface(tmp_path / "mask.nrrd", tmp_path / f"{name}.stl", tmp_path / f"{name}.json", mesh_config["surface"])
    assert (tmp_path / "a.stl").read_bytes() == (tmp_path / "b.stl").read_bytes()
    verts, faces = read_surface(tmp_path / "a.stl")
    report = surface_quality(verts, faces)
    assert report["watertight"] and report["volume_mm3"] > 0
