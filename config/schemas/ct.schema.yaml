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
  plausible_hu_range:
    description: >
      Every slice's CT numbers after RescaleSlope/RescaleIntercept must lie within [low, high], HU.
      The default admits air (−1000), the padding values scanners store outside the reconstruction
      circle (−2048, −3024) and the extended CT scale for metal (up to 30 710); a slice outside it
      (a flipped PixelRepresentation, a wrong intercept) is an error naming the file and the tags.
    type: array
    prefixItems:
      - {type: number, minimum: -100000, maximum: 0}
      - {type: number, minimum: 0, maximum: 100000}
    minItems: 2
    maxItems: 2
    default: [-3100.0, 31000.0]
  max_volume_mb:
    description: >
      Largest HU volume (float32) ingest allocates, MB; checked from Rows, Columns and the slice
      count before any pixel data is read. The ct_ingest rule requests 4000 MB of memory for the
      default (the volume plus its compressed copy); raise both together.
    type: number
    exclusiveMinimum: 0
    maximum: 1000000
    default: 2000.0
  max_blanked_fraction:
    description: >
      More partly blanked slices than this fraction of the series (and more than one) is an error
      even with repair_blanked_slices: true; a noise-only or non-anatomical series looks blanked
      on nearly every slice and is not a case for repair.
    type: number
    minimum: 0
    maximum: 1
    default: 0.1
