"""Linear-elastic FE of the radius under a fall's ground reaction force (paper §6.2–6.3).

One concept per module:

- :mod:`~pipeline.fe.errors` – the stage's input error type;
- :mod:`~pipeline.fe.elasticity` – bases, stiffness/mass assembly, element strain operator;
- :mod:`~pipeline.fe.solver` – sparse Cholesky factorisation (CHOLMOD), two-level PCG and LOBPCG for large models;
- :mod:`~pipeline.fe.boundary` – bone axial coordinate, fixed DOFs, loaded faces, load vector;
- :mod:`~pipeline.fe.sites` – load sites on the geometry: area profile, radial neck, articular surface, fossae;
- :mod:`~pipeline.fe.protocols` – load protocols (radial neck, distal articular, physiological): the model of each;
- :mod:`~pipeline.fe.model` – :class:`~pipeline.fe.model.FEModel`, built from arrays or from the mesh file;
- :mod:`~pipeline.fe.loads` – GRF history from ``grf.csv``, contact, analysis window, time grid;
- :mod:`~pipeline.fe.dynamics` – natural frequencies, direct and modal Newmark integration;
- :mod:`~pipeline.fe.strain_stress` – von Mises, equivalent strain, principal strains;
- :mod:`~pipeline.fe.statistics` – robust maxima, sites and regions along the bone, volume fractions;
- :mod:`~pipeline.fe.cases` – the (case → fall scenario, φ_arm, load protocol) list a configuration asks for;
- :mod:`~pipeline.fe.case` – one FE case (static + transient) from files to files;
- :mod:`~pipeline.fe.table3` – Table 3 per load protocol and the fracture assessment;
- :mod:`~pipeline.fe.sensitivity` – the radial-neck results against the position and length of the band;
- :mod:`~pipeline.fe.export` – ParaView series, ``ccx`` decks of the model, Fig 12/13-like figures;
- :mod:`~pipeline.fe.geometry` – gmsh reference geometries for the verification tests and benchmarks
  (no rule uses it).

Units throughout: mm, N, MPa, tonne, s (density in tonne/mm³ = kg/m³ × 1e-12).
"""
