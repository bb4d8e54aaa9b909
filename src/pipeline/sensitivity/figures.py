"""Bar chart of first-order and total Sobol' indices with their bootstrap confidence intervals."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

#: Axis labels of the inputs.
LABELS = {
    "v0_m_s": "$v_0$",
    "phi_arm_deg": "φ_arm",
    "k_y_N_m3": "$k_y$",
    "b_y_s_m": "$b_y$",
    "mass_kg": "mass",
    "height_m": "height",
    "modulus_scale": "E scale",
}
TITLES = {"grf_peak_per_hand_N": "peak GRF per hand", "strain_factor_of_risk": "strain factor of risk"}


def indices_figure(table: pd.DataFrame, confidence_level: float):
    """One panel per output (and load protocol) of ``table`` (one size N), two panels a row."""
    keys = [key for key in ("output", "load_protocol") if key in table]
    groups = list(table.groupby(keys, sort=False, dropna=False))
    ncols = min(2, len(groups))
    nrows = -(-len(groups) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(5.6 * ncols, 3.8 * nrows), squeeze=False)
    for ax in axes.flat[len(groups) :]:
        ax.set_visible(False)
    for ax, (values, rows) in zip(axes.flat, groups):
        values = values if isinstance(values, tuple) else (values,)
        output = values[0]
        protocol = values[1] if len(values) > 1 and isinstance(values[1], str) and values[1] else None
        x = np.arange(len(rows))
        for offset, key, label in ((-0.2, "S1", "first order $S_1$"), (0.2, "ST", "total $S_T$")):
            ax.bar(x + offset, rows[key], width=0.4, yerr=rows[f"{key}_conf"], capsize=3, label=label)
        ax.set_xticks(x, [LABELS.get(name, name) for name in rows["input"]])
        n = int(rows["base_samples"].iloc[0])
        title = TITLES.get(output, output) + (f", {protocol}" if protocol else "")
        ax.set(
            ylim=(min(0.0, float(rows["S1"].min()) - 0.05), 1.0),
            ylabel="Sobol' index",
            title=f"{title}\n(N = {n}, {100 * confidence_level:g} % CI)",
        )
        ax.axhline(0.0, color="k", lw=0.5)
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
