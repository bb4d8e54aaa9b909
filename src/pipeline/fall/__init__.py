"""The broomstick forward-fall model and its ground reaction force (paper §3–5).

- :mod:`~pipeline.fall.model` – §3.1 equations of motion (3.1–3.5), §3.2 contact law (3.6–3.7),
  §3.3 initial conditions (3.8), §4.1 subject, §4.2 arm motion (4.1); solver;
- :mod:`~pipeline.fall.scenarios` – §5.1 Tables 1–2 and the (v0, φ_arm) scenario grid;
- :mod:`~pipeline.fall.simulation` – GRF histories, peaks, summary and Table 2 files;
- :mod:`~pipeline.fall.figures` – Figs 6–10.
"""
