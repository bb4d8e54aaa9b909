"""FE cases: the radius under a GRF history in a direction (static + transient).

:func:`run_protocol` is what the workflow calls: every case of one load
protocol from one solved model; :func:`evaluate` turns a case's response into
the per-step histories, the peaks and the fields that Table 3, the figures and
ParaView use.
"""

from __future__ import annotations

import logging
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.fe import boundary, dynamics, export, loads, protocols, statistics, superposition
from pipeline.fe import model as fe_model
from pipeline.fe.solver import large_array_memory, one_blas_thread
from pipeline.fe.strain_stress import StrainHistory, equivalent_strain, principal_strains
from pipeline.io import write_csv, write_json

log = logging.getLogger(__name__)


def element_fields(strain: np.ndarray, model: fe_model.FEModel) -> dict:
    """Von Mises stress (MPa), equivalent strain and principal strains from element strains (..., 6).

    Uses σ_vM = E · ε_eq, exact for isotropic linear elasticity with ν' = ν
    (:func:`pipeline.fe.strain_stress.equivalent_strain`).
    """
    eq = equivalent_strain(strain, model.nu)
    shape = (-1,) + (1,) * (eq.ndim - 1)
    principal = principal_strains(strain)
    return {
        "von_mises_MPa": eq * model.E_MPa.reshape(shape),
        "equiv_strain": eq,
        "max_principal_strain": principal[..., 2],
        "min_principal_strain": principal[..., 0],
    }


#: time steps per block of :func:`step_statistics` (a block of both fields, transposed: 2 × 16 × 8 bytes per element)
STEPS_PER_BLOCK = 16
#: elements per chunk of :func:`_rows_of_steps` (a chunk's rows of a block of steps stay in cache)
ELEMENTS_PER_CHUNK = 2048


def _rows_of_steps(values: np.ndarray, steps: slice) -> np.ndarray:
    """``values[:, steps].T`` (n_elements, n_times → k, n_elements) as a C-contiguous copy, chunk by chunk of
    elements: the whole strided block at once took 1.5× as long (its cache lines were read once per step)."""
    out = np.empty((len(range(*steps.indices(values.shape[1]))), values.shape[0]))
    for start in range(0, values.shape[0], ELEMENTS_PER_CHUNK):
        out[:, start : start + ELEMENTS_PER_CHUNK] = values[start : start + ELEMENTS_PER_CHUNK, steps].T
    return out


def step_statistics(eq: np.ndarray, model: fe_model.FEModel, eligible: np.ndarray, settings: dict) -> dict:
    """Per-step statistics of the (n_elements, n_times) equivalent-strain history ``eq``.

    ``robust_von_mises``, ``robust_equiv_strain`` (:func:`pipeline.fe.statistics.robust_maxima`; NaN with no
    eligible element), ``critical_strain`` (:func:`critical_strain`) and ``volume_fraction_above_<y>`` of
    each yield strain, arrays (n_times,). The steps are taken a block at a time, transposed so that each
    step's values are contiguous (a column of ``eq`` is one value per cache line) and every statistic reads
    the block while it is in cache; von Mises is E · ε_eq of the block (the same products as ``eq · E``).
    """
    n_steps, volumes = eq.shape[1], model.volumes_mm3
    fracture, robust = settings["fracture"], settings["robust"]
    yields = fracture["yield_strains"]
    out = {name: np.full(n_steps, np.nan) for name in ("robust_von_mises", "robust_equiv_strain", "critical_strain")}
    out.update({f"volume_fraction_above_{y:g}": np.empty(n_steps) for y in yields})
    total_volume = volumes.sum()
    for start in range(0, n_steps, STEPS_PER_BLOCK):
        steps = slice(start, min(start + STEPS_PER_BLOCK, n_steps))
        eq_rows = _rows_of_steps(eq, steps)
        if eligible.any():
            vm_rows = eq_rows * model.E_MPa
            out["robust_von_mises"][steps] = statistics.robust_maxima(vm_rows, volumes, eligible, robust)
            out["robust_equiv_strain"][steps] = statistics.robust_maxima(eq_rows, volumes, eligible, robust)
        out["critical_strain"][steps] = statistics.weighted_quantiles(
            eq_rows, volumes, 1.0 - fracture["critical_volume_fraction"]
        )
        for y in yields:
            out[f"volume_fraction_above_{y:g}"][steps] = (eq_rows > y) @ volumes / total_volume
    return out


