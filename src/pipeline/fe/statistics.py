"""Maxima that converge with mesh refinement, sites along the bone, volume fractions.

The raw element maximum of a stress field sits at the singular corner where
the fixed nodes meet the free surface and grows without bound as the mesh is
refined; Table 3 therefore also reports a robust maximum over the elements
away from the fixed and loaded regions (:meth:`pipeline.fe.model.FEModel.robust_elements`).
"""

from __future__ import annotations

import numpy as np

REGIONS = ("distal", "diaphysis", "proximal")


def _stable_order(values: np.ndarray) -> np.ndarray:
    """``np.argsort(values, kind="stable")``, 5× faster at 200k elements.

    numpy's (SIMD) quicksort, then each run of equal values (e.g. the exactly
    zero strain of elements inside the fixed region) put in index order, which
    is what the stable sort gives.
    """
    order = np.argsort(values)
    ordered = values[order]
    equal = ordered[1:] == ordered[:-1]
    if not equal.any():
        return order
    tied = np.zeros(values.size, dtype=bool)
    tied[1:] |= equal
    tied[:-1] |= equal
    run = np.cumsum(np.concatenate([[True], ~equal]))[tied]
    members = order[tied]
    order[tied] = members[np.lexsort((members, run))]
    return order


def weighted_quantile(values: np.ndarray, weights: np.ndarray, q: float) -> float:
    """Quantile ``q`` ∈ [0, 1] of ``values`` with ``weights`` (e.g. element volumes).

    The smallest value whose cumulative weight reaches ``q`` of the total.
    """
    order = _stable_order(values)
    cumulative = np.cumsum(weights[order])
    index = int(np.searchsorted(cumulative, q * cumulative[-1], side="left"))
    return float(values[order][min(index, values.size - 1)])


def weighted_quantiles(rows: np.ndarray, weights: np.ndarray, q: float) -> np.ndarray:
    """:func:`weighted_quantile` of each row of ``rows`` (k, n), e.g. one row per time step.

    For an upper quantile only the largest values matter: the m largest of every row are picked by one
    ``argpartition`` and sorted alone (m from 4 (1 − q) n, doubled for the rows where they carry too
    little weight); at 206k elements 2–3 ms per row instead of the full sort's 17 ms. The cumulative
    weight below them is the total less theirs, so a result can differ from :func:`weighted_quantile`
    only where ``q`` of the total falls within round-off of a cumulative weight.
    """
    rows = np.asarray(rows, dtype=float)
    weights = np.asarray(weights, dtype=float)
    k, n = rows.shape
    total = float(weights.sum())
    target = q * total
    out = np.empty(k)
    pending = np.arange(k)
    m = min(n, max(64, int(np.ceil(4.0 * (1.0 - q) * n))))
    while pending.size and m < n:
        values = rows[pending]
        top = np.argpartition(values, n - m, axis=1)[:, n - m :]
        top_values = np.take_along_axis(values, top, axis=1)
        ascending = np.argsort(top_values, axis=1)
        top_values = np.take_along_axis(top_values, ascending, axis=1)
        top_weights = weights[np.take_along_axis(top, ascending, axis=1)]
        below = total - top_weights.sum(axis=1)
        # the quantile is among the m largest only if the weight below them is short of the target (with a margin
        # for the round-off of the two ways of summing)
        found = below < target - 1e-12 * total
        cumulative = below[found, None] + np.cumsum(top_weights[found], axis=1)
        index = np.minimum(np.count_nonzero(cumulative < target, axis=1), m - 1)
        out[pending[found]] = top_values[found][np.arange(index.size), index]
        pending = pending[~found]
        m = min(n, 2 * m)
    for row in pending:
        out[row] = weighted_quantile(rows[row], weights, q)
    return out


def _worst_count(volumes: np.ndarray, volume_mm3: float) -> int:
    """Elements enough to hold ``volume_mm3`` whatever their values: that many of the smallest volume, plus one."""
    return int(np.ceil(volume_mm3 / volumes.min())) + 1 if volumes.min() > 0.0 else volumes.size


