"""Body parameters from height, mass and sex against de Leva (1996) Table 4 and the paper's §4.1 subject."""

import math

import numpy as np
import pytest

from pipeline.config import ConfigError, validate_config
from pipeline.fall.anthropometry import (
    DE_LEVA_1996,
    REFERENCE_SUBJECTS,
    SEXES,
    TRUNK_PARTS,
    WHOLE_BODY,
    body_parameters,
    height_for_shoulder_m,
    segment_masses_kg,
    segments,
)
from pipeline.fall.scenarios import fall_config, person_names, scenarios_from_config, subject_parameters
from pipeline.fall.simulation import simulate_person

# §4.1 of the paper (GrabCAD model, 68.4 kg)
PAPER = {
    "a1_m": 1.01,
    "a2_m": 0.22,
    "l1_m": 1.4,
    "l2_m": 0.53,
    "r_m": 1.03,
    "m1_kg": 61.0,
    "m2_kg": 7.4,
    "I1_kg_m2": 9.9,
    "I2_kg_m2": 0.232,
    "I_kg_m2": 82.86,
}


@pytest.mark.parametrize("sex", SEXES)
def test_table4_mass_fractions_sum_to_the_whole_body(sex):
    table = DE_LEVA_1996[sex]
    total = sum(count * table[name].mass_pct for name, count in WHOLE_BODY.items())
    assert total == pytest.approx(100.0, abs=0.015)  # published to 0.01 %: male 100.00, female 99.99
    assert sum(table[name].mass_pct for name in TRUNK_PARTS) == pytest.approx(table["trunk"].mass_pct, abs=1e-9)


@pytest.mark.parametrize("sex", SEXES)
@pytest.mark.parametrize(
    "rows, shared_end",
    [
        (("head", "head_VERT_CERV"), "first"),  # VERT
        (("trunk", "trunk_CERV_MIDH", "trunk_MIDS_MIDH"), "second"),  # MIDH
        (("shank", "shank_KJC_AJC"), "first"),  # KJC
    ],
)
def test_alternative_definitions_of_one_segment_agree(sex, rows, shared_end):
    """Table 4 gives some segments with two or three endpoint pairs: the same mass, the same CoM and the same
    transverse moment of inertia in mm must follow from each (checks the transcription of 7 numbers per row)."""
    table = DE_LEVA_1996[sex]
    com_mm, gyration_mm = [], []
    for name in rows:
        row = table[name]
        fraction = row.com_pct / 100.0 if shared_end == "first" else 1.0 - row.com_pct / 100.0
        com_mm.append(fraction * row.length_mm)
        gyration_mm.append(row.r_transverse_pct / 100.0 * row.length_mm)
        assert row.mass_pct == table[rows[0]].mass_pct
    assert max(com_mm) - min(com_mm) < 0.35  # mm, the published lengths and % are rounded
    assert max(gyration_mm) - min(gyration_mm) < 0.35


def test_published_values_of_the_reference_man():
    """Spot values of Table 4 (male): trunk 43.46 % → 31.73 kg of 73 kg; thigh CoM 40.95 % of 422.2 mm."""
    masses = segment_masses_kg(73.0, "male")
    assert masses["trunk"] == pytest.approx(31.7258)
    assert masses["head"] == pytest.approx(5.0662)
    thigh = DE_LEVA_1996["male"]["thigh"]
    assert thigh.com_pct / 100 * thigh.length_mm == pytest.approx(172.89, abs=0.01)
    assert DE_LEVA_1996["female"]["forearm"].r_longitudinal_pct == 9.4


@pytest.mark.parametrize("sex", SEXES)
@pytest.mark.parametrize("height_m, mass_kg", [(1.60, 55.0), (1.90, 95.0)])
def test_whole_body_mass_is_conserved_and_the_bodies_are_consistent(sex, height_m, mass_kg):
    p = body_parameters(height_m, mass_kg, sex)
    assert p["m1_kg"] + p["m2_kg"] == pytest.approx(mass_kg, rel=1e-12)
    assert sum(s.mass_kg for s in segments(height_m, mass_kg, sex)) == pytest.approx(mass_kg, rel=1e-12)
    # each segment keeps its Table 4 share (to the 0.01 % rounding of the female column)
    thighs = next(s for s in segments(height_m, mass_kg, sex) if s.name == "thigh")
    assert thighs.mass_kg == pytest.approx(2 * DE_LEVA_1996[sex]["thigh"].mass_pct / 100 * mass_kg, rel=2e-4)
    # parallel-axis theorem: I about the ankle from each body's own inertia, arms hanging along body 1
    m1, m2 = p["m1_kg"], p["m2_kg"]
    arm_centre = p["l1_m"] - p["a2_m"]
    assert p["I_kg_m2"] == pytest.approx(p["I1_kg_m2"] + m1 * p["a1_m"] ** 2 + p["I2_kg_m2"] + m2 * arm_centre**2)
    assert p["r_m"] == pytest.approx((m1 * p["a1_m"] + m2 * arm_centre) / (m1 + m2))
    assert 0 < p["a1_m"] < p["l1_m"] and 0 < p["a2_m"] < p["l2_m"]


def test_lengths_scale_with_height_and_inertias_with_mass_times_height_squared():
    small, large = body_parameters(1.6, 60.0, "female"), body_parameters(1.8, 75.0, "female")
    k, m = 1.8 / 1.6, 75.0 / 60.0
    for key in ("a1_m", "a2_m", "l1_m", "l2_m", "r_m"):
        assert large[key] == pytest.approx(k * small[key])
    for key in ("I1_kg_m2", "I2_kg_m2", "I_kg_m2"):
        assert large[key] == pytest.approx(m * k**2 * small[key])