def _peak(
    values: np.ndarray,
    robust_t: np.ndarray,
    t_s: np.ndarray,
    model: fe_model.FEModel,
    eligible: np.ndarray,
    regions: dict,
):
    """Raw and robust peaks of an (n_elements, n_times) field with time and site.

    ``robust_t`` is the field's robust maximum at each step (:func:`step_statistics`); with no eligible
    element (the fixed and loaded regions within two margins of each other, e.g. a radial-neck band next to
    the elbow) it is NaN and the robust entries are None.
    """
    element, step = np.unravel_index(int(np.argmax(values)), values.shape)
    peaks = [("", element, step, float(values[element, step]))]
    if eligible.any():
        robust_step = int(np.argmax(robust_t))
        masked = np.where(eligible, values[:, robust_step], -np.inf)
        peaks.append(("robust_", int(np.argmax(masked)), robust_step, float(robust_t[robust_step])))
    out = {f"robust_{key}": None for key in ("value", "t_s", "step", "site_pct", "site_mm", "region")}
    for prefix, e, k, value in peaks:
        site = float(statistics.site_from_distal_pct(model.axial_mm[e], model.length_mm))
        out[prefix + "value"] = value
        out[prefix + "t_s"] = float(t_s[k])
        out[prefix + "step"] = int(k)
        out[prefix + "site_pct"] = site
        out[prefix + "site_mm"] = float(model.length_mm - model.axial_mm[e])
        out[prefix + "region"] = statistics.region(site, regions["distal_pct"], regions["proximal_pct"])
    return out


def validity(max_displacement_mm: float, modelled_length_mm: float, strain: float, limits: dict) -> dict:
    """Whether a case stays in the small-displacement linear-elastic range (``fe.validity`` limits).

    Parameters
    ----------
    max_displacement_mm : float
        Largest nodal displacement over the analysis.
    modelled_length_mm : float
        Axial length of the modelled bone (the segment for a cut radius).
    strain : float
        The equivalent strain compared with ``limits["max_strain"]`` (robust maximum, else raw).

    Examples
    --------
    >>> validity(6.0, 240.0, 0.004, {"max_displacement_fraction": 0.02, "max_strain": 0.01})["linear"]
    False
    """
    fraction = max_displacement_mm / modelled_length_mm
    reasons = []
    if fraction > limits["max_displacement_fraction"]:
        reasons.append(
            f"max displacement {max_displacement_mm:.2f} mm = {100 * fraction:.1f} % of the "
            f"{modelled_length_mm:.0f} mm bone (limit {100 * limits['max_displacement_fraction']:g} %)"
        )
    if strain > limits["max_strain"]:
        reasons.append(f"equivalent strain {strain:.4f} beyond the elastic range (limit {limits['max_strain']:g})")
    return {
        "displacement_fraction_of_length": float(fraction),
        "modelled_length_mm": float(modelled_length_mm),
        "strain_checked": float(strain),
        "linear": not reasons,
        "reasons": reasons,
    }


def critical_strain(equiv_strain: np.ndarray, volumes_mm3: np.ndarray, fracture: dict) -> float:
    """The strain criterion's measure: the (1 − ``critical_volume_fraction``) volume quantile of ε_eq."""
    return statistics.weighted_quantile(equiv_strain, volumes_mm3, 1.0 - fracture["critical_volume_fraction"])


