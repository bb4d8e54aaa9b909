"""Time the phantom from DICOM to per-element materials, step by step, and the material mapping rate.

Run: ``python benchmarks/bench_ct.py [--elements 100000]``. Writes the default phantom as a DICOM
series into a temporary folder, then times ingest, segmentation, surface, tetrahedral mesh + axes and
materials through the same stage functions the workflow runs (schema defaults). Then meshes the
phantom with ``--elements`` tetrahedra and times ``element_materials`` alone in each mode.
Targets (issue 3): DICOM → materials ≤ 60 s on 2 cores; mapping ≥ 100 000 elements/s.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from pipeline.config import validate_config
from pipeline.ct.dicom_io import ingest_ct
from pipeline.ct.phantom import write_phantom_dataset
from pipeline.ct.volume_io import read_volume
from pipeline.mesh.materials import element_materials, run_materials
from pipeline.mesh.segmentation import run_segmentation
from pipeline.mesh.surface import run_surface
from pipeline.mesh.tetmesh import read_surface, run_volume_mesh, tetrahedralize


def timed(label: str, func, *args, **kwargs):
    start = time.perf_counter()
    result = func(*args, **kwargs)
    elapsed = time.perf_counter() - start
    print(f"{label:<28s} {elapsed:7.2f} s")
    return result, elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elements", type=int, default=100_000, help="element count for the mapping-rate test")
    args = parser.parse_args()
    cfg = validate_config({"datasets": {"phantom": {"phantom": {"seed": 0}}}})
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        timed("phantom → DICOM (not counted)", write_phantom_dataset, d / "dicom", d / "truth.nrrd", seed=0)
        steps = [
            ("ingest", ingest_ct, (d / "dicom", d / "ct.nrrd", d / "ct.json"), {}),
            (
                "segmentation",
                run_segmentation,
                (d / "ct.nrrd", d / "mask.nrrd", d / "seg.json", cfg["segmentation"], d / "truth.nrrd"),
                {},
            ),
            ("surface", run_surface, (d / "mask.nrrd", d / "surf.stl", d / "surf.json", cfg["surface"]), {}),
            (
                "volume mesh + axes",
                run_volume_mesh,
                (
                    d / "surf.stl",
                    d / "ct.nrrd",
                    d / "seg.json",
                    d / "g4.vtu",
                    d / "g10.vtu",
                    d / "q.json",
                    d / "axes.json",
                    cfg["mesh"],
                    cfg["segmentation"]["distal_end"],
                ),
                {},
            ),
            (
                "materials + outputs",
                run_materials,
                (
                    d / "g4.vtu",
                    d / "g10.vtu",
                    d / "ct.nrrd",
                    d / "axes.json",
                    cfg["materials"],
                    d / "r.vtu",
                    d / "r10.vtu",
                    d / "r.inp",
                    d / "m.json",
                    d / "f.png",
                ),
                {},
            ),
        ]
        total = sum(timed(label, func, *a, **kw)[1] for label, func, a, kw in steps)
        print(f"{'DICOM → materials total':<28s} {total:7.2f} s   (target ≤ 60 s)")

        hu, affine = read_volume(d / "ct.nrrd")
        verts, faces = read_surface(d / "surf.stl")
        mesh, _ = timed(f"mesh {args.elements} tets", tetrahedralize, verts, faces, target_elements=args.elements)
        corners = mesh.points_mm[: mesh.n_corner]
        for mode in ("mean_hu", "integrate_hu", "integrate_e"):
            settings = {**cfg["materials"], "mode": mode}
            _, elapsed = timed(
                f"map {len(mesh.tet4)} elements, {mode}", element_materials, hu, affine, corners, mesh.tet4, settings
            )
            print(f"{'':<28s} {len(mesh.tet4) / elapsed:9.0f} elements/s   (target ≥ 100000)")


if __name__ == "__main__":
    main()
