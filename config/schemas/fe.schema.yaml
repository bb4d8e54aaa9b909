$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  FE stage (paper §6.2–6.3): linear-elastic static and transient analysis of the
  radius under the fall's GRF, Table 3 and the fracture assessment. Units mm, N,
  MPa, tonne, s.
type: object
additionalProperties: false
properties:
  element_order:
    description: "Tetrahedron nodes: 10 (quadratic, default) or 4 (linear; far too stiff in bending at radius mesh sizes)."
    type: integer
    enum: [4, 10]
    default: 10
  load_protocols:
    description: "Load protocols run side by side, each with one case per phi_arm_deg (docs/fe.md): radial_neck (the paper's §6.2 literally: elbow fixed, GRF on a band at the radial neck; its Table 3 is table3.csv), distal_articular (elbow fixed, GRF on the distal articular end: a 24 cm cantilever), physiological (Burkhart et al. 2012: a potted distal segment loaded through the scaphoid and lunate fossae). Every protocol but radial_neck writes table3_<protocol>.csv."
    type: array
    items: {type: string, enum: [radial_neck, distal_articular, physiological]}
    minItems: 1
    uniqueItems: true
    default: [radial_neck, physiological, distal_articular]
  fixed_length_mm:
    description: "Protocols radial_neck and distal_articular: every node within this distance of the proximal end (along the long axis) is fixed in x, y, z (§6.2, elbow)."
    type: number
    exclusiveMinimum: 0
    maximum: 200
    default: 10.0
  load_length_mm:
    description: "Protocol distal_articular: the GRF is spread by area over the boundary faces within this distance of the distal end (articular surface)."
    type: number
    exclusiveMinimum: 0
    maximum: 200
    default: 5.0
  radial_neck:
    description: "Protocol radial_neck: the band loaded by the GRF, centred on the radial neck = the narrowest cross-section distal to the radial head (the widest section of the proximal search_pct %), found on the mesh's exact cross-section area profile. Never fitted to Table 3."
    type: object
    additionalProperties: false
    default: {}
    properties:
      search_pct:
        description: "The radial head and neck are sought within this % of the bone length from the proximal end (adult radius: neck 10–20 mm, bicipital tuberosity 20–35 mm below the head's top, i.e. within ≈ 15 % of 240 mm)."
        type: number
        exclusiveMinimum: 0
        maximum: 50
        default: 15.0
      band_length_mm:
        description: "Axial length of the loaded band centred on the neck (the neck is ≈ 10 mm long in adults)."
        type: number
        exclusiveMinimum: 0
        maximum: 100
        default: 10.0
      offset_mm:
        description: "Shift of the band's centre from the neck along the long axis (+ distal), for sensitivity studies."
        type: number
        minimum: -100
        maximum: 100
        default: 0.0
      profile_step_mm:
        description: "Spacing of the cross-sections of the area profile (mm)."
        type: number
        minimum: 0.1
        maximum: 10
        default: 1.0
      smoothing_mm:
        description: "Moving-average window of the area profile (mm), against mesh and segmentation noise."
        type: number
        minimum: 0
        maximum: 50
        default: 5.0
      sensitivity_offsets_mm:
        description: "Band shifts (mm) of the static sensitivity table (radial_neck_sensitivity.csv)."
        type: array
        items: {type: number, minimum: -100, maximum: 100}
        default: [-5.0, 0.0, 5.0]
      sensitivity_band_lengths_mm:
        description: "Band lengths (mm) of the static sensitivity table, at zero shift."
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 100}
        default: [5.0, 10.0, 20.0]
  physiological:
    description: "Protocol physiological (Burkhart et al. 2012, J Orthop Res 30:885: the distal third of 8 radii potted, the articular surface loaded through a model scaphoid and lunate at 45° wrist extension): a distal segment, potted at its cut, loaded through the two fossae."
    type: object
    additionalProperties: false
    default: {}
    properties:
      segment_length_mm:
        description: "Length of the distal segment kept, from the distal end to the cut (Burkhart: the distal third, 80 mm of a 240 mm radius)."
        type: number
        exclusiveMinimum: 0
        maximum: 400
        default: 80.0
      pot_depth_mm:
        description: "Every node within this distance of the cut is fixed in x, y, z (the potting)."
        type: number
        exclusiveMinimum: 0
        maximum: 200
        default: 10.0
      scaphoid_fraction:
        description: "Share of the force carried by the scaphoid fossa; the lunate fossa carries the rest (60/40, radiocarpal load share)."
        type: number
        minimum: 0
        maximum: 1
        default: 0.6
      articular_depth_mm:
        description: "The articular surface is sought among the boundary faces within this distance of the distal end."
        type: number
        exclusiveMinimum: 0
        maximum: 50
        default: 15.0
      articular_max_angle_deg:
        description: "Articular faces have their outward normal within this angle of the distal direction (the metaphysis' sides face outward, its flare proximally)."
        type: number
        exclusiveMinimum: 0
        maximum: 90
        default: 45.0
      lateral:
        description: "How the lateral (scaphoid) side is found: ulna (away from the ulna at the wrist, found by the segmentation: any pronation, either side, also a scan of the distal forearm only), bow (the convex side of the shaft's bow: the radius bows laterally; needs the shaft), auto (ulna when the segmentation found it at the wrist, else bow) or a signed axis of bone_axes.json."
        type: string
        enum: [auto, ulna, bow, second_axis, -second_axis, third_axis, -third_axis]
        default: auto
  load_plane:
    description: "Axis of bone_axes.json that, with the long axis, spans the plane in which the GRF is tilted by phi_arm."
    type: string
    enum: [second_axis, third_axis]
    default: second_axis
  phi_arm_deg:
    description: "Angles between the GRF and the bone's long axis (degrees), one FE case and Table 3 row each (§6.2)."
    type: array
    items: {type: number, minimum: 0, maximum: 90}
    minItems: 1
    uniqueItems: true
    default: [0, 15, 30]
  protocol:
    description: "paper: the GRF of paper_scenario applied in every phi_arm direction (§6.2); per_scenario: each phi_arm uses the GRF of the fall scenario v{scenario_v0_m_s}_phi{phi_arm}."
    type: string
    enum: [paper, per_scenario]
    default: paper
  paper_scenario:
    description: "Fall scenario whose per-hand GRF is the load of protocol 'paper' (the paper's Fig 6: standing fall, v0 1.5 m/s, phi 15°)."
    type: string
    minLength: 1
    default: v1.5_phi15
  scenario_v0_m_s:
    description: "Walking speed (m/s) of the fall scenarios used by protocol 'per_scenario'."
    type: number
    exclusiveMinimum: 0
    maximum: 10
    default: 1.5
  dt_s:
    description: "Constant time step of the transient analysis (s); at least 20 steps must span the load pulse."
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
    default: 0.0004
  end_fraction_of_peak:
    description: "The analysis window runs from hand contact until the GRF has fallen below this fraction of its peak."
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
    default: 0.2
  rayleigh:
    description: "Rayleigh damping C = alpha M + beta K."
    type: object
    additionalProperties: false
    default: {}
    properties:
      alpha_per_s:
        description: "Mass-proportional coefficient alpha (1/s)."
        type: number
        minimum: 0
        maximum: 10000
        default: 0.0
      beta_s:
        description: "Stiffness-proportional coefficient beta (s)."
        type: number
        minimum: 0
        maximum: 0.01
        default: 0.0
  n_modes:
    description: "Natural modes computed (reported) and, for method 'modal', superposed with a static correction."
    type: integer
    minimum: 1
    maximum: 200
    default: 12
  method:
    description: "Transient solution: 'modal' (mode superposition + static correction, fast) or 'direct' (Newmark on all DOFs)."
    type: string
    enum: [modal, direct]
    default: modal
  export_every_n_steps:
    description: "Write every n-th time step to the ParaView series."
    type: integer
    minimum: 1
    maximum: 100000
    default: 10
  robust:
    description: "Robust maximum over the elements away from the fixed and loaded regions (the raw maximum sits on the fixed-edge singularity)."
    type: object
    additionalProperties: false
    default: {}
    properties:
      statistic:
        description: "'worst_volume': volume-weighted mean over the worst volume_mm3; 'percentile': volume-weighted percentile."
        type: string
        enum: [worst_volume, percentile]
        default: worst_volume
      volume_mm3:
        description: "Volume (mm³) averaged by statistic 'worst_volume'."
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 1.0
      percentile:
        description: "Percentile (%) used by statistic 'percentile'."
        type: number
        minimum: 50
        maximum: 100
        default: 99.9
      end_margin_mm:
        description: "Elements within this distance beyond the fixed and the loaded regions (and those touching their nodes) are left out of the robust maximum."
        type: number
        minimum: 0
        maximum: 100
        default: 5.0
  regions:
    description: "Bone regions for the fracture site, in % of bone length from each end."
    type: object
    additionalProperties: false
    default: {}
    properties:
      distal_pct:
        description: "Sites within this % of length from the distal end are 'distal'."
        type: number
        minimum: 0
        maximum: 50
        default: 20.0
      proximal_pct:
        description: "Sites within this % of length from the proximal end are 'proximal'; between is 'diaphysis'."
        type: number
        minimum: 0
        maximum: 50
        default: 20.0
  fracture:
    description: "Fracture assessment: Pistoia-type strain criterion (the force criterion's threshold is fall.fracture_threshold_per_hand_N)."
    type: object
    additionalProperties: false
    default: {}
    properties:
      yield_strains:
        description: "Equivalent-strain thresholds whose exceeded bone-volume fraction is reported; the first one is the yield strain of the strain criterion."
        type: array
        items: {type: number, exclusiveMinimum: 0, maximum: 1}
        minItems: 1
        default: [0.007, 0.02]
      critical_volume_fraction:
        description: "The strain criterion fails when this fraction of the bone volume exceeds the yield strain (Pistoia et al. 2002: 2 %)."
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.02
  validity:
    description: "Range of the small-displacement linear-elastic model: a case beyond it is flagged in Table 3, warned in the log, and its fracture verdict marked as an extrapolation."
    type: object
    additionalProperties: false
    default: {}
    properties:
      max_displacement_fraction:
        description: "Largest nodal displacement allowed, as a fraction of the modelled bone length."
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.02
      max_strain:
        description: "Largest equivalent strain allowed (robust maximum; raw where no element is eligible): 1 % is past the yield strains of cortical and trabecular bone (0.6–0.9 %, Bayraktar et al. 2004)."
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.01