def strain_criterion(critical_strain_max: float, peak_force_N: float, fracture: dict) -> dict:
    """Strain factor of risk and failure load (N) from the largest :func:`critical_strain` over time.

    Examples
    --------
    >>> strain_criterion(0.014, 2000.0, {"yield_strains": [0.007]})
    {'strain_factor_of_risk': 2.0, 'failure_load_N': 1000.0}
    """
    first_yield = fracture["yield_strains"][0]
    return {
        "strain_factor_of_risk": critical_strain_max / first_yield,
        # linear elasticity: the criterion is met at the applied peak divided by the factor of risk
        "failure_load_N": peak_force_N * first_yield / critical_strain_max,
    }


def critical_volume_site_mm(values: np.ndarray, model: fe_model.FEModel, threshold: float) -> float:
    """Volume-weighted median distance (mm) from the distal end of the elements with ``values >= threshold``."""
    above = values >= threshold
    distance = model.length_mm - model.axial_mm[above]
    order = np.argsort(distance, kind="stable")
    cumulative = np.cumsum(model.volumes_mm3[above][order])
    return float(distance[order][int(np.searchsorted(cumulative, 0.5 * cumulative[-1]))])


@large_array_memory()
def evaluate(
    model: fe_model.FEModel,
    u_unit_mm: np.ndarray,
    response: dynamics.Response,
    load: loads.LoadHistory,
    settings: dict,
    strains: StrainHistory | None = None,
):
    """Histories, peaks and the static comparison of a solved case.

    Parameters
    ----------
    load : LoadHistory
        The applied history; the static solution and the force criterion use
        its source peak (``peak_N``, the fall stage's value), not the peak of
        the resampled grid.
    settings : dict
        The ``fe`` config block (``robust``, ``regions``, ``fracture``).
    strains : StrainHistory, optional
        ``response.element_strains(model.strain_op)`` if already at hand.

    Returns
    -------
    summary : dict
        Peaks (``von_mises``, ``equiv_strain`` sub-dicts), static values,
        dynamic amplification, strain-criterion results.
    history : pandas.DataFrame
        One row per time step.
    strains : ndarray, shape (n_elements, n_times, 6)
    """
    with one_blas_thread():
        return _evaluate(model, u_unit_mm, response, load, settings, strains)


def _evaluate(model, u_unit_mm, response, load, settings, strains):
    t_s = response.t_s
    if strains is None:
        strains = response.element_strains(model.strain_op)
    eq = equivalent_strain(strains, model.nu)
    vm = eq * model.E_MPa[:, None]
    eligible = model.robust_elements(settings["robust"]["end_margin_mm"])
    robust, regions = settings["robust"], settings["regions"]
    per_step = step_statistics(eq, model, eligible, settings)
    vm_robust_t, eq_robust_t = per_step["robust_von_mises"], per_step["robust_equiv_strain"]
    vm_peak = _peak(vm, vm_robust_t, t_s, model, eligible, regions)
    eq_peak = _peak(eq, eq_robust_t, t_s, model, eligible, regions)

    fracture = settings["fracture"]
    fractions = {
        f"volume_fraction_above_{y:g}": per_step[f"volume_fraction_above_{y:g}"] for y in fracture["yield_strains"]
    }
    quantile_t = per_step["critical_strain"]
    critical_step = int(np.argmax(quantile_t))
    u_max_t = response.max_displacement_mm()
    peak_force_N = load.peak_N
    static_strain = (model.strain_op @ (peak_force_N * u_unit_mm)).reshape(-1, 6)
    static_eq = equivalent_strain(static_strain, model.nu)
    static_vm = static_eq * model.E_MPa
    static_robust_vm = statistics.robust_max(static_vm, model.volumes_mm3, eligible, robust) if eligible.any() else None
    static_u_max = float(np.linalg.norm(model.nodal(peak_force_N * u_unit_mm), axis=1).max())
    summary = {
        "von_mises": vm_peak,
        "equiv_strain": eq_peak,
        "peak_grf_N": peak_force_N,
        "t_peak_grf_s": load.t_peak_s,
        "static": {
            "max_displacement_mm": static_u_max,
            "max_von_mises_MPa": float(static_vm.max()),
            "robust_von_mises_MPa": static_robust_vm,
        },
        "max_displacement_mm": float(u_max_t.max()),
        "t_max_displacement_s": float(t_s[int(np.argmax(u_max_t))]),
        "dynamic_amplification_displacement": float(u_max_t.max() / static_u_max),
        "dynamic_amplification_robust_von_mises": (
            float(vm_robust_t.max() / static_robust_vm) if static_robust_vm else None
        ),
        "max_volume_fraction_above_yield": {k: float(v.max()) for k, v in fractions.items()},
        **strain_criterion(float(quantile_t.max()), peak_force_N, fracture),
        "critical_volume_site_mm": critical_volume_site_mm(eq[:, critical_step], model, quantile_t[critical_step]),
        "validity": validity(
            float(u_max_t.max()),
            model.modelled_length_mm,
            eq_peak["robust_value"] if eq_peak["robust_value"] is not None else eq_peak["value"],
            settings["validity"],
        ),
        "n_elements": int(model.E_MPa.size),
        "n_dofs": int(model.basis.N),
        "n_steps": int(t_s.size - 1),
        "dt_s": float(t_s[1] - t_s[0]),
    }
    history = pd.DataFrame(
        {
            "t_s": t_s,
            "grf_N": load.force_N,
            "max_displacement_mm": u_max_t,
            "max_von_mises_MPa": vm.max(axis=0),
            "robust_von_mises_MPa": vm_robust_t,
            "max_equiv_strain": eq.max(axis=0),
            "robust_equiv_strain": eq_robust_t,
            **fractions,
        }
    )
    return summary, history, strains