def test_reference_man_lengths_are_table4_sums():
    """At the reference stature l1 = KJC–AJC + HJC–KJC + MIDS–MIDH, l2 = SJC–EJC + EJC–WJC (Table 4, mm)."""
    p = body_parameters(REFERENCE_SUBJECTS["male"][0], 73.0, "male")
    assert p["l1_m"] == pytest.approx((440.3 + 422.2 + 515.5) / 1000)
    assert p["l2_m"] == pytest.approx((281.7 + 268.9) / 1000)
    # arms' CoM from the shoulder: Σ m d / Σ m with each segment's CoM %
    d = [0.5772 * 281.7, 281.7 + 0.4574 * 268.9, 281.7 + 268.9 + 0.79 * 86.2]
    w = [2.71, 1.62, 0.61]
    assert p["a2_m"] == pytest.approx(sum(a * b for a, b in zip(w, d)) / sum(w) / 1000)


def test_paper_subject_against_de_leva_for_the_same_l1_and_mass():
    """The paper gives no stature: the one whose de Leva l1 is 1.4 m is 1.769 m. The differences are those
    reported in docs/fall.md; the bounds fail if the mapping or the table changes."""
    height = height_for_shoulder_m(1.4, "male")
    assert height == pytest.approx(1.7688, abs=1e-4)
    p = body_parameters(height, 68.4, "male")
    diff = {key: 100.0 * (p[key] / PAPER[key] - 1.0) for key in PAPER}
    expected = {
        "a1_m": -7.5,
        "a2_m": +37.8,
        "l1_m": 0.0,
        "l2_m": +5.5,
        "r_m": -7.7,
        "m1_kg": +1.1,
        "m2_kg": -8.7,
        "I1_kg_m2": +10.0,
        "I2_kg_m2": -5.1,
        "I_kg_m2": -11.8,
    }
    for key, value in expected.items():
        assert diff[key] == pytest.approx(value, abs=0.06), key


def test_fall_config_person_replaces_the_body_parameters():
    fall = fall_config({"subject": {"height_m": 1.6, "mass_kg": 55.0, "sex": "female", "theta20_deg": 7.0}})
    body = subject_parameters(fall["subject"])
    assert body["l1_m"] == pytest.approx(body_parameters(1.6, 55.0, "female")["l1_m"])
    assert body["theta20_deg"] == 7.0 and body["g_m_s2"] == 9.81
    assert "height_m" not in body
    # Table 1's θ2max follows the person's own l1, l2: asin(l2 cos φ / l1)
    scenario = next(s for s in scenarios_from_config(fall) if s.name == "v1.5_phi15")
    expected = 105.0 - math.degrees(math.asin(body["l2_m"] * math.cos(math.radians(15)) / body["l1_m"]))
    assert scenario.theta2max_deg == pytest.approx(expected)
    # the default block is the paper's
    assert subject_parameters(fall_config()["subject"])["I_kg_m2"] == 82.86


@pytest.mark.parametrize(
    "subject, message",
    [
        ({"height_m": 1.6}, "config key fall.subject: 'mass_kg' is a dependency of 'height_m'"),
        ({"height_m": 1.6, "mass_kg": 55, "sex": "other"}, "config key fall.subject.sex"),
        ({"height_m": 0.5, "mass_kg": 55, "sex": "male"}, "config key fall.subject.height_m"),
        ({"height_m": 1.6, "mass_kg": 55, "sex": "male", "m2_kg": 5.0}, "config key fall.subject.m2_kg: 5.0 cannot"),
    ],
)
def test_bad_person_names_the_key(subject, message):
    with pytest.raises(ConfigError, match=message.replace("(", r"\(")):
        subject_parameters(fall_config({"subject": subject})["subject"])


def test_each_listed_subject_gives_its_own_scenario_set(tmp_path):
    """The top-level ``subjects`` list: every scenario of the fall block, simulated with the person's body."""
    fall = fall_config({"grid": {"v0_m_s": [1.5], "phi_arm_deg": [0, 30]}, "custom_scenarios": {}})
    people = validate_config(
        {
            "subjects": [
                {"name": "woman_160", "height_m": 1.60, "mass_kg": 55.0, "sex": "female"},
                {"name": "man_185", "height_m": 1.85, "mass_kg": 85.0, "sex": "male"},
            ]
        }
    )["subjects"]
    assert person_names(people) == ["woman_160", "man_185"]
    peaks = {}
    for person in people:
        folder = tmp_path / person["name"]
        paths = {name: str(folder / name / "grf.csv") for name in ("v1.5_phi0", "v1.5_phi30")}
        summary = simulate_person(fall, person, paths, folder / "peaks.csv", folder / "summary.csv", 2400.0)
        body = body_parameters(person["height_m"], person["mass_kg"], person["sex"])
        expected = 90.0 - math.degrees(math.asin(body["l2_m"] / body["l1_m"]))  # Table 1 at φ = 0
        assert summary["theta2max_deg"].iloc[0] == pytest.approx(expected)
        assert (folder / "v1.5_phi30" / "grf.csv").is_file()
        peaks[person["name"]] = summary["grf_peak_per_hand_N"].to_numpy()
    # a lighter, shorter body lands more softly than a heavier, taller one
    assert np.all(peaks["woman_160"] < 0.85 * peaks["man_185"])


def test_a_subject_name_used_twice_is_an_error():
    person = {"name": "a", "height_m": 1.7, "mass_kg": 70.0, "sex": "male"}
    with pytest.raises(ValueError, match="config key subjects: name 'a' is used more than once"):
        person_names([person, person])
    with pytest.raises(ConfigError, match="config key subjects.0.height_m"):
        validate_config({"subjects": [{**person, "height_m": 3.0}]})
