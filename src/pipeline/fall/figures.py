"""Figures of §5.2 (Figs 6–10) from the fall stage's CSV outputs.

Grid scenarios are picked by the grid values closest to the paper's
(v0 = 1.5 m/s, φ_arm = 15°), so the figures exist for any grid; titles give the
values actually drawn.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from pipeline.fall.scenarios import FIGURE_FILES, grid_scenario_name, subject_parameters  # noqa: E402
from pipeline.io import save_figure  # noqa: E402

PAPER_V0_M_S = 1.5
PAPER_PHI_ARM_DEG = 15.0
#: Peak GRF per hand quoted in §5.2 of the paper, (v0 [m/s], φ_arm [°]) -> N, drawn for comparison.
PAPER_PEAKS_PER_HAND_N = {
    (1.5, 0.0): 2374.0,
    (1.5, 15.0): 2400.0,
    (1.5, 30.0): 2486.0,
    (0.5, 15.0): 2246.0,
    (2.0, 15.0): 2534.0,
    (0.5, 0.0): 2217.0,
    (3.0, 0.0): 2898.0,
    (0.5, 30.0): 2335.0,
    (3.0, 30.0): 3000.0,
}


def grid_rows(summary: pd.DataFrame) -> pd.DataFrame:
    """Rows of ``summary`` that are grid scenarios (named ``v{v0:g}_phi{phi:g}``)."""
    names = [grid_scenario_name(v, p) for v, p in zip(summary["v0_m_s"], summary["phi_arm_deg"])]
    return summary[summary["scenario"] == pd.Series(names, index=summary.index)]


def nearest(values, target: float) -> float:
    """The value in ``values`` closest to ``target`` (the smaller one on a tie)."""
    values = np.unique(np.asarray(values, dtype=float))
    return float(values[np.argmin(np.abs(values - target))])


def _after_contact(grf: pd.DataFrame) -> pd.DataFrame:
    contact = int(np.argmax(grf["hand_y_m"].to_numpy() <= 0.0))
    out = grf.iloc[contact:].copy()
    out["t_after_contact_ms"] = 1e3 * (out["t_s"] - out["t_s"].iloc[0])
    return out


def _history_and_peaks(
    rows: pd.DataFrame,
    grf: dict[str, pd.DataFrame],
    label_column: str,
    symbol: str,
    unit: str,
    title: str,
    threshold_N: float,
):
    fig, (ax_history, ax_peaks) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [2, 1]})
    colors = plt.cm.viridis(np.linspace(0.0, 0.9, len(rows)))
    for color, (_, row) in zip(colors, rows.iterrows()):
        after = _after_contact(grf[row["scenario"]])
        ax_history.plot(
            after["t_after_contact_ms"], after["grf_per_hand_N"], color=color, label=f"{row[label_column]:g} {unit}"
        )
    ax_history.axhline(threshold_N, color="red", ls="--", lw=1, label=f"fracture threshold {threshold_N:g} N")
    ax_history.set(xlabel="time after hand contact [ms]", ylabel="GRF per hand $F_y$ [N]", title=f"(a) {title}")
    ax_history.legend(fontsize=8)
    positions = np.arange(len(rows))
    ax_peaks.bar(positions, rows["grf_peak_per_hand_N"], color=colors)
    ax_peaks.set_xticks(positions, [f"{v:g}" for v in rows[label_column]])
    ax_peaks.axhline(threshold_N, color="red", ls="--", lw=1)
    for x, peak in enumerate(rows["grf_peak_per_hand_N"]):
        ax_peaks.text(x, peak, f"{peak:.0f}", ha="center", va="bottom", fontsize=7)
    ax_peaks.set(xlabel=f"{symbol} [{unit}]", ylabel="peak GRF per hand $F_{y,max}$ [N]", title="(b) peaks")
    fig.tight_layout()
    return fig


def stick_figure(grf: pd.DataFrame, l1_m: float, l2_m: float, n_snapshots: int = 10):
    """Fig 7: the two-body model drawn at regular time intervals from the trip to the peak force."""
    peak = int(np.argmax(grf["grf_per_hand_N"].to_numpy()))
    times = np.linspace(0.0, grf["t_s"].iloc[peak], n_snapshots)
    rows = [int(np.argmin(np.abs(grf["t_s"].to_numpy() - t))) for t in times]
    fig, ax = plt.subplots(figsize=(7, 5))
    colors = plt.cm.plasma(np.linspace(0.0, 0.85, len(rows)))
    for color, i in zip(colors, rows):
        theta1 = math.radians(grf["theta1_deg"].iloc[i])
        arm = theta1 + math.radians(grf["theta2_deg"].iloc[i]) - math.pi  # absolute arm angle
        shoulder = np.array([l1_m * math.cos(theta1), l1_m * math.sin(theta1)])
        hand = shoulder + l2_m * np.array([math.cos(arm), math.sin(arm)])
        head = shoulder + 0.12 * np.array([math.cos(theta1), math.sin(theta1)])
        ax.plot([0.0, shoulder[0]], [0.0, shoulder[1]], color=color, lw=2.5)
        ax.plot([shoulder[0], hand[0]], [shoulder[1], hand[1]], color=color, lw=1.5)
        ax.add_patch(plt.Circle(head, 0.1, fill=False, color=color))
        ax.annotate(f"{1e3 * grf['t_s'].iloc[i]:.0f} ms", hand, fontsize=6, color=color)
    ax.axhline(0.0, color="k", lw=1)
    ax.set_aspect("equal")
    ax.set(xlabel="x [m]", ylabel="y [m]", title="snapshots from the trip to the peak GRF (body 1 thick, arms thin)")
    fig.tight_layout()
    return fig


def make_figures(
    summary_csv: str | Path,
    grf_csvs: dict[str, str],
    subject: dict,
    fracture_threshold_per_hand_N: float,
    out_dir: str | Path,
) -> dict[str, Path]:
    """Draw Figs 6–10 into ``out_dir`` (names in ``FIGURE_FILES``) and return their paths.

    Parameters
    ----------
    summary_csv : path
        ``results/fall/summary.csv``.
    grf_csvs : dict
        Scenario name → ``grf.csv`` path.
    subject : dict
        The ``fall.subject`` block (segment lengths for the stick figure; a person's through de Leva 1996).
    fracture_threshold_per_hand_N : float
        Drawn as a dashed line [N].
    out_dir : path
        ``results/fall/figures``.
    """
    summary = grid_rows(pd.read_csv(summary_csv))
    if summary.empty:
        raise ValueError(f"{summary_csv}: no grid scenario to plot (fall.grid is empty)")
    grf = {name: pd.read_csv(path) for name, path in grf_csvs.items()}
    out_dir = Path(out_dir)
    paths = {key: out_dir / name for key, name in FIGURE_FILES.items()}
    v0 = nearest(summary["v0_m_s"], PAPER_V0_M_S)
    phi = nearest(summary["phi_arm_deg"], PAPER_PHI_ARM_DEG)
    threshold = fracture_threshold_per_hand_N

    name = grid_scenario_name(v0, phi)
    after = _after_contact(grf[name])
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(after["t_after_contact_ms"], after["grf_per_hand_N"], label="per hand")
    ax.plot(after["t_after_contact_ms"], after["grf_total_N"], ls=":", label="both hands")
    ax.axhline(threshold, color="red", ls="--", lw=1, label=f"fracture threshold {threshold:g} N")
    ax.set(
        xlabel="time after hand contact [ms]",
        ylabel="GRF $F_y$ [N]",
        title=f"Fig 6: standing start, v0 = {v0:g} m/s, φ_arm = {phi:g}°",
    )
    ax.legend()
    fig.tight_layout()
    save_figure(fig, paths["fig6"])

    body = subject_parameters(subject)
    save_figure(stick_figure(grf[name], body["l1_m"], body["l2_m"]), paths["fig7"])

    rows = summary[np.isclose(summary["v0_m_s"], v0)].sort_values("phi_arm_deg")
    save_figure(
        _history_and_peaks(rows, grf, "phi_arm_deg", "φ_arm", "°", f"Fig 8: v0 = {v0:g} m/s", threshold), paths["fig8"]
    )
    rows = summary[np.isclose(summary["phi_arm_deg"], phi)].sort_values("v0_m_s")
    save_figure(
        _history_and_peaks(rows, grf, "v0_m_s", "$v_0$", "m/s", f"Fig 9: φ_arm = {phi:g}°", threshold), paths["fig9"]
    )

    fig, ax = plt.subplots(figsize=(7, 4.2))
    for phi_value, rows in summary.sort_values("v0_m_s").groupby("phi_arm_deg"):
        ax.plot(rows["v0_m_s"], rows["grf_peak_per_hand_N"], marker="o", label=f"φ_arm = {phi_value:g}°")
    paper = np.array([(v0_, peak) for (v0_, _), peak in PAPER_PEAKS_PER_HAND_N.items()])
    ax.plot(paper[:, 0], paper[:, 1], "kx", label="paper §5.2 (φ_arm 0/15/30°)")
    ax.axhline(threshold, color="red", ls="--", lw=1, label=f"fracture threshold {threshold:g} N")
    ax.set(
        xlabel="walking speed before the trip $v_0$ [m/s]",
        ylabel="peak GRF per hand $F_{y,max}$ [N]",
        title="Fig 10: peak GRF per hand",
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, paths["fig10"])
    return paths
