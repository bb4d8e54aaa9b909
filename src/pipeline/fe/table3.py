"""Table 3 of the paper (peak von Mises stress and strain per φ_arm) and the fracture assessment."""

from __future__ import annotations

import json
from pathlib import Path

import meshio
import numpy as np
import pandas as pd

from pipeline.atomic import write_text
from pipeline.fe import export
from pipeline.fe.model import read_axes
from pipeline.io import write_csv

#: Table 3 of Biesiacki et al. (2018): φ_arm → (σ_vM MPa, t s, strain, t s), Ansys transient.
PAPER_TABLE3 = {
    0.0: (65.54, 0.122, 0.0154, 0.126),
    15.0: (78.88, 0.132, 0.0186, 0.132),
    30.0: (148.58, 0.124, 0.0363, 0.124),
}


def table_row(summary: dict) -> dict:
    """One Table 3 row from a case's ``summary.json`` content."""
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
    row["static_robust_von_mises_MPa"] = summary["static"]["robust_von_mises_MPa"]
    row["dynamic_amplification"] = summary["dynamic_amplification_robust_von_mises"]
    row["first_frequency_Hz"] = summary["natural_frequencies_Hz"][0]
    row.update(summary["max_volume_fraction_above_yield"])
    row["force_factor_of_risk"] = summary["force_factor_of_risk"]
    row["force_criterion_fracture"] = summary["force_factor_of_risk"] >= 1.0
    row["strain_factor_of_risk"] = summary["strain_factor_of_risk"]
    row["strain_criterion_fracture"] = summary["strain_factor_of_risk"] >= 1.0
    row["same_region"] = vm["robust_region"] == eq["robust_region"]
    return row


def table3(summaries: list[dict]) -> pd.DataFrame:
    """Table 3: one row per case, sorted by φ_arm."""
    return (
        pd.DataFrame([table_row(s) for s in summaries]).sort_values("phi_arm_deg", kind="stable").reset_index(drop=True)
    )


def markdown(table: pd.DataFrame, settings: dict) -> str:
    """Human-readable Table 3 with the paper's values beside ours and the fracture assessment."""
    lines = [
        "# Table 3: peak von Mises stress and equivalent strain of the radius",
        "",
        "Raw: largest element value anywhere; robust: "
        + (
            f"volume-weighted mean over the worst {settings['robust']['volume_mm3']:g} mm³"
            if settings["robust"]["statistic"] == "worst_volume"
            else f"volume-weighted {settings['robust']['percentile']:g}th percentile"
        )
        + " of the elements touching neither fixed nor loaded nodes nor lying within"
        + f" {settings['robust']['end_margin_mm']:g} mm"
        " of those regions. Site: distance from the distal end in % of bone length.",
        "",
        "| φ_arm (°) | peak GRF (N) | σ_vM raw (MPa) | t (s) | σ_vM robust (MPa) | t (s) | site (%) | region "
        "| ε_eq raw | t (s) | ε_eq robust | t (s) | site (%) | region | paper σ_vM (MPa) | t (s) | paper ε | t (s) |",
        "|" + "---|" * 18,
    ]
    for _, r in table.iterrows():
        paper = PAPER_TABLE3.get(float(r["phi_arm_deg"]))
        paper_cells = " | ".join(f"{v:g}" for v in paper) if paper else "– | – | – | –"
        lines.append(
            f"| {r['phi_arm_deg']:g} | {r['peak_grf_N']:.0f} | {r['max_von_mises_MPa']:.2f} "
            f"| {r['t_max_von_mises_s']:.4f} | {r['robust_von_mises_MPa']:.2f} | {r['t_robust_von_mises_s']:.4f} "
            f"| {r['robust_von_mises_site_pct']:.1f} | {r['robust_von_mises_region']} | {r['max_equiv_strain']:.4f} "
            f"| {r['t_max_equiv_strain_s']:.4f} | {r['robust_equiv_strain']:.4f} | {r['t_robust_equiv_strain_s']:.4f} "
            f"| {r['robust_equiv_strain_site_pct']:.1f} "
            f"| {r['robust_equiv_strain_region']} | {paper_cells} |"
        )
    fracture = settings["fracture"]
    lines += [
        "",
        "## Fracture assessment",
        "",
        f"Force criterion: peak GRF against {fracture['force_threshold_N']:g} N. Strain criterion (Pistoia type): "
        f"fracture when more than {100 * fracture['critical_volume_fraction']:g} % of the bone volume exceeds an "
        f"equivalent strain of {fracture['yield_strains'][0]:g}; "
        "factor of risk = applied load / load that meets the criterion.",
        "",
        "| φ_arm (°) | force factor of risk | force criterion | strain factor of risk | strain criterion | "
        + " | ".join(f"volume > {y:g} (%)" for y in fracture["yield_strains"])
        + " | stress and strain site in the same region | dynamic amplification | first frequency (Hz) |",
        "|" + "---|" * (8 + len(fracture["yield_strains"])),
    ]
    for _, r in table.iterrows():
        fractions = " | ".join(f"{100 * r[f'volume_fraction_above_{y:g}']:.2f}" for y in fracture["yield_strains"])
        lines.append(
            f"| {r['phi_arm_deg']:g} | {r['force_factor_of_risk']:.3f} "
            f"| {'fracture' if r['force_criterion_fracture'] else 'no fracture'} "
            f"| {r['strain_factor_of_risk']:.3f} | {'fracture' if r['strain_criterion_fracture'] else 'no fracture'} "
            f"| {fractions} "
            f"| {'yes' if r['same_region'] else 'no'} "
            f"({r['robust_von_mises_region']} / {r['robust_equiv_strain_region']}) "
            f"| {r['dynamic_amplification']:.4f} | {r['first_frequency_Hz']:.1f} |"
        )
    return "\n".join(lines) + "\n"


def write_table3(
    summary_jsons: list[str],
    peaks_vtus: list[str],
    bone_axes_json: str,
    settings: dict,
    table_csv: str,
    table_md: str,
    fig_von_mises_png: str,
    fig_strain_png: str,
) -> pd.DataFrame:
    """Write Table 3 (CSV, Markdown) and the Fig 12/13-like figures of all cases of a dataset.

    Parameters
    ----------
    summary_jsons, peaks_vtus : list of str
        Per case, in the same order: ``summary.json`` and ``peaks.vtu`` from :func:`pipeline.fe.case.run_case`.
    bone_axes_json : str
        Bone frame, for the view direction of the figures.
    settings : dict
        The validated ``fe`` config block.
    """
    summaries = [json.loads(Path(p).read_text()) for p in summary_jsons]
    table = table3(summaries)
    write_csv(table_csv, table)
    write_text(table_md, markdown(table, settings))
    axes = read_axes(bone_axes_json)
    view = np.asarray(axes["third_axis" if settings["load_plane"] == "second_axis" else "second_axis"], dtype=float)
    meshes = [meshio.read(p) for p in peaks_vtus]
    order = np.argsort([s["phi_arm_deg"] for s in summaries], kind="stable")
    for path, field, label in (
        (fig_von_mises_png, "von_mises_MPa", "von Mises stress at its peak (MPa)"),
        (fig_strain_png, "equiv_strain", "equivalent strain at its peak (–)"),
    ):
        panels = [
            (f"φ_arm = {summaries[i]['phi_arm_deg']:g}°", np.asarray(meshes[i].cell_data[field][0])) for i in order
        ]
        first = meshes[order[0]]
        export.surface_figure(
            path, first.points, first.cells[0].data, panels, view, np.asarray(axes["long_axis"]), label
        )
    return table