def _vertex_fields(model: fe_model.FEModel, u_mm: np.ndarray) -> dict:
    return {"displacement_mm": model.nodal(u_mm)[: model.basis.mesh.nvertices]}


#: The files written per case (keys of ``case_outputs`` in :func:`run_protocol`).
CASE_OUTPUTS = ("summary", "history", "static", "peaks", "series", "frames", "inp")


@large_array_memory()
def run_protocol(
    mesh_vtu: str,
    bone_axes_json: str,
    settings: dict,
    load_protocol: str,
    cases: list[dict],
    grf_csvs: list[str],
    case_outputs: dict[str, list[str]],
    solved_npz: str,
) -> list[dict]:
    """Every case of one load protocol from one assembled and solved model, files to files.

    The model is assembled, K factorised and the modes extracted once; each
    case's response is the superposition of the three unit-load responses
    and the modes (:mod:`pipeline.fe.superposition`), equal to a solve of
    that case alone.

    Parameters
    ----------
    mesh_vtu, bone_axes_json : str
        Inputs (docs/architecture.md).
    settings : dict
        The validated ``fe`` config block.
    load_protocol : str
        Where the bone is fixed and loaded (:mod:`pipeline.fe.protocols`).
    cases : list of dict
        ``name``, ``scenario`` (the fall scenario whose GRF loads it) and ``phi_arm_deg`` (GRF direction
        relative to the long axis, degrees) of each case.
    grf_csvs : list of str
        The GRF history of each case, in the order of ``cases``.
    case_outputs : dict
        For each of :data:`CASE_OUTPUTS`, one path per case: ``summary`` JSON, ``history`` CSV, ``static``
        and ``peaks`` VTU, the ParaView ``series`` (PVD) and the ``frames`` folder it lists, and ``inp``, the
        same model, load history and ``*DYNAMIC`` step as a CalculiX/Abaqus deck.
    solved_npz : str
        The solved model for the fracture-risk map (:func:`pipeline.fe.superposition.save`).

    Returns
    -------
    list of dict
        The summaries written.
    """
    started = time.perf_counter()
    # scikit-fem logs every basis and assembly at INFO, burying this stage's own lines in the rule log
    logging.getLogger("skfem").setLevel(logging.WARNING)
    arrays = fe_model.read_mesh(mesh_vtu)
    axes = fe_model.read_axes(bone_axes_json)
    model, site = protocols.protocol_model(arrays, axes, settings, load_protocol, 0.0, source=str(mesh_vtu))
    log.info(
        "%s: fixed up to %.1f mm, loaded %.1f–%.1f mm from the proximal end; %d elements, %d DOFs, assembled in %.1f s",
        load_protocol,
        site["fixed_to_mm"],
        site["load_from_mm"],
        site["load_to_mm"],
        model.E_MPa.size,
        model.basis.N,
        time.perf_counter() - started,
    )
    unit = superposition.unit_responses(model, settings["n_modes"])
    log.info(
        "3 unit loads and %d modes (first %.1f Hz) solved at %.1f s",
        unit.frequencies_Hz.size,
        unit.frequencies_Hz[0],
        time.perf_counter() - started,
    )
    superposition.save(solved_npz, model, unit, model.robust_elements(settings["robust"]["end_margin_mm"]))
    summaries = []
    for index, (case, grf_csv) in enumerate(zip(cases, grf_csvs, strict=True)):
        files = {key: case_outputs[key][index] for key in CASE_OUTPUTS}
        summaries.append(_run_case(model, unit, site, axes, settings, load_protocol, case, grf_csv, files))
        log.info("case %s done at %.1f s", case["name"], time.perf_counter() - started)
    return summaries


