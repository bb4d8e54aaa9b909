"""The FE cases a configuration asks for: which fall scenario's GRF loads each, at which φ_arm (§6.2)."""

from __future__ import annotations

from pipeline.fall.scenarios import grid_scenario_name


def fe_case_scenarios(fe: dict) -> dict[str, tuple[str, float]]:
    """Case name → (fall scenario whose GRF loads it, φ_arm in degrees).

    Parameters
    ----------
    fe : dict
        The validated ``fe`` block. With ``protocol: paper`` every angle is loaded by the GRF of
        ``paper_scenario`` (as §6.2 applies the Fig 6 history); with ``per_scenario`` each angle takes
        the GRF of its own fall scenario ``v{scenario_v0_m_s}_phi{φ}``.

    Examples
    --------
    >>> fe_case_scenarios({"protocol": "paper", "phi_arm_deg": [0, 15], "paper_scenario": "v1.5_phi15"})
    {'phi0': ('v1.5_phi15', 0), 'phi15': ('v1.5_phi15', 15)}
    >>> fe_case_scenarios({"protocol": "per_scenario", "phi_arm_deg": [30], "scenario_v0_m_s": 2.0})
    {'v2_phi30': ('v2_phi30', 30)}
    """
    cases = {}
    for phi in fe["phi_arm_deg"]:
        if fe["protocol"] == "paper":
            cases[f"phi{phi:g}"] = (fe["paper_scenario"], phi)
        else:
            scenario = grid_scenario_name(fe["scenario_v0_m_s"], phi)
            cases[scenario] = (scenario, phi)
    return cases
