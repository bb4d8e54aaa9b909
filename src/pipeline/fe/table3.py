"""Table 3 of the paper (peak von Mises stress and strain per φ_arm) per load protocol, and the fracture assessment.

The paper-literal protocol (:data:`pipeline.fe.protocols.PAPER_LITERAL`) writes ``table3.csv``, every other
one ``table3_<protocol>.csv`` with the same columns; ``table3.md`` puts the protocols side by side with the
paper's values (beside the rows loaded by the paper's GRF only), the fracture assessment and the
radial-neck band sensitivity.
"""

from __future__ import annotations

import json
import logging
import math
from pathlib import Path

import meshio
import numpy as np
import pandas as pd

from pipeline.atomic import write_text
from pipeline.fe import export
from pipeline.fe.model import read_axes
from pipeline.fe.protocols import LOAD_PROTOCOLS
from pipeline.io import write_csv

log = logging.getLogger(__name__)

#: Table 3 of Biesiacki et al. (2018): φ_arm → (σ_vM MPa, t s, strain, t s), Ansys transient.
PAPER_TABLE3 = {
    0.0: (65.54, 0.122, 0.0154, 0.126),
    15.0: (78.88, 0.132, 0.0186, 0.132),
    30.0: (148.58, 0.124, 0.0363, 0.124),
}
#: The fall whose GRF the paper applies at every φ_arm (§6.2, its Fig 6: standing, v0 = 1.5 m/s, φ = 15°).
PAPER_SCENARIO = "v1.5_phi15"
#: Burkhart et al. (2012), isolated distal radii, impact through scaphoid and lunate: failure force mean, SD, n.
BURKHART_2012_N = (2142.0, 1229.0, 8)
#: Clinical Colles fracture site: 1–4 cm proximal to the distal articular surface.
COLLES_SITE_MM = (10.0, 40.0)

PROTOCOL_MEANING = {
    "radial_neck": (
        "the paper's §6.2 read literally: proximal radius (elbow) fixed, the GRF spread over a band centred on the "
        "radial neck (narrowest section distal to the radial head, found on the mesh). Only the few millimetres "
        "of bone between the head and the neck carry the load, so the maxima sit there; the distal radius is "
        "unloaded."
    ),
    "distal_articular": (
        "elbow fixed, the GRF on the distal articular end: the whole radius is a 24 cm cantilever, bending "
        "dominates for φ_arm > 0 and the maxima sit near the elbow."
    ),
    "physiological": (
        "a fall on the outstretched hand as tested by Burkhart et al. (2012): the distal segment of the radius "
        "potted at its cut, the force entering through the scaphoid and lunate fossae (located on the articular "
        "surface); φ_arm = 0 is their axial impact, φ_arm > 0 tilts it and bends the segment from its pot."
    ),
}


def _is_number(value) -> bool:
    return value is not None and not (isinstance(value, float) and math.isnan(value))


def _cell(value, spec: str) -> str:
    """Formatted number, or "–" for a missing one."""
    return format(value, spec) if _is_number(value) else "–"


