$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Configuration of the radius fall-FE workflow. Each stage's block is described
  in its own file under config/schemas/ and joined here; defaults are filled in
  by pipeline.config.validate_config (which inlines these $refs).
type: object
additionalProperties: false
properties:
  fall:
    $ref: "schemas/fall.schema.yaml"
  datasets:
    $ref: "schemas/datasets.schema.yaml"
  ct:
    $ref: "schemas/ct.schema.yaml"
  segmentation:
    $ref: "schemas/segmentation.schema.yaml"
  surface:
    $ref: "schemas/surface.schema.yaml"
  mesh:
    $ref: "schemas/mesh.schema.yaml"
  materials:
    $ref: "schemas/materials.schema.yaml"
  fe:
    $ref: "schemas/fe.schema.yaml"
  subjects:
    $ref: "schemas/subjects.schema.yaml"
  sensitivity:
    $ref: "schemas/sensitivity.schema.yaml"
