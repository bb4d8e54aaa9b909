"""The case files written beside the evaluation (``case.evaluate_and_write``) against the sequential path."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.config import validate_config
from pipeline.fe import case, dynamics, loads

FE_SCHEMA = Path(__file__).resolve().parents[1] / "config/schemas/fe.schema.yaml"
FILES = {"static": "static.vtu", "peaks": "peaks.vtu", "series": "series.pvd", "frames": "frames", "inp": "model.inp"}


def _files(directory: Path) -> dict:
    return {key: directory / name for key, name in FILES.items()}


def test_files_written_beside_the_evaluation_are_byte_identical_to_the_sequential_ones(tube, tmp_path):
    cfg = validate_config({"dt_s": 5e-4}, FE_SCHEMA)
    t_s = np.linspace(0.0, 0.02, 200)
    history = loads.load_history(t_s, 2000.0 * np.sin(np.pi * t_s / 0.02) ** 2, cfg["dt_s"], 0.2)
    u_unit, response, _ = dynamics.solve(tube, history.t_s, history.force_N, cfg)
    summary, table, strains = case.evaluate(tube, u_unit, response, history, cfg)
    case.write_case_files(tube, u_unit, response, summary, strains, history, cfg, _files(tmp_path / "sequential"))
    summary_overlapped, table_overlapped = case.evaluate_and_write(
        tube, u_unit, response, history, cfg, _files(tmp_path / "overlapped")
    )
    assert summary_overlapped == summary
    pd.testing.assert_frame_equal(table_overlapped, table, check_exact=True)
    written = sorted(p.relative_to(tmp_path / "sequential") for p in (tmp_path / "sequential").rglob("*.*"))
    assert len(written) == 4 + response.t_s[:: cfg["export_every_n_steps"]].size
    for name in written:
        assert (tmp_path / "overlapped" / name).read_bytes() == (tmp_path / "sequential" / name).read_bytes(), name
