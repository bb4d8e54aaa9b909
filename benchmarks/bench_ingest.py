"""Time the CT front end on the default phantom: generation, DICOM write, ingest.

Run: ``python benchmarks/bench_ingest.py [--repeat 3] [--syntax all] [--fov-mm 100]``
(``--fov-mm 500 --repeat 1 --syntax explicit_vr_little_endian``: a 512 × 512 matrix like the paper's CT).
Prints the best of
``--repeat`` wall times (s) for phantom generation (in memory), writing the DICOM series,
and ingest (read + checks + HU + NRRD/JSON), per transfer syntax, plus the series size.
Target (issue 3): generation in a few seconds; phantom DICOM → materials ≤ 60 s overall.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from pipeline.ct.dicom_io import TRANSFER_SYNTAXES, ingest_ct, write_ct_series
from pipeline.ct.phantom import forearm_phantom, synthetic_patient_tags


def best_of(repeat: int, func):
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = func()
        times.append(time.perf_counter() - start)
    return min(times), result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--syntax", default="all", choices=["all", *TRANSFER_SYNTAXES])
    parser.add_argument("--fov-mm", type=float, default=100.0, help="in-plane field of view of the phantom")
    args = parser.parse_args()
    syntaxes = list(TRANSFER_SYNTAXES) if args.syntax == "all" else [args.syntax]

    seconds, phantom = best_of(args.repeat, lambda: forearm_phantom(0, fov_mm=args.fov_mm))
    print(f"phantom generation {phantom.hu.shape} ({phantom.hu.size / 1e6:.2f} M voxels): {seconds:.2f} s")
    with tempfile.TemporaryDirectory() as tmp:
        for syntax in syntaxes:
            folder, out = Path(tmp) / syntax / "dicom", Path(tmp) / syntax / "ct"
            write_s, _ = best_of(
                args.repeat,
                lambda folder=folder, syntax=syntax: write_ct_series(
                    folder, phantom.hu, phantom.affine, synthetic_patient_tags(0), "bench", transfer_syntax=syntax
                ),
            )
            size_mb = sum(p.stat().st_size for p in folder.iterdir()) / 1e6
            ingest_s, _ = best_of(
                args.repeat,
                lambda folder=folder, out=out: ingest_ct(folder, out / "volume.nrrd", out / "metadata.json"),
            )
            print(
                f"{syntax:26s} DICOM write {write_s:5.2f} s  ingest {ingest_s:5.2f} s  "
                f"series {size_mb:5.1f} MB ({phantom.hu.shape[2]} files)"
            )


if __name__ == "__main__":
    main()
