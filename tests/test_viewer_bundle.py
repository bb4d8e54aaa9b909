"""The committed viewer bundle is what its sources and lock file build (npm ci + esbuild, docs/decisions.md)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

VIEWER = Path(__file__).resolve().parents[1] / "workflow" / "viewer"


def test_rebuilding_the_bundle_gives_the_committed_file(tmp_path):
    npm = shutil.which("npm")
    if npm is None:
        pytest.skip("npm is not installed (the committed bundle is used as it is)")
    work = tmp_path / "viewer"
    shutil.copytree(VIEWER, work, ignore=shutil.ignore_patterns("node_modules", "dist"))
    for args in (["ci", "--no-audit", "--no-fund"], ["run", "build"]):
        proc = subprocess.run([npm, *args], cwd=work, capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, f"npm {' '.join(args)}:\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}"
    built = (work / "dist" / "viewer.js").read_bytes()
    assert built == (VIEWER / "dist" / "viewer.js").read_bytes(), (
        "workflow/viewer/dist/viewer.js is stale: run `npm ci && npm run build` in workflow/viewer and commit it"
    )
