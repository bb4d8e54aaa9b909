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


def _worst_first(values: np.ndarray, volumes: np.ndarray, volume_mm3: float) -> np.ndarray:
    """The start of ``np.argsort(-values, kind="stable")`` that holds at least ``volume_mm3``.

    Sorting all 200k elements at each of 313 steps cost 20 s; the k largest
    (k elements of the smallest volume already exceed ``volume_mm3``) are found
    by partition, and every element tied with the k-th is kept, so the result is
    exactly the prefix of the full stable sort.
    """
    k = int(np.ceil(volume_mm3 / volumes.min())) + 1 if volumes.min() > 0.0 else values.size
    if k >= values.size:
        return _stable_order(-values)
    threshold = np.partition(values, values.size - k)[values.size - k]
    candidates = np.flatnonzero(values >= threshold)
    return candidates[_stable_order(-values[candidates])]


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
        raise ValueError(
            "config key fe.robust.end_margin_mm: no element lies outside the fixed and loaded regions and their margins"
        )
    if statistic["statistic"] == "percentile":
        return weighted_quantile(values, volumes, statistic["percentile"] / 100.0)
    order = _worst_first(values, volumes, statistic["volume_mm3"])
    cumulative = np.cumsum(volumes[order])
    n = int(np.searchsorted(cumulative, statistic["volume_mm3"], side="left")) + 1
    worst = order[:n]
    return float(np.average(values[worst], weights=volumes[worst]))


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
