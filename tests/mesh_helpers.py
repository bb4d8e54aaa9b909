"""Plain helpers of the mesh tests (the fixtures are in conftest.py)."""

from __future__ import annotations

import numpy as np

from pipeline.mesh.segmentation import segment_bone, with_dataset_overrides


def segment(p, cfg, **override):
    """Run :func:`segment_bone` on a phantom with the schema defaults and ``override``."""
    settings = {**with_dataset_overrides(cfg["segmentation"], None), **override}
    keys = (
        "threshold_hu",
        "select",
        "seed_mm",
        "roi_mm",
        "separation_hu",
        "separation_mm",
        "min_elongation",
        "closing_iterations",
        "opening_iterations",
    )
    return segment_bone(p.hu, p.affine, **{k: settings[k] for k in keys})


def sphere_mask(radius_mm: float, spacing_mm=(1.0, 1.0, 1.0), shape=(40, 40, 40)):
    """Boolean ball (voxel centres within radius of the grid centre) and its diagonal affine."""
    spacing = np.asarray(spacing_mm, float)
    idx = np.indices(shape).reshape(3, -1).T
    centre = (np.asarray(shape) - 1) / 2.0
    inside = np.linalg.norm((idx - centre) * spacing, axis=1) <= radius_mm
    affine = np.diag([*spacing, 1.0])
    return inside.reshape(shape), affine
