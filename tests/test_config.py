"""The config schema: defaults filled in, one-line errors naming the key."""

import re

import pytest
import yaml

from pipeline.config import SCHEMA_PATH, ConfigError, validate_config


def repo_config():
    return yaml.safe_load((SCHEMA_PATH.parent / "config.yaml").read_text())


def test_repository_config_is_valid_and_complete():
    filled = validate_config(repo_config())
    assert set(filled) == {
        "fall",
        "subjects",
        "datasets",
        "ct",
        "segmentation",
        "surface",
        "mesh",
        "materials",
        "fe",
        "sensitivity",
    }


def test_default_filling_is_idempotent():
    once = validate_config(repo_config())
    assert validate_config(once) == once


def test_unknown_top_level_key_is_named():
    with pytest.raises(ConfigError, match=r"^config key fal \(unknown key\)"):
        validate_config({"fal": {}})


@pytest.mark.parametrize(
    "text,key",
    [
        ("ct: {spacing_tolerance_mm: .nan}", r"ct\.spacing_tolerance_mm: nan"),  # NaN passes every min/max test
        ("ct: {blank_contrast_hu: .inf}", r"ct\.blank_contrast_hu: inf"),
        ("ct: {plausible_hu_range: [-.inf, 3000]}", r"ct\.plausible_hu_range\.0: -inf"),
        ("datasets: {x: {dicom_dir: /ct, seed_mm: [0, .NaN, 0]}}", r"datasets\.x\.seed_mm\.1: nan"),
        ("datasets: {x: {dicom_dir: /ct, threshold_hu: .nan}}", r"datasets\.x\.threshold_hu: nan"),
        ("fall: {fracture_threshold_per_hand_N: .nan}", r"fall\.fracture_threshold_per_hand_N: nan"),
    ],
)
def test_nan_and_infinity_are_refused_wherever_they_are(text, key):
    with pytest.raises(ConfigError, match=rf"^config key {key} is not a finite number$"):
        validate_config(yaml.safe_load(text))


@pytest.mark.parametrize(
    "entry,given",
    [
        ({"dicom_dir": "/ct", "phantom": {"seed": 1}}, "phantom and dicom_dir given"),
        ({"series_uid": "1.2"}, "none given"),
    ],
)
def test_a_dataset_is_a_phantom_or_a_dicom_dir(entry, given):
    # the schema may offer more kinds of input than these two; the message lists them all
    with pytest.raises(
        ConfigError, match=rf"^config key datasets\.x: give exactly one of phantom, dicom_dir(, \w+)* \({given}\)$"
    ):
        validate_config({"datasets": {"x": entry}})


@pytest.mark.parametrize(
    "ct,message",
    [
        ({"plausible_hu_range": [500, 3000]}, r"ct\.plausible_hu_range\.0: 500 is greater than the maximum of 0"),
        ({"plausible_hu_range": [-1000]}, r"ct\.plausible_hu_range: \[-1000\] is too short"),
        ({"max_volume_mb": 0}, r"ct\.max_volume_mb: 0 is less than or equal to the minimum of 0"),
        ({"max_blanked_fraction": 1.5}, r"ct\.max_blanked_fraction: 1\.5 is greater than the maximum of 1"),
    ],
)
def test_ingest_limits(ct, message):
    with pytest.raises(ConfigError, match=rf"^config key {message}$"):
        validate_config({"ct": ct})


def test_the_workflow_names_the_config_file_of_a_bad_value(tmp_path):
    """Snakemake stops before any job with one line: the --configfile by name, then the key."""
    from workflow_utils import make_workdir, run_snakemake

    work = make_workdir(tmp_path)
    bad = work / "config" / "forearm.yaml"
    bad.write_text("datasets: {x: {dicom_dir: /ct, phantom: {seed: 1}}}\n")
    proc = run_snakemake(work, "-n", "--configfile", "config/forearm.yaml", check=False)
    assert proc.returncode != 0
    line = (
        rf"{re.escape(str(bad))}: config key datasets\.x: "
        r"give exactly one of phantom, dicom_dir(, \w+)* \(phantom and dicom_dir given\)"
    )
    assert [text for text in proc.stderr.splitlines() if re.fullmatch(line, text)] and "PosixPath" not in proc.stderr
    assert not (work / "results").exists()
