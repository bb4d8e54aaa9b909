"""Global sensitivity and fracture probability of the fall → GRF → radius-strain chain (docs/sensitivity.md).

- :mod:`~pipeline.sensitivity.sobol`: Saltelli/Sobol' design and indices (SALib), independent Monte Carlo
  samples and the exceedance probability with its Clopper–Pearson interval;
- :mod:`~pipeline.sensitivity.fall_response`: peak GRF per hand of one fall of a de Leva (1996) person with
  the self-consistent arm timing, for many input rows on several processes;
- :mod:`~pipeline.sensitivity.fe_response`: the radius' strain factor of risk of a GRF of any magnitude,
  direction and modulus scale, by superposition of two static unit-load solutions;
- :mod:`~pipeline.sensitivity.study`: the workflow's two steps (fall samples and GRF indices; per dataset
  the strain-factor indices and the fracture probability) from files to files.
"""
