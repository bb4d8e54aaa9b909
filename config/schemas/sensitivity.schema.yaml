$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Global sensitivity study (docs/sensitivity.md, `snakemake sensitivity_all`): Sobol'
  indices of the peak GRF per hand and of the radius' strain factor of risk over
  seven independent uniform inputs, and the probability that a fall meets the strain
  criterion. Each input is [low, high] in the unit of its name.
type: object
additionalProperties: false
properties:
  base_samples:
    description: "N of the Saltelli design, a power of 2: N (7 + 2) model runs; indices are also reported for N/4 and N/2 (convergence by doubling)."
    type: integer
    minimum: 16
    maximum: 65536
    default: 1024
  probability_samples:
    description: "Independent Monte Carlo draws for the fracture probability."
    type: integer
    minimum: 100
    maximum: 1000000
    default: 4096
  seed:
    description: "Seed of the scrambled Sobol' sequence (the Monte Carlo draws use seed + 1) and of the bootstrap."
    type: integer
    minimum: 0
    default: 0
  bootstrap_resamples:
    description: "Bootstrap resamples of the confidence intervals of the indices."
    type: integer
    minimum: 10
    maximum: 100000
    default: 1000
  confidence_level:
    description: "Level of the confidence intervals of the indices and of the probability."
    type: number
    exclusiveMinimum: 0.5
    exclusiveMaximum: 1
    default: 0.95
  sex:
    description: "de Leva (1996) table of the sampled bodies (the paper's faller and DeGoede's volunteers were men)."
    enum: [male, female]
    default: male
  solver:
    description: "solve_ivp tolerances of the sampled falls (method from fall.solver); 1e-6 changes peaks by <= 1.5e-5 relative to 1e-10."
    type: object
    additionalProperties: false
    default: {}
    properties:
      rtol: {type: number, exclusiveMinimum: 0, maximum: 0.001, default: 1.0e-6, description: "relative tolerance"}
      atol: {type: number, exclusiveMinimum: 0, maximum: 0.001, default: 1.0e-8, description: "absolute tolerance [rad, rad/s]"}
  timing_tolerance_s:
    description: "|t_contact − T| accepted for the self-consistent arm timing [s]; 1e-4 changes peaks by <= 0.03 N."
    type: number
    exclusiveMinimum: 0
    maximum: 0.01
    default: 1.0e-4
  inputs:
    description: "Uniform ranges [low, high] of the inputs."
    type: object
    additionalProperties: false
    default: {}
    properties:
      v0_m_s:
        description: "walking speed before the trip [m/s]; the paper's Table 2 range"
        type: array
        items: {type: number, minimum: 0, maximum: 10}
        minItems: 2
        maxItems: 2
        default: [0.5, 3.0]
      phi_arm_deg:
        description: "arm angle to the vertical at impact, also the GRF's angle to the radius [deg]; the paper's Table 1 / Table 3 range"
        type: array
        items: {type: number, minimum: -45, maximum: 90}
        minItems: 2
        maxItems: 2
        default: [0.0, 30.0]
      k_y_N_m3:
        description: "ground stiffness k_y [N/m^3]; the §4.3 value ± 50 %"
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 2
        maxItems: 2
        default: [25000.0, 75000.0]
      b_y_s_m:
        description: "ground damping b_y [s/m]; the §4.3 value ± 50 %"
        type: array
        items: {type: number, minimum: 0}
        minItems: 2
        maxItems: 2
        default: [0.3, 0.9]
      mass_kg:
        description: "body mass [kg] (independent of height)"
        type: array
        items: {type: number, minimum: 20, maximum: 250}
        minItems: 2
        maxItems: 2
        default: [50.0, 100.0]
      height_m:
        description: "stature [m]"
        type: array
        items: {type: number, minimum: 1.0, maximum: 2.3}
        minItems: 2
        maxItems: 2
        default: [1.55, 1.9]
      modulus_scale:
        description: "factor on every element's Young's modulus (the density-modulus law ± 20 %)"
        type: array
        items: {type: number, exclusiveMinimum: 0}
        minItems: 2
        maxItems: 2
        default: [0.8, 1.2]
