"""Bone axes: PCA long axis, distal end (auto by the wider metaphysis, or by slice end), contract keys."""

import json

import numpy as np
import pytest

from pipeline.mesh.bone_axes import bone_axes, write_bone_axes

CONTRACT_KEYS = {
    "centroid_mm",
    "long_axis",
    "second_axis",
    "third_axis",
    "proximal_point_mm",
    "distal_point_mm",
    "length_mm",
    "distal_end",
}


def _cone(direction, wide_at_high_end=True, n=20000, seed=0):
    """Points of a solid truncated cone of length 200 along ``direction``, radius 5 → 15 mm, and their weights."""
    rng = np.random.default_rng(seed)
    s = rng.uniform(0, 200, n)
    radius = 5 + 10 * (s / 200 if wide_at_high_end else 1 - s / 200)
    r = radius * np.sqrt(rng.uniform(0, 1, n))
    phi = rng.uniform(0, 2 * np.pi, n)
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    u = np.cross(d, [0.3, 0.5, 0.8])
    u /= np.linalg.norm(u)
    v = np.cross(d, u)
    points = s[:, None] * d + (r * np.cos(phi))[:, None] * u + (r * np.sin(phi))[:, None] * v + [10.0, -20.0, 300.0]
    return points, radius**2  # uniform in s, so each point stands for a slab of area π r²


@pytest.mark.parametrize("wide_high", [True, False])
def test_auto_points_the_axis_to_the_wider_end(wide_high):
    direction = np.array([0.2, -0.1, 1.0])
    pts, w = _cone(direction, wide_high)
    axes = bone_axes(pts, w, pts, slice_direction=[0, 0, 1.0], distal_end="auto")
    expected = direction / np.linalg.norm(direction) * (1 if wide_high else -1)
    assert np.dot(axes["long_axis"], expected) > 0.999
    assert axes["distal_end"] == ("last_slice" if wide_high else "first_slice")
    assert axes["length_mm"] == pytest.approx(200, abs=1.0)
    frame = np.array([axes["long_axis"], axes["second_axis"], axes["third_axis"]])
    assert np.allclose(frame @ frame.T, np.eye(3), atol=1e-9) and np.linalg.det(frame) == pytest.approx(1.0)
    s_distal = (np.asarray(axes["distal_point_mm"]) - axes["proximal_point_mm"]) @ np.asarray(axes["long_axis"])
    assert s_distal == pytest.approx(axes["length_mm"])


def test_slice_setting_overrides_the_shape():
    pts, w = _cone([0, 0, 1.0], wide_at_high_end=True)
    axes = bone_axes(pts, w, pts, slice_direction=[0, 0, 1.0], distal_end="first_slice")
    assert axes["distal_end"] == "first_slice" and axes["long_axis"][2] < -0.999
    with pytest.raises(ValueError, match="segmentation.distal_end"):
        bone_axes(pts, np.ones(len(pts)), pts, slice_direction=[0, 0, 1.0], distal_end="wrist")


def _voxel_axes(p, mask, distal_end="auto"):
    centres = np.argwhere(mask) @ p.affine[:3, :3].T + p.affine[:3, 3]
    return bone_axes(centres, np.ones(len(centres)), centres, p.affine[:3, 2], distal_end)


@pytest.mark.parametrize("which", ["phantom", "phantom_reversed"])
def test_auto_finds_the_wrist_in_both_slice_orders(which, request, mesh_config):
    p = request.getfixturevalue(which)
    axes = _voxel_axes(p, p.labels == 1)
    assert axes["distal_end"] == p.options.distal_end
    carpals = np.argwhere(p.labels == 3) @ p.affine[:3, :3].T + p.affine[:3, 3]
    to_carpals = carpals.mean(axis=0) - np.asarray(axes["centroid_mm"])
    assert np.dot(to_carpals, axes["long_axis"]) > 0  # the long axis points at the wrist
    assert axes["length_mm"] == pytest.approx(p.options.length_mm, rel=0.05)


def test_phantom_mesh_axes_written_per_contract(tmp_path, phantom, phantom_mesh):
    corners = phantom_mesh.points_mm[: phantom_mesh.n_corner]
    x = corners[phantom_mesh.tet4]
    vol = np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]), x[:, 3] - x[:, 0]) / 6
    axes = bone_axes(x.mean(axis=1), vol, corners, phantom.affine[:3, 2])
    write_bone_axes(tmp_path / "bone_axes.json", axes)
    on_disk = json.loads((tmp_path / "bone_axes.json").read_text())
    assert CONTRACT_KEYS <= set(on_disk)
    assert on_disk["distal_end"] == "first_slice"
    assert np.linalg.norm(on_disk["long_axis"]) == pytest.approx(1.0)
    voxel = _voxel_axes(phantom, phantom.labels == 1)
    assert np.dot(on_disk["long_axis"], voxel["long_axis"]) > 0.999
    assert on_disk["length_mm"] == pytest.approx(voxel["length_mm"], rel=0.02)
