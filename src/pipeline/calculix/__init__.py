"""CalculiX/Abaqus decks and results, the independent check of :mod:`pipeline.fe`.

A low-level writer and reader that imports no stage: it takes arrays (nodes, elements, materials,
fixed nodes, loads, amplitude) and writes a deck; the stages call it.

- :mod:`~pipeline.calculix.inp` – ``.inp`` decks: mesh with materials, static + ``*DYNAMIC`` fall model,
  ``*FREQUENCY``;
- :mod:`~pipeline.calculix.results` – running ``ccx`` and parsing its ``.dat`` output (used by the tests
  and benchmarks that compare our FE with CalculiX; no rule calls it).
"""
