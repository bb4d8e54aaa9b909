"""Fixtures shared by the tests: the phantom and its mesh-stage products, built once per session."""

from __future__ import annotations

from functools import cache

import pytest
from mesh_helpers import segment

from pipeline.config import validate_config
from pipeline.ct.phantom import forearm_phantom
from pipeline.mesh.surface import bone_surface
from pipeline.mesh.tetmesh import tetrahedralize


@cache
def _config():
    return validate_config({"datasets": {"phantom": {"phantom": {"seed": 0}}}})


@cache
def _phantom(seed: int, distal_end: str):
    return forearm_phantom(seed, distal_end=distal_end)


@cache
def _segmentation():
    return segment(_phantom(0, "first_slice"), _config())


@cache
def _surface():
    return bone_surface(_segmentation().mask, _phantom(0, "first_slice").affine, _config()["surface"])


@cache
def _mesh():
    verts, faces, _ = _surface()
    m = _config()["mesh"]
    return tetrahedralize(
        verts,
        faces,
        target_elements=m["target_elements"],
        algorithm=m["algorithm"],
        optimize_netgen=m["optimize_netgen"],
        tolerance=m["element_count_tolerance"],
    )


@pytest.fixture(scope="session")
def mesh_config():
    """Schema defaults of the mesh-stage blocks (with a minimal datasets block)."""
    return _config()


@pytest.fixture(scope="session")
def phantom():
    return _phantom(0, "first_slice")


@pytest.fixture(scope="session")
def phantom_reversed():
    """Another seed, with the wrist at the last slice."""
    return _phantom(1, "last_slice")


@pytest.fixture(scope="session")
def phantom_segmentation():
    return _segmentation()


@pytest.fixture(scope="session")
def phantom_surface():
    return _surface()


@pytest.fixture(scope="session")
def phantom_mesh():
    return _mesh()
