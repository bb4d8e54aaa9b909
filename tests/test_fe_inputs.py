"""Bad input to the FE stage: one clear line naming the file or config key, nothing written."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from pipeline.fe import geometry
from pipeline.fe.errors import FEInputError
from pipeline.fe.loads import load_history, read_grf
from pipeline.fe.model import build_model


def grf_table(contact_row: int = 5, n: int = 200, dt_s: float = 1e-3) -> pd.DataFrame:
    t_s = dt_s * np.arange(n)
    hand_y_m = np.maximum(0.0, (contact_row - np.arange(n)) * 0.01)
    after = np.clip((t_s - t_s[contact_row]) / 0.1, 0.0, 1.0)
    force = 2400.0 * np.sin(np.pi * after) ** 2
    return pd.DataFrame(
        {
            "t_s": t_s,
            "theta1_deg": 0.0,
            "theta2_deg": 0.0,
            "hand_y_m": hand_y_m,
            "hand_vy_m_s": 0.0,
            "grf_total_N": 2 * force,
            "grf_per_hand_N": force,
        }
    )


def test_grf_time_is_measured_from_the_first_contact_row(tmp_path):
    path = tmp_path / "grf.csv"
    grf_table(contact_row=5).to_csv(path, index=False)
    t_s, force_N = read_grf(path)
    assert t_s[0] == 0.0 and t_s.size == 195
    history = load_history(t_s, force_N, dt_s=1e-3, end_fraction_of_peak=0.2)
    assert history.peak_N == pytest.approx(2400.0)
    assert history.t_peak_s == pytest.approx(0.05)
    # sin²(π t / 0.1) falls below 20 % of its peak at t = 0.1 − asin(√0.2)·0.1/π ≈ 0.0852 s
    assert history.t_s[-1] == pytest.approx(0.086, abs=1e-9)
    assert np.allclose(np.diff(history.t_s), 1e-3)


@pytest.mark.parametrize(
    "damage, message",
    [
        (lambda t: t.assign(t_s=t.t_s.where(t.index != 50, t.t_s[49])), "t_s is not strictly increasing"),
        (lambda t: t.assign(grf_per_hand_N=t.grf_per_hand_N.where(t.index != 60, np.nan)), "NaN"),
        (lambda t: t.assign(hand_y_m=1.0), "no contact row"),
        (lambda t: t.drop(columns="grf_per_hand_N"), "column 'grf_per_hand_N' missing"),
    ],
)
def test_bad_grf_files_name_the_file_and_the_problem(tmp_path, damage, message):
    path = tmp_path / "grf.csv"
    damage(grf_table()).to_csv(path, index=False)
    with pytest.raises(FEInputError, match=message) as err:
        read_grf(path)
    assert str(path) in str(err.value) and "\n" not in str(err.value)


def test_missing_grf_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="grf.csv"):
        read_grf(tmp_path / "grf.csv")


def test_time_step_too_coarse_for_the_pulse_names_the_config_key():
    t_s = np.linspace(0.0, 0.2, 201)
    force_N = 2400.0 * np.sin(np.pi * np.clip(t_s / 0.1, 0, 1)) ** 2
    load_history(t_s, force_N, dt_s=0.0042, end_fraction_of_peak=0.2)  # 21 steps: accepted
    with pytest.raises(FEInputError, match=r"config key fe.dt_s: .* 18 steps"):
        load_history(t_s, force_N, dt_s=0.005, end_fraction_of_peak=0.2)


@pytest.fixture(scope="module")
def bar():
    return geometry.cylinder(4.0, 40.0, 2.5)


def build(bar, E_MPa=None, **kwargs):
    points, tets, axes = bar
    n = len(tets)
    options = dict(element_order=4, fixed_length_mm=2.0, load_length_mm=2.0, phi_arm_deg=0.0, source="radius.vtu")
    options.update(kwargs)
    E = np.full(n, 5000.0) if E_MPa is None else E_MPa
    return build_model(points, tets, E, np.full(n, 0.3), np.full(n, 1500.0), axes, **options)


def test_non_positive_modulus_names_the_mesh_file(bar):
    E_MPa = np.full(len(bar[1]), 5000.0)
    E_MPa[[3, 7]] = [0.0, -10.0]
    with pytest.raises(FEInputError, match=r"radius.vtu: cell data E_MPa must be > 0 everywhere \(2 elements"):
        build(bar, E_MPa=E_MPa)


def test_empty_fixed_region_names_the_config_key(bar):
    points, tets, axes = bar
    shifted = dict(axes, proximal_point_mm=[0.0, 0.0, -5.0])  # the bone starts 5 mm beyond the axis origin
    with pytest.raises(FEInputError, match="config key fe.fixed_length_mm: 2.0 mm"):
        build((points, tets, shifted))


def test_load_region_without_faces_names_the_config_key(bar):
    points, tets, axes = bar
    longer = dict(axes, length_mm=60.0)  # the distal end claimed 20 mm beyond the mesh
    with pytest.raises(FEInputError, match="config key fe.load_length_mm: no boundary face"):
        build((points, tets, longer))
