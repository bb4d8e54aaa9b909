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
TITLES = {"grf_peak_per_hand_N": "peak GRF per hand", "strain_factor_of_risk": "strain factor of risk (radius)"}


def indices_figure(table: pd.DataFrame, confidence_level: float):
    """One panel per output of ``table`` (:data:`pipeline.sensitivity.sobol.INDEX_COLUMNS`, one size N)."""
    outputs = list(dict.fromkeys(table["output"]))
    fig, axes = plt.subplots(1, len(outputs), figsize=(5.2 * len(outputs), 3.8), squeeze=False)
    for ax, output in zip(axes[0], outputs):
        rows = table[table["output"] == output]
        x = np.arange(len(rows))
        for offset, key, label in ((-0.2, "S1", "first order $S_1$"), (0.2, "ST", "total $S_T$")):
            ax.bar(x + offset, rows[key], width=0.4, yerr=rows[f"{key}_conf"], capsize=3, label=label)
        ax.set_xticks(x, [LABELS.get(name, name) for name in rows["input"]])
        n = int(rows["base_samples"].iloc[0])
        ax.set(
            ylim=(min(0.0, float(rows["S1"].min()) - 0.05), 1.0),
            ylabel="Sobol' index",
            title=f"{TITLES.get(output, output)} (N = {n}, {100 * confidence_level:g} % CI)",
        )
        ax.axhline(0.0, color="k", lw=0.5)
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig
