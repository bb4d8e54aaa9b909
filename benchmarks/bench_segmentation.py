"""Time the whole-bone segmentation of a 512 × 512 × 300 series (issue 9: goal ≤ 20 s on 2 cores, ≤ 4 GB).

Run: ``python benchmarks/bench_segmentation.py [--case lower_leg|forearm]``. The lower-leg phantom
(1 mm slices, tibia + fibula + talus + femur, 300 slices) or the forearm phantom is generated on its
own field of view and padded with air to a 512 × 512 in-plane matrix at 0.977 mm (a full scanner
field of view), then ``run_segmentation`` (segmentation + threshold-stability re-run + end, edge and
metal checks + writing) is timed in a fresh process, whose peak resident memory is reported.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CHILD = """
import json, resource, sys, time
from pipeline.config import validate_config
from pipeline.mesh.segmentation import run_segmentation, with_dataset_overrides
d, seed = sys.argv[1], json.loads(sys.argv[2])
cfg = validate_config({"datasets": {"p": {"phantom": {"seed": 0}}}})
settings = with_dataset_overrides(cfg["segmentation"], {"seed_mm": seed}, "bench")
start = time.perf_counter()
report = run_segmentation(f"{d}/ct.nrrd", f"{d}/mask.nrrd", f"{d}/seg.json", settings, f"{d}/truth.nrrd")
elapsed = time.perf_counter() - start
peak_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6
print(json.dumps({"seconds": elapsed, "peak_gb": peak_gb, "dice": report["dice"],
                  "volume_error": report["volume_error"], "length_error_mm": report["length_error_mm"]}))
"""


def padded_phantom(case: str):
    """The phantom on a 512 × 512 × 300 grid (0.977 mm pixels), air around it, and a seed in the target."""
    import numpy as np

    from pipeline.ct.phantom import forearm_phantom

    if case == "lower_leg":
        # 430 reference mm of field of view at 1 mm slices → 300 slices for a 251 mm tibia
        p = forearm_phantom(0, variant="lower_leg", length_mm=251.0, pixel_mm=0.977, fov_mm=140.0)
    else:
        p = forearm_phantom(0, slice_mm=1.0, length_mm=250.0)
    n = 512
    pad_i = ((n - p.hu.shape[0]) // 2, n - p.hu.shape[0] - (n - p.hu.shape[0]) // 2)
    pad_k = (0, max(300 - p.hu.shape[2], 0))
    hu = np.pad(p.hu, (pad_i, pad_i, pad_k), constant_values=-1000.0)[:, :, :300]
    labels = np.pad(p.labels, (pad_i, pad_i, pad_k))[:, :, :300]
    affine = p.affine.copy()
    affine[:3, 3] -= affine[:3, :3] @ [pad_i[0], pad_i[0], 0]
    idx = np.argwhere(labels == 1)
    seed = (affine @ [*idx[np.argmin(np.linalg.norm(idx - idx.mean(axis=0), axis=1))], 1.0])[:3].tolist()
    return hu.astype(np.float32), labels, affine, seed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", choices=["lower_leg", "forearm"], default="lower_leg")
    args = parser.parse_args()
    import numpy as np

    from pipeline.ct.volume_io import write_volume

    start = time.perf_counter()
    hu, labels, affine, seed = padded_phantom(args.case)
    print(f"phantom {args.case} {list(hu.shape)} generated in {time.perf_counter() - start:.1f} s (not counted)")
    with tempfile.TemporaryDirectory() as tmp:
        write_volume(Path(tmp) / "ct.nrrd", hu, affine)
        write_volume(Path(tmp) / "truth.nrrd", (labels == 1).astype(np.uint8), affine)
        del hu, labels
        proc = subprocess.run(
            [sys.executable, "-c", CHILD, tmp, json.dumps(seed)], capture_output=True, text=True, check=True
        )
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    print(
        f"run_segmentation: {result['seconds']:.1f} s (goal ≤ 20 s), peak {result['peak_gb']:.2f} GB (goal ≤ 4 GB); "
        f"Dice {result['dice']:.3f}, volume {100 * result['volume_error']:+.1f} %, "
        f"length {result['length_error_mm']:+.1f} mm"
    )


if __name__ == "__main__":
    main()
