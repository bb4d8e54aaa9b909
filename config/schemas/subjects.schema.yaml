$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  People to run every fall scenario for, besides fall.subject (docs/fall.md, "Several
  subjects"): each gives one scenario set, results/subjects/<name>/<scenario>/grf.csv and
  results/subjects/<name>/summary.csv, with the body parameters of de Leva (1996) and the
  rest of the fall block (θ20, g, contact, grid, mode, ...).
type: array
default: []
items:
  type: object
  additionalProperties: false
  required: [name, height_m, mass_kg, sex]
  properties:
    name: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_.-]*$", description: "folder name under results/subjects/ (unique)"}
    height_m: {type: number, minimum: 1.0, maximum: 2.3, description: "stature [m]"}
    mass_kg: {type: number, minimum: 20, maximum: 250, description: "body mass [kg]"}
    sex: {type: string, enum: [male, female], description: "de Leva (1996) table of this sex"}
