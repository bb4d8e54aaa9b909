"""Digital CT phantoms of a forearm (radius, ulna, carpals) and a lower leg (tibia, fibula, talus, femur).

The paper's cadaver CT (274 slices, 0.977 mm pixels, 1.5 mm slices) is not
public, so the built-in dataset is a phantom. Every structure is a stack of
elliptical cross-sections whose centre, semi-axes and wall thickness vary
smoothly along the bone (PCHIP through anatomical knots), which keeps the
generator vectorised and fast while giving the features segmentation has to
cope with: a bowed shaft with a cortical wall and marrow canal, flared
metaphyses with thin cortex over trabecular bone, a second long bone and small
bones touching the target through joint spaces thinner than a voxel,
partial-volume edges, blur and noise.

The default options give the phantom of issue 3 (the workflow's default
dataset). :data:`PHANTOM_VARIANTS` adds the hard cases of issue 9, each with
ends as measured on a real long-bone CT (``shared/notes/real-ct-facts.md``):
a 0.3–0.8 mm cortex over 100–400 HU trabecular bone at both ends, fatty
marrow, cartilage in sub-millimetre joint spaces, strong blur and noise,
supersampled partial volume, an ulna larger than the radius, a forearm
oblique to the scanner axis, and a lower leg.

Patient frame (DICOM LPS, mm): the limb lies along z, so the target bone's
axial coordinate ``s`` runs from its proximal end (s = 0: top of the radial
head, or of the tibial plateau) to its distal articular surface
(s = ``length_mm``). In the forearm the radius is lateral (towards −x, the
patient's right, for a right arm at the side) and the ulna medial; in the
lower leg the fibula is lateral (−x) of the tibia. With ``tilt_deg`` the
limb is rotated in the x–z plane about the centre of the field of view.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.ndimage import gaussian_filter, map_coordinates, uniform_filter

from pipeline.ct.dicom_io import write_ct_series
from pipeline.ct.volume_io import write_volume

HU_AIR = -1000.0
HU_FAT = -100.0
HU_MUSCLE = 50.0
HU_MARROW = 30.0
LABEL_RADIUS, LABEL_ULNA, LABEL_CARPAL = 1, 2, 3
#: Labels of the lower leg: the tibia is the target (1), the fibula the second long bone (2), talus and femur 3.
LABEL_TIBIA, LABEL_FIBULA, LABEL_SMALL_BONE = LABEL_RADIUS, LABEL_ULNA, LABEL_CARPAL

# ---- Forearm: knots for a 240 mm radius, scaled with ``length_mm``; (s_mm, value_mm) pairs from adult anatomy.
_RADIUS_HALF_WIDTH = [
    (0, 9.5),
    (3, 10.0),
    (9, 10.0),
    (13, 8.5),
    (20, 6.5),
    (60, 6.8),
    (120, 7.0),
    (170, 7.5),
    (195, 10.0),
    (215, 13.5),
    (228, 15.0),
    (240, 15.0),
]
_RADIUS_HALF_DEPTH = [
    (0, 9.5),
    (3, 10.0),
    (9, 10.0),
    (13, 8.5),
    (20, 6.4),
    (120, 6.5),
    (170, 6.8),
    (195, 7.5),
    (215, 9.0),
    (228, 10.0),
    (240, 10.0),
]
_RADIUS_CORTEX = [
    (0, 1.0),
    (9, 1.0),
    (14, 1.5),
    (30, 2.3),
    (50, 2.6),
    (150, 2.6),
    (180, 2.0),
    (205, 1.2),
    (215, 1.0),
    (240, 1.0),
]
_RADIUS_CORTEX_HU = [(0, 1300), (30, 1500), (60, 1700), (160, 1700), (200, 1450), (240, 1300)]
_RADIUS_TRABECULAR_HU = [(0, 320), (20, 250), (195, 200), (230, 300), (240, 380)]
_ULNA_HALF_WIDTH = [
    (-18, 9.0),
    (-12, 11.0),
    (0, 11.5),
    (10, 10.0),
    (25, 8.0),
    (60, 7.0),
    (150, 6.0),
    (200, 5.5),
    (214, 6.5),
    (222, 8.0),
    (230, 8.0),
    (236, 7.5),
]
_ULNA_HALF_DEPTH = [
    (-18, 11.0),
    (-12, 12.0),
    (0, 12.0),
    (10, 10.0),
    (25, 8.0),
    (60, 6.5),
    (150, 5.5),
    (200, 5.5),
    (214, 6.5),
    (222, 8.0),
    (230, 8.0),
    (236, 7.5),
]
_ULNA_CORTEX = [(-18, 1.0), (0, 1.5), (40, 2.5), (170, 2.5), (205, 1.0), (236, 1.0)]
_ULNA_CORTEX_HU = [(-18, 1300), (40, 1650), (170, 1650), (236, 1300)]
_ULNA_TRABECULAR_HU = [(-18, 300), (236, 300)]
# Marrow canal (1) versus trabecular filling (0) inside the cortex.
_MARROW_WEIGHT = [(-18, 0.0), (20, 0.0), (40, 1.0), (170, 1.0), (195, 0.0), (240, 0.0)]
_SKIN_HALF_WIDTH = [(-24, 44.0), (0, 44.0), (60, 42.0), (200, 33.0), (240, 30.0), (264, 32.0)]
_SKIN_HALF_DEPTH = [(-24, 36.0), (0, 36.0), (60, 34.0), (200, 24.0), (240, 21.0), (264, 20.0)]
_FAT_THICKNESS = [(-24, 5.0), (120, 4.5), (240, 3.0), (264, 3.0)]
_CARPAL_CORTEX_MM, _CARPAL_CORTEX_HU, _CARPAL_TRABECULAR_HU = 1.0, 1300.0, 280.0
_PRUJ_S, _DRUJ_S = (1.0, 11.0), (222.0, 234.0)
_RADIUS_U0_MM, _SKIN_V0_MM = -10.0, -3.0
_FOV_S = (-24.0, 264.0)
# The hand in view (option ``hand``): metacarpals II–V beyond the carpals, as a wrist CT shows their bases and
# shafts; the field of view reaches this much further distally and cuts them mid-shaft, mm at 240 mm.
_HAND_FOV_MM = 40.0
_METACARPAL_BASE_MM, _METACARPAL_HALF_LENGTH_MM, _METACARPAL_RADIUS_MM = 16.0, 30.0, 4.0
_END_ROUND_MM = 2.0
# Patient-frame position of the field of view: right arm at the side, below the table isocentre.
_PATIENT_CENTRE_XY_MM = (-180.0, 40.0)
_PATIENT_Z_LOW_MM = -620.0

# ---- Lower leg: knots for a 360 mm tibia (plateau s = 0 to plafond s = 360). Cross-section areas, cortex
# thickness and HU follow the real adult lower-leg CT of shared/notes/real-ct-facts.md (plateau 1100–2700 mm²
# over a 0.3–0.45 mm cortex, metaphysis 540–730 mm², shaft 410–470 mm² with a 3.5 mm cortex, distal end
# 950–1800 mm² over a ≈ 1 mm cortex, trabecular interior 170–330 HU).
_TIBIA_HALF_WIDTH = [
    (0, 36.0),
    (8, 37.0),
    (20, 33.0),
    (35, 25.0),
    (50, 18.5),
    (65, 15.5),
    (80, 14.0),
    (110, 13.0),
    (200, 12.0),
    (260, 12.3),
    (290, 13.5),
    (310, 15.0),
    (325, 18.0),
    (340, 21.5),
    (350, 23.0),
    (360, 23.0),
]
_TIBIA_HALF_DEPTH = [
    (0, 23.0),
    (8, 24.0),
    (20, 23.0),
    (35, 20.0),
    (50, 18.0),
    (65, 15.0),
    (80, 13.5),
    (110, 12.5),
    (200, 11.5),
    (260, 12.0),
    (290, 13.0),
    (310, 14.5),
    (325, 16.0),
    (340, 18.5),
    (350, 19.0),
    (360, 19.0),
]
_TIBIA_CORTEX = [
    (0, 0.3),
    (15, 0.35),
    (30, 0.45),
    (45, 1.8),
    (60, 2.6),
    (90, 3.5),
    (270, 3.5),
    (295, 2.8),
    (315, 2.0),
    (330, 1.3),
    (345, 1.0),
    (360, 0.9),
]
_TIBIA_CORTEX_HU = [(0, 1400), (60, 1700), (300, 1700), (360, 1450)]
_TIBIA_TRABECULAR_HU = [(0, 170), (30, 190), (60, 250), (300, 250), (335, 320), (360, 330)]
_TIBIA_MARROW_WEIGHT = [(0, 0.0), (70, 0.0), (110, 1.0), (260, 1.0), (295, 0.0), (360, 0.0)]
_FIBULA_HALF_WIDTH = [
    (10, 11.0),
    (16, 13.0),
    (28, 12.0),
    (40, 8.0),
    (60, 7.0),
    (200, 6.5),
    (300, 7.0),
    (330, 9.0),
    (350, 11.0),
    (365, 10.0),
    (372, 9.0),
]
_FIBULA_HALF_DEPTH = [
    (10, 11.0),
    (16, 13.0),
    (28, 12.0),
    (40, 8.0),
    (60, 7.5),
    (200, 7.0),
    (300, 7.5),
    (330, 9.0),
    (350, 12.0),
    (365, 11.0),
    (372, 9.0),
]
_FIBULA_CORTEX = [(10, 0.6), (30, 1.0), (60, 2.5), (300, 2.5), (340, 1.2), (372, 0.8)]
_FIBULA_CORTEX_HU = [(10, 1400), (60, 1650), (300, 1650), (372, 1400)]
_FIBULA_TRABECULAR_HU = [(10, 230), (372, 280)]
_FIBULA_MARROW_WEIGHT = [(10, 0.0), (70, 0.0), (100, 1.0), (270, 1.0), (300, 0.0), (372, 0.0)]
_PTFJ_S, _DTFJ_S = (14.0, 26.0), (335.0, 352.0)
_LEG_SKIN_HALF_WIDTH = [(-40, 55.0), (0, 52.0), (60, 58.0), (120, 60.0), (250, 46.0), (330, 40.0), (390, 40.0)]
_LEG_SKIN_HALF_DEPTH = [(-40, 50.0), (0, 48.0), (60, 55.0), (120, 58.0), (250, 44.0), (330, 40.0), (390, 40.0)]
_LEG_FAT_THICKNESS = [(-40, 6.0), (390, 4.0)]
_LEG_SMALL_CORTEX_MM, _LEG_SMALL_CORTEX_HU, _LEG_SMALL_TRABECULAR_HU = 0.8, 1300.0, 250.0
_TIBIA_U0_MM, _LEG_SKIN_U0_MM, _LEG_SKIN_V0_MM = 10.0, -8.0, 8.0
_LEG_FOV_S = (-40.0, 390.0)
_LEG_PATIENT_CENTRE_XY_MM = (-100.0, 20.0)
_LEG_PATIENT_Z_LOW_MM = -900.0

# Where the thin-ends option (``end_cortex_mm``) thins the cortex: from the knots' value at
# ``_THIN_FROM`` of the length from an end to ``end_cortex_mm`` at ``_THIN_TO`` and beyond.
_THIN_FROM, _THIN_TO = 0.17, 0.06
# Cartilage covers the articular ends (fractions of the target length) and every small bone.
_ARTICULAR_FRACTION = 0.05


@dataclass(frozen=True)
class _LongBone:
    """Knots of one long bone (``s`` in the anatomy's reference length)."""

    s_range: tuple[float, float]
    half_width: list
    half_depth: list
    cortex: list
    cortex_hu: list
    trabecular_hu: list
    marrow_weight: list


@dataclass(frozen=True)
class _Anatomy:
    """Everything that differs between the forearm and the lower leg."""

    reference_length_mm: float
    target: _LongBone
    second: _LongBone
    second_side: float  # +1: the second bone is towards +u of the target (ulna), −1 towards −u (fibula)
    joints_s: tuple[tuple[float, float], tuple[float, float]]
    target_u0_mm: float
    skin_half_width: list
    skin_half_depth: list
    fat_thickness: list
    skin_centre_mm: tuple[float, float]
    fov_s: tuple[float, float]
    patient_centre_xy_mm: tuple[float, float]
    patient_z_low_mm: float
    small_cortex_mm: float
    small_cortex_hu: float
    small_trabecular_hu: float


_FOREARM = _Anatomy(
    240.0,
    _LongBone(
        (0.0, 240.0),
        _RADIUS_HALF_WIDTH,
        _RADIUS_HALF_DEPTH,
        _RADIUS_CORTEX,
        _RADIUS_CORTEX_HU,
        _RADIUS_TRABECULAR_HU,
        _MARROW_WEIGHT,
    ),
    _LongBone(
        (-18.0, 236.0),
        _ULNA_HALF_WIDTH,
        _ULNA_HALF_DEPTH,
        _ULNA_CORTEX,
        _ULNA_CORTEX_HU,
        _ULNA_TRABECULAR_HU,
        _MARROW_WEIGHT,
    ),
    1.0,
    (_PRUJ_S, _DRUJ_S),
    _RADIUS_U0_MM,
    _SKIN_HALF_WIDTH,
    _SKIN_HALF_DEPTH,
    _FAT_THICKNESS,
    (0.0, _SKIN_V0_MM),
    _FOV_S,
    _PATIENT_CENTRE_XY_MM,
    _PATIENT_Z_LOW_MM,
    _CARPAL_CORTEX_MM,
    _CARPAL_CORTEX_HU,
    _CARPAL_TRABECULAR_HU,
)
_LOWER_LEG = _Anatomy(
    360.0,
    _LongBone(
        (0.0, 360.0),
        _TIBIA_HALF_WIDTH,
        _TIBIA_HALF_DEPTH,
        _TIBIA_CORTEX,
        _TIBIA_CORTEX_HU,
        _TIBIA_TRABECULAR_HU,
        _TIBIA_MARROW_WEIGHT,
    ),
    _LongBone(
        (10.0, 372.0),
        _FIBULA_HALF_WIDTH,
        _FIBULA_HALF_DEPTH,
        _FIBULA_CORTEX,
        _FIBULA_CORTEX_HU,
        _FIBULA_TRABECULAR_HU,
        _FIBULA_MARROW_WEIGHT,
    ),
    -1.0,
    (_PTFJ_S, _DTFJ_S),
    _TIBIA_U0_MM,
    _LEG_SKIN_HALF_WIDTH,
    _LEG_SKIN_HALF_DEPTH,
    _LEG_FAT_THICKNESS,
    (_LEG_SKIN_U0_MM, _LEG_SKIN_V0_MM),
    _LEG_FOV_S,
    _LEG_PATIENT_CENTRE_XY_MM,
    _LEG_PATIENT_Z_LOW_MM,
    _LEG_SMALL_CORTEX_MM,
    _LEG_SMALL_CORTEX_HU,
    _LEG_SMALL_TRABECULAR_HU,
)
ANATOMIES = {"forearm": _FOREARM, "lower_leg": _LOWER_LEG}

_ISSUE3_OPTIONS = (
    "length_mm",
    "bow_mm",
    "pixel_mm",
    "slice_mm",
    "fov_mm",
    "joint_gap_mm",
    "blur_fwhm_mm",
    "noise_hu",
    "texture_hu",
    "distal_end",
)
# Hard variants (issue 9): realistic ends everywhere, one more difficulty each. Any option may still be given
# beside a variant and overrides it.
_THIN_ENDS = dict(end_cortex_mm=0.5, trabecular_hu_scale=0.6, marrow_hu=-50.0)
PHANTOM_VARIANTS: dict[str, dict] = {
    "default": {},
    # 0.5 mm cortex over 120–230 HU trabecular bone at both ends, fatty marrow: a 600 HU threshold loses the ends
    "thin_ends": dict(_THIN_ENDS),
    # 0.2 mm joint spaces filled with cartilage at 100 HU, the thinnest ends (0.3 mm) and watery marrow
    "narrow_joints": dict(_THIN_ENDS, end_cortex_mm=0.3, joint_gap_mm=0.2, cartilage_hu=100.0, marrow_hu=50.0),
    # 1.5 mm FWHM blur and 60 HU noise
    "blurred_noisy": dict(_THIN_ENDS, blur_fwhm_mm=1.5, noise_hu=60.0, marrow_hu=0.0),
    # partial volume by 3× supersampling in every direction, 0.4 mm end cortex, fat marrow at −100 HU
    "partial_volume": dict(_THIN_ENDS, end_cortex_mm=0.4, supersample=3, marrow_hu=-100.0),
    # an ulna 1.3× as wide and deep as the default one: more volume than the radius
    "big_ulna": dict(_THIN_ENDS, ulna_scale=1.3, end_cortex_mm=0.8),
    # the forearm at 25° to the scanner axis (in the x–z plane), with a wider field of view
    "oblique": dict(_THIN_ENDS, tilt_deg=25.0, fov_mm=180.0),
    # the elbow in the field of view: the capitulum against the radial head across a cartilage-filled joint
    "elbow": dict(_THIN_ENDS, elbow=True, cartilage_hu=100.0),
    # the hand in the field of view: four metacarpals beyond the carpals, long bones side by side as the forearm's
    "hand": dict(_THIN_ENDS, hand=True),
    # tibia, fibula, talus and femoral condyles at 1 mm voxels (as the real CT of the issue), ends included
    "lower_leg": dict(
        anatomy="lower_leg",
        length_mm=360.0,
        bow_mm=3.0,
        pixel_mm=1.0,
        slice_mm=1.0,
        fov_mm=140.0,
        blur_fwhm_mm=1.2,
        noise_hu=40.0,
        marrow_hu=-60.0,
        cartilage_hu=100.0,
        joint_gap_mm=0.5,
    ),
}


@dataclass(frozen=True)
class PhantomOptions:
    """Geometry and imaging options of :func:`forearm_phantom` (defaults: the realistic forearm phantom).

    Attributes
    ----------
    length_mm : float
        Target bone length (radius: head to distal articular surface; tibia: plateau to plafond); every
        axial dimension scales with it.
    bow_mm : float
        Lateral bow of the target's shaft (mid-shaft offset from the line through its ends).
    pixel_mm : float
        In-plane voxel size (the paper's CT: 0.977 mm).
    slice_mm : float
        Slice spacing and thickness (the paper's CT: 1.5 mm).
    fov_mm : float
        Side of the square in-plane field of view.
    joint_gap_mm : float
        Width of the joint spaces between the bones (thinner than a voxel).
    blur_fwhm_mm : float
        Full width at half maximum of the Gaussian point-spread function.
    noise_hu : float
        Standard deviation of the white image noise, HU.
    texture_hu : float
        Standard deviation of the trabecular texture, HU.
    distal_end : {"first_slice", "last_slice"}
        Where the distal end lies along the slice axis (slices sorted along +z).
    anatomy : {"forearm", "lower_leg"}
        Radius + ulna + carpals, or tibia + fibula + talus + femoral condyles (labels 1, 2, 3 alike).
    end_cortex_mm : float
        0: the anatomy's cortex knots. > 0: the cortex thins towards both ends of both long bones to this
        thickness (also the subchondral plate), as in real CT of adult long bones.
    trabecular_hu_scale : float
        Factor on the trabecular bone's HU knots.
    marrow_hu : float
        CT number of the marrow canal, HU (fatty marrow −100…−50, red marrow 0…+50).
    cartilage_hu : float or None
        None: the joint spaces hold muscle. A number: cartilage of this HU covers the articular ends and
        the small bones (1 mm thick), so it fills the joint spaces.
    supersample : int
        Partial volume by supersampling: the image is rendered on a grid this many times finer along each
        axis and block-averaged (1: the analytic pixel ramp and 3 sub-slices per slice).
    ulna_scale : float
        Factor on the second long bone's (ulna, fibula) widths and depths.
    tilt_deg : float
        Angle of the limb to the scanner (z) axis, rotated in the x–z plane about the field-of-view centre.
    elbow : bool
        Forearm: the humerus' capitulum over the radial head, through the joint space (label 3, as the carpals).
    hand : bool
        Forearm: metacarpals II–V beyond the carpals (label 3), the field of view 40 mm (at 240 mm) longer
        distally, which cuts them mid-shaft.
    axial_shift_mm : float
        Shift of the slice positions along the limb (towards its distal end), mm: where the bones' ends fall
        between slice centres, i.e. how much of the last slice at each end is bone (at 0 the 240 mm radius
        ends exactly on slice centres of 1.5 mm slices).
    """

    length_mm: float = 240.0
    bow_mm: float = 7.0
    pixel_mm: float = 0.977
    slice_mm: float = 1.5
    fov_mm: float = 100.0
    joint_gap_mm: float = 0.5
    blur_fwhm_mm: float = 1.0
    noise_hu: float = 20.0
    texture_hu: float = 40.0
    distal_end: str = "first_slice"
    anatomy: str = "forearm"
    end_cortex_mm: float = 0.0
    trabecular_hu_scale: float = 1.0
    marrow_hu: float = HU_MARROW
    cartilage_hu: float | None = None
    supersample: int = 1
    ulna_scale: float = 1.0
    tilt_deg: float = 0.0
    elbow: bool = False
    hand: bool = False
    axial_shift_mm: float = 0.0

    def __post_init__(self):
        for name in ("length_mm", "pixel_mm", "slice_mm", "fov_mm", "trabecular_hu_scale", "ulna_scale"):
            if not getattr(self, name) > 0:
                raise ValueError(f"phantom option {name} must be > 0, got {getattr(self, name)}")
        for name in ("bow_mm", "joint_gap_mm", "blur_fwhm_mm", "noise_hu", "texture_hu", "end_cortex_mm"):
            if getattr(self, name) < 0:
                raise ValueError(f"phantom option {name} must be >= 0, got {getattr(self, name)}")
        if self.distal_end not in ("first_slice", "last_slice"):
            raise ValueError(
                f"phantom option distal_end must be 'first_slice' or 'last_slice', got {self.distal_end!r}"
            )
        if self.anatomy not in ANATOMIES:
            raise ValueError(f"phantom option anatomy must be one of {sorted(ANATOMIES)}, got {self.anatomy!r}")
        if int(self.supersample) != self.supersample or not 1 <= self.supersample <= 6:
            raise ValueError(f"phantom option supersample must be an integer 1..6, got {self.supersample}")
        if not abs(self.axial_shift_mm) <= 15.0:
            raise ValueError(f"phantom option axial_shift_mm must be within ±15 mm, got {self.axial_shift_mm}")
        if not -60.0 <= self.tilt_deg <= 60.0:
            raise ValueError(f"phantom option tilt_deg must be within ±60, got {self.tilt_deg}")
        if self.anatomy != "forearm" and (self.hand or self.elbow):
            raise ValueError(f"phantom options hand and elbow are for the forearm, not anatomy {self.anatomy!r}")


@dataclass(frozen=True)
class Phantom:
    """A generated phantom on its voxel grid.

    Attributes
    ----------
    hu : numpy.ndarray
        float32 ``[i, j, k]`` CT numbers, HU.
    labels : numpy.ndarray
        uint8 ``[i, j, k]``: 0 background, 1 radius (tibia), 2 ulna (fibula), 3 carpals (talus, femur)
        — voxels more than half inside the bone.
    affine : numpy.ndarray
        4×4 voxel → patient LPS (mm).
    options : PhantomOptions
        The options it was generated with.
    seed : int
        Seed of the noise and texture.
    """

    hu: np.ndarray
    labels: np.ndarray
    affine: np.ndarray
    options: PhantomOptions = field(default_factory=PhantomOptions)
    seed: int = 0


def _profile(knots, s_mm: np.ndarray, scale: float) -> np.ndarray:
    """PCHIP through ``knots`` (s scaled by ``scale``), constant beyond the end knots."""
    s_knots = np.array([k[0] for k in knots], dtype=float) * scale
    values = np.array([k[1] for k in knots], dtype=float)
    return PchipInterpolator(s_knots, values)(np.clip(s_mm, s_knots[0], s_knots[-1]))


def _end_rounding(s_mm: np.ndarray, s_start: float, s_end: float) -> np.ndarray:
    """Factor in [0, 1] that is 0 outside [s_start, s_end] and rounds the bone ends over ``_END_ROUND_MM``."""
    to_end = np.minimum(s_mm - s_start, s_end - s_mm)
    inside = np.clip(to_end / _END_ROUND_MM, 0.0, 1.0)
    return np.where(to_end < 0, 0.0, np.sqrt(1.0 - (1.0 - inside) ** 2))


def _ellipse_fraction(u, v, cu, cv, a, b, pixel_mm: float) -> np.ndarray:
    """Fraction of each pixel inside an axis-aligned ellipse (linear ramp over one pixel across the edge).

    ``u, v`` are pixel-centre coordinates (mm) broadcast against the per-slice
    centre ``cu, cv`` and semi-axes ``a, b`` (mm); semi-axes ≤ 0 give 0. The
    signed distance to the edge is estimated as ``(q − 1)/|∇q|`` for
    ``q = |((u−cu)/a, (v−cv)/b)|``, exact on circles and within a few per cent
    of the true distance for the aspect ratios used here.
    """
    present = (a > 1e-6) & (b > 1e-6)
    a = np.where(present, a, 1.0)
    b = np.where(present, b, 1.0)
    x = (u - cu) / a
    y = (v - cv) / b
    q = np.sqrt(x * x + y * y)
    grad = np.sqrt((x / a) ** 2 + (y / b) ** 2)
    distance = np.where(grad > 1e-9, (q - 1.0) * q / np.maximum(grad, 1e-9), -np.minimum(a, b))
    return np.where(present, np.clip(0.5 - distance / pixel_mm, 0.0, 1.0), 0.0).astype(np.float32)


def _second_centre_u(
    s_mm: np.ndarray, target_u: Callable, o: PhantomOptions, anatomy: _Anatomy, scale: float
) -> np.ndarray:
    """Centre (u, mm) of the second long bone that keeps a ``joint_gap_mm`` space to the target at both joints.

    Inside the joints the second bone's facing edge follows the target's edge;
    between them the shaft runs smoothly (PCHIP) from one joint to the other.
    """
    joint_s = np.concatenate([np.linspace(*anatomy.joints_s[0], 6), np.linspace(*anatomy.joints_s[1], 7)]) * scale
    target_half_width = _profile(anatomy.target.half_width, joint_s, scale) * _end_rounding(joint_s, 0.0, o.length_mm)
    second_half_width = o.ulna_scale * _profile(anatomy.second.half_width, joint_s, scale)
    if anatomy.second_side > 0:
        contact_u = target_u(joint_s) + target_half_width + o.joint_gap_mm + second_half_width
    else:
        contact_u = target_u(joint_s) - target_half_width - o.joint_gap_mm - second_half_width
    return PchipInterpolator(joint_s, contact_u)(np.clip(s_mm, joint_s[0], joint_s[-1]))


def _small_bones(o: PhantomOptions, anatomy: _Anatomy, target_end_u: float, second_end_u: float, scale: float):
    """Small bones as ellipsoids ``(cu, cv, cs, au, av, as)``, mm.

    Forearm: the proximal carpal row; scaphoid and lunate touch the flat distal
    radius face through the joint space, the triquetrum sits beyond the ulnar
    head, clear of the radius. Lower leg: the talus under the tibial plafond
    and the femoral condyles over the tibial plateau, both through the joint space.
    """
    end = o.length_mm
    if anatomy is _LOWER_LEG:
        talus = (target_end_u, 0.0, end + o.joint_gap_mm + 14.0 * scale, 17.0, 22.0, 14.0 * scale)
        target_top_u = target_end_u  # the bow is 0 at both ends
        femur = (target_top_u, 0.0, -o.joint_gap_mm - 18.0 * scale, 38.0, 30.0, 18.0 * scale)
        return [talus, femur]
    scaphoid = (target_end_u - 7.0, 0.0, end + o.joint_gap_mm + 5.0 * scale, 7.0, 6.0, 5.0 * scale)
    lunate = (target_end_u + 5.0, 0.0, end + o.joint_gap_mm + 5.5 * scale, 6.0, 7.0, 5.5 * scale)
    triquetrum = (second_end_u + 1.0, 2.0, end + 8.0 * scale, 5.0, 5.0, 5.0 * scale)
    bones = [scaphoid, lunate, triquetrum]
    if o.hand:
        # side by side across the wrist, from beyond the radial side to beyond the ulnar head
        half_length = _METACARPAL_HALF_LENGTH_MM * scale
        centre_s = end + _METACARPAL_BASE_MM * scale + half_length
        for u in np.linspace(target_end_u - 3.0, second_end_u + 3.0, 4):
            bones.append((float(u), 0.0, centre_s, _METACARPAL_RADIUS_MM, _METACARPAL_RADIUS_MM, half_length))
    if o.elbow:
        # the humerus' capitulum over the radial head's cup, narrower across u so that it clears the ulna
        target_top_u = anatomy.target_u0_mm  # the bow is 0 at both ends
        bones.append((target_top_u, 0.0, -o.joint_gap_mm - 10.0 * scale, 8.0, 10.0, 10.0 * scale))
    return bones


class _Painter:
    """Composes HU on sub-slices by painting nested shapes over each other with their pixel fractions.

    Each shape is evaluated only inside its bounding box, which keeps the
    small bones cheap on a large field of view.
    """

    def __init__(self, u, v, n_sub: int, pixel_mm: float, marrow_hu: float = HU_MARROW):
        self.u, self.v, self.pixel_mm, self.marrow_hu = u, v, pixel_mm, marrow_hu
        shape = (u.shape[0], v.shape[1], n_sub)
        self.hu = np.full(shape, HU_AIR, dtype=np.float32)
        self.trabecular = np.zeros(shape, dtype=np.float32)

    def paint(self, cu, cv, a, b, hu, trabecular_weight=0.0, accumulate=None) -> None:
        """Paint one elliptical stack; add its pixel fractions to ``accumulate`` if given."""
        n_sub = self.hu.shape[2]
        cu, cv, a, b, hu, weight = (
            np.broadcast_to(np.asarray(x, dtype=np.float32), (1, 1, n_sub))
            for x in (cu, cv, a, b, hu, trabecular_weight)
        )
        present = ((a > 1e-6) & (b > 1e-6)).ravel()
        if not present.any():
            return
        ks = np.flatnonzero(present)
        k_block = slice(ks[0], ks[-1] + 1)
        cu, cv, a, b, hu, weight = (x[..., k_block] for x in (cu, cv, a, b, hu, weight))
        on = present[k_block]
        u_axis, v_axis = self.u[:, 0, 0], self.v[0, :, 0]
        i0, i1 = np.searchsorted(
            u_axis, [(cu - a).ravel()[on].min() - self.pixel_mm, (cu + a).ravel()[on].max() + self.pixel_mm]
        )
        j0, j1 = np.searchsorted(
            v_axis, [(cv - b).ravel()[on].min() - self.pixel_mm, (cv + b).ravel()[on].max() + self.pixel_mm]
        )
        if i1 <= i0 or j1 <= j0:
            return
        block = (slice(i0, i1), slice(j0, j1), k_block)
        frac = _ellipse_fraction(self.u[i0:i1], self.v[:, j0:j1], cu, cv, a, b, self.pixel_mm)
        hu_block = self.hu[block]
        hu_block += frac * (hu - hu_block)
        trabecular_block = self.trabecular[block]
        trabecular_block += frac * (weight - trabecular_block)
        if accumulate is not None:
            accumulate[block] += frac

    def bone(self, cu, cv, outer, core, cortex_hu, trabecular_hu, marrow_weight, accumulate) -> None:
        """Paint a bone: the cortex over ``outer`` (a, b), then its marrow/trabecular ``core`` (a, b).

        The outer fraction is added to ``accumulate`` (the bone's label).
        """
        self.paint(cu, cv, *outer, cortex_hu, accumulate=accumulate)
        core_hu = marrow_weight * self.marrow_hu + (1.0 - marrow_weight) * trabecular_hu
        self.paint(cu, cv, *core, core_hu, 1.0 - marrow_weight)


def _thin_towards_ends(thickness: np.ndarray, s_mm: np.ndarray, s0: float, s1: float, o: PhantomOptions):
    """Cortex that thins from the knots' value to ``end_cortex_mm`` near both ends of a bone."""
    if o.end_cortex_mm <= 0:
        return thickness
    to_end = np.minimum(s_mm - s0, s1 - s_mm)
    ramp = np.clip((to_end - _THIN_TO * o.length_mm) / ((_THIN_FROM - _THIN_TO) * o.length_mm), 0.0, 1.0)
    return np.minimum(thickness, o.end_cortex_mm + (thickness - o.end_cortex_mm) * ramp)


def _render(o: PhantomOptions, u_mm: np.ndarray, v_mm: np.ndarray, s_sub_mm: np.ndarray, n_sub: int, pixel_mm: float):
    """Paint the limb on a (u, v) grid at the axial positions ``s_sub_mm`` (``n_sub`` per output slice).

    Returns
    -------
    hu, trabecular : numpy.ndarray
        float32 ``(nu, nv, nk)`` noise-free HU and trabecular weight, averaged over each slice's sub-slices.
    fractions : numpy.ndarray
        float32 ``(3, nu, nv, nk)`` fractions of each voxel inside labels 1, 2, 3.
    """
    anatomy = ANATOMIES[o.anatomy]
    scale = o.length_mm / anatomy.reference_length_mm
    s = s_sub_mm[None, None, :]
    u = u_mm[:, None, None].astype(np.float32)
    v = v_mm[None, :, None].astype(np.float32)

    def target_u(s_mm):
        return anatomy.target_u0_mm - o.bow_mm * np.sin(np.pi * np.clip(s_mm / o.length_mm, 0.0, 1.0))

    painter = _Painter(u, v, s.shape[2], pixel_mm, o.marrow_hu)
    skin_a, skin_b = _profile(anatomy.skin_half_width, s, scale), _profile(anatomy.skin_half_depth, s, scale)
    fat = _profile(anatomy.fat_thickness, s, scale)
    painter.paint(anatomy.skin_centre_mm[0], anatomy.skin_centre_mm[1], skin_a, skin_b, HU_FAT)
    painter.paint(anatomy.skin_centre_mm[0], anatomy.skin_centre_mm[1], skin_a - fat, skin_b - fat, HU_MUSCLE)

    second_s = tuple(x * scale for x in anatomy.second.s_range)
    second_u = _second_centre_u(s, target_u, o, anatomy, scale)
    target_end_u = float(target_u(np.array(o.length_mm)))
    second_end_u = float(_second_centre_u(np.array(second_s[1]), target_u, o, anatomy, scale))
    small = _small_bones(o, anatomy, target_end_u, second_end_u, scale)
    bones = [
        (anatomy.target, target_u(s), (0.0, o.length_mm), 1.0),
        (anatomy.second, second_u, second_s, o.ulna_scale),
    ]

    if o.cartilage_hu is not None:
        # A 1 mm layer over the articular ends and the small bones, painted under the bones: what the bones
        # leave of it fills the joint spaces.
        layer, zone = 1.0, _ARTICULAR_FRACTION * o.length_mm
        for bone, centre_u, (s0, s1), factor in bones:
            near_end = (s - s0 <= zone) | (s1 - s <= zone)
            grown = _end_rounding(s, s0 - layer, s1 + layer)
            a = np.where(near_end, factor * _profile(bone.half_width, s, scale) * grown + layer, 0.0)
            b = np.where(near_end, factor * _profile(bone.half_depth, s, scale) * grown + layer, 0.0)
            painter.paint(centre_u, 0.0, a, b, o.cartilage_hu)
        for cu, cv, cs, au, av, a_s in small:
            shrink = np.sqrt(np.clip(1.0 - ((s - cs) / (a_s + layer)) ** 2, 0.0, None))
            painter.paint(cu, cv, (au + layer) * shrink, (av + layer) * shrink, o.cartilage_hu)

    fractions = np.zeros((3, *painter.hu.shape), np.float32)
    for label, (bone, centre_u, (s0, s1), factor) in enumerate(bones):
        # The core stops one end-cortex short of each end: a subchondral plate caps the bone.
        t = _thin_towards_ends(_profile(bone.cortex, s, scale), s, s0, s1, o)
        cap = (bone.cortex[0][1], bone.cortex[-1][1]) if o.end_cortex_mm <= 0 else (o.end_cortex_mm,) * 2
        a, b = _profile(bone.half_width, s, scale), _profile(bone.half_depth, s, scale)
        if factor != 1.0:
            a, b, t = a * factor, b * factor, t * factor
        outer_round = _end_rounding(s, s0, s1)
        core_round = _end_rounding(s, s0 + cap[0], s1 - cap[1])
        trabecular_hu = _profile(bone.trabecular_hu, s, scale)
        if o.trabecular_hu_scale != 1.0:
            trabecular_hu = trabecular_hu * o.trabecular_hu_scale
        painter.bone(
            centre_u,
            0.0,
            (a * outer_round, b * outer_round),
            (a * core_round - t, b * core_round - t),
            _profile(bone.cortex_hu, s, scale),
            trabecular_hu,
            _profile(bone.marrow_weight, s, scale),
            fractions[label],
        )
    for cu, cv, cs, au, av, a_s in small:
        # An ellipsoid's cross-section at s is an ellipse scaled by sqrt(1 − ((s − cs)/a_s)²).
        cortex = anatomy.small_cortex_mm
        shrink = np.sqrt(np.clip(1.0 - ((s - cs) / a_s) ** 2, 0.0, None))
        core_shrink = np.sqrt(np.clip(1.0 - ((s - cs) / (a_s - cortex)) ** 2, 0.0, None))
        painter.bone(
            cu,
            cv,
            (au * shrink, av * shrink),
            ((au - cortex) * core_shrink, (av - cortex) * core_shrink),
            anatomy.small_cortex_hu,
            anatomy.small_trabecular_hu * o.trabecular_hu_scale,
            0.0,
            fractions[2],
        )

    def per_slice(sub):
        return sub.reshape(*sub.shape[:-1], sub.shape[-1] // n_sub, n_sub).mean(axis=-1)

    return per_slice(painter.hu), per_slice(painter.trabecular), per_slice(fractions)


def phantom_grid(o: PhantomOptions) -> tuple[np.ndarray, np.ndarray]:
    """Voxel grid of the phantom: array shape ``(ni, nj, nk)`` and the 4×4 voxel → LPS affine (mm).

    Positions are rounded to 1 µm so that they survive DICOM's decimal-string
    encoding exactly.
    """
    anatomy = ANATOMIES[o.anatomy]
    n_xy = int(round(o.fov_mm / o.pixel_mm))
    s_first, s_last = _fov_s(o)
    n_k = int(math.floor((s_last - s_first) / o.slice_mm)) + 1
    origin = [round(c - 0.5 * (n_xy - 1) * o.pixel_mm, 6) for c in anatomy.patient_centre_xy_mm]
    affine = np.diag([o.pixel_mm, o.pixel_mm, o.slice_mm, 1.0])
    affine[:3, 3] = origin + [anatomy.patient_z_low_mm]
    return np.array([n_xy, n_xy, n_k]), affine


def _fov_s(o: PhantomOptions) -> tuple[float, float]:
    """Axial extent ``(s_first, s_last)`` of the field of view, mm (proximal to distal)."""
    anatomy = ANATOMIES[o.anatomy]
    scale = o.length_mm / anatomy.reference_length_mm
    reach = _HAND_FOV_MM if o.hand else 0.0
    return anatomy.fov_s[0] * scale, (anatomy.fov_s[1] + reach) * scale


def _s_of_slice(o: PhantomOptions, k: np.ndarray, n_k: int) -> np.ndarray:
    """Axial coordinate ``s`` (mm) at (fractional) slice index ``k``: distal at the first or the last slice."""
    s_first = _fov_s(o)[0] + o.axial_shift_mm
    if o.distal_end == "first_slice":
        return s_first + (n_k - 1) * o.slice_mm - k * o.slice_mm
    return s_first + k * o.slice_mm


def ends_on_slice_centres(o: PhantomOptions) -> tuple[bool, bool]:
    """Whether each end of the target bone (proximal, distal) lies on a slice centre.

    There the slice beyond the label volume's end is half bone on the bone's axis, and the label
    volume's length is a knife edge: moving the slice grid by 1 % of a slice adds that slice at one end
    (the few voxels of the dome's tip), so the truth's length is only known to one slice at such an end.
    A tilted limb crosses the slices obliquely and has no such slice.

    Parameters
    ----------
    o : PhantomOptions
        The phantom's options.

    Returns
    -------
    tuple of bool
        ``(proximal, distal)``.

    Examples
    --------
    >>> ends_on_slice_centres(PhantomOptions())  # 240 mm = 160 slices of 1.5 mm
    (True, True)
    >>> ends_on_slice_centres(PhantomOptions(axial_shift_mm=0.375))
    (False, False)
    """
    if o.tilt_deg:
        return False, False
    n_k = int(phantom_grid(o)[0][2])
    slice_s = _s_of_slice(o, np.arange(n_k), n_k)
    return tuple(bool(np.min(np.abs(slice_s - end_s)) < 1e-6 * o.slice_mm) for end_s in (0.0, o.length_mm))


def _render_on_grid(o: PhantomOptions, shape) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Noise-free HU, trabecular weight and label fractions on the scanner grid of an untilted limb."""
    n = int(o.supersample)
    n_sub = 3 * n  # sub-slices per slice: boxcar slice profile across the slice thickness
    coords = (np.arange(shape[0] * n) - 0.5 * (shape[0] * n - 1)) * (o.pixel_mm / n)
    hu = np.empty(tuple(shape), np.float32)
    trabecular = np.empty(tuple(shape), np.float32)
    fractions = np.empty((3, *shape), np.float32)
    # Slabs of slices keep the sub-sampled arrays small; every voxel is computed as in one piece.
    slab = max(1, int(8e6 // (coords.size**2 * n_sub)))
    k_sub_all = (np.arange(shape[2] * n_sub) + 0.5) / n_sub - 0.5
    for k0 in range(0, shape[2], slab):
        k1 = min(k0 + slab, shape[2])
        k_sub = k_sub_all[k0 * n_sub : k1 * n_sub]
        h, t, f = _render(o, coords, coords, _s_of_slice(o, k_sub, shape[2]), n_sub, o.pixel_mm / n)
        if n > 1:
            h, t = (x.reshape(shape[0], n, shape[1], n, -1).mean(axis=(1, 3)) for x in (h, t))
            f = f.reshape(3, shape[0], n, shape[1], n, -1).mean(axis=(2, 4))
        hu[:, :, k0:k1], trabecular[:, :, k0:k1], fractions[:, :, :, k0:k1] = h, t, f
    return hu, trabecular, fractions


def _render_tilted(o: PhantomOptions, shape, affine) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """As :func:`_render_on_grid` for a limb rotated by ``tilt_deg`` in the x–z plane about the grid centre.

    The limb is rendered untilted on a fine grid of its own (isotropic, the
    smaller voxel size / ``supersample``), box-filtered to the scanner voxel's
    size (partial volume) and resampled trilinearly at the scanner voxels.
    """
    anatomy = ANATOMIES[o.anatomy]
    h = min(o.pixel_mm, o.slice_mm) / o.supersample
    centre_ijk = (np.asarray(shape) - 1) / 2.0
    pivot = affine[:3, :3] @ centre_ijk + affine[:3, 3]
    theta = math.radians(o.tilt_deg)
    rot = np.array([[math.cos(theta), 0.0, math.sin(theta)], [0.0, 1.0, 0.0], [-math.sin(theta), 0.0, math.cos(theta)]])
    # scanner voxel -> untilted patient position -> (u, v, k) of the untilted grid
    ii, jj, kk = (np.arange(n, dtype=np.float64) for n in shape)
    corners = np.array(np.meshgrid(*[[0, n - 1] for n in shape], indexing="ij")).reshape(3, -1).T
    xyz = corners @ affine[:3, :3].T + affine[:3, 3]
    back = (xyz - pivot) @ rot + pivot  # R^T (p - pivot) + pivot
    half_skin = max(max(k[1] for k in anatomy.skin_half_width), max(k[1] for k in anatomy.skin_half_depth)) + 5.0
    centre_xy = np.asarray(anatomy.patient_centre_xy_mm)
    lo = np.maximum(back[:, :2].min(axis=0), centre_xy - half_skin)
    hi = np.minimum(back[:, :2].max(axis=0), centre_xy + half_skin)
    z_lo, z_hi = back[:, 2].min() - h, back[:, 2].max() + h
    u_axis = np.arange(lo[0] - centre_xy[0] - h, hi[0] - centre_xy[0] + h, h)
    v_axis = np.arange(lo[1] - centre_xy[1] - h, hi[1] - centre_xy[1] + h, h)
    z_axis = np.arange(z_lo, z_hi, h)
    # s of an untilted z, as on the scanner grid (_s_of_slice with k = (z - z_low) / slice)
    k_of_z = (z_axis - affine[2, 3]) / o.slice_mm
    s_axis = _s_of_slice(o, k_of_z, shape[2])
    hu_b, trab_b, frac_b = _render(o, u_axis, v_axis, s_axis, 1, h)
    fields = []
    size = [max(1, int(round(o.pixel_mm / h))), max(1, int(round(o.pixel_mm / h))), max(1, int(round(o.slice_mm / h)))]
    for field_ in (hu_b, trab_b, *frac_b):
        fields.append(uniform_filter(field_, size=size, mode="nearest") if max(size) > 1 else field_)
    del hu_b, trab_b, frac_b
    hu = np.empty(tuple(shape), np.float32)
    trabecular = np.empty(tuple(shape), np.float32)
    fractions = np.empty((3, *shape), np.float32)
    outside = [HU_AIR, 0.0, 0.0, 0.0, 0.0]
    plane_i, plane_j = np.meshgrid(ii, jj, indexing="ij")
    for k in kk.astype(int):
        p = np.stack([plane_i, plane_j, np.full_like(plane_i, k)], axis=-1) @ affine[:3, :3].T + affine[:3, 3]
        q = (p - pivot) @ rot + pivot
        idx = np.stack(
            [
                (q[..., 0] - centre_xy[0] - u_axis[0]) / h,
                (q[..., 1] - centre_xy[1] - v_axis[0]) / h,
                (q[..., 2] - z_axis[0]) / h,
            ]
        )
        values = [map_coordinates(f, idx, order=1, mode="constant", cval=c) for f, c in zip(fields, outside)]
        hu[:, :, k], trabecular[:, :, k] = values[0], values[1]
        fractions[:, :, :, k] = values[2:]
    return hu, trabecular, fractions


def forearm_phantom(seed: int = 0, variant: str = "default", **options) -> Phantom:
    """Generate a limb CT phantom (forearm by default) and its label volume.

    Parameters
    ----------
    seed : int
        Seed of the trabecular texture and the image noise; the anatomy is
        fixed by ``options``. Same seed and options → identical arrays.
    variant : str
        A key of :data:`PHANTOM_VARIANTS`: preset options (``default``: the issue-3 phantom).
    **options
        Fields of :class:`PhantomOptions` (e.g. ``length_mm=80, pixel_mm=2``
        for a small test phantom); they override the variant's.

    Returns
    -------
    Phantom
        ``hu`` (float32, HU), ``labels`` (uint8), ``affine`` (LPS mm).

    Examples
    --------
    >>> p = forearm_phantom(seed=1, length_mm=60, pixel_mm=2.0, slice_mm=3.0, fov_mm=60)
    >>> p.hu.shape, p.hu.dtype.name, sorted(np.unique(p.labels).tolist())
    ((30, 30, 25), 'float32', [0, 1, 2, 3])
    """
    if variant not in PHANTOM_VARIANTS:
        raise ValueError(f"unknown phantom variant {variant!r}; known: {', '.join(PHANTOM_VARIANTS)}")
    known = [f.name for f in dataclasses.fields(PhantomOptions)]
    unknown = sorted(set(options) - set(known))
    if unknown:
        raise ValueError(f"unknown phantom option {', '.join(unknown)}; known: {', '.join(known)}")
    o = PhantomOptions(**{**PHANTOM_VARIANTS[variant], **options})
    shape, affine = phantom_grid(o)
    if o.tilt_deg:
        hu, trabecular, fractions = _render_tilted(o, shape, affine)
    else:
        hu, trabecular, fractions = _render_on_grid(o, shape)
    # a voxel belongs to the bone covering more than half of it (the 0.5 "background" wins ties)
    labels = np.argmax(np.concatenate([np.full((1, *shape), 0.5, np.float32), fractions]), axis=0).astype(np.uint8)
    del fractions

    rng = np.random.default_rng(seed)
    spacing = np.array([o.pixel_mm, o.pixel_mm, o.slice_mm])
    if o.texture_hu > 0:
        # correlated over ≈ 0.6 mm, the scale of trabecular spacing, so texture is not mistaken for noise
        texture = gaussian_filter(rng.standard_normal(hu.shape, dtype=np.float32), sigma=0.6 / spacing)
        texture *= o.texture_hu / max(float(texture.std()), 1e-6)
        hu += texture * trabecular
    if o.blur_fwhm_mm > 0:
        sigma_mm = o.blur_fwhm_mm / (2.0 * math.sqrt(2.0 * math.log(2.0)))
        hu = gaussian_filter(hu, sigma=sigma_mm / spacing, mode="nearest")
    hu += rng.normal(0.0, o.noise_hu, hu.shape).astype(np.float32)
    return Phantom(hu=hu.astype(np.float32), labels=labels, affine=affine, options=o, seed=int(seed))


def synthetic_patient_tags(seed: int = 0) -> dict[str, str]:
    """Realistic-looking but plainly fake patient, study and equipment tags for the phantom series.

    The identifying values (names, IDs, dates, institution) are what the
    de-identification tests look for in ``results/``; they depend on the seed.
    Equipment facts mirror the paper's scan (a 64-slice CT at 120 kVp) without
    claiming a real manufacturer.
    """
    study_date = (np.datetime64("2017-03-21") + np.timedelta64(seed % 1000, "D")).astype(str).replace("-", "")
    birth_date = (np.datetime64("1982-04-12") + np.timedelta64(seed % 1000, "D")).astype(str).replace("-", "")
    return {
        "PatientName": f"SYNTHETIC-DOE^JANE^PHANTOM{seed:03d}",
        "PatientID": f"SYN-{seed:04d}-RAD7731",
        "PatientBirthDate": birth_date,
        "PatientSex": "M",
        "PatientAge": "035Y",
        "OtherPatientIDs": f"SYNALT{seed:05d}",
        "InstitutionName": "Synthetic Institute of Forensic Phantoms",
        "InstitutionAddress": "1 Nowhere Lane, Phantomville",
        "ReferringPhysicianName": "SYNTHREF-NOWAK^ADAM^DR",
        "OperatorsName": "SYNTHOP-WISNIEWSKI^EWA",
        "StationName": "SYNCT64X",
        "AccessionNumber": f"SYNACC{seed:06d}",
        "StudyID": f"SYNSTUDY{seed:04d}",
        "StudyDate": study_date,
        "SeriesDate": study_date,
        "AcquisitionDate": study_date,
        "ContentDate": study_date,
        "StudyTime": "101530.250000",
        "SeriesTime": "101547.125000",
        "AcquisitionTime": "101547.125000",
        "ContentTime": "101547.125000",
        "StudyDescription": "FOREARM SYNTHETIC PHANTOM",
        "BodyPartExamined": "ARM",
        "PatientPosition": "FFS",
        "Manufacturer": "radius-fall-fe synthetic phantom",
        "ManufacturerModelName": "forearm_phantom 64-slice",
        "KVP": "120",
        "ConvolutionKernel": "B60s",
    }


def write_phantom_dataset(
    dicom_dir: str | os.PathLike,
    truth_path: str | os.PathLike,
    seed: int = 0,
    transfer_syntax: str = "explicit_vr_little_endian",
    slice_order: str = "ascending",
    variant: str = "default",
    **options,
) -> Phantom:
    """Generate the phantom and write it as a DICOM CT series plus its radius truth labels.

    Parameters
    ----------
    dicom_dir : str or PathLike
        Folder for the series (``CT0001.dcm`` …), replaced atomically.
    truth_path : str or PathLike
        NRRD of the radius label (uint8, 1 inside the radius) on the grid that
        ingest produces (same ``[i, j, k]`` order and affine).
    seed : int
        Phantom seed (noise, texture, UIDs, fake patient tags).
    transfer_syntax : str
        A key of :data:`pipeline.ct.dicom_io.TRANSFER_SYNTAXES`.
    slice_order : {"ascending", "descending"}
        File/instance numbering along +z or from the top slice down.
    variant : str
        A key of :data:`PHANTOM_VARIANTS`.
    **options
        :class:`PhantomOptions` fields; one equal to its default does not override the variant's value.

    Returns
    -------
    Phantom
        The generated phantom (in memory).
    """
    if slice_order not in ("ascending", "descending"):
        raise ValueError(f"phantom option slice_order must be 'ascending' or 'descending', got {slice_order!r}")
    # The config schema fills every option's default, so an option equal to its default leaves the variant's.
    defaults = PhantomOptions()
    options = {k: v for k, v in options.items() if not (hasattr(defaults, k) and getattr(defaults, k) == v)}
    phantom = forearm_phantom(seed, variant, **options)
    fields = dataclasses.asdict(phantom.options)
    # the issue-3 phantom keeps its UIDs: the new options enter the UID entropy only when they differ
    fields = {k: v for k, v in fields.items() if k in _ISSUE3_OPTIONS or v != getattr(defaults, k)}
    entropy = json.dumps({"seed": seed, **fields}, sort_keys=True)
    write_ct_series(
        dicom_dir,
        phantom.hu,
        phantom.affine,
        synthetic_patient_tags(seed),
        f"forearm-phantom {entropy}",
        transfer_syntax=transfer_syntax,
        descending=slice_order == "descending",
    )
    write_volume(truth_path, (phantom.labels == LABEL_RADIUS).astype(np.uint8), phantom.affine)
    return phantom
