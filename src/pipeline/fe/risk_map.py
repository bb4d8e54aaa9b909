"""Fracture-risk map: the strain criterion over the whole fall grid, each scenario loaded by its own GRF.

Every (v0, φ_arm) scenario of the fall stage is a load case of the solved
model of each load protocol (:mod:`pipeline.fe.superposition`): its GRF
history, tilted by its own φ_arm. Per case the map needs only maxima over
time — the robust ε_eq and σ_vM, the volume quantile of ε_eq behind the strain
factor of risk, the largest displacement — not the fields at every step.

Each of them is a statistic T of a field that is a seminorm of the response
coefficients c_k at step k (ε_eq and |u| are norms of linear functions of
u = V c_k), so with a_j the field of the response vector j alone the field is
at most Σ_j |c_jk| a_j element by element. A volume-weighted quantile and a
maximum are monotone, positively homogeneous and shift with a constant, so

    T(field(c_k)) ≤ Σ_j |c_jk| β_j,   β_0 = T(a_0),  β_j = max a_j (j ≥ 1),

a bound of (1 + n_modes) multiplications per step. The worst-volume mean is
not monotone (a larger value elsewhere can enlarge the averaged set), but it
never exceeds the maximum, so for it β_0 = max a_0. :func:`peak_over_time`
evaluates exactly only the steps whose bound can beat the best value found so
far, in decreasing order of the bound: the result is the exact maximum over
all steps (tests compare it with the step-by-step evaluation), at the cost of
a few steps, because the quasi-static vector 0 dominates a fall's response.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd

from pipeline.fe import boundary, loads, statistics, superposition
from pipeline.fe.case import critical_strain, strain_criterion, validity
from pipeline.fe.model import read_axes
from pipeline.fe.strain_stress import equivalent_strain
from pipeline.io import save_figure, write_csv

log = logging.getLogger(__name__)

#: relative slack on the bound: steps whose bound is within rounding of the best are still evaluated
BOUND_SLACK = 1e-9
#: time steps evaluated together (one matrix product per block)
STEPS_PER_BLOCK = 8


def peak_over_time(
    field_at: Callable[[np.ndarray], np.ndarray],
    statistic: Callable[[np.ndarray], float],
    upper_bound: np.ndarray,
    steps_per_block: int = STEPS_PER_BLOCK,
) -> tuple[float, int, int]:
    """``max_k statistic(field_at([k])[:, 0])`` evaluating only the steps whose bound can reach the maximum.

    Parameters
    ----------
    field_at : callable
        Steps (int array, length b) → the field at those steps, shape (n_items, b).
    statistic : callable
        Field (n_items,) → float.
    upper_bound : ndarray, shape (n_steps,)
        ``upper_bound[k] ≥ statistic(field at k)`` for every step.

    Returns
    -------
    value : float
        The maximum over all steps.
    step : int
        The first step where it is reached.
    n_evaluated : int
        Steps evaluated exactly.

    Examples
    --------
    >>> fields = np.array([[1.0, 4.0, 2.0, 3.0]])
    >>> bound = np.array([1.5, 4.0, 9.0, 3.0])
    >>> peak_over_time(lambda k: fields[:, k], lambda f: float(f.max()), bound, steps_per_block=1)
    (4.0, 1, 2)
    """
    order = np.argsort(-upper_bound, kind="stable")
    best, best_step, evaluated = -np.inf, -1, 0
    for start in range(0, order.size, steps_per_block):
        steps = order[start : start + steps_per_block]
        steps = steps[upper_bound[steps] * (1.0 + BOUND_SLACK) >= best]
        if steps.size == 0:
            break
        block = field_at(steps)
        evaluated += steps.size
        for column, step in enumerate(steps):
            value = statistic(block[:, column])
            if value > best or (value == best and step < best_step):
                best, best_step = value, int(step)
    return float(best), best_step, evaluated


def _bound(coeffs: np.ndarray, vector_fields: np.ndarray, beta_0: float) -> np.ndarray:
    """Σ_j |c_jk| β_j with β_j = max a_j for j ≥ 1: ``vector_fields`` (n_items, n_vectors) are the a_j."""
    beta = np.concatenate([[beta_0], vector_fields[:, 1:].max(axis=0)])
    return np.abs(coeffs).T @ beta


@dataclass(frozen=True)
class ModeFields:
    """ε_eq of each mode alone (n_elements, n_modes) and |u| of each mode alone (n_nodes, n_modes)."""

    equiv_strain: np.ndarray
    displacement_mm: np.ndarray


def mode_fields(solved: superposition.SolvedModel) -> ModeFields:
    """The fields of the modes alone, the same for every load case of ``solved`` (bounds of :func:`case_peaks`)."""
    n_elements, n_modes = solved.E_MPa.size, solved.frequencies_Hz.size
    strains = solved.strain_of_vectors[:, 3:].reshape(n_elements, 6, n_modes)
    displacements = solved.displacement_of_vectors[:, 3:].reshape(-1, 3, n_modes)
    return ModeFields(
        equivalent_strain(np.moveaxis(strains, 1, -1), solved.nu), np.sqrt((displacements**2).sum(axis=1))
    )


def case_peaks(
    solved: superposition.SolvedModel,
    direction: np.ndarray,
    history: loads.LoadHistory,
    settings: dict,
    modes: ModeFields | None = None,
) -> dict:
    """Maxima over time of one load case of a solved model, as :func:`pipeline.fe.case.evaluate` defines them.

    Parameters
    ----------
    direction : ndarray, shape (3,)
        Unit GRF direction.
    history : LoadHistory
        The GRF magnitude on the FE time grid.
    settings : dict
        The ``fe`` config block (``rayleigh``, ``robust``, ``fracture``, ``validity``).
    modes : ModeFields, optional
        :func:`mode_fields` of ``solved`` (computed here without it).

    Returns
    -------
    dict
        ``robust_equiv_strain``, ``robust_von_mises_MPa`` (None with no eligible element), ``max_equiv_strain``,
        ``strain_factor_of_risk``, ``failure_load_N``, ``max_displacement_mm``, ``linear``,
        ``steps_evaluated`` (time steps whose fields were evaluated) and ``n_steps``.
    """
    modes = modes if modes is not None else mode_fields(solved)
    rayleigh = settings["rayleigh"]
    direction = np.asarray(direction, dtype=float)
    coeffs = superposition.coefficients(
        solved.unit, direction, history.force_N, history.t_s, rayleigh["alpha_per_s"], rayleigh["beta_s"]
    )
    # coefficients of all saved vectors (x, y, z unit responses, then the modes): no per-case basis is formed
    full = np.vstack([np.outer(direction, coeffs[0]), coeffs[1:]])
    n_elements = solved.E_MPa.size
    strain_cache: dict[int, np.ndarray] = {}

    def equiv_strain_at(steps):
        missing = np.array([k for k in steps if k not in strain_cache], dtype=int)
        if missing.size:
            block = (solved.strain_of_vectors @ full[:, missing]).reshape(n_elements, 6, missing.size)
            for k, column in zip(missing, equivalent_strain(np.moveaxis(block, 1, -1), solved.nu).T, strict=True):
                strain_cache[int(k)] = column
        return np.column_stack([strain_cache[int(k)] for k in steps])

    static_strain = (solved.strain_of_vectors[:, :3] @ direction).reshape(n_elements, 6)
    vector_eq = np.column_stack([equivalent_strain(static_strain, solved.nu), modes.equiv_strain])
    volumes, eligible = solved.volumes_mm3, solved.eligible
    fracture = settings["fracture"]

    def quantile(values):
        return critical_strain(values, volumes, fracture)

    def robust(values):
        return statistics.robust_max(values, volumes, eligible, settings["robust"])

    def robust_beta_0(field):
        monotone = settings["robust"]["statistic"] == "percentile"
        return robust(field) if monotone else float(field.max())

    def maximum(values):
        return float(values.max())

    peaks = {}

    def peak(name, field_at, statistic, vector_fields, beta_0):
        peaks[name] = peak_over_time(field_at, statistic, _bound(coeffs, vector_fields, beta_0))[0]

    peak("max_equiv_strain", equiv_strain_at, maximum, vector_eq, maximum(vector_eq[:, 0]))
    peak("quantile_equiv_strain", equiv_strain_at, quantile, vector_eq, quantile(vector_eq[:, 0]))
    if eligible.any():
        # robust_max looks at the eligible elements only: so must the bound's maxima
        eligible_eq = np.where(eligible[:, None], vector_eq, 0.0)
        peak("robust_equiv_strain", equiv_strain_at, robust, eligible_eq, robust_beta_0(eligible_eq[:, 0]))
        E = solved.E_MPa[:, None]
        peak(
            "robust_von_mises_MPa",
            lambda steps: E * equiv_strain_at(steps),
            robust,
            E * eligible_eq,
            robust_beta_0(E[:, 0] * eligible_eq[:, 0]),
        )
    else:
        peaks["robust_equiv_strain"] = peaks["robust_von_mises_MPa"] = None
    strain_steps = len(strain_cache)

    def displacement_at(steps):
        block = (solved.displacement_of_vectors @ full[:, steps]).reshape(-1, 3, steps.size)
        return np.sqrt((block**2).sum(axis=1))

    static_u = np.linalg.norm((solved.displacement_of_vectors[:, :3] @ direction).reshape(-1, 3), axis=1)
    vector_u = np.column_stack([static_u, modes.displacement_mm])
    peak("max_displacement_mm", displacement_at, maximum, vector_u, maximum(static_u))
    strain_checked = (
        peaks["robust_equiv_strain"] if peaks["robust_equiv_strain"] is not None else peaks["max_equiv_strain"]
    )
    quantile_max = peaks.pop("quantile_equiv_strain")
    return {
        **peaks,
        **strain_criterion(quantile_max, history.peak_N, fracture),
        "linear": validity(
            peaks["max_displacement_mm"], solved.modelled_length_mm, strain_checked, settings["validity"]
        )["linear"],
        "steps_evaluated": strain_steps,
        "n_steps": int(history.t_s.size),
    }


def risk_map(
    solved: dict[str, superposition.SolvedModel],
    scenarios: list[dict],
    axes: dict,
    settings: dict,
    threshold_N: float,
) -> pd.DataFrame:
    """Strain factor of risk and robust ε_eq of every (load protocol, scenario).

    Parameters
    ----------
    solved : dict
        Load protocol → its solved model.
    scenarios : list of dict
        ``name``, ``v0_m_s``, ``phi_arm_deg`` and the GRF ``t_s``, ``force_N`` (from contact) of each scenario.
    axes : dict
        Bone frame (``bone_axes.json``): the GRF of a scenario is tilted by its φ_arm toward ``load_plane``.
    settings : dict
        The ``fe`` config block.
    threshold_N : float
        The force criterion's per-hand threshold (``fall.fracture_threshold_per_hand_N``).

    Returns
    -------
    pandas.DataFrame
        One row per protocol and scenario (protocol-major, scenarios in the given order).
    """
    rows = []
    for protocol, model in solved.items():
        modes = mode_fields(model)
        for scenario in scenarios:
            history = loads.load_history(
                scenario["t_s"], scenario["force_N"], settings["dt_s"], settings["end_fraction_of_peak"]
            )
            direction = boundary.load_direction(axes, scenario["phi_arm_deg"], settings["load_plane"])
            peaks = case_peaks(model, direction, history, settings, modes)
            rows.append(
                {
                    "load_protocol": protocol,
                    "scenario": scenario["name"],
                    "v0_m_s": float(scenario["v0_m_s"]),
                    "phi_arm_deg": float(scenario["phi_arm_deg"]),
                    "peak_grf_N": history.peak_N,
                    "force_criterion_fracture": bool(history.peak_N > threshold_N),
                    "strain_factor_of_risk": peaks["strain_factor_of_risk"],
                    "strain_criterion_fracture": bool(peaks["strain_factor_of_risk"] >= 1.0),
                    "failure_load_N": peaks["failure_load_N"],
                    "robust_equiv_strain": peaks["robust_equiv_strain"],
                    "robust_von_mises_MPa": peaks["robust_von_mises_MPa"],
                    "max_equiv_strain": peaks["max_equiv_strain"],
                    "max_displacement_mm": peaks["max_displacement_mm"],
                    "linear": peaks["linear"],
                    "steps_evaluated": peaks["steps_evaluated"],
                    "n_steps": peaks["n_steps"],
                }
            )
    return pd.DataFrame(rows)


def risk_figure(table: pd.DataFrame, png: str, threshold_N: float) -> None:
    """Heat map of the strain factor of risk over v0 × φ_arm, one panel per load protocol.

    Each cell is annotated with its factor of risk; a black frame marks the scenarios whose peak GRF exceeds
    the force criterion's threshold, a ``*`` those beyond the linear-elastic range (extrapolated verdicts).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import TwoSlopeNorm

    protocols = list(dict.fromkeys(table["load_protocol"]))
    fig, axes = plt.subplots(
        1, len(protocols), figsize=(4.2 * len(protocols) + 1.2, 4.2), squeeze=False, layout="constrained"
    )
    # factors of risk span 0.5–20: colour by their logarithm, white at 1 (the criterion)
    log_risk = np.log10(table["strain_factor_of_risk"].to_numpy())
    norm = TwoSlopeNorm(vcenter=0.0, vmin=min(float(log_risk.min()), -0.01), vmax=max(float(log_risk.max()), 0.01))
    for ax, protocol in zip(axes[0], protocols, strict=True):
        part = table[table["load_protocol"] == protocol]
        grid = part.pivot(index="v0_m_s", columns="phi_arm_deg", values="strain_factor_of_risk")
        image = ax.imshow(np.log10(grid.to_numpy()), origin="lower", cmap="RdYlBu_r", norm=norm, aspect="auto")
        ax.set_xticks(range(grid.shape[1]), [f"{phi:g}" for phi in grid.columns])
        ax.set_yticks(range(grid.shape[0]), [f"{v0:g}" for v0 in grid.index])
        ax.set_xlabel("φ_arm (deg)")
        ax.set_ylabel("v0 (m/s)")
        ax.set_title(protocol)
        for row in part.itertuples():
            i, j = grid.index.get_loc(row.v0_m_s), grid.columns.get_loc(row.phi_arm_deg)
            label = f"{row.strain_factor_of_risk:.2g}" + ("" if row.linear else "*")
            ax.text(j, i, label, ha="center", va="center", fontsize=7)
            if row.force_criterion_fracture:
                ax.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, edgecolor="black", linewidth=1.5))
    bar = fig.colorbar(image, ax=axes[0].tolist(), label="strain factor of risk (≥ 1: strain criterion met)")
    ticks = [t for t in (0.2, 0.5, 1, 2, 5, 10, 20, 50) if norm.vmin <= np.log10(t) <= norm.vmax]
    bar.set_ticks(np.log10(ticks), labels=[f"{t:g}" for t in ticks])
    fig.suptitle(
        f"Fracture risk over the fall grid (framed: peak GRF > {threshold_N:g} N per hand; *: beyond the linear range)",
        fontsize=9,
    )
    save_figure(fig, png)


