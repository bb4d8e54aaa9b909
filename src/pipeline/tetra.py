"""Geometry of tetrahedra, shared by the mesh stage and the deck writer (which may import no stage)."""

from __future__ import annotations

import numpy as np


def tet_volumes_mm3(points_mm: np.ndarray, tets: np.ndarray) -> np.ndarray:
    """Signed volumes (mm³) of 4-node tetrahedra; positive for VTK/gmsh orientation."""
    x = points_mm[tets[:, :4]]
    return np.einsum("ij,ij->i", np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]), x[:, 3] - x[:, 0]) / 6.0
