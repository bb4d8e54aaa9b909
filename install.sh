#!/usr/bin/env bash
# Set-up on a fresh Debian/Ubuntu machine: system libraries, then a virtualenv in .venv with this
# package and its test tools. Used by the README's two commands and by CI (.ci/run).
set -euo pipefail
cd "$(dirname "$0")"

if command -v apt-get >/dev/null 2>&1; then
    SUDO=""
    [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -qq
    # calculix-ccx: the independent FE reference the tests compare against;
    # libsuitesparse-dev + OpenBLAS: CHOLMOD (scikit-sparse builds against them);
    # the GL/X client libraries: needed to import gmsh's wheel on a headless machine;
    # slurm-wlm + munge: the one-node Slurm of tests/test_slurm_e2e.py (scripts/slurm-single-node.sh starts it);
    # chromium: the real browser tests/test_viewer_browser.py drives through playwright (software WebGL).
    $SUDO apt-get install -y -qq calculix-ccx libsuitesparse-dev libopenblas0-pthread \
        libglu1-mesa libxcursor1 libxinerama1 libxft2 libxrender1 slurm-wlm munge chromium >/dev/null
fi

python3 -m venv .venv
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -e ".[test]"