def case_response(
    model: fe_model.FEModel, unit: superposition.UnitResponses, history: loads.LoadHistory, settings: dict
) -> tuple[np.ndarray, dynamics.Response]:
    """Static unit response and transient response of ``model``'s load direction from the solved ``unit``.

    ``method: modal`` superposes the unit responses and modes; ``direct`` runs Newmark on all DOFs for the
    case (the reference the modal method is verified against).
    """
    rayleigh = settings["rayleigh"]
    alpha, beta = rayleigh["alpha_per_s"], rayleigh["beta_s"]
    if settings["method"] == "modal":
        response = superposition.modal_response(unit, model.direction, history.t_s, history.force_N, alpha, beta)
    else:
        response = dynamics.transient_direct(model, history.t_s, history.force_N, alpha, beta)
    return unit.static(model.direction), response


def _run_case(model, unit, site, axes, settings, load_protocol, case, grf_csv, files) -> dict:
    phi_arm_deg = float(case["phi_arm_deg"])
    model = model.redirected(boundary.load_direction(axes, phi_arm_deg, settings["load_plane"]))
    history_in = loads.load_history(*loads.read_grf(grf_csv), settings["dt_s"], settings["end_fraction_of_peak"])
    u_unit, response = case_response(model, unit, history_in, settings)
    summary, history = evaluate_and_write(model, u_unit, response, history_in, settings, files)
    if not summary["validity"]["linear"]:
        log.warning(
            "%s, phi %g: beyond the small-displacement linear-elastic range (%s); a fracture verdict is an "
            "extrapolation",
            load_protocol,
            phi_arm_deg,
            "; ".join(summary["validity"]["reasons"]),
        )
    summary.update(
        load_protocol=load_protocol,
        grf_scenario=case["scenario"],
        load_site={k: (v if not isinstance(v, float) or np.isfinite(v) else None) for k, v in site.items()},
        phi_arm_deg=phi_arm_deg,
        natural_frequencies_Hz=[float(f) for f in unit.frequencies_Hz],
        method=settings["method"],
        element_order=settings["element_order"],
    )
    write_csv(files["history"], history)
    write_json(files["summary"], summary)
    return summary


