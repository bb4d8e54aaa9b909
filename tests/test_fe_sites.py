"""Load sites found on the geometry: exact section areas, radial neck, articular surface, fossae, segment.

Every rule must give the same anatomy for a left and a right bone and for either slice order.
"""

from __future__ import annotations

import numpy as np
import pytest

from pipeline.config import ConfigError, validate_config
from pipeline.fall.scenarios import scenario_names
from pipeline.fe import geometry, protocols, sites
from pipeline.fe.cases import check_fe_scenarios
from pipeline.fe.errors import FEInputError

LENGTH_MM, BOW_MM = 120.0, 4.0
NECK_KNOT_MM = 22.0 / 240.0 * LENGTH_MM  # the narrowest section of geometry.radius_like


def fe_settings(**overrides):
    fe = validate_config({})["fe"]
    fe.update(element_order=4, fixed_length_mm=4.0)
    fe["radial_neck"] = {**fe["radial_neck"], "band_length_mm": 5.0}
    fe["physiological"] = {**fe["physiological"], "segment_length_mm": 40.0, "pot_depth_mm": 5.0}
    for key, value in overrides.items():
        fe[key] = {**fe[key], **value} if isinstance(value, dict) else value
    return fe


def arrays_of(points, tets):
    n = len(tets)
    return {
        "points_mm": points,
        "tets": tets,
        "E_MPa": np.full(n, 10000.0),
        "nu": np.full(n, 0.3),
        "density_kg_m3": np.full(n, 1500.0),
    }


@pytest.fixture(scope="module")
def bones():
    """The right-hand radius-like bone, its mirror image (left), and the right one in reversed slice order."""
    points, tets, axes = geometry.radius_like(length_mm=LENGTH_MM, bow_mm=BOW_MM, size_mm=3.0)
    mirrored = points * [-1.0, 1.0, 1.0]
    left_tets = tets[:, [0, 2, 1, 3]]  # mirroring inverts the tets; swap two vertices back
    left_axes = {**axes, "second_axis": [-1.0, 0.0, 0.0], "third_axis": [0.0, -1.0, 0.0]}
    flipped = points * [1.0, -1.0, -1.0] + [0.0, 0.0, LENGTH_MM]  # rotation by π about x: z runs distal → proximal
    flipped_axes = {
        **axes,
        "long_axis": [0.0, 0.0, -1.0],
        "third_axis": [0.0, -1.0, 0.0],
        "proximal_point_mm": [0.0, 0.0, LENGTH_MM],
        "distal_point_mm": [0.0, 0.0, 0.0],
    }
    return {
        "right": (arrays_of(points, tets), axes),
        "left": (arrays_of(mirrored, left_tets), left_axes),
        "reversed": (arrays_of(flipped, tets), flipped_axes),
    }


def test_section_area_is_exact_for_a_tet_and_a_box():
    tet = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    for h in (0.1, 0.5, 0.9):  # triangle (1 − h)² / 2 at height h
        assert sites.section_area_mm2(tet, np.array([[0, 1, 2, 3]]), tet[:, 2], h) == pytest.approx((1 - h) ** 2 / 2)
    points, tets, axes = geometry.box((6.0, 4.0, 20.0), 2.0)
    s, area = sites.area_profile(points, tets, axes, 0.7)
    assert np.allclose(area, 24.0, rtol=1e-10)  # every plane crosses triangles and quadrilaterals alike


def test_radial_neck_is_the_narrowest_section_below_the_head_on_either_side_and_slice_order(bones):
    found = {}
    for name, (arrays, axes) in bones.items():
        s, area = sites.area_profile(arrays["points_mm"], arrays["tets"], axes, 1.0)
        found[name] = sites.radial_neck(s, area, axes["length_mm"], 15.0, 5.0)
    # the smoothed minimum sits within a smoothing half-window of the geometry's narrowest knot
    assert found["right"]["neck_s_mm"] == pytest.approx(NECK_KNOT_MM, abs=2.5)
    assert found["right"]["head_s_mm"] < found["right"]["neck_s_mm"]
    assert found["right"]["head_area_mm2"] > 1.5 * found["right"]["neck_area_mm2"]
    for other in ("left", "reversed"):
        assert found[other]["neck_s_mm"] == pytest.approx(found["right"]["neck_s_mm"], abs=1e-9)
        assert found[other]["neck_area_mm2"] == pytest.approx(found["right"]["neck_area_mm2"], rel=1e-9)