def table_row(summary: dict, force_threshold_N: float) -> dict:
    """One Table 3 row from a case's ``summary.json`` content.

    Parameters
    ----------
    force_threshold_N : float
        Per-hand fracture force of the force criterion (``fall.fracture_threshold_per_hand_N``).
    """
    vm, eq = summary["von_mises"], summary["equiv_strain"]
    row = {
        "phi_arm_deg": summary["phi_arm_deg"],
        "peak_grf_N": summary["peak_grf_N"],
        "max_von_mises_MPa": vm["value"],
        "t_max_von_mises_s": vm["t_s"],
        "max_equiv_strain": eq["value"],
        "t_max_equiv_strain_s": eq["t_s"],
    }
    for name, peak in (("von_mises", vm), ("equiv_strain", eq)):
        row[f"{name}_site_pct"] = peak["site_pct"]
        row[f"{name}_region"] = peak["region"]
    for name, peak, unit in (("von_mises", vm, "_MPa"), ("equiv_strain", eq, "")):
        row[f"robust_{name}{unit}"] = peak["robust_value"]
        row[f"t_robust_{name}_s"] = peak["robust_t_s"]
        row[f"robust_{name}_site_pct"] = peak["robust_site_pct"]
        row[f"robust_{name}_region"] = peak["robust_region"]
    row["static_max_von_mises_MPa"] = summary["static"]["max_von_mises_MPa"]
    row["static_robust_von_mises_MPa"] = summary["static"]["robust_von_mises_MPa"]
    row["dynamic_amplification"] = summary["dynamic_amplification_robust_von_mises"]
    row["first_frequency_Hz"] = summary["natural_frequencies_Hz"][0]
    row.update(summary["max_volume_fraction_above_yield"])
    row["force_factor_of_risk"] = summary["peak_grf_N"] / force_threshold_N
    row["force_criterion_fracture"] = row["force_factor_of_risk"] >= 1.0
    row["strain_factor_of_risk"] = summary["strain_factor_of_risk"]
    row["strain_criterion_fracture"] = summary["strain_factor_of_risk"] >= 1.0
    row["same_region"] = vm["robust_region"] is not None and vm["robust_region"] == eq["robust_region"]
    validity = summary["validity"]
    row["max_displacement_mm"] = summary["max_displacement_mm"]
    row["displacement_fraction_of_length"] = validity["displacement_fraction_of_length"]
    row["linear_range_exceeded"] = not validity["linear"]
    row["validity_note"] = "; ".join(validity["reasons"])
    row["load_protocol"] = summary["load_protocol"]
    row["grf_scenario"] = summary["grf_scenario"]
    row["failure_load_N"] = summary["failure_load_N"]
    # predicted fracture site: the strain maximum (robust where defined), in mm from the distal end
    row["fracture_site_mm"] = eq["robust_site_mm"] if eq["robust_site_mm"] is not None else eq["site_mm"]
    row["critical_volume_site_mm"] = summary["critical_volume_site_mm"]
    for key, value in sorted(summary.get("load_site", {}).items()):
        if isinstance(value, (int, float)) or value is None:
            row[f"site_{key}"] = value
    return row


def table3(summaries: list[dict], force_threshold_N: float) -> pd.DataFrame:
    """Table 3: one row per case, sorted by φ_arm."""
    return (
        pd.DataFrame([table_row(s, force_threshold_N) for s in summaries])
        .sort_values("phi_arm_deg", kind="stable")
        .reset_index(drop=True)
    )


def paper_values(row) -> tuple | None:
    """The paper's Table 3 values for a row loaded by the paper's GRF, else None."""
    if row["grf_scenario"] != PAPER_SCENARIO:
        return None
    return PAPER_TABLE3.get(float(row["phi_arm_deg"]))


def verdict(fracture: bool, row) -> str:
    """ "fracture" / "no fracture", marked as an extrapolation when the case left the linear range."""
    text = "fracture" if fracture else "no fracture"
    return text + " (extrapolated: beyond the linear range)" if row["linear_range_exceeded"] else text


