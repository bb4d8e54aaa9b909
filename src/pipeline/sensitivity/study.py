"""The sensitivity study from files to files: what ``workflow/rules/sensitivity.smk`` runs.

1. :func:`run_fall_study` (once): the Saltelli design and an independent Monte Carlo sample of the seven
   inputs, the peak GRF per hand of every row, and its Sobol' indices.
2. :func:`run_fe_study` (per dataset): the strain factor of risk of the same rows on the dataset's radius under
   each load protocol of ``fe.load_protocols``, its Sobol' indices, the probability that it reaches 1 (the
   strain criterion), the share of falls within the linear range, and the bar chart.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.fall.model import Solver
from pipeline.fall.scenarios import subject_parameters
from pipeline.fe import model as fe_model
from pipeline.io import save_figure, write_csv, write_json
from pipeline.sensitivity import fall_response, fe_response, figures, sobol

LOG = logging.getLogger(__name__)

#: The study's inputs in design-column order (config keys of ``sensitivity.inputs``).
INPUTS = (*fall_response.FALL_INPUTS, "modulus_scale")
GRF_OUTPUT = "grf_peak_per_hand_N"
SFR_OUTPUT = "strain_factor_of_risk"


def input_problem(settings: dict) -> dict:
    """SALib problem of the ``sensitivity.inputs`` ranges, in :data:`INPUTS` order."""
    return sobol.problem({name: tuple(settings["inputs"][name]) for name in INPUTS})


def prefix_sizes(base_samples: int) -> list[int]:
    """N/4, N/2 and N (those ≥ 16): the doubling steps reported for convergence."""
    return [n for n in (base_samples // 4, base_samples // 2, base_samples) if n >= 16]


def fall_settings(fall: dict, settings: dict) -> fall_response.FallSettings:
    """:class:`~pipeline.sensitivity.fall_response.FallSettings` from the ``fall`` and ``sensitivity`` blocks."""
    body = subject_parameters(fall["subject"])
    return fall_response.FallSettings(
        sex=settings["sex"],
        theta20_deg=body["theta20_deg"],
        g_m_s2=body["g_m_s2"],
        formulation=fall["formulation"],
        solver=Solver(fall["solver"]["method"], settings["solver"]["rtol"], settings["solver"]["atol"]),
        t_max_s=fall["t_max_s"],
        window_after_contact_s=fall["window_after_contact_s"],
        timing_tolerance_s=settings["timing_tolerance_s"],
    )


def run_fall_study(
    fall: dict,
    settings: dict,
    design_csv: str | Path,
    monte_carlo_csv: str | Path,
    indices_csv: str | Path,
    processes: int = 1,
) -> pd.DataFrame:
    """Sample the inputs, simulate every fall and write the samples and the peak-GRF indices.

    Parameters
    ----------
    fall : dict
        The validated ``fall`` block (formulation, solver method, θ20, g, time limits).
    settings : dict
        The validated ``sensitivity`` block.
    design_csv, monte_carlo_csv : path
        Inputs (:data:`INPUTS`) and fall outputs of every Saltelli row / independent draw.
    indices_csv : path
        :data:`pipeline.sensitivity.sobol.INDEX_COLUMNS` of the peak GRF per hand for N/4, N/2, N.
    processes : int
        Worker processes for the falls.

    Returns
    -------
    pandas.DataFrame
        The indices.
    """
    started = time.perf_counter()
    prob = input_problem(settings)
    x = sobol.design(prob, settings["base_samples"], settings["seed"])
    x_mc = sobol.uniform_samples(prob, settings["probability_samples"], settings["seed"] + 1)
    n_fall = len(fall_response.FALL_INPUTS)
    LOG.info(
        "%d Saltelli rows (N = %d, D = %d) and %d Monte Carlo draws; %d processes",
        len(x),
        settings["base_samples"],
        prob["num_vars"],
        len(x_mc),
        processes,
    )
    falls = fall_response.evaluate_falls(
        np.vstack([x[:, :n_fall], x_mc[:, :n_fall]]), fall_settings(fall, settings), processes=processes
    )
    LOG.info("falls done at %.1f s", time.perf_counter() - started)
    design = pd.concat([pd.DataFrame(x, columns=list(INPUTS)), falls.iloc[: len(x)].reset_index(drop=True)], axis=1)
    draws = pd.concat([pd.DataFrame(x_mc, columns=list(INPUTS)), falls.iloc[len(x) :].reset_index(drop=True)], axis=1)
    table = sobol.indices(
        prob,
        design[GRF_OUTPUT].to_numpy(),
        GRF_OUTPUT,
        prefix_sizes(settings["base_samples"]),
        settings["bootstrap_resamples"],
        settings["confidence_level"],
        settings["seed"],
    )
    write_csv(design_csv, design)
    write_csv(monte_carlo_csv, draws)
    write_csv(indices_csv, table)
    LOG.info("fall study done in %.1f s", time.perf_counter() - started)
    return table


def _protocol_study(design, draws, arrays, axes, fe, settings, prob, protocol, source):
    """Indices, probability and linear-range share of one load protocol; adds its SFR columns in place."""
    started = time.perf_counter()
    model = fe_response.unit_model(arrays, axes, fe, protocol, source=source)
    assembled = time.perf_counter()
    response = fe_response.unit_response(model, axes, fe["load_plane"], fe["robust"]["end_margin_mm"])
    del model
    LOG.info(
        "%s: unit responses of %d elements: assembly %.1f s, factorisation and 2 solves %.1f s",
        protocol,
        response.info["n_elements"],
        assembled - started,
        response.info["solve_s"],
    )
    fracture = fe["fracture"]
    column = f"{SFR_OUTPUT}_{protocol}"
    evaluated = time.perf_counter()
    for table in (design, draws):
        table[column] = fe_response.strain_factor_of_risk(
            response,
            table[GRF_OUTPUT].to_numpy(),
            table["phi_arm_deg"].to_numpy(),
            table["modulus_scale"].to_numpy(),
            fracture["critical_volume_fraction"],
            fracture["yield_strains"][0],
        )
    evaluated = time.perf_counter() - evaluated
    linear = fe_response.linear_range(
        response,
        draws[GRF_OUTPUT].to_numpy(),
        draws["phi_arm_deg"].to_numpy(),
        draws["modulus_scale"].to_numpy(),
        fe["robust"],
        fe["validity"],
    )
    draws[f"linear_{protocol}"] = linear["linear"]
    table = sobol.indices(
        prob,
        design[column].to_numpy(),
        SFR_OUTPUT,
        prefix_sizes(settings["base_samples"]),
        settings["bootstrap_resamples"],
        settings["confidence_level"],
        settings["seed"],
    )
    table.insert(1, "load_protocol", protocol)
    sfr = draws[column].to_numpy()
    fails = sfr >= 1.0
    quantiles = np.quantile(sfr, [0.05, 0.5, 0.95])
    summary = {
        "strain_criterion_probability": sobol.exceedance_probability(sfr, 1.0, settings["confidence_level"]),
        "strain_factor_of_risk_quantiles": {"p05": quantiles[0], "p50": quantiles[1], "p95": quantiles[2]},
        "linear_range": {
            "fraction_of_draws": float(linear["linear"].mean()),
            "fraction_of_fractures_beyond": float((fails & ~linear["linear"]).sum() / max(int(fails.sum()), 1)),
            "limits": fe["validity"],
        },
        "n_elements": response.info["n_elements"],
        "n_dofs": response.info["n_dofs"],
        "cost_s": {
            "assembly": assembled - started,
            "unit_solves": response.info["solve_s"],
            "strain_factor_of_risk_all_samples": evaluated,
            "total": time.perf_counter() - started,
        },
    }
    p = summary["strain_criterion_probability"]
    LOG.info(
        "%s: P(strain factor of risk >= 1) = %.4f [%.4f, %.4f] from %d draws, %.1f %% of them in the linear range",
        protocol,
        p["probability"],
        p["ci_low"],
        p["ci_high"],
        p["samples"],
        100 * summary["linear_range"]["fraction_of_draws"],
    )
    return table, summary


def run_fe_study(
    design_csv: str | Path,
    monte_carlo_csv: str | Path,
    grf_indices_csv: str | Path,
    mesh_vtu: str | Path,
    bone_axes_json: str | Path,
    fe: dict,
    settings: dict,
    indices_csv: str | Path,
    convergence_csv: str | Path,
    samples_csv: str | Path,
    probability_json: str | Path,
    figure_png: str | Path,
) -> dict:
    """Strain factor of risk of every sample on one dataset, per load protocol: indices and fracture probability.

    Parameters
    ----------
    design_csv, monte_carlo_csv, grf_indices_csv : path
        Outputs of :func:`run_fall_study`.
    mesh_vtu, bone_axes_json : path
        The dataset's ``radius.vtu`` (with materials) and ``bone_axes.json``.
    fe : dict
        The validated ``fe`` block: every protocol of ``load_protocols`` is evaluated with its mesh order,
        fixation and loaded faces, ``fracture`` criterion and ``validity`` limits.
    settings : dict
        The validated ``sensitivity`` block.
    indices_csv : path
        Indices of the peak GRF (``load_protocol`` empty) and of each protocol's strain factor of risk, for
        N/4, N/2, N.
    convergence_csv : path
        :func:`pipeline.sensitivity.sobol.convergence` of every output.
    samples_csv : path
        The Monte Carlo draws with ``strain_factor_of_risk_<protocol>`` and ``linear_<protocol>``.
    probability_json : path
        Per protocol: P(strain factor of risk ≥ 1) with its Clopper–Pearson interval, SFR quantiles, the share
        of draws within ``fe.validity`` and the cost.
    figure_png : path
        Bar chart of S1 and ST of every output at N.

    Returns
    -------
    dict
        What ``probability_json`` holds.
    """
    started = time.perf_counter()
    logging.getLogger("skfem").setLevel(logging.WARNING)  # one INFO line per basis and assembly otherwise
    design, draws = pd.read_csv(design_csv), pd.read_csv(monte_carlo_csv)
    prob = input_problem(settings)
    if len(design) != settings["base_samples"] * (prob["num_vars"] + 2):
        raise ValueError(f"{design_csv}: {len(design)} rows do not match sensitivity.base_samples")
    arrays, axes = fe_model.read_mesh(mesh_vtu), fe_model.read_axes(bone_axes_json)
    grf = pd.read_csv(grf_indices_csv)
    grf.insert(1, "load_protocol", "")
    tables, protocols = [grf], {}
    for protocol in fe["load_protocols"]:
        table, protocols[protocol] = _protocol_study(
            design, draws, arrays, axes, fe, settings, prob, protocol, str(mesh_vtu)
        )
        tables.append(table)
    table = pd.concat(tables, ignore_index=True)
    fracture = fe["fracture"]
    summary = {
        "criterion": (
            f"strain factor of risk >= 1: more than {100 * fracture['critical_volume_fraction']:g} % of the modelled "
            f"bone volume above an equivalent strain of {fracture['yield_strains'][0]:g} (quasi-static)"
        ),
        "protocols": protocols,
        "grf_peak_per_hand_N_mean": float(draws[GRF_OUTPUT].mean()),
        "samples_evaluated": int(len(design) + len(draws)),
        "total_s": time.perf_counter() - started,
    }
    final = table[table["base_samples"] == settings["base_samples"]]
    save_figure(figures.indices_figure(final, settings["confidence_level"]), figure_png)
    write_csv(indices_csv, table)
    write_csv(convergence_csv, sobol.convergence(table))
    write_csv(samples_csv, draws)
    write_json(probability_json, summary)
    LOG.info("strain study of %d protocols done in %.1f s", len(protocols), summary["total_s"])
    return summary
