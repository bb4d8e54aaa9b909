"""Sobol' indices by Saltelli's design (SALib) and exceedance probabilities by Monte Carlo.

The design of N base samples has N (D + 2) rows (first-order and total
indices only): per base sample the rows A, AB_1 … AB_D, B. SALib builds A and
B from one scrambled Sobol' sequence of dimension 2D, so the first n (D + 2)
rows of a design of N ≥ n base samples are the design of n: indices for N/4,
N/2 and N come from one set of model runs, and their differences show the
convergence of doubling the samples.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
from SALib.analyze import sobol as sobol_analyze
from SALib.sample import sobol as sobol_sample
from scipy import stats

INDEX_COLUMNS = ["output", "input", "base_samples", "S1", "S1_conf", "ST", "ST_conf"]


def problem(ranges: dict[str, tuple[float, float]]) -> dict:
    """SALib problem of independent uniform inputs ``name → (low, high)``, in the dict's order.

    Raises
    ------
    ValueError
        ``low >= high`` (the message names the input).
    """
    for name, (low, high) in ranges.items():
        if not low < high:
            raise ValueError(f"config key sensitivity.inputs.{name}: low {low:g} must be below high {high:g}")
    return {
        "num_vars": len(ranges),
        "names": list(ranges),
        "bounds": [[float(low), float(high)] for low, high in ranges.values()],
    }


def design(prob: dict, base_samples: int, seed: int) -> np.ndarray:
    """Saltelli design of ``base_samples`` (a power of 2) for first-order and total indices.

    Returns
    -------
    ndarray, shape (base_samples (D + 2), D)
    """
    if base_samples < 2 or base_samples & (base_samples - 1):
        raise ValueError(f"config key sensitivity.base_samples: {base_samples} is not a power of 2")
    return sobol_sample.sample(prob, base_samples, calc_second_order=False, scramble=True, seed=seed)


def indices(
    prob: dict,
    y: np.ndarray,
    output: str,
    base_samples: list[int],
    bootstrap_resamples: int,
    confidence_level: float,
    seed: int,
) -> pd.DataFrame:
    """First-order and total Sobol' indices with bootstrap confidence half-widths, for each prefix size.

    Parameters
    ----------
    prob : dict
        :func:`problem`.
    y : ndarray, shape (N (D + 2),)
        Model output on :func:`design` rows.
    output : str
        Name of the output (a column of the result).
    base_samples : list of int
        Prefix sizes n ≤ N whose indices to compute (each uses the first n (D + 2) rows).
    bootstrap_resamples, confidence_level, seed
        SALib's bootstrap of the confidence interval (``S1_conf`` is the half-width).

    Returns
    -------
    pandas.DataFrame
        :data:`INDEX_COLUMNS`, one row per input and prefix size.
    """
    d = prob["num_vars"]
    y = np.asarray(y, dtype=float)
    if y.size % (d + 2):
        raise ValueError(f"{output}: {y.size} values are not a multiple of D + 2 = {d + 2}")
    rows = []
    for n in base_samples:
        if n * (d + 2) > y.size:
            raise ValueError(f"{output}: {n} base samples need {n * (d + 2)} values, have {y.size}")
        result = sobol_analyze.analyze(
            prob,
            y[: n * (d + 2)],
            calc_second_order=False,
            num_resamples=bootstrap_resamples,
            conf_level=confidence_level,
            seed=seed,
        )
        for i, name in enumerate(prob["names"]):
            rows.append(
                {
                    "output": output,
                    "input": name,
                    "base_samples": n,
                    "S1": float(result["S1"][i]),
                    "S1_conf": float(result["S1_conf"][i]),
                    "ST": float(result["ST"][i]),
                    "ST_conf": float(result["ST_conf"][i]),
                }
            )
    return pd.DataFrame(rows, columns=INDEX_COLUMNS)


def convergence(table: pd.DataFrame) -> pd.DataFrame:
    """Largest change of S1 and ST per output (and ``load_protocol``, if a column) between each prefix size
    and its double."""
    keys = [key for key in ("output", "load_protocol") if key in table]
    rows = []
    for values, group in table.groupby(keys, sort=False, dropna=False):
        values = values if isinstance(values, tuple) else (values,)
        sizes = sorted(group["base_samples"].unique())
        for small, large in zip(sizes[:-1], sizes[1:]):
            a = group[group["base_samples"] == small].set_index("input")
            b = group[group["base_samples"] == large].set_index("input")
            rows.append(
                {
                    **dict(zip(keys, values)),
                    "from_base_samples": int(small),
                    "to_base_samples": int(large),
                    "max_change_S1": float((b["S1"] - a["S1"]).abs().max()),
                    "max_change_ST": float((b["ST"] - a["ST"]).abs().max()),
                    "max_conf_S1": float(b["S1_conf"].max()),
                    "max_conf_ST": float(b["ST_conf"].max()),
                }
            )
    columns = [*keys, "from_base_samples", "to_base_samples", "max_change_S1", "max_change_ST"]
    return pd.DataFrame(rows, columns=[*columns, "max_conf_S1", "max_conf_ST"])


def uniform_samples(prob: dict, n: int, seed: int) -> np.ndarray:
    """``n`` independent (pseudo-random, not quasi-random) draws of the inputs, shape (n, D)."""
    rng = np.random.default_rng(seed)
    low, high = np.array(prob["bounds"]).T
    return low + (high - low) * rng.random((n, prob["num_vars"]))


def exceedance_probability(values: np.ndarray, threshold: float, confidence_level: float) -> dict:
    """P(value ≥ threshold) from independent samples with its exact (Clopper–Pearson) interval.

    Examples
    --------
    >>> p = exceedance_probability(np.array([0.5, 1.5, 2.0, 0.1]), 1.0, 0.95)
    >>> p["probability"], p["exceeding"], p["samples"]
    (0.5, 2, 4)
    """
    values = np.asarray(values, dtype=float)
    n = values.size
    k = int(np.count_nonzero(values >= threshold))
    alpha = 1.0 - confidence_level
    low = 0.0 if k == 0 else float(stats.beta.ppf(alpha / 2.0, k, n - k + 1))
    high = 1.0 if k == n else float(stats.beta.ppf(1.0 - alpha / 2.0, k + 1, n - k))
    return {
        "probability": k / n,
        "ci_low": low,
        "ci_high": high,
        "confidence_level": confidence_level,
        "exceeding": k,
        "samples": n,
        "standard_error": math.sqrt(k / n * (1.0 - k / n) / n),
    }