def _side_by_side(tables: dict[str, pd.DataFrame]) -> list[str]:
    names = list(tables)
    phis = sorted({float(p) for t in tables.values() for p in t["phi_arm_deg"]})
    header = (
        "| φ_arm (°) | paper σ_vM (MPa) | "
        + " | ".join(f"{n} σ_vM raw (robust)" for n in names)
        + " | paper ε | "
        + " | ".join(f"{n} ε_eq raw (robust)" for n in names)
        + " |"
    )
    lines = [header, "|" + "---|" * (3 + 2 * len(names))]
    for phi in phis:
        rows = {n: t[t["phi_arm_deg"] == phi] for n, t in tables.items()}
        rows = {n: r.iloc[0] for n, r in rows.items() if len(r)}
        paper = next((paper_values(r) for r in rows.values() if paper_values(r)), None)
        vm = [
            f"{_cell(r['max_von_mises_MPa'], '.1f')} ({_cell(r['robust_von_mises_MPa'], '.1f')})" if n in rows else "–"
            for n in names
            for r in [rows.get(n)]
        ]
        eq = [
            f"{_cell(r['max_equiv_strain'], '.4f')} ({_cell(r['robust_equiv_strain'], '.4f')})" if n in rows else "–"
            for n in names
            for r in [rows.get(n)]
        ]
        lines.append(
            f"| {phi:g} | {_cell(paper[0] if paper else None, 'g')} | "
            + " | ".join(vm)
            + f" | {_cell(paper[2] if paper else None, 'g')} | "
            + " | ".join(eq)
            + " |"
        )
    return lines


def _ratios(tables: dict[str, pd.DataFrame]) -> list[str]:
    """φ30/φ0 ratio of the raw σ_vM per protocol, against the paper's."""
    out = []
    paper = PAPER_TABLE3[30.0][0] / PAPER_TABLE3[0.0][0]
    for name, t in tables.items():
        by_phi = dict(zip(t["phi_arm_deg"].astype(float), t["max_von_mises_MPa"]))
        if 0.0 in by_phi and 30.0 in by_phi:
            out.append(f"{name} {by_phi[30.0] / by_phi[0.0]:.2f}")
    return [f"σ_vM at φ_arm 30° / 0°: paper {paper:.2f}; " + ", ".join(out) + "."] if out else []


def _assessment(tables: dict[str, pd.DataFrame], force_threshold_N: float) -> list[str]:
    lines = [
        "| protocol | φ_arm (°) | peak GRF (N) | force factor of risk | force criterion | failure load by strain (N) "
        "| strain factor of risk | strain criterion | fracture site (mm from distal end) | 2 % most strained volume "
        "(median, mm from distal end) | max displacement (% of length) | linear range |",
        "|" + "---|" * 12,
    ]
    for name, t in tables.items():
        for _, r in t.iterrows():
            lines.append(
                f"| {name} | {r['phi_arm_deg']:g} | {r['peak_grf_N']:.0f} | {r['force_factor_of_risk']:.3f} "
                f"| {'fracture' if r['force_criterion_fracture'] else 'no fracture'} | {r['failure_load_N']:.0f} "
                f"| {r['strain_factor_of_risk']:.3f} | {verdict(r['strain_criterion_fracture'], r)} "
                f"| {r['fracture_site_mm']:.1f} | {r['critical_volume_site_mm']:.1f} "
                f"| {100 * r['displacement_fraction_of_length']:.2f} "
                f"| {'exceeded: ' + r['validity_note'] if r['linear_range_exceeded'] else 'within'} |"
            )
    lines += [
        "",
        f"Force criterion: peak per-hand GRF / {force_threshold_N:g} N (`fall.fracture_threshold_per_hand_N`, Kim and "
        "Ashton-Miller 2009). Failure load by strain: the force at which the strain criterion is met, by linear "
        "scaling (peak GRF / strain factor of risk).",
    ]
    if "physiological" in tables:
        mean, sd, n = BURKHART_2012_N
        for _, r in tables["physiological"].iterrows():
            lo, hi = COLLES_SITE_MM
            inside = lo <= r["fracture_site_mm"] <= hi
            lines.append(
                f"- physiological, φ_arm {r['phi_arm_deg']:g}°: failure load {r['failure_load_N']:.0f} N vs "
                f"Burkhart et al. (2012) {mean:.0f} ± {sd:.0f} N (n = {n}; "
                f"{(r['failure_load_N'] - mean) / sd:+.2f} SD); fracture site {r['fracture_site_mm']:.1f} mm "
                f"from the distal end, {'inside' if inside else 'outside'} the Colles range {lo:g}–{hi:g} mm."
            )
    return lines


def _details(name: str, table: pd.DataFrame) -> list[str]:
    lines = [
        f"### {name}",
        "",
        "| φ_arm (°) | GRF | peak GRF (N) | σ_vM raw (MPa) | t (s) | site (%) | σ_vM robust (MPa) | t (s) | site (%) "
        "| region | ε_eq raw | t (s) | site (%) | ε_eq robust | t (s) | site (%) | region | paper σ_vM (MPa) | t (s) "
        "| paper ε | t (s) |",
        "|" + "---|" * 21,
    ]
    for _, r in table.iterrows():
        paper = paper_values(r)
        paper_cells = " | ".join(f"{v:g}" for v in paper) if paper else "– | – | – | –"
        lines.append(
            f"| {r['phi_arm_deg']:g} | {r['grf_scenario']} | {r['peak_grf_N']:.0f} | {r['max_von_mises_MPa']:.2f} "
            f"| {r['t_max_von_mises_s']:.4f} | {r['von_mises_site_pct']:.1f} "
            f"| {_cell(r['robust_von_mises_MPa'], '.2f')} | {_cell(r['t_robust_von_mises_s'], '.4f')} "
            f"| {_cell(r['robust_von_mises_site_pct'], '.1f')} | {r['robust_von_mises_region'] or '–'} "
            f"| {r['max_equiv_strain']:.4f} | {r['t_max_equiv_strain_s']:.4f} | {r['equiv_strain_site_pct']:.1f} "
            f"| {_cell(r['robust_equiv_strain'], '.4f')} | {_cell(r['t_robust_equiv_strain_s'], '.4f')} "
            f"| {_cell(r['robust_equiv_strain_site_pct'], '.1f')} | {r['robust_equiv_strain_region'] or '–'} "
            f"| {paper_cells} |"
        )
    return lines


def _sensitivity(sensitivity: pd.DataFrame) -> list[str]:
    lines = [
        "## Sensitivity of the radial-neck protocol to its band (static, at the peak GRF)",
        "",
        "| band shift (mm) | band length (mm) | band (mm from proximal end) | φ_arm (°) | σ_vM raw (MPa) | change "
        "| ε_eq raw | change |",
        "|" + "---|" * 8,
    ]
    for _, r in sensitivity.iterrows():
        lines.append(
            f"| {r['offset_mm']:+g} | {r['band_length_mm']:g} | {r['band_from_mm']:.1f}–{r['band_to_mm']:.1f} "
            f"| {r['phi_arm_deg']:g} | {r['max_von_mises_MPa']:.1f} | {100 * r['von_mises_change']:+.0f} % "
            f"| {r['max_equiv_strain']:.4f} | {100 * r['equiv_strain_change']:+.0f} % |"
        )
    return lines


def markdown(
    tables: dict[str, pd.DataFrame], settings: dict, force_threshold_N: float, sensitivity: pd.DataFrame | None = None
) -> str:
    """Human-readable Table 3 of every protocol, side by side with the paper's values, and the fracture assessment."""
    robust = settings["robust"]
    lines = [
        "# Table 3: peak von Mises stress and equivalent strain of the radius, per load protocol",
        "",
        *(f"- **{name}**: {PROTOCOL_MEANING[name]}" for name in tables),
        "",
        "Raw: largest element value anywhere; robust: "
        + (
            f"volume-weighted mean over the worst {robust['volume_mm3']:g} mm³"
            if robust["statistic"] == "worst_volume"
            else f"volume-weighted {robust['percentile']:g}th percentile"
        )
        + " of the elements on the load path touching neither fixed nor loaded nodes nor lying within"
        + f" {robust['end_margin_mm']:g} mm of those regions (– where no element qualifies). Site: distance from"
        " the distal end (% of bone length, or mm). The paper's values stand beside the rows loaded by the paper's"
        f" GRF ({PAPER_SCENARIO}) only.",
        "",
        "## Side by side",
        "",
        *_side_by_side(tables),
        "",
        *_ratios(tables),
        "",
        "## Fracture assessment",
        "",
        *_assessment(tables, force_threshold_N),
        "",
        "## Per protocol",
        "",
    ]
    for name, table in tables.items():
        lines += [*_details(name, table), ""]
    if sensitivity is not None:
        lines += _sensitivity(sensitivity)
    return "\n".join(lines).rstrip("\n") + "\n"


