"""Fall scenarios of §5 (Tables 1 and 2) from the ``fall`` config block, and the stage's file names.

A scenario is one fall: walking speed v0 (→ θ̇1(0), eq. 3.8), arm angle at
impact φ_arm (→ θ2max, Table 1) and the arm-swing timing T, λ of eq. 4.1
(Table 2 in mode ``table``, or found at run time so that the hand lands at
t = T in mode ``self_consistent``). Custom scenarios may instead set θ1(0),
θ̇1(0), a constant θ2 and their own T, λ.

Deliberately light (no numerics imported): the workflow reads scenario names
from here while it parses, before any job runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pipeline.config import SCHEMA_PATH, ConfigError, load_schema, validate_config
from pipeline.fall.anthropometry import body_parameters

GRF_COLUMNS = ["t_s", "theta1_deg", "theta2_deg", "hand_y_m", "hand_vy_m_s", "grf_total_N", "grf_per_hand_N"]
PEAK_COLUMNS = [
    "scenario",
    "v0_m_s",
    "phi_arm_deg",
    "theta2max_deg",
    "T_s",
    "lambda_1_s",
    "t_contact_s",
    "t_peak_s",
    "grf_peak_per_hand_N",
]
SUMMARY_COLUMNS = [*PEAK_COLUMNS, "exceeds_fracture_threshold"]
#: Figures drawn by :mod:`pipeline.fall.figures` into ``results/fall/figures/``.
FIGURE_FILES = {
    "fig6": "fig6_grf_history.png",
    "fig7": "fig7_stick_figure.png",
    "fig8": "fig8_phi_arm.png",
    "fig9": "fig9_walking_speed.png",
    "fig10": "fig10_peak_vs_v0.png",
}

FALL_SCHEMA_PATH = SCHEMA_PATH.parent / "schemas" / "fall.schema.yaml"


def fall_config(block: dict | None = None) -> dict:
    """The ``fall`` block ``block`` validated on its own, with defaults filled in.

    For scripts, notebooks and benchmarks that use the fall model without the
    rest of the workflow configuration.

    Raises
    ------
    ConfigError
        ``config key fall.<key>: ...``.
    """
    try:
        return validate_config(block or {}, schema_path=FALL_SCHEMA_PATH)
    except ConfigError as err:
        raise ConfigError(str(err).replace("config key ", "config key fall.", 1)) from None


#: Keys of ``fall.subject`` that de Leva (1996) derives from height_m, mass_kg and sex.
ANTHROPOMETRIC_KEYS = ("a1_m", "a2_m", "l1_m", "l2_m", "r_m", "m1_kg", "m2_kg", "I1_kg_m2", "I2_kg_m2", "I_kg_m2")
PERSON_KEYS = ("height_m", "mass_kg", "sex")


def subject_parameters(subject: dict) -> dict:
    """The body parameters of a validated ``fall.subject`` block (the keys of :class:`pipeline.fall.model.Subject`).

    The block as it is, or, when it describes a person (``height_m``, ``mass_kg``,
    ``sex``), a1_m … I_kg_m2 from :func:`pipeline.fall.anthropometry.body_parameters`
    with the block's ``theta20_deg`` and ``g_m_s2``.

    Raises
    ------
    ConfigError
        A person's block also sets one of the ten derived keys to a value other
        than its default (``config key fall.subject.<key>: ...``).
    """
    if "height_m" not in subject:
        return dict(subject)
    defaults = load_schema(FALL_SCHEMA_PATH)["properties"]["subject"]["properties"]
    for key in ANTHROPOMETRIC_KEYS:
        if subject[key] != defaults[key]["default"]:
            raise ConfigError(
                f"config key fall.subject.{key}: {subject[key]!r} cannot be combined with height_m, mass_kg and sex "
                "(de Leva 1996 derives it); remove one or the other"
            )
    rest = {key: value for key, value in subject.items() if key not in PERSON_KEYS + ANTHROPOMETRIC_KEYS}
    return {**rest, **body_parameters(subject["height_m"], subject["mass_kg"], subject["sex"])}


def person_names(subjects: list[dict]) -> list[str]:
    """Names of the validated top-level ``subjects`` list, in order.

    Raises
    ------
    ValueError
        A name is used twice (``config key subjects: ...``).
    """
    names = [person["name"] for person in subjects]
    twice = sorted({name for name in names if names.count(name) > 1})
    if twice:
        raise ValueError(f"config key subjects: name {twice[0]!r} is used more than once")
    return names


def person_fall_block(fall: dict, person: dict) -> dict:
    """The validated ``fall`` block with ``fall.subject`` replaced by one entry of ``subjects``.

    θ20 and g stay those of ``fall.subject``; the body is de Leva's for the person's height, mass and sex.

    Examples
    --------
    >>> block = person_fall_block(fall_config(), {"name": "a", "height_m": 1.6, "mass_kg": 55.0, "sex": "female"})
    >>> sorted(k for k in block["subject"] if k in PERSON_KEYS), round(subject_parameters(block["subject"])["l1_m"], 3)
    (['height_m', 'mass_kg', 'sex'], 1.203)
    """
    subject = {key: fall["subject"][key] for key in ("theta20_deg", "g_m_s2")}
    subject.update({key: person[key] for key in PERSON_KEYS})
    return fall_config({**fall, "subject": subject})


def theta2max_deg(phi_arm_deg: float, l1_m: float, l2_m: float) -> float:
    """Arm angle θ2max that puts the hand on the ground with the arm at φ_arm to the vertical (Table 1).

    At contact y = l1 sin θ1 − l2 sin α = 0 and the arm's angle to the
    vertical is φ = θ1 + θ2 − 90°, so sin α = cos φ, θ1 = asin(l2 cos φ / l1)
    and θ2max = 90° + φ − θ1.

    Examples
    --------
    >>> round(theta2max_deg(15.0, 1.4, 0.53), 2)
    83.55
    """
    theta1_contact = math.asin(l2_m * math.cos(math.radians(phi_arm_deg)) / l1_m)
    return 90.0 + phi_arm_deg - math.degrees(theta1_contact)


def grid_scenario_name(v0_m_s: float, phi_arm_deg: float) -> str:
    """``v{v0:g}_phi{phi:g}`` (docs/architecture.md)."""
    return f"v{v0_m_s:g}_phi{phi_arm_deg:g}"


@dataclass(frozen=True)
class Scenario:
    """One fall to simulate; ``T_s``/``lambda_1_s`` are None until found (mode ``self_consistent``)."""

    name: str
    v0_m_s: float
    phi_arm_deg: float | None
    theta2max_deg: float
    theta1_0_deg: float
    theta1_dot_0_rad_s: float | None  # None: from v0 by eq. 3.8
    T_s: float | None
    lambda_1_s: float | None
    constant_theta2: bool = False


def table2_timing(v0_m_s: float, table2: list[dict], scenario: str) -> tuple[float, float]:
    """T [s] and λ [1/s] of the Table-2 row for ``v0_m_s``; ValueError naming the scenario otherwise."""
    for row in table2:
        if math.isclose(row["v0_m_s"], v0_m_s, rel_tol=0.0, abs_tol=1e-9):
            return float(row["T_s"]), float(row["lambda_1_s"])
    known = ", ".join(f"{row['v0_m_s']:g}" for row in table2)
    raise ValueError(
        f"config key fall.mode: scenario {scenario} has v0_m_s = {v0_m_s:g}, which is not in "
        f"fall.table2 (v0 = {known} m/s); use mode self_consistent or give the scenario T_s and lambda_1_s"
    )


def scenarios_from_config(fall: dict) -> list[Scenario]:
    """All scenarios of a validated ``fall`` config block: the grid, then the custom ones by name.

    Raises
    ------
    ValueError
        A custom scenario's name collides with a grid scenario, it sets both or
        neither of ``phi_arm_deg``/``theta2_const_deg``, only one of
        ``T_s``/``lambda_1_s``, or (mode ``table``) a v0 is not in ``fall.table2``.
    """
    body = subject_parameters(fall["subject"])
    l1_m, l2_m = body["l1_m"], body["l2_m"]
    table_mode = fall["mode"] == "table"

    def swing(name, v0, phi, theta1_0_deg, theta1_dot, timing):
        theta2max = theta2max_deg(phi, l1_m, l2_m)
        if timing is None and table_mode:
            timing = table2_timing(v0, fall["table2"], name)
        T, lam = timing if timing is not None else (None, None)
        return Scenario(name, v0, phi, theta2max, theta1_0_deg, theta1_dot, T, lam)

    scenarios = []
    for v0 in fall["grid"]["v0_m_s"]:
        for phi in fall["grid"]["phi_arm_deg"]:
            scenarios.append(swing(grid_scenario_name(v0, phi), float(v0), float(phi), 90.0, None, None))
    grid_names = {s.name for s in scenarios}
    for name in sorted(fall["custom_scenarios"]):
        spec = fall["custom_scenarios"][name]
        key = f"config key fall.custom_scenarios.{name}"
        if name in grid_names:
            raise ValueError(f"{key}: the name is already used by a grid scenario")
        if (spec["phi_arm_deg"] is None) == (spec["theta2_const_deg"] is None):
            raise ValueError(f"{key}: give exactly one of phi_arm_deg, theta2_const_deg")
        if (spec["T_s"] is None) != (spec["lambda_1_s"] is None):
            raise ValueError(f"{key}: give both T_s and lambda_1_s, or neither")
        v0 = float(spec["v0_m_s"])
        theta1_dot = None if spec["theta1_dot_0_rad_s"] is None else float(spec["theta1_dot_0_rad_s"])
        if spec["theta2_const_deg"] is not None:
            theta2 = float(spec["theta2_const_deg"])
            scenarios.append(
                Scenario(
                    name, v0, None, theta2, float(spec["theta1_0_deg"]), theta1_dot, None, None, constant_theta2=True
                )
            )
            continue
        timing = None if spec["T_s"] is None else (float(spec["T_s"]), float(spec["lambda_1_s"]))
        scenarios.append(swing(name, v0, float(spec["phi_arm_deg"]), float(spec["theta1_0_deg"]), theta1_dot, timing))
    return scenarios


def scenario_names(fall: dict) -> list[str]:
    """Names of all scenarios of a ``fall`` config block (checks it, see :func:`scenarios_from_config`)."""
    return [s.name for s in scenarios_from_config(fall)]