def test_radial_neck_window_too_short_or_bone_without_a_head_is_one_line_naming_the_key(bones):
    arrays, axes = bones["right"]
    s, area = sites.area_profile(arrays["points_mm"], arrays["tets"], axes, 1.0)
    with pytest.raises(FEInputError, match="config key fe.radial_neck.search_pct: the cross-section still narrows"):
        sites.radial_neck(s, area, axes["length_mm"], 6.0, 5.0)
    points, tets, cyl_axes = geometry.cylinder(6.0, 60.0, 3.0)
    s, area = sites.area_profile(points, tets, cyl_axes, 1.0)
    with pytest.raises(FEInputError, match="config key fe.radial_neck.search_pct") as err:
        sites.radial_neck(s, area, 60.0, 30.0, 5.0)
    assert "\n" not in str(err.value)


def test_fossae_put_the_scaphoid_on_the_bow_side_for_a_left_and_a_right_bone(bones):
    lateral_x = {}
    for name, (arrays, axes) in bones.items():
        faces, normals = sites.boundary_faces(arrays["points_mm"], arrays["tets"])
        articular = sites.articular_faces(arrays["points_mm"], faces, normals, axes, 15.0, 45.0)
        lateral, bow = sites.lateral_direction(arrays["points_mm"], arrays["tets"], axes, "bow")
        found = sites.fossae(arrays["points_mm"], faces, articular, axes, lateral, bow)
        # the bow of the knots: BOW·(1 − sin 0.2π) ≈ 0.41 BOW between the 20/50/80 % stations
        assert bow == pytest.approx(BOW_MM * (1 - np.sin(0.2 * np.pi)), rel=0.15)
        lateral_x[name] = found["scaphoid_centre_mm"][0] - found["lunate_centre_mm"][0]
        # the distal end's widest axis (28 mm across in x, 19 mm in y) is the mediolateral axis
        assert abs(found["mediolateral_axis"][0]) > 0.99
        total = found["scaphoid_area_mm2"] + found["lunate_area_mm2"]
        assert total == pytest.approx(np.pi * 14.0 * 9.5, rel=0.05)  # the flat distal cap
    assert lateral_x["right"] > 8.0 and lateral_x["reversed"] > 8.0  # bow toward +x
    assert lateral_x["left"] < -8.0  # mirrored: the scaphoid follows the bow to −x


def test_a_straight_bone_cannot_tell_lateral_from_the_bow():
    points, tets, axes = geometry.radius_like(length_mm=LENGTH_MM, bow_mm=0.0, size_mm=4.0)
    arrays = arrays_of(points, tets)
    with pytest.raises(FEInputError, match="config key fe.physiological.lateral: the shaft's bow"):
        protocols.protocol_model(arrays, axes, fe_settings(), "physiological", 0.0)
    # an explicit axis works
    model, site = protocols.protocol_model(
        arrays, axes, fe_settings(physiological={"lateral": "-second_axis"}), "physiological", 0.0
    )
    assert site["scaphoid_centre_mm"][0] < site["lunate_centre_mm"][0]


