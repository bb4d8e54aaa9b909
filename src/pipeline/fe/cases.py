"""The FE cases a configuration asks for: per load protocol and φ_arm, which fall scenario's GRF loads it (§6.2)."""

from __future__ import annotations

from pipeline.fall.scenarios import grid_scenario_name


def fe_case_scenarios(fe: dict) -> dict[str, tuple[str, float, str]]:
    """Case name → (fall scenario whose GRF loads it, φ_arm in degrees, load protocol).

    Parameters
    ----------
    fe : dict
        The validated ``fe`` block. With ``protocol: paper`` every angle is loaded by the GRF of
        ``paper_scenario`` (as §6.2 applies the Fig 6 history); with ``per_scenario`` each angle takes
        the GRF of its own fall scenario ``v{scenario_v0_m_s}_phi{φ}``. Each of ``load_protocols``
        (where the bone is held and loaded, :mod:`pipeline.fe.protocols`) gets every angle; the case
        is named ``<load protocol>_phi<φ>`` (``paper``) or ``<load protocol>_<scenario>``.

    Examples
    --------
    >>> fe = {"protocol": "paper", "phi_arm_deg": [0, 15], "paper_scenario": "v1.5_phi15"}
    >>> fe_case_scenarios({**fe, "load_protocols": ["radial_neck"]})
    {'radial_neck_phi0': ('v1.5_phi15', 0, 'radial_neck'), 'radial_neck_phi15': ('v1.5_phi15', 15, 'radial_neck')}
    >>> fe = {"protocol": "per_scenario", "phi_arm_deg": [30], "scenario_v0_m_s": 2.0}
    >>> fe_case_scenarios({**fe, "load_protocols": ["physiological"]})
    {'physiological_v2_phi30': ('v2_phi30', 30, 'physiological')}
    """
    cases = {}
    for load_protocol in fe["load_protocols"]:
        for phi in fe["phi_arm_deg"]:
            if fe["protocol"] == "paper":
                cases[f"{load_protocol}_phi{phi:g}"] = (fe["paper_scenario"], phi, load_protocol)
            else:
                scenario = grid_scenario_name(fe["scenario_v0_m_s"], phi)
                cases[f"{load_protocol}_{scenario}"] = (scenario, phi, load_protocol)
    return cases


def cases_of(cases: dict[str, tuple[str, float, str]], load_protocol: str) -> list[str]:
    """Names of the cases of one load protocol, in configuration order.

    Examples
    --------
    >>> cases_of({"a_phi0": ("s", 0, "a"), "b_phi0": ("s", 0, "b")}, "b")
    ['b_phi0']
    """
    return [name for name, (_, _, protocol) in cases.items() if protocol == load_protocol]
