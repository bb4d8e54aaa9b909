$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Broomstick forward-fall model (paper §3–5): body parameters, contact law, the
  scenario grid and custom scenarios, solver settings and the fracture threshold.
  SI units, as in the paper; the unit is part of every key's name.
type: object
additionalProperties: false
properties:
  formulation:
    description: >
      "paper": eq. 3.5 as printed (I2·θ̈2). "consistent": body 2's absolute angular
      acceleration θ̈1+θ̈2 (θ2 is a relative joint angle); conserves energy exactly.
    type: string
    enum: [paper, consistent]
    default: paper
  mode:
    description: >
      How T and λ of eq. 4.1 are chosen for scenarios that do not set them. "table":
      fall.table2 (the paper's Table 2), an error for any other v0. "self_consistent":
      T such that the hand lands at t = T, λ = π/(2T).
    type: string
    enum: [table, self_consistent]
    default: table
  subject:
    description: >
      Body parameters of §4.1 (GrabCAD model) and θ20 of §4.2. Or a person: height_m,
      mass_kg and sex (all three) give a1_m … I_kg_m2 by de Leva (1996), docs/fall.md;
      those ten keys must then keep their defaults.
    type: object
    additionalProperties: false
    default: {}
    dependentRequired:
      height_m: [mass_kg, sex]
      mass_kg: [height_m, sex]
      sex: [height_m, mass_kg]
    properties:
      height_m: {type: number, minimum: 1.0, maximum: 2.3, description: "stature, for de Leva (1996) body parameters [m]; absent: the §4.1 parameters"}
      mass_kg: {type: number, minimum: 20, maximum: 250, description: "body mass, for de Leva (1996) body parameters [kg]"}
      sex: {type: string, enum: [male, female], description: "de Leva (1996) table of this sex"}
      a1_m: {type: number, exclusiveMinimum: 0, default: 1.01, description: "ankle to centre of gravity of body 1 [m]"}
      a2_m: {type: number, exclusiveMinimum: 0, default: 0.22, description: "shoulder to centre of gravity of the arms [m]"}
      l1_m: {type: number, exclusiveMinimum: 0, default: 1.4, description: "ankle to shoulder [m]"}
      l2_m: {type: number, exclusiveMinimum: 0, default: 0.53, description: "shoulder to hand [m]"}
      r_m: {type: number, exclusiveMinimum: 0, default: 1.03, description: "ankle to whole-body centre of gravity, arms along the body (eq. 3.8) [m]"}
      m1_kg: {type: number, exclusiveMinimum: 0, default: 61.0, description: "mass of torso, legs and head [kg]"}
      m2_kg: {type: number, exclusiveMinimum: 0, default: 7.4, description: "mass of both arms [kg]"}
      I1_kg_m2: {type: number, exclusiveMinimum: 0, default: 9.9, description: "moment of inertia of body 1 about its centre of gravity [kg m^2]"}
      I2_kg_m2: {type: number, exclusiveMinimum: 0, default: 0.232, description: "moment of inertia of both arms about their centre of gravity [kg m^2]"}
      I_kg_m2: {type: number, exclusiveMinimum: 0, default: 82.86, description: "whole-body moment of inertia about the ankle (eq. 3.8) [kg m^2]"}
      theta20_deg: {type: number, minimum: -90, maximum: 180, default: 5.0, description: "arm angle to the body at the trip, θ20 of eq. 4.1 [deg]"}
      g_m_s2: {type: number, exclusiveMinimum: 0, default: 9.81, description: "gravitational acceleration [m/s^2]"}
  contact:
    description: Hand-ground contact law, eqs. 3.6-3.7, identified in §4.3 (y in m).
    type: object
    additionalProperties: false
    default: {}
    properties:
      k_y_N_m3: {type: number, exclusiveMinimum: 0, default: 50000.0, description: "ground stiffness k_y [N/m^3]"}
      b_y_s_m: {type: number, minimum: 0, default: 0.6, description: "ground damping b_y [s/m]"}
  grid:
    description: Scenario grid, every v0 with every φ_arm; scenarios are named v{v0:g}_phi{phi:g}.
    type: object
    additionalProperties: false
    default: {}
    properties:
      v0_m_s:
        description: walking speeds before the trip [m/s]
        type: array
        uniqueItems: true
        items: {type: number, minimum: 0}
        default: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
      phi_arm_deg:
        description: arm angle to the vertical at impact [deg]
        type: array
        uniqueItems: true
        items: {type: number, minimum: -45, maximum: 90}
        default: [0, 5, 10, 15, 20, 25, 30]
  table2:
    description: T and λ per walking speed used by mode "table" (default the paper's Table 2).
    type: array
    minItems: 1
    items:
      type: object
      additionalProperties: false
      required: [v0_m_s, T_s, lambda_1_s]
      properties:
        v0_m_s: {type: number, minimum: 0, description: "walking speed [m/s]"}
        T_s: {type: number, exclusiveMinimum: 0, description: "duration of the arm swing T [s]"}
        lambda_1_s: {type: number, exclusiveMinimum: 0, description: "arm-swing rate λ [1/s]"}
    default:
      - {v0_m_s: 0.5, T_s: 1.0, lambda_1_s: 1.58}
      - {v0_m_s: 1.0, T_s: 0.7, lambda_1_s: 2.23}
      - {v0_m_s: 1.5, T_s: 0.58, lambda_1_s: 2.70}
      - {v0_m_s: 2.0, T_s: 0.5, lambda_1_s: 3.15}
      - {v0_m_s: 2.5, T_s: 0.4, lambda_1_s: 3.92}
      - {v0_m_s: 3.0, T_s: 0.35, lambda_1_s: 4.50}
  custom_scenarios:
    description: >
      Named extra falls. Each sets exactly one of phi_arm_deg (θ2 swings as eq. 4.1 to
      Table 1's θ2max) or theta2_const_deg (θ2 constant). The default is the §4.3
      calibration fall from 1 m shoulder height.
    type: object
    propertyNames: {pattern: "^[A-Za-z][A-Za-z0-9_.-]*$"}
    default:
      calibration_1m:
        theta1_0_deg: 45.0
        theta1_dot_0_rad_s: 0.0
        theta2_const_deg: 83.5
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        v0_m_s: {type: number, minimum: 0, default: 0.0, description: "walking speed before the trip, gives θ̇1(0) by eq. 3.8 [m/s]"}
        theta1_0_deg: {type: number, exclusiveMinimum: 0, maximum: 180, default: 90.0, description: "θ1(0), body angle to the horizontal [deg]"}
        theta1_dot_0_rad_s: {type: [number, "null"], default: null, description: "θ̇1(0) [rad/s]; null: from v0_m_s by eq. 3.8"}
        phi_arm_deg: {type: [number, "null"], minimum: -45, maximum: 90, default: null, description: "arm angle to the vertical at impact [deg]"}
        theta2_const_deg: {type: [number, "null"], minimum: -90, maximum: 180, default: null, description: "constant arm angle θ2 [deg]"}
        T_s: {type: [number, "null"], exclusiveMinimum: 0, default: null, description: "own T of eq. 4.1 [s]; null: from fall.mode"}
        lambda_1_s: {type: [number, "null"], exclusiveMinimum: 0, default: null, description: "own λ of eq. 4.1 [1/s]; null: from fall.mode"}
  solver:
    description: scipy solve_ivp settings for θ1(t).
    type: object
    additionalProperties: false
    default: {}
    properties:
      method: {type: string, enum: [DOP853, RK45, Radau, LSODA], default: DOP853, description: "integration method"}
      rtol: {type: number, exclusiveMinimum: 0, maximum: 0.001, default: 1.0e-9, description: "relative tolerance"}
      atol: {type: number, exclusiveMinimum: 0, maximum: 0.001, default: 1.0e-11, description: "absolute tolerance [rad, rad/s]"}
  t_max_s:
    description: A scenario whose hand has not landed by this time fails [s].
    type: number
    exclusiveMinimum: 0.01
    maximum: 60
    default: 3.0
  window_after_contact_s:
    description: Simulated time after first hand contact; the force pulse has decayed by 0.3 s [s].
    type: number
    exclusiveMinimum: 0
    maximum: 10
    default: 0.3
  sample_dt_before_contact_s:
    description: Output sampling step of grf.csv before contact [s].
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
    default: 0.001
  sample_dt_after_contact_s:
    description: Output sampling step of grf.csv from contact on (FE load steps) [s].
    type: number
    exclusiveMinimum: 0
    maximum: 0.01
    default: 0.0001
  fracture_threshold_per_hand_N:
    description: Distal-radius fracture threshold on the force per hand (Kim and Ashton-Miller 2009) [N]; the one threshold of the fall summary, the fall figures and Table 3's force criterion.
    type: number
    exclusiveMinimum: 0
    maximum: 100000
    default: 2400.0