def write_table3(
    summary_jsons: list[str],
    peaks_vtus: list[str],
    bone_axes_json: str,
    settings: dict,
    force_threshold_N: float,
    table_csvs: list[str],
    table_md: str,
    fig_von_mises_pngs: list[str],
    fig_strain_pngs: list[str],
    sensitivity_csv: str | None = None,
) -> dict[str, pd.DataFrame]:
    """Write each protocol's Table 3 (CSV), ``table3.md`` and the Fig 12/13-like figures of a dataset.

    Parameters
    ----------
    summary_jsons, peaks_vtus : list of str
        Per case, in the same order: ``summary.json`` and ``peaks.vtu`` from :func:`pipeline.fe.case.run_case`.
    bone_axes_json : str
        Bone frame, for the view direction of the figures.
    settings : dict
        The validated ``fe`` config block.
    force_threshold_N : float
        ``fall.fracture_threshold_per_hand_N``.
    table_csvs, fig_von_mises_pngs, fig_strain_pngs : list of str
        One per ``settings["load_protocols"]``, in that order.
    sensitivity_csv : str, optional
        :func:`pipeline.fe.sensitivity.write_sensitivity` output, shown in the Markdown.
    """
    summaries = [json.loads(Path(p).read_text()) for p in summary_jsons]
    protocols = [p for p in settings["load_protocols"] if p in LOAD_PROTOCOLS]
    tables = {}
    for name, csv_path, fig_vm, fig_eq in zip(protocols, table_csvs, fig_von_mises_pngs, fig_strain_pngs, strict=True):
        chosen = [i for i, s in enumerate(summaries) if s["load_protocol"] == name]
        tables[name] = table3([summaries[i] for i in chosen], force_threshold_N)
        write_csv(csv_path, tables[name])
        for _, r in tables[name].iterrows():
            if r["linear_range_exceeded"]:
                log.warning(
                    "%s, phi %g: %s; the fracture verdict is an extrapolation",
                    name,
                    r["phi_arm_deg"],
                    r["validity_note"],
                )
        _figures(
            [summaries[i] for i in chosen], [peaks_vtus[i] for i in chosen], bone_axes_json, settings, fig_vm, fig_eq
        )
    sensitivity = pd.read_csv(sensitivity_csv) if sensitivity_csv else None
    write_text(table_md, markdown(tables, settings, force_threshold_N, sensitivity))
    return tables


def _figures(summaries, peaks_vtus, bone_axes_json, settings, fig_von_mises_png, fig_strain_png) -> None:
    axes = read_axes(bone_axes_json)
    view = np.asarray(axes["third_axis" if settings["load_plane"] == "second_axis" else "second_axis"], dtype=float)
    meshes = [meshio.read(p) for p in peaks_vtus]
    order = np.argsort([s["phi_arm_deg"] for s in summaries], kind="stable")
    name = summaries[0]["load_protocol"]
    for path, field, label in (
        (fig_von_mises_png, "von_mises_MPa", "von Mises stress at its peak (MPa)"),
        (fig_strain_png, "equiv_strain", "equivalent strain at its peak (–)"),
    ):
        panels = [
            (f"{name}\nφ_arm = {summaries[i]['phi_arm_deg']:g}°", np.asarray(meshes[i].cell_data[field][0]))
            for i in order
        ]
        first = meshes[order[0]]
        export.surface_figure(
            path, first.points, first.cells[0].data, panels, view, np.asarray(axes["long_axis"]), label
        )
