"""The sensitivity study from files to files: what ``workflow/rules/sensitivity.smk`` runs.

1. :func:`run_fall_study` (once): the Saltelli design and an independent Monte Carlo sample of the seven
   inputs, the peak GRF per hand of every row, and its Sobol' indices.
2. :func:`run_fe_study` (per dataset): the strain factor of risk of the same rows on the dataset's radius,
   its Sobol' indices, the probability that it reaches 1 (the strain criterion) and the bar chart.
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
    """Strain factor of risk of every sample on one dataset, its indices and the fracture probability.

    Parameters
    ----------
    design_csv, monte_carlo_csv, grf_indices_csv : path
        Outputs of :func:`run_fall_study`.
    mesh_vtu, bone_axes_json : path
        The dataset's ``radius.vtu`` (with materials) and ``bone_axes.json``.
    fe : dict
        The validated ``fe`` block (mesh order, boundary conditions, ``fracture``).
    settings : dict
        The validated ``sensitivity`` block.
    indices_csv : path
        Indices of the strain factor of risk (and, repeated, of the peak GRF) for N/4, N/2, N.
    convergence_csv : path
        :func:`pipeline.sensitivity.sobol.convergence` of both outputs.
    samples_csv : path
        The Monte Carlo draws with their strain factor of risk.
    probability_json : path
        P(strain factor of risk ≥ 1) with its Clopper–Pearson interval, and the response's cost.
    figure_png : path
        Bar chart of S1 and ST of both outputs at N.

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
    model = fe_response.unit_model(arrays, axes, fe, source=str(mesh_vtu))
    assembled = time.perf_counter()
    response = fe_response.unit_response(model, axes, fe["load_plane"])
    del model
    LOG.info(
        "unit responses of %d elements: assembly %.1f s, factorisation and 2 solves %.1f s",
        response.info["n_elements"],
        assembled - started,
        response.info["solve_s"],
    )
    fracture = fe["fracture"]

    def sfr(table):
        return fe_response.strain_factor_of_risk(
            response,
            table[GRF_OUTPUT].to_numpy(),
            table["phi_arm_deg"].to_numpy(),
            table["modulus_scale"].to_numpy(),
            fracture["critical_volume_fraction"],
            fracture["yield_strains"][0],
        )

    evaluated = time.perf_counter()
    design[SFR_OUTPUT] = sfr(design)
    draws[SFR_OUTPUT] = sfr(draws)
    evaluated = time.perf_counter() - evaluated
    table = pd.concat(
        [
            pd.read_csv(grf_indices_csv),
            sobol.indices(
                prob,
                design[SFR_OUTPUT].to_numpy(),
                SFR_OUTPUT,
                prefix_sizes(settings["base_samples"]),
                settings["bootstrap_resamples"],
                settings["confidence_level"],
                settings["seed"],
            ),
        ],
        ignore_index=True,
    )
    probability = sobol.exceedance_probability(draws[SFR_OUTPUT].to_numpy(), 1.0, settings["confidence_level"])
    quantiles = np.quantile(draws[SFR_OUTPUT], [0.05, 0.5, 0.95])
    summary = {
        "criterion": (
            f"strain factor of risk >= 1: more than {100 * fracture['critical_volume_fraction']:g} % of the bone "
            f"volume above an equivalent strain of {fracture['yield_strains'][0]:g} (quasi-static)"
        ),
        "strain_criterion_probability": probability,
        "strain_factor_of_risk_quantiles": {"p05": quantiles[0], "p50": quantiles[1], "p95": quantiles[2]},
        "grf_peak_per_hand_N_mean": float(draws[GRF_OUTPUT].mean()),
        "n_elements": response.info["n_elements"],
        "n_dofs": response.info["n_dofs"],
        "cost_s": {
            "assembly": assembled - started,
            "unit_solves": response.info["solve_s"],
            "strain_factor_of_risk_all_samples": evaluated,
            "total": time.perf_counter() - started,
        },
        "samples_evaluated": int(len(design) + len(draws)),
    }
    final = table[table["base_samples"] == settings["base_samples"]]
    save_figure(figures.indices_figure(final, settings["confidence_level"]), figure_png)
    write_csv(indices_csv, table)
    write_csv(convergence_csv, sobol.convergence(table))
    write_csv(samples_csv, draws)
    write_json(probability_json, summary)
    LOG.info(
        "P(strain factor of risk >= 1) = %.4f [%.4f, %.4f] from %d draws; done in %.1f s",
        probability["probability"],
        probability["ci_low"],
        probability["ci_high"],
        probability["samples"],
        time.perf_counter() - started,
    )
    return summary
