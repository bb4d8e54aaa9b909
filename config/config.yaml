# Workflow configuration. Every key is described (with its default) in config/schemas/.

fall:
  # Broomstick fall model (docs/fall.md). Body parameters (subject), contact law (contact),
  # solver settings and the paper's Table 2 (table2) default to the paper: see
  # config/schemas/fall.schema.yaml to override them.
  formulation: paper          # paper (eq. 3.5 as printed) | consistent (I2 (θ̈1 + θ̈2))
  mode: table                 # T, λ of eq. 4.1: table (paper's Table 2) | self_consistent (lands at t = T)
  grid:                       # every v0 with every φ_arm -> scenarios v{v0}_phi{phi}
    v0_m_s: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
    phi_arm_deg: [0, 5, 10, 15, 20, 25, 30]
  custom_scenarios:
    calibration_1m:           # §4.3: fall from 1 m shoulder height, arms held at 83.5°
      theta1_0_deg: 45.0
      theta1_dot_0_rad_s: 0.0
      theta2_const_deg: 83.5
  window_after_contact_s: 0.3
  fracture_threshold_per_hand_N: 2400.0

datasets:
  # name -> {phantom: {...}} (built-in forearm phantom, generated into resources/phantom/<name>/)
  #      or {dicom_dir: path, series_uid?, seed_mm?, threshold_hu?, distal_end?, roi_mm?} (docs/ct.md)
  #      or {volume: NIfTI/NRRD path, mask?: label map, label?: N, ...} (docs/mesh.md)
  phantom:
    phantom:
      seed: 0

ct:
  # DICOM ingest (docs/ct.md, config/schemas/ct.schema.yaml)
  repair_blanked_slices: false   # a partly blanked slice: error (false) or interpolate from its neighbours (true)

segmentation:
  # the whole radius from the HU volume, ends and canal included (docs/mesh.md,
  # config/schemas/segmentation.schema.yaml); a dataset may override the seed, threshold_hu, distal_end, roi_mm
  method: whole_bone         # whole_bone | threshold (issue-3 method: cuts thin-walled ends)
  threshold_hu: 600          # cortical bone level, HU (whole_bone grows the bone from it)
  select: auto               # without a seed: the radius by anatomy (wider at the wrist), or stop listing candidates
  seed_mm: null              # [x, y, z] patient LPS mm; or seed_ras_mm (Slicer's views) or seed_file (.mrk.json)
  roi_mm: null               # [[xmin, xmax], [ymin, ymax], [zmin, zmax]] patient LPS mm
  distal_end: auto           # auto (wider metaphysis) | first_slice | last_slice

surface:
  # marching cubes -> Taubin smoothing -> isotropic remeshing (config/schemas/surface.schema.yaml)
  target_triangles: 3444     # the paper's surface mesh

mesh:
  # gmsh tetrahedra (config/schemas/mesh.schema.yaml)
  target_elements: 15751     # the paper's FE count
  algorithm: delaunay        # delaunay (+ Netgen optimiser) | hxt

materials:
  # eq. 6.1 (config/schemas/materials.schema.yaml)
  law: rho1995               # rho1995 | morgan2003 | keller1994 | custom (custom_law: {...})
  mode: mean_hu              # mean_hu | integrate_hu | integrate_e
  E_min_MPa: 100.0
  E_max_MPa: 25000.0
  poisson_ratio: 0.3
  n_bins: 0                  # > 0: group into N modulus bins as Mimics does

fe:
  # linear-elastic FE of the radius, Table 3 (docs/fe.md, config/schemas/fe.schema.yaml)
  element_order: 10          # 10-node tets (4-node ones are far too stiff in bending)
  load_protocols:            # where the bone is held and loaded, side by side (docs/fe.md)
    - radial_neck            #   §6.2 literally: elbow fixed, GRF on the radial neck -> tables/table3.csv
    - physiological          #   Burkhart 2012: potted distal segment, GRF through the fossae -> table3_physiological.csv
    - distal_articular       #   elbow fixed, GRF on the distal end (24 cm cantilever) -> table3_distal_articular.csv
  fixed_length_mm: 10.0      # radial_neck, distal_articular: proximal (elbow) region fixed in x, y, z
  load_length_mm: 5.0        # distal_articular: distal faces carrying the GRF, area-weighted
  load_plane: second_axis    # GRF tilted by phi_arm from the long axis toward this bone axis
  phi_arm_deg: [0, 15, 30]   # one case and Table 3 row each
  protocol: paper            # paper: paper_scenario's GRF in every direction | per_scenario
  paper_scenario: v1.5_phi15
  dt_s: 0.0004               # 361 steps across the v1.5_phi15 pulse (contact to 20 % after the peak)
  end_fraction_of_peak: 0.2  # window: contact until the GRF falls below 20 % of its peak
  rayleigh: {alpha_per_s: 0.0, beta_s: 0.0}
  n_modes: 12
  method: modal              # modal (mode superposition + static correction) | direct Newmark
