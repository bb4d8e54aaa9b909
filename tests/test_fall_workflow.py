"""The fall rules run for real in a temporary copy; re-runs follow exactly the config and code they read."""

import re
import shutil

import pandas as pd
import pytest
import yaml
from workflow_utils import REPO, make_workdir, run_snakemake

pytestmark = pytest.mark.e2e

SMALL = {"fall": {"grid": {"v0_m_s": [1.5], "phi_arm_deg": [0, 15]}, "window_after_contact_s": 0.2}}
FALL_RULES = {"fall_simulate", "fall_summary", "fall_table2", "fall_figures", "fall_all"}


def planned_rules(work):
    """Rules that ``snakemake --dry-run fall_all`` would run."""
    out = run_snakemake(work, "--dry-run", "fall_all").stdout
    return set(re.findall(r"^(?:local)?rule (\w+):", out, flags=re.M))


@pytest.fixture(scope="module")
def workflow_run(tmp_path_factory):
    """A full run of the fall rules, importing the library from a copy of src/ (so tests may edit it)."""
    tmp = tmp_path_factory.mktemp("fall")
    work = make_workdir(tmp, overrides=SMALL)
    shutil.copytree(REPO / "src" / "pipeline", work / "src" / "pipeline")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("PYTHONPATH", str(work / "src"))
        run_snakemake(work, "fall_all")
        yield work


def test_outputs_reproduce_the_paper(workflow_run):
    fall = workflow_run / "results" / "fall"
    summary = pd.read_csv(fall / "summary.csv").set_index("scenario")
    assert list(summary.index) == ["v1.5_phi0", "v1.5_phi15", "calibration_1m"]
    assert summary.loc["v1.5_phi0", "grf_peak_per_hand_N"] == pytest.approx(2374, rel=0.03)
    assert summary.loc["v1.5_phi15", "grf_peak_per_hand_N"] == pytest.approx(2400, rel=0.03)
    assert summary.loc["v1.5_phi15", "theta2max_deg"] == pytest.approx(83.55, abs=0.05)
    assert (summary.loc["v1.5_phi15", "T_s"], summary.loc["v1.5_phi15", "lambda_1_s"]) == (0.58, 2.70)
    # §4.3 calibration fall: lands with the arm ≈ 15° past vertical, no walking speed
    assert summary.loc["calibration_1m", "v0_m_s"] == 0 and pd.isna(summary.loc["calibration_1m", "T_s"])
    grf = pd.read_csv(fall / "v1.5_phi15" / "grf.csv")
    contact = grf[grf["hand_y_m"] <= 0].iloc[0]
    assert contact["hand_y_m"] == 0.0
    assert contact["t_s"] == pytest.approx(summary.loc["v1.5_phi15", "t_contact_s"], abs=1e-9)
    assert grf["t_s"].iloc[-1] - contact["t_s"] == pytest.approx(0.2, abs=1e-9)
    assert grf["grf_per_hand_N"].max() == pytest.approx(summary.loc["v1.5_phi15", "grf_peak_per_hand_N"], rel=1e-9)
    table2 = pd.read_csv(fall / "table2.csv")
    assert len(table2) == 12 and set(table2["phi_arm_deg"]) == {0, 15}
    for png in (fall / "figures").iterdir():
        assert png.read_bytes()[:4] == b"\x89PNG" and png.stat().st_size > 10_000
    assert len(list((fall / "figures").iterdir())) == 5


def set_config(work, **fall_changes):
    path = work / "config" / "config.yaml"
    config = yaml.safe_load(path.read_text())
    for dotted, value in fall_changes.items():
        node = config["fall"]
        *parents, leaf = dotted.split("__")
        for key in parents:
            node = node.setdefault(key, {})
        node[leaf] = value
    path.write_text(yaml.safe_dump(config, sort_keys=False))


def test_reruns_follow_config_and_library_code(workflow_run):
    work = workflow_run
    config_text = (work / "config" / "config.yaml").read_text()
    assert planned_rules(work) == set()

    set_config(work, contact__b_y_s_m=0.5)  # the fall before contact, hence Table 2, does not depend on it
    assert planned_rules(work) == FALL_RULES - {"fall_table2"}
    (work / "config" / "config.yaml").write_text(config_text)

    set_config(work, fracture_threshold_per_hand_N=2500.0)
    assert planned_rules(work) == {"fall_summary", "fall_figures", "fall_all"}
    (work / "config" / "config.yaml").write_text(config_text)

    figures = work / "src" / "pipeline" / "fall" / "figures.py"
    figures.write_text(figures.read_text() + "\n# edited\n")
    assert planned_rules(work) == {"fall_figures", "fall_all"}
    model = work / "src" / "pipeline" / "fall" / "model.py"
    model.write_text(model.read_text() + "\n# edited\n")
    assert planned_rules(work) == FALL_RULES


@pytest.mark.parametrize(
    "fall, message",
    [
        ({"subject": {"m2_kg": -7.4}}, "config key fall.subject.m2_kg: -7.4 is less than or equal to the minimum of 0"),
        (
            {"grid": {"v0_m_s": [1.2]}},
            "config key fall.mode: scenario v1.2_phi0 has v0_m_s = 1.2, which is not in fall.table2",
        ),
    ],
)
def test_bad_config_fails_before_any_job(tmp_path, fall, message):
    work = make_workdir(tmp_path, overrides={"fall": fall})
    proc = run_snakemake(work, "fall_all", check=False)
    assert proc.returncode != 0
    assert message in proc.stderr + proc.stdout
    assert not (work / "results").exists() and not (work / "logs").exists()


def test_scenario_that_never_lands_fails_without_output(tmp_path):
    work = make_workdir(
        tmp_path,
        overrides={
            "fall": {
                "grid": {"v0_m_s": [1.5], "phi_arm_deg": [15]},
                "t_max_s": 1.0,
                "custom_scenarios": {"arms_up": {"theta2_const_deg": 170.0}},
            }
        },
    )
    proc = run_snakemake(work, "results/fall/summary.csv", check=False)
    assert proc.returncode != 0
    assert "fall scenario arms_up: the hand never reaches the ground within t_max_s = 1 s" in proc.stderr
    assert not list((work / "results").rglob("*.csv"))