@large_array_memory()
def evaluate_and_write(
    model: fe_model.FEModel,
    u_unit_mm: np.ndarray,
    response: dynamics.Response,
    load: loads.LoadHistory,
    settings: dict,
    files: dict,
) -> tuple[dict, pd.DataFrame]:
    """:func:`evaluate` and :func:`write_case_files` of a solved case, the files that need no peak written on a
    thread beside the evaluation.

    The static field, the frames, the series and the deck depend on the response alone, only ``peaks`` on the
    evaluation's peak steps: at 206k 10-node tets the evaluation (7–9 s) and those files (5.5–8.6 s) overlap.
    numpy's products, zlib and the file writes release the GIL. The files are byte-identical to
    :func:`write_case_files`'.

    Returns
    -------
    summary : dict
    history : pandas.DataFrame
        As :func:`evaluate`.
    """
    strains = response.element_strains(model.strain_op)
    with ThreadPoolExecutor(1) as pool:
        written = pool.submit(
            _write_response_files, model, load.peak_N * u_unit_mm, response, strains, load, settings, files
        )
        summary, history, _ = evaluate(model, u_unit_mm, response, load, settings, strains)
        _write_peaks(model, response, summary, strains, settings, files)
        written.result()
    return summary, history


@large_array_memory()
def write_case_files(
    model: fe_model.FEModel,
    u_unit_mm: np.ndarray,
    response: dynamics.Response,
    summary: dict,
    strains,
    load: loads.LoadHistory,
    settings: dict,
    files: dict,
) -> None:
    """The ParaView files and the deck of an evaluated case (``static``, ``peaks``, ``series``, ``frames``,
    ``inp`` of ``files``): static and peak fields, one VTU frame every ``export_every_n_steps``."""
    _write_response_files(model, summary["peak_grf_N"] * u_unit_mm, response, strains, load, settings, files)
    _write_peaks(model, response, summary, strains, settings, files)


def _write_response_files(model, static_u_mm, response, strains, load, settings, files) -> None:
    """``static`` (displacement ``static_u_mm``), ``frames``, ``series`` and ``inp`` of :func:`write_case_files`."""
    points, tets = model.basis.mesh.p.T, model.basis.mesh.t.T
    export.write_vtu(
        files["static"],
        points,
        tets,
        _vertex_fields(model, static_u_mm),
        element_fields((model.strain_op @ static_u_mm).reshape(-1, 6), model),
    )
    frames = []
    frames_path = Path(files["frames"])
    for k in range(0, response.t_s.size, settings["export_every_n_steps"]):
        name = f"step_{k:05d}.vtu"
        export.write_vtu(
            frames_path / name,
            points,
            tets,
            _vertex_fields(model, response.displacement_mm(k)),
            element_fields(strains[:, k], model),
        )
        frames.append((float(response.t_s[k]), f"{frames_path.name}/{name}"))
    export.write_pvd(files["series"], frames)
    rayleigh = settings["rayleigh"]
    export.write_fe_model_inp(
        files["inp"],
        model,
        load,
        rayleigh_alpha_per_s=rayleigh["alpha_per_s"],
        rayleigh_beta_s=rayleigh["beta_s"],
        output_every=settings["export_every_n_steps"],
    )


def _write_peaks(model, response, summary, strains, settings, files) -> None:
    """``peaks`` of :func:`write_case_files`: the fields at the (robust) peak steps of ``summary``."""
    points, tets = model.basis.mesh.p.T, model.basis.mesh.t.T
    vm_step, eq_step = (
        peak["step"] if peak["robust_step"] is None else peak["robust_step"]
        for peak in (summary["von_mises"], summary["equiv_strain"])
    )
    at_vm, at_eq = element_fields(strains[:, vm_step], model), element_fields(strains[:, eq_step], model)
    export.write_vtu(
        files["peaks"],
        points,
        tets,
        _vertex_fields(model, response.displacement_mm(vm_step)),
        {
            "von_mises_MPa": at_vm["von_mises_MPa"],
            "equiv_strain": at_eq["equiv_strain"],
            "max_principal_strain": at_eq["max_principal_strain"],
            "min_principal_strain": at_eq["min_principal_strain"],
            "E_MPa": model.E_MPa,
            "excluded_from_robust": (~model.robust_elements(settings["robust"]["end_margin_mm"])).astype(np.uint8),
        },
    )
