$schema: "https://json-schema.org/draft/2020-12/schema"
description: "DICOM ingest options (pipeline.ct.dicom_io.ingest_ct), shared by every dataset."
type: object
additionalProperties: false
properties:
  repair_blanked_slices:
    description: >
      A slice partly replaced by air while both neighbours agree there is tissue is an error
      (false) or is repaired by interpolating its neighbours over the blanked pixels (true).
    type: boolean
    default: false
  blank_air_hu:
    description: "Pixels below this count as blanked air, HU."
    type: number
    minimum: -3000
    maximum: 0
    default: -900.0
  blank_contrast_hu:
    description: "The neighbours' mean must exceed blank_air_hu by this, and the two neighbours agree within it, HU."
    type: number
    exclusiveMinimum: 0
    maximum: 3000
    default: 300.0
  blank_min_area_mm2:
    description: "Smallest inconsistent area that flags a slice as partly blanked, mm²."
    type: number
    exclusiveMinimum: 0
    maximum: 100000
    default: 20.0
  spacing_tolerance_mm:
    description: "Allowed deviation of each slice gap from the median gap, mm (larger: error; > 1.5 gaps: missing slice)."
    type: number
    exclusiveMinimum: 0
    maximum: 1
    default: 0.01