def run_risk_map(
    solved_npzs: list[str],
    load_protocols: list[str],
    bone_axes_json: str,
    scenarios: list[dict],
    grf_csvs: list[str],
    settings: dict,
    threshold_N: float,
    csv: str,
    figure_png: str,
) -> pd.DataFrame:
    """The fracture-risk map from files to files: ``csv`` (one row per protocol and scenario) and its heat map.

    Parameters
    ----------
    solved_npzs : list of str
        The solved model of each of ``load_protocols`` (:func:`pipeline.fe.superposition.save`).
    scenarios : list of dict
        ``name``, ``v0_m_s``, ``phi_arm_deg`` of each grid scenario; ``grf_csvs`` holds their GRFs in order.
    """
    started = time.perf_counter()
    solved = {p: superposition.load(path) for p, path in zip(load_protocols, solved_npzs, strict=True)}
    with_grf = []
    for scenario, path in zip(scenarios, grf_csvs, strict=True):
        t_s, force_N = loads.read_grf(path)
        with_grf.append({**scenario, "t_s": t_s, "force_N": force_N})
    table = risk_map(solved, with_grf, read_axes(bone_axes_json), settings, threshold_N)
    log.info(
        "%d load cases (%d protocols x %d scenarios) in %.1f s; fields evaluated at no more than %d of %d time steps",
        len(table),
        len(solved),
        len(scenarios),
        time.perf_counter() - started,
        table["steps_evaluated"].max(),
        table["n_steps"].max(),
    )
    write_csv(csv, table.drop(columns=["steps_evaluated", "n_steps"]))
    risk_figure(table, figure_png, threshold_N)
    return table
