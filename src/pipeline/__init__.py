"""Broomstick forward-fall GRF and transient FE of the radius from CT (Biesiacki et al. 2018).

One sub-package per stage, mirroring ``workflow/rules/*.smk`` (docs/architecture.md):

- :mod:`pipeline.fall` – §3–5, the fall model and its GRF;
- :mod:`pipeline.ct` – §6.1, DICOM → HU volume;
- :mod:`pipeline.mesh` – §6.1 and eq. 6.1, segmentation → surface → tetrahedra → materials;
- :mod:`pipeline.fe` – §6.2–6.3, the transient FE and Table 3;
- :mod:`pipeline.calculix` – CalculiX decks and results (the independent check).

Shared below them: :mod:`pipeline.io` (JSON/CSV/PNG writers), :mod:`pipeline.atomic`,
:mod:`pipeline.units`, :mod:`pipeline.tetra`, :mod:`pipeline.config`, :mod:`pipeline.logs`,
:mod:`pipeline.provenance`, :mod:`pipeline.codeversion`.
"""

__version__ = "0.1.0"
