$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Segmentation of the radius from the HU volume (docs/mesh.md). A dataset entry may override
  seed_mm / seed_ras_mm / seed_file, threshold_hu, distal_end and roi_mm. A seed (any of the
  three) always means "the bone containing this point".
type: object
additionalProperties: false
properties:
  method:
    description: "whole_bone: the bone's outer boundary with trabecular ends and canal (hysteresis, local half-maximum edge, gap closing and filling); threshold: the issue-3 method (voxels >= threshold_hu, filled) that cuts thin-walled ends."
    enum: [whole_bone, threshold]
    default: whole_bone
  threshold_hu:
    description: "Cortical bone level, HU: whole_bone grows the bone from voxels above it; threshold keeps the voxels above it."
    type: number
    minimum: -1000
    maximum: 3000
    default: 600
  low_hu:
    description: "whole_bone: weakest bone (trabecular ends, thin shell) connected to the cortex, HU; soft tissue is below about 60 HU."
    type: number
    minimum: -200
    maximum: 1000
    default: 150
  smoothing_mm:
    description: "whole_bone: Gaussian sigma of the smoothing before any decision, mm."
    type: number
    minimum: 0
    maximum: 3
    default: 0.5
  local_max_mm:
    description: "whole_bone: radius of the neighbourhood whose brightest bone sets the local half-maximum edge level, mm."
    type: number
    exclusiveMinimum: 0
    maximum: 10
    default: 2.5
  local_max_axial_mm:
    description: "whole_bone: reach of that neighbourhood along the slice axis, mm, at most (at least the adjacent slices; one 1.5 mm slice: further along a finer slice axis it takes a neighbouring bone's brighter cortex across a tilted joint)."
    type: number
    exclusiveMinimum: 0
    maximum: 10
    default: 1.5
  seal_mm:
    description: "whole_bone: closing radius that seals holes in a thin shell before the filling, mm (what it adds outside the bone is removed again)."
    type: number
    minimum: 0
    maximum: 5
    default: 1.6
  gap_mm:
    description: "whole_bone: radius of the black top-hat that finds joint gaps, mm (gaps narrower than twice this)."
    type: number
    exclusiveMinimum: 0
    maximum: 5
    default: 1.5
  gap_hu:
    description: "whole_bone: black top-hat level above which a voxel is a joint gap, HU."
    type: number
    exclusiveMinimum: 0
    maximum: 2000
    default: 200
  interior_hu:
    description: "whole_bone: a bone's interior (watershed marker) is darker than this, HU."
    type: number
    minimum: -200
    maximum: 2000
    default: 450
  interior_depth_mm:
    description: "whole_bone: and deeper than this below the bone's surface, mm."
    type: number
    minimum: 0
    maximum: 10
    default: 2.0
  thin_shell_correction:
    description: "whole_bone: 0 keeps the half-maximum edge; 0.5 peels the outer layer where a sub-voxel shell puts the half maximum outside the bone."
    type: number
    minimum: 0
    maximum: 1
    default: 0.5
  stability_delta_hu:
    description: "Re-segment at threshold_hu + this and warn when the bone's length (> 5 mm) or volume (> 10 %) jumps (a neighbour merged or lost); 0: no check."
    type: number
    minimum: 0
    maximum: 1000
    default: 100
  select:
    description: "Without a seed: auto finds the radius by anatomy (of the two long bones, the one wider at the wrist) or stops listing the candidates' centroids. A seed always wins; select: seed only insists that one is given."
    enum: [auto, seed]
    default: auto
  seed_mm:
    description: "A point inside the target bone in patient LPS mm (DICOM patient coordinates; what 3D Slicer writes in its files)."
    type: [array, "null"]
    items: {type: number, minimum: -10000, maximum: 10000}
    minItems: 3
    maxItems: 3
    default: null
  seed_ras_mm:
    description: "The same point in RAS mm, as 3D Slicer's views and Data Probe show it (x and y of LPS negated)."
    type: [array, "null"]
    items: {type: number, minimum: -10000, maximum: 10000}
    minItems: 3
    maxItems: 3
    default: null
  seed_file:
    description: "A 3D Slicer point list (.mrk.json) with one control point inside the bone; its coordinateSystem (LPS or RAS) is honoured."
    type: [string, "null"]
    minLength: 1
    default: null
  roi_mm:
    description: "Search box [[xmin, xmax], [ymin, ymax], [zmin, zmax]], patient LPS mm (null: the whole volume)."
    type: [array, "null"]
    minItems: 3
    maxItems: 3
    items:
      type: array
      minItems: 2
      maxItems: 2
      items: {type: number, minimum: -10000, maximum: 10000}
    default: null
  separation_hu:
    description: "Marker threshold, HU, for separating bones that touch through joints: the blurred joint space falls below it, the cortices do not."
    type: number
    minimum: -1000
    maximum: 3000
    default: 900
  separation_mm:
    description: "Depth, mm, by which the markers are eroded to break bridges that survive separation_hu."
    type: number
    minimum: 0
    maximum: 20
    default: 1.5
  min_elongation:
    description: "select: auto takes the largest region whose first / second principal standard deviation is at least this."
    type: number
    minimum: 1
    maximum: 100
    default: 3.0
  closing_iterations:
    description: "Voxels of closing (3x3x3 cube) of the target: fills pinholes that would become handles of the surface."
    type: integer
    minimum: 0
    maximum: 10
    default: 1
  opening_iterations:
    description: "Voxels of opening (6-neighbourhood) of the target: cuts spurs joined only by an edge or corner."
    type: integer
    minimum: 0
    maximum: 10
    default: 1
  distal_end:
    description: "Which end of the bone is distal: auto (the wider metaphysis), first_slice or last_slice."
    enum: [auto, first_slice, last_slice]
    default: auto