def _worst_first(values: np.ndarray, volumes: np.ndarray, volume_mm3: float, threshold: float | None = None):
    """The start of ``np.argsort(-values, kind="stable")`` that holds at least ``volume_mm3``.

    Sorting all 200k elements at each of 313 steps cost 20 s; the k largest
    (k elements of the smallest volume already exceed ``volume_mm3``) are found
    by partition, and every element tied with the k-th is kept, so the result is
    exactly the prefix of the full stable sort. ``threshold`` is that k-th largest
    value when the caller has it already (:func:`robust_maxima`).
    """
    k = _worst_count(volumes, volume_mm3)
    if k >= values.size:
        return _stable_order(-values)
    if threshold is None:
        threshold = np.partition(values, values.size - k)[values.size - k]
    candidates = np.flatnonzero(values >= threshold)
    return candidates[_stable_order(-values[candidates])]


def _worst_volume_mean(values: np.ndarray, volumes: np.ndarray, order: np.ndarray, volume_mm3: float) -> float:
    """Volume-weighted mean of the first elements of ``order`` (worst first) that hold ``volume_mm3``."""
    cumulative = np.cumsum(volumes[order])
    n = int(np.searchsorted(cumulative, volume_mm3, side="left")) + 1
    worst = order[:n]
    return float(np.average(values[worst], weights=volumes[worst]))


def _no_eligible_element() -> ValueError:
    return ValueError(
        "config key fe.robust.end_margin_mm: no element lies outside the fixed and loaded regions and their margins"
    )


def robust_max(values: np.ndarray, volumes_mm3: np.ndarray, eligible: np.ndarray, statistic: dict) -> float:
    """Robust maximum of an element field over the ``eligible`` elements.

    Parameters
    ----------
    values : ndarray, shape (n_elements,)
    volumes_mm3 : ndarray, shape (n_elements,)
    eligible : ndarray of bool, shape (n_elements,)
    statistic : dict
        ``{"statistic": "percentile", "percentile": p}`` – volume-weighted
        p-th percentile; ``{"statistic": "worst_volume", "volume_mm3": v}`` –
        volume-weighted mean over the worst ``v`` mm³.
    """
    values, volumes = values[eligible], volumes_mm3[eligible]
    if values.size == 0:
        raise _no_eligible_element()
    if statistic["statistic"] == "percentile":
        return weighted_quantile(values, volumes, statistic["percentile"] / 100.0)
    order = _worst_first(values, volumes, statistic["volume_mm3"])
    return _worst_volume_mean(values, volumes, order, statistic["volume_mm3"])


def robust_maxima(rows: np.ndarray, volumes_mm3: np.ndarray, eligible: np.ndarray, statistic: dict) -> np.ndarray:
    """:func:`robust_max` of each row of ``rows`` (k, n_elements), e.g. one row per time step.

    The same values: ``worst_volume`` partitions all rows at once (one call instead of one per step) and
    then takes each row's candidates as :func:`robust_max` does; ``percentile`` is :func:`weighted_quantiles`.
    """
    values, volumes = np.asarray(rows, dtype=float)[:, eligible], volumes_mm3[eligible]
    if values.shape[1] == 0:
        raise _no_eligible_element()
    if statistic["statistic"] == "percentile":
        return weighted_quantiles(values, volumes, statistic["percentile"] / 100.0)
    volume_mm3 = statistic["volume_mm3"]
    n, k = values.shape[1], _worst_count(volumes, volume_mm3)
    thresholds = np.partition(values, n - k, axis=1)[:, n - k] if k < n else [None] * len(values)
    return np.array(
        [
            _worst_volume_mean(row, volumes, _worst_first(row, volumes, volume_mm3, threshold), volume_mm3)
            for row, threshold in zip(values, thresholds)
        ]
    )


def site_from_distal_pct(axial_mm: np.ndarray, length_mm: float) -> np.ndarray:
    """Distance from the distal end in % of bone length (0 distal, 100 proximal)."""
    return 100.0 * (length_mm - np.asarray(axial_mm)) / length_mm


def region(site_pct: float, distal_pct: float, proximal_pct: float) -> str:
    """Region of a site: ``distal`` within ``distal_pct`` % of the distal end, ``proximal`` within
    ``proximal_pct`` % of the proximal end, else ``diaphysis``."""
    if site_pct <= distal_pct:
        return "distal"
    if site_pct >= 100.0 - proximal_pct:
        return "proximal"
    return "diaphysis"


def volume_fraction_above(values: np.ndarray, volumes_mm3: np.ndarray, threshold: float) -> np.ndarray:
    """Fraction of the total volume whose value exceeds ``threshold``; ``values`` (n_elements, ...)."""
    above = np.asarray(values) > threshold
    return np.tensordot(volumes_mm3, above, axes=(0, 0)) / volumes_mm3.sum()
