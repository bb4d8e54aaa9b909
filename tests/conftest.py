"""Fixtures shared by the tests: the phantom and its mesh-stage products, built once per session; the reduced
whole-workflow run."""

from __future__ import annotations

import os
from functools import cache

import numpy as np
import pytest
from mesh_helpers import segment
from workflow_utils import REDUCED, BackgroundRun, make_workdir

from pipeline.config import validate_config
from pipeline.ct.phantom import forearm_phantom
from pipeline.fe import geometry
from pipeline.fe.model import build_model
from pipeline.mesh.surface import bone_surface
from pipeline.mesh.tetmesh import tetrahedralize


@pytest.fixture(scope="session", autouse=True)
def no_slurm_probe_in_local_runs():
    """Every ``snakemake`` process imports the installed Slurm executor plugin, which runs ``scontrol show config``
    at import (to word a help text). With slurm-wlm installed but no controller running (on this machine before
    and after tests/test_slurm_e2e.py), that call waits ~9 s for its timeout: in every dry run and every local run
    of the tests, none of which uses Slurm. An empty SLURM_CONF makes scontrol fail at once. test_slurm_e2e.py
    gives sbatch, squeue and its Slurm run the machine's configuration back (workflow_utils.slurm_env).
    """
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("SLURM_CONF", os.devnull)
        yield


@pytest.fixture(scope="session")
def reduced_run_started(tmp_path_factory):
    """The whole workflow (``rule all``) on workflow_utils.REDUCED, started in the background: a test that has
    something else to do meanwhile (test_slurm_e2e.py) asks for this, then for ``reduced_run``."""
    run = BackgroundRun(make_workdir(tmp_path_factory.mktemp("reduced"), REDUCED))
    yield run
    run.stop()


@pytest.fixture(scope="session")
def slurm_run_started(reduced_run_started, tmp_path_factory):
    """test_slurm_e2e.py's one-node Slurm cluster and its run of REDUCED, in a background thread (a few minutes
    that are mostly waiting: sbatch, the Snakemake starts inside each job, status polls)."""
    from test_slurm_e2e import SlurmRun

    run = SlurmRun(make_workdir(tmp_path_factory.mktemp("slurm"), REDUCED))
    yield run
    run.stop()


@pytest.fixture(scope="session", autouse=True)
def long_runs_start_first(request, no_slurm_probe_in_local_runs):
    """When the session selects test_slurm_e2e.py, its Slurm run and the local reference start with the session and
    run beside the other tests (which leave a core idle most of the time) instead of before the module's tests."""
    if any(item.path.name == "test_slurm_e2e.py" for item in request.session.items):
        request.getfixturevalue("slurm_run_started")


@pytest.fixture(scope="session")
def reduced_run(reduced_run_started):
    """The working directory of one clean run of the whole workflow on REDUCED, shared (read-only) by
    test_workflow_e2e.py, test_slurm_e2e.py (the local reference) and test_viewer_browser.py (the page)."""
    return reduced_run_started.result()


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


@pytest.fixture(scope="module")
def tube():
    """A bowed hollow tube with random heterogeneous E and density, 10-node, loaded at φ_arm 30° (FE tests)."""
    points, tets, axes = geometry.curved_tube(
        outer_radius_mm=8.0, inner_radius_mm=4.0, length_mm=120.0, bow_mm=5.0, size_mm=4.0
    )
    rng = np.random.default_rng(3)
    n = len(tets)
    return build_model(
        points,
        tets,
        rng.uniform(600.0, 12000.0, n),
        np.full(n, 0.3),
        rng.uniform(1000.0, 1900.0, n),
        axes,
        element_order=10,
        fixed_length_mm=8.0,
        load_length_mm=4.0,
        phi_arm_deg=30.0,
    )
