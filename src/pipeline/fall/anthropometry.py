"""Body parameters of the broomstick model from height, mass and sex (de Leva 1996).

de Leva P. (1996) Adjustments to Zatsiorsky–Seluyanov's segment inertia
parameters. *J Biomech* 29(9):1223–1230, Table 4: for each segment its
endpoints, the mean longitudinal length of the reference subjects, the mass
in % of body mass, the centre-of-mass (CoM) position in % of the segment
length from the first (proximal or cranial) endpoint, and the radii of
gyration in % of the segment length about the sagittal (antero-posterior),
transverse (medio-lateral) and longitudinal axes. The reference subjects are
Zatsiorsky's: 100 men (1.741 m, 73.0 kg) and 15 women (1.735 m, 61.9 kg).

Mapping to the two bodies of §3.1 (docs/fall.md, "Subject from height, mass
and sex"):

- every segment is a point on the body's straight long axis, its length
  the reference length scaled by ``height / reference stature`` (the body is
  a scaled copy of the reference subject), its mass the % of body mass;
- body 1 stacks, from the ankle joint centre (AJC, the pivot): 2 shanks
  (KJC–AJC), 2 thighs (HJC–KJC), the trunk (MIDH–MIDS, whose upper endpoint
  is the mid-point of the shoulder joint centres, the arms' pivot) and the
  head with neck, placed by its VERT–CERV definition on the trunk's CERV–MIDH
  length; the feet do not rotate with the body in a trip about the ankles, so
  their mass is kept (whole-body mass is conserved) but lumped at the pivot,
  where it adds nothing to the moments about the ankle;
- body 2 is both arms (upper arm SJC–EJC, forearm EJC–WJC, hand WJC–MET3),
  straight, from the shoulder joint centre; the hand touches the ground with
  its heel, so l2 ends at the wrist joint centre;
- moments of inertia about the medio-lateral (transverse) axis, the axis of
  the sagittal-plane fall, by the parallel-axis theorem; I and r of eq. 3.8
  with the arms hanging along the body.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

SEXES = ("male", "female")


@dataclass(frozen=True)
class Segment:
    """One row of de Leva (1996) Table 4 for one sex.

    Attributes
    ----------
    endpoints : tuple of str
        First (origin of the CoM position) and second endpoint, de Leva's abbreviations.
    length_mm : float
        Mean longitudinal length of the reference subjects [mm].
    mass_pct : float
        Segment mass [% of body mass].
    com_pct : float
        CoM distance from the first endpoint [% of ``length_mm``].
    r_sagittal_pct, r_transverse_pct, r_longitudinal_pct : float
        Radii of gyration about the sagittal, transverse and longitudinal axes [% of ``length_mm``].
    """

    endpoints: tuple[str, str]
    length_mm: float
    mass_pct: float
    com_pct: float
    r_sagittal_pct: float
    r_transverse_pct: float
    r_longitudinal_pct: float


#: Reference subjects of Table 4: sex → (stature [m], body mass [kg]).
REFERENCE_SUBJECTS = {"male": (1.741, 73.0), "female": (1.735, 61.9)}


def _rows(values: dict) -> dict[str, dict[str, Segment]]:
    table = {sex: {} for sex in SEXES}
    for name, (endpoints, male, female) in values.items():
        table["male"][name] = Segment(endpoints, *male)
        table["female"][name] = Segment(endpoints, *female)
    return table


#: de Leva (1996) Table 4, sex → segment → :class:`Segment`. Values per sex: length [mm], mass [%],
#: CoM [%], r sagittal, transverse, longitudinal [%]. The first eleven rows are the table's main segment
#: definitions (they partition the body: one head, one trunk, two of each limb segment); the rows whose
#: names end in an endpoint are its alternative definitions of the same segments (same mass, other
#: endpoints), of which the model uses ``head_VERT_CERV``, ``trunk_MIDS_MIDH``, ``trunk_CERV_MIDH`` and
#: ``shank_KJC_AJC``. Endpoints: VERT vertex, MIDG mid-gonion, CERV cervicale (C7), SUPR suprasternale,
#: XYPH xiphoid, OMPH omphalion, MIDH / MIDS mid-points of the hip / shoulder joint centres, SJC / EJC /
#: WJC / HJC / KJC / AJC shoulder / elbow / wrist / hip / knee / ankle joint centres, MET3 third
#: metacarpale, LMAL lateral malleolus, HEEL, TTIP tip of the longest toe.
DE_LEVA_1996 = _rows(
    {
        "head": (("VERT", "MIDG"), (203.3, 6.94, 59.76, 36.2, 37.6, 31.2), (200.2, 6.68, 58.94, 33.0, 35.9, 31.8)),
        "trunk": (("SUPR", "MIDH"), (531.9, 43.46, 44.86, 37.2, 34.7, 19.1), (529.3, 42.57, 41.51, 35.7, 33.9, 17.1)),
        "upper_trunk": (
            ("SUPR", "XYPH"),
            (170.7, 15.96, 29.99, 71.6, 45.4, 65.9),
            (142.5, 15.45, 20.77, 74.6, 50.2, 71.8),
        ),
        "middle_trunk": (
            ("XYPH", "OMPH"),
            (215.5, 16.33, 45.02, 48.2, 38.3, 46.8),
            (205.3, 14.65, 45.12, 43.3, 35.4, 41.5),
        ),
        "lower_trunk": (
            ("OMPH", "MIDH"),
            (145.7, 11.17, 61.15, 61.5, 55.1, 58.7),
            (181.5, 12.47, 49.20, 43.3, 40.2, 44.4),
        ),
        "upper_arm": (("SJC", "EJC"), (281.7, 2.71, 57.72, 28.5, 26.9, 15.8), (275.1, 2.55, 57.54, 27.8, 26.0, 14.8)),
        "forearm": (("EJC", "WJC"), (268.9, 1.62, 45.74, 27.6, 26.5, 12.1), (264.3, 1.38, 45.59, 26.1, 25.7, 9.4)),
        "hand": (("WJC", "MET3"), (86.2, 0.61, 79.00, 62.8, 51.3, 40.1), (78.0, 0.56, 74.74, 53.1, 45.4, 33.5)),
        "thigh": (("HJC", "KJC"), (422.2, 14.16, 40.95, 32.9, 32.9, 14.9), (368.5, 14.78, 36.12, 36.9, 36.4, 16.2)),
        "shank": (("KJC", "LMAL"), (434.0, 4.33, 44.59, 25.5, 24.9, 10.3), (432.3, 4.81, 44.16, 27.1, 26.7, 9.3)),
        "foot": (("HEEL", "TTIP"), (258.1, 1.37, 44.15, 25.7, 24.5, 12.4), (228.3, 1.29, 40.14, 29.9, 27.9, 13.9)),
        "head_VERT_CERV": (
            ("VERT", "CERV"),
            (242.9, 6.94, 50.02, 30.3, 31.5, 26.1),
            (243.7, 6.68, 48.41, 27.1, 29.5, 26.1),
        ),
        "trunk_CERV_MIDH": (
            ("CERV", "MIDH"),
            (603.3, 43.46, 51.38, 32.8, 30.6, 16.9),
            (614.8, 42.57, 49.64, 30.7, 29.2, 14.7),
        ),
        "trunk_MIDS_MIDH": (
            ("MIDS", "MIDH"),
            (515.5, 43.46, 43.10, 38.4, 35.8, 19.7),
            (497.9, 42.57, 37.82, 37.9, 36.1, 18.2),
        ),
        "shank_KJC_AJC": (
            ("KJC", "AJC"),
            (440.3, 4.33, 43.95, 25.1, 24.6, 10.2),
            (438.6, 4.81, 43.52, 26.7, 26.3, 9.2),
        ),
    }
)

#: The main segments of Table 4 and how many of each a body has; their masses sum to 100 %.
WHOLE_BODY = {"head": 1, "trunk": 1, "upper_arm": 2, "forearm": 2, "hand": 2, "thigh": 2, "shank": 2, "foot": 2}
#: Sub-segments of the trunk; their masses sum to the trunk's.
TRUNK_PARTS = ("upper_trunk", "middle_trunk", "lower_trunk")


@dataclass(frozen=True)
class PointSegment:
    """A segment placed on a body's long axis (SI units).

    Attributes
    ----------
    name : str
    body : int
        1 (torso, legs, head) or 2 (arms).
    mass_kg : float
        Mass of all copies (e.g. both thighs).
    position_m : float
        CoM distance along the body's axis from its pivot: the ankle for body 1, the shoulder for body 2.
    radius_of_gyration_m : float
        About the segment's own CoM and the medio-lateral axis.
    """

    name: str
    body: int
    mass_kg: float
    position_m: float
    radius_of_gyration_m: float


def _check(height_m: float, mass_kg: float, sex: str) -> None:
    if sex not in SEXES:
        raise ValueError(f"sex must be one of {SEXES}, not {sex!r}")
    if not (height_m > 0.0 and mass_kg > 0.0 and math.isfinite(height_m) and math.isfinite(mass_kg)):
        raise ValueError(f"height_m and mass_kg must be finite and > 0 (got {height_m!r}, {mass_kg!r})")


def segment_masses_kg(mass_kg: float, sex: str) -> dict[str, float]:
    """Mass [kg] of one of each main segment of a body of ``mass_kg`` (Table 4 mass %).

    Examples
    --------
    >>> round(segment_masses_kg(73.0, "male")["trunk"], 2)
    31.73
    """
    return {name: DE_LEVA_1996[sex][name].mass_pct / 100.0 * mass_kg for name in WHOLE_BODY}


def segments(height_m: float, mass_kg: float, sex: str) -> list[PointSegment]:
    """The segments of the two bodies placed on their axes (see the module docstring for the layout).

    Parameters
    ----------
    height_m : float
        Stature [m]; every length is Table 4's reference length × ``height_m`` / reference stature.
    mass_kg : float
        Body mass [kg]; the segment masses are Table 4's % normalised by their sum (100.00 % for men,
        99.99 % for women), so that they add up to ``mass_kg``.
    sex : {"male", "female"}
    """
    _check(height_m, mass_kg, sex)
    table = DE_LEVA_1996[sex]
    scale = height_m / REFERENCE_SUBJECTS[sex][0]
    # the published % sum to 99.99 (female) by rounding: spread the rest so the bodies weigh mass_kg
    mass_kg = mass_kg * 100.0 / sum(count * table[name].mass_pct for name, count in WHOLE_BODY.items())

    def place(name, body, count, start_m, direction, row=None):
        row = row or table[name]
        length = row.length_mm * 1e-3 * scale
        return PointSegment(
            name,
            body,
            count * row.mass_pct / 100.0 * mass_kg,
            start_m + direction * row.com_pct / 100.0 * length,
            row.r_transverse_pct / 100.0 * length,
        )

    def length_m(name):
        return table[name].length_mm * 1e-3 * scale

    knee = length_m("shank_KJC_AJC")
    hip = knee + length_m("thigh")
    shoulder = hip + length_m("trunk_MIDS_MIDH")
    cervicale = hip + length_m("trunk_CERV_MIDH")
    vertex = cervicale + length_m("head_VERT_CERV")
    elbow = length_m("upper_arm")
    wrist = elbow + length_m("forearm")
    return [
        PointSegment("foot", 1, 2 * table["foot"].mass_pct / 100.0 * mass_kg, 0.0, 0.0),
        place("shank", 1, 2, knee, -1.0, table["shank_KJC_AJC"]),
        place("thigh", 1, 2, hip, -1.0),
        place("trunk", 1, 1, shoulder, -1.0, table["trunk_MIDS_MIDH"]),
        place("head", 1, 1, vertex, -1.0, table["head_VERT_CERV"]),
        place("upper_arm", 2, 2, 0.0, 1.0),
        place("forearm", 2, 2, elbow, 1.0),
        place("hand", 2, 2, wrist, 1.0),
    ]


def _lengths_m(height_m: float, sex: str) -> tuple[float, float]:
    table, scale = DE_LEVA_1996[sex], height_m / REFERENCE_SUBJECTS[sex][0] * 1e-3
    l1 = (table["shank_KJC_AJC"].length_mm + table["thigh"].length_mm + table["trunk_MIDS_MIDH"].length_mm) * scale
    l2 = (table["upper_arm"].length_mm + table["forearm"].length_mm) * scale
    return l1, l2


def _mass_centre(parts: list[PointSegment]) -> tuple[float, float, float]:
    """Mass [kg], CoM position [m] and moment of inertia about the CoM [kg m²] of ``parts``."""
    mass = sum(p.mass_kg for p in parts)
    centre = sum(p.mass_kg * p.position_m for p in parts) / mass
    inertia = sum(p.mass_kg * (p.radius_of_gyration_m**2 + (p.position_m - centre) ** 2) for p in parts)
    return mass, centre, inertia


def body_parameters(height_m: float, mass_kg: float, sex: str) -> dict[str, float]:
    """The model's body parameters (the ``fall.subject`` keys a1_m … I_kg_m2) of a person.

    Parameters
    ----------
    height_m : float
        Stature [m].
    mass_kg : float
        Body mass [kg].
    sex : {"male", "female"}

    Returns
    -------
    dict
        ``l1_m`` ankle → shoulder, ``l2_m`` shoulder → wrist, ``a1_m``, ``a2_m`` CoM of each body from its
        pivot, ``m1_kg``, ``m2_kg``, ``I1_kg_m2``, ``I2_kg_m2`` about each body's CoM, and (arms along the
        body) ``r_m`` whole-body CoM above the ankle and ``I_kg_m2`` about the ankle.

    Examples
    --------
    >>> p = body_parameters(1.741, 73.0, "male")
    >>> round(p["m1_kg"] + p["m2_kg"], 6), round(p["l1_m"], 4), round(p["l2_m"], 4)
    (73.0, 1.378, 0.5506)
    """
    parts = segments(height_m, mass_kg, sex)
    m1, a1, I1 = _mass_centre([p for p in parts if p.body == 1])
    m2, a2, I2 = _mass_centre([p for p in parts if p.body == 2])
    l1, l2 = _lengths_m(height_m, sex)
    arms_along_body_m = l1 - a2
    return {
        "a1_m": a1,
        "a2_m": a2,
        "l1_m": l1,
        "l2_m": l2,
        "r_m": (m1 * a1 + m2 * arms_along_body_m) / (m1 + m2),
        "m1_kg": m1,
        "m2_kg": m2,
        "I1_kg_m2": I1,
        "I2_kg_m2": I2,
        "I_kg_m2": I1 + m1 * a1**2 + I2 + m2 * arms_along_body_m**2,
    }


def height_for_shoulder_m(l1_m: float, sex: str) -> float:
    """The stature [m] whose de Leva ankle-to-shoulder length is ``l1_m`` (inverse of the length scaling).

    Examples
    --------
    >>> round(height_for_shoulder_m(1.4, "male"), 4)
    1.7688
    """
    return l1_m / _lengths_m(1.0, sex)[0]
