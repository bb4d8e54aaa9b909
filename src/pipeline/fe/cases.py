"""The FE cases a configuration asks for: per load protocol and φ_arm, which fall scenario's GRF loads it (§6.2)."""

from __future__ import annotations

import re

from pipeline.config import ConfigError
from pipeline.fall.scenarios import grid_scenario_name


def case_labels(fe: dict) -> list[str]:
    """The part of each case name after its load protocol, the same for every protocol: ``phi<φ>``
    (``protocol: paper``) or the fall scenario ``v<v0>_phi<φ>`` (``per_scenario``), in ``phi_arm_deg`` order.

    Examples
    --------
    >>> case_labels({"protocol": "paper", "phi_arm_deg": [0, 15]})
    ['phi0', 'phi15']
    """
    if fe["protocol"] == "paper":
        return [f"phi{phi:g}" for phi in fe["phi_arm_deg"]]
    return [grid_scenario_name(fe["scenario_v0_m_s"], phi) for phi in fe["phi_arm_deg"]]


def fe_case_scenarios(fe: dict) -> dict[str, tuple[str, float, str]]:
    """Case name → (fall scenario whose GRF loads it, φ_arm in degrees, load protocol).

    Parameters
    ----------
    fe : dict
        The validated ``fe`` block. With ``protocol: paper`` every angle is loaded by the GRF of
        ``paper_scenario`` (as §6.2 applies the Fig 6 history); with ``per_scenario`` each angle takes
        the GRF of its own fall scenario ``v{scenario_v0_m_s}_phi{φ}``. Each of ``load_protocols``
        (where the bone is held and loaded, :mod:`pipeline.fe.protocols`) gets every angle; the case
        is named ``<load protocol>_<label>`` (:func:`case_labels`).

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
        for phi, label in zip(fe["phi_arm_deg"], case_labels(fe), strict=True):
            scenario = fe["paper_scenario"] if fe["protocol"] == "paper" else label
            cases[f"{load_protocol}_{label}"] = (scenario, phi, load_protocol)
    return cases


def protocol_cases(cases: dict[str, tuple[str, float, str]], load_protocol: str) -> list[dict]:
    """The cases of one load protocol as :func:`pipeline.fe.case.run_protocol` takes them, in config order.

    Examples
    --------
    >>> protocol_cases({"a_phi0": ("v1_phi0", 0, "a"), "b_phi5": ("v1_phi0", 5, "b")}, "b")
    [{'name': 'b_phi5', 'scenario': 'v1_phi0', 'phi_arm_deg': 5}]
    """
    return [
        {"name": name, "scenario": scenario, "phi_arm_deg": phi}
        for name, (scenario, phi, protocol) in cases.items()
        if protocol == load_protocol
    ]


def grid_scenarios(fall: dict) -> list[dict]:
    """Every v0 × φ_arm scenario of the fall grid (the fracture-risk map's load cases), v0-major.

    Examples
    --------
    >>> grid_scenarios({"grid": {"v0_m_s": [1.0, 2.5], "phi_arm_deg": [0]}})[1]
    {'name': 'v2.5_phi0', 'v0_m_s': 2.5, 'phi_arm_deg': 0}
    """
    grid = fall["grid"]
    return [
        {"name": grid_scenario_name(v0, phi), "v0_m_s": v0, "phi_arm_deg": phi}
        for v0 in grid["v0_m_s"]
        for phi in grid["phi_arm_deg"]
    ]


def check_fe_scenarios(fe: dict, fall: dict, fall_scenarios: list[str]) -> None:
    """Every fall scenario the FE cases are loaded with must be one the fall block simulates.

    Run after the fall block's own checks (:func:`pipeline.fall.scenarios.scenario_names`), so that a fall
    block that is wrong in itself is reported as such first.

    Parameters
    ----------
    fe, fall : dict
        The validated ``fe`` and ``fall`` blocks.
    fall_scenarios : list of str
        The scenarios of ``fall`` (grid and custom).

    Raises
    ------
    ConfigError
        One line naming ``fe.paper_scenario`` (or ``fe.scenario_v0_m_s``) and the fall grid.

    Examples
    --------
    >>> fall = {"grid": {"v0_m_s": [1.0], "phi_arm_deg": [0]}, "custom_scenarios": {}}
    >>> check_fe_scenarios({"protocol": "paper", "paper_scenario": "v1.5_phi15"}, fall, ["v1_phi0"])
    Traceback (most recent call last):
    ...
    pipeline.config.ConfigError: config key fe.paper_scenario: fall scenario 'v1.5_phi15' is not configured: \
fall.grid has v0_m_s [1.0] and phi_arm_deg [0], fall.custom_scenarios []
    >>> check_fe_scenarios({"protocol": "paper", "paper_scenario": "v1.0_phi0"}, fall, ["v1_phi0"])
    Traceback (most recent call last):
    ...
    pipeline.config.ConfigError: config key fe.paper_scenario: fall scenario 'v1.0_phi0' is not configured: \
fall.grid has v0_m_s [1.0] and phi_arm_deg [0], fall.custom_scenarios [] (grid scenarios are spelled \
v{v0:g}_phi{phi:g}: did you mean 'v1_phi0'?)
    """
    if fe["protocol"] == "paper":
        key, wanted = "fe.paper_scenario", [fe["paper_scenario"]]
    else:
        key = "fe.scenario_v0_m_s"
        wanted = [grid_scenario_name(fe["scenario_v0_m_s"], phi) for phi in fe["phi_arm_deg"]]
    missing = [name for name in wanted if name not in set(fall_scenarios)]
    if missing:
        grid = fall["grid"]
        spelled = _grid_spelling(missing[0])
        hint = (
            f" (grid scenarios are spelled v{{v0:g}}_phi{{phi:g}}: did you mean {spelled!r}?)"
            if spelled in set(fall_scenarios)
            else ""
        )
        raise ConfigError(
            f"config key {key}: fall scenario {missing[0]!r} is not configured: fall.grid has v0_m_s "
            f"{list(grid['v0_m_s'])} and phi_arm_deg {list(grid['phi_arm_deg'])}, fall.custom_scenarios "
            f"{sorted(fall.get('custom_scenarios') or {})}{hint}"
        )


def _grid_spelling(name: str) -> str | None:
    """The grid's own name for a scenario written with other number formatting (``v2.0_phi20.0`` → ``v2_phi20``)."""
    match = re.fullmatch(r"v([0-9]*\.?[0-9]+)_phi([0-9]*\.?[0-9]+)", name)
    return grid_scenario_name(float(match[1]), float(match[2])) if match else None


#: Peak resident memory of one FE case against its 10-node tets (``benchmarks/bench_fe.py``, a case with its files,
#: the fifth pass's code): (16,423, 996 MB), (51,232, 2,821 MB) with CHOLMOD, (206,187, 4,158 MB) with the two-level
#: solver, which takes over above ``dynamics.DIRECT_MAX_FREE_DOFS`` free DOFs (≈ 65k tets at 4.6 DOFs per tet).
_DIRECT_PEAK_MB = (200.0, 0.051)  # MB + MB per tet through the two CHOLMOD points
_ITERATIVE_PEAK_MB = (1500.0, 0.0135)  # MB + MB per tet at the 206k point
_FREE_DOFS_PER_TET = 4.6
#: Margin of a job's memory request over the measured peak (other meshes, several load cases per job).
MEMORY_MARGIN = 1.5
#: Least request, MB: Python with numpy, scipy and scikit-fem and a small model (a 7.4k-tet physiological protocol
#: job peaked at 0.57 GB in the default run).
MIN_JOB_MEMORY_MB = 1000


def job_memory_mb(n_elements: int | None) -> int:
    """Memory to request (MB) for an FE job on a mesh of ``n_elements`` 10-node tets (4-node ones need less).

    The measured peak of one case (:data:`_DIRECT_PEAK_MB` up to the direct solver's limit, then
    :data:`_ITERATIVE_PEAK_MB`) times :data:`MEMORY_MARGIN`, at least :data:`MIN_JOB_MEMORY_MB`; 8000 MB when the
    count is not known before meshing.
    A cluster job asking for more than its node has is never scheduled, so the request follows the measurement
    rather than a bound (the earlier 1000 + 0.08 MB per element asked 17 GB at 206k tets, which peak at 4.2 GB).

    Examples
    --------
    >>> job_memory_mb(3000), job_memory_mb(15751), job_memory_mb(200000)
    (1000, 1505, 6300)
    """
    # here, not at the top: the Snakefile imports this module at every parse, and dynamics brings scipy and skfem
    from pipeline.fe.dynamics import DIRECT_MAX_FREE_DOFS

    if n_elements is None:
        return 8000
    direct = _FREE_DOFS_PER_TET * n_elements <= DIRECT_MAX_FREE_DOFS
    base, per_tet = _DIRECT_PEAK_MB if direct else _ITERATIVE_PEAK_MB
    return max(MIN_JOB_MEMORY_MB, int(round(MEMORY_MARGIN * (base + per_tet * n_elements))))