def test_protocol_models_carry_a_1_N_resultant_split_as_configured(bones):
    arrays, axes = bones["right"]
    fe = fe_settings(physiological={"scaphoid_fraction": 0.6})
    for name in protocols.LOAD_PROTOCOLS:
        model, site = protocols.protocol_model(arrays, axes, fe, name, 30.0)
        forces = model.nodal(model.load_unit_N)
        assert forces.sum(axis=0) == pytest.approx(model.direction, abs=1e-12)
        loaded_s = sites.axial_mm(model.node_coords_mm[np.any(forces != 0, axis=1)], axes)
        assert loaded_s.min() >= site["load_from_mm"] - 1e-9 and loaded_s.max() <= site["load_to_mm"] + 1e-9
        fixed_s = sites.axial_mm(model.node_coords_mm[np.unique(model.fixed // 3)], axes)
        assert fixed_s.max() <= site["fixed_to_mm"] + 1e-9
        if name == "physiological":
            (scaphoid, share), (lunate, rest) = model.load_patches
            assert (share, rest) == pytest.approx((0.6, 0.4))
            assert site["cut_mm"] == pytest.approx(LENGTH_MM - 40.0)
            assert sites.axial_mm(model.node_coords_mm, axes).min() > site["cut_mm"] - 4.0  # the segment only
        if name == "radial_neck":
            assert site["band_to_mm"] - site["band_from_mm"] == pytest.approx(5.0)
            assert (site["band_from_mm"] + site["band_to_mm"]) / 2 == pytest.approx(site["neck_s_mm"])


def test_band_reaching_the_fixed_region_is_refused_naming_the_key(bones):
    arrays, axes = bones["right"]
    with pytest.raises(FEInputError, match="config key fe.radial_neck.offset_mm: the loaded band"):
        protocols.protocol_model(arrays, axes, fe_settings(radial_neck={"offset_mm": -8.0}), "radial_neck", 0.0)
    with pytest.raises(FEInputError, match="config key fe.physiological.segment_length_mm"):
        protocols.protocol_model(
            arrays, axes, fe_settings(physiological={"segment_length_mm": 500.0}), "physiological", 0.0
        )


@pytest.mark.parametrize(
    "key, value",
    [
        ("load_protocols", ["radial_neck", "elbow"]),
        ("load_protocols", []),
        ("radial_neck.search_pct", 0),
        ("radial_neck.band_length_mm", -1.0),
        ("radial_neck.offset_mm", 500.0),
        ("radial_neck.profile_step_mm", 0.0),
        ("radial_neck.smoothing_mm", -1.0),
        ("radial_neck.sensitivity_offsets_mm", [300.0]),
        ("radial_neck.sensitivity_band_lengths_mm", [0.0]),
        ("physiological.segment_length_mm", 0.0),
        ("physiological.pot_depth_mm", -2.0),
        ("physiological.scaphoid_fraction", 1.5),
        ("physiological.articular_depth_mm", 0.0),
        ("physiological.articular_max_angle_deg", 120.0),
        ("physiological.lateral", "ulnar"),
        ("validity.max_displacement_fraction", 0.0),
        ("validity.max_strain", -0.01),
    ],
)
def test_every_new_fe_key_has_bounds_and_a_one_line_error_naming_it(key, value):
    block: dict = {}
    node = block
    *parents, leaf = key.split(".")
    for part in parents:
        node = node.setdefault(part, {})
    node[leaf] = value
    with pytest.raises(ConfigError, match=rf"^config key fe\.{key.split('.')[0]}") as err:
        validate_config({"fe": block})
    assert key.split(".")[-1] in str(err.value) or "load_protocols" in str(err.value)
    assert "\n" not in str(err.value)


def test_the_force_threshold_is_one_key_of_the_fall_block():
    with pytest.raises(ConfigError, match="config key fe.fracture.force_threshold_N"):
        validate_config({"fe": {"fracture": {"force_threshold_N": 2400.0}}})
    with pytest.raises(ConfigError, match="config key fall.fracture_threshold_per_hand_N"):
        validate_config({"fall": {"fracture_threshold_per_hand_N": 0}})


def test_a_grid_without_the_fe_scenario_is_one_line_naming_both_keys():
    def check(config):
        cfg = validate_config(config)
        check_fe_scenarios(cfg["fe"], cfg["fall"], scenario_names(cfg["fall"]))

    with pytest.raises(ConfigError) as err:
        check({"fall": {"grid": {"v0_m_s": [1.0, 2.0], "phi_arm_deg": [0, 30]}}})
    message = str(err.value)
    assert message.startswith("config key fe.paper_scenario: fall scenario 'v1.5_phi15' is not configured")
    assert "fall.grid has v0_m_s [1.0, 2.0]" in message and "\n" not in message
    with pytest.raises(ConfigError, match="config key fe.scenario_v0_m_s: fall scenario 'v2_phi15'"):
        check(
            {
                "fall": {"grid": {"v0_m_s": [2.0], "phi_arm_deg": [0, 30]}},
                "fe": {"protocol": "per_scenario", "scenario_v0_m_s": 2.0, "phi_arm_deg": [0, 15]},
            }
        )
    check({"fall": {"grid": {"v0_m_s": [1.5], "phi_arm_deg": [15]}}})  # the paper's scenario: fine
    check(
        {
            "fall": {
                "grid": {"v0_m_s": [1.0], "phi_arm_deg": [0]},
                "custom_scenarios": {"v1.5_phi15": {"v0_m_s": 1.5, "phi_arm_deg": 15}},
            }
        }
    )
