"""A user's NIfTI volume and label map through the workflow, and bad inputs stopping it cleanly (issue 9)."""

from __future__ import annotations

import json

import nibabel
import numpy as np
import pytest
from workflow_utils import make_workdir, run_snakemake

from pipeline.ct.phantom import forearm_phantom

pytestmark = pytest.mark.e2e

LPS_TO_RAS = np.diag([-1.0, -1.0, 1.0, 1.0])
SEGMENTATION = "results/{ds}/segmentation"


def save_nifti(path, array, affine_lps, oriented=True):
    image = nibabel.Nifti1Image(array, LPS_TO_RAS @ affine_lps)
    code = 1 if oriented else 0
    image.set_qform(LPS_TO_RAS @ affine_lps, code)
    image.set_sform(LPS_TO_RAS @ affine_lps, code)
    nibabel.save(image, str(path))


@pytest.fixture(scope="module")
def user_files(tmp_path_factory):
    root = tmp_path_factory.mktemp("PATIENT_DOE_JANE")
    p = forearm_phantom(0, length_mm=80, pixel_mm=1.5, slice_mm=2.0, fov_mm=72)
    save_nifti(root / "ct.nii.gz", p.hu, p.affine)
    save_nifti(root / "flat.nii.gz", p.hu, p.affine, oriented=False)
    save_nifti(root / "seg.nii.gz", (p.labels == 1).astype(np.uint8) * 5, p.affine)
    return root, p


def test_volume_and_label_map_run_and_bad_inputs_stop_cleanly(tmp_path, user_files):
    root, p = user_files
    air_mm = (p.affine @ [1, 1, 1, 1.0])[:3].tolist()
    datasets = {
        "own": {"volume": str(root / "ct.nii.gz"), "mask": str(root / "seg.nii.gz"), "label": 5},
        "flat": {"volume": str(root / "flat.nii.gz")},
        "nolabel": {"volume": str(root / "ct.nii.gz"), "mask": str(root / "seg.nii.gz"), "label": 3},
        "air": {"volume": str(root / "ct.nii.gz"), "seed_mm": air_mm},
    }
    work = make_workdir(tmp_path, {"surface": {"target_triangles": 800}}, replace={"datasets": datasets})
    expected = {
        "flat": ("results/flat/ct/volume.nrrd", "config key datasets.flat.volume: flat.nii.gz has no orientation"),
        "nolabel": ("results/nolabel/segmentation/report.json", "config key datasets.nolabel.label: label 3 is absent"),
        "air": ("results/air/segmentation/report.json", "config key datasets.air.seed_mm: point"),
    }
    # one run for all (a DAG costs seconds): the good dataset completes, each bad one stops at its step
    targets = ["results/own/segmentation/qc.png", *(target for target, _ in expected.values())]
    proc = run_snakemake(work, "--keep-going", *targets, check=False)
    output = proc.stdout + proc.stderr
    assert proc.returncode != 0
    report = json.loads((work / "results/own/segmentation/report.json").read_text())
    assert report["selection"] == {"rule": "user label map", "label": 5}
    assert report["voxels"] == int((p.labels == 1).sum())
    assert (work / "results/own/segmentation/qc.png").stat().st_size > 30_000
    for sub in ("results", "logs"):
        for path in (work / sub).rglob("*"):
            if path.is_file() and path.suffix in (".json", ".log", ".txt", ".tsv"):
                assert "DOE_JANE" not in path.read_text(errors="replace"), path
    for name, (target, message) in expected.items():
        assert message in output, name
        stage = (work / target).parent
        assert not stage.exists() or not any(stage.iterdir()), name
    assert "HU there: soft tissue or air" in (work / "logs/air/mesh_segment.log").read_text()
