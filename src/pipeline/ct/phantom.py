"""Digital forearm CT phantom: radius, ulna, proximal carpal row, soft tissue, air.

The paper's cadaver CT (274 slices, 0.977 mm pixels, 1.5 mm slices) is not
public, so the built-in dataset is this phantom. Every structure is a stack of
elliptical cross-sections whose centre, semi-axes and wall thickness vary
smoothly along the bone (PCHIP through anatomical knots), which keeps the
generator vectorised and fast while giving the features segmentation has to
cope with: a bowed shaft with a cortical wall and marrow canal, a flared
distal metaphysis with thin cortex over trabecular bone, a radial head, an ulna
and carpals touching the radius through joint spaces thinner than a voxel,
partial-volume edges, blur and noise.

Patient frame (DICOM LPS, mm): the forearm lies along z (arm at the side,
supine, palm up), so the radius is lateral (towards −x, the patient's right)
and the ulna medial. Axial coordinate ``s`` runs from the top of the radial
head (s = 0) to the distal articular surface (s = ``length_mm``).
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
from scipy.ndimage import gaussian_filter

from pipeline.ct.dicom_io import write_ct_series
from pipeline.ct.volume_io import write_volume

HU_AIR = -1000.0
HU_FAT = -100.0
HU_MUSCLE = 50.0
HU_MARROW = 30.0
LABEL_RADIUS, LABEL_ULNA, LABEL_CARPAL = 1, 2, 3

# Knots are given for a 240 mm radius and scaled with ``length_mm``;
# (s_mm, value_mm) pairs from adult radius/ulna anatomy.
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
_END_ROUND_MM = 2.0
# Patient-frame position of the field of view: right arm at the side, below the table isocentre.
_PATIENT_CENTRE_XY_MM = (-180.0, 40.0)
_PATIENT_Z_LOW_MM = -620.0


@dataclass(frozen=True)
class PhantomOptions:
    """Geometry and imaging options of :func:`forearm_phantom` (defaults: the realistic phantom).

    Attributes
    ----------
    length_mm : float
        Radius length, head to distal articular surface; every axial dimension scales with it.
    bow_mm : float
        Lateral bow of the radius shaft (mid-shaft offset from the line through its ends).
    pixel_mm : float
        In-plane voxel size (the paper's CT: 0.977 mm).
    slice_mm : float
        Slice spacing and thickness (the paper's CT: 1.5 mm).
    fov_mm : float
        Side of the square in-plane field of view.
    joint_gap_mm : float
        Width of the radioulnar and radiocarpal joint spaces (thinner than a voxel).
    blur_fwhm_mm : float
        Full width at half maximum of the Gaussian point-spread function.
    noise_hu : float
        Standard deviation of the white image noise, HU.
    texture_hu : float
        Standard deviation of the trabecular texture, HU.
    distal_end : {"first_slice", "last_slice"}
        Where the wrist lies along the slice axis (slices sorted along +z).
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

    def __post_init__(self):
        for name in ("length_mm", "pixel_mm", "slice_mm", "fov_mm"):
            if not getattr(self, name) > 0:
                raise ValueError(f"phantom option {name} must be > 0, got {getattr(self, name)}")
        for name in ("bow_mm", "joint_gap_mm", "blur_fwhm_mm", "noise_hu", "texture_hu"):
            if getattr(self, name) < 0:
                raise ValueError(f"phantom option {name} must be >= 0, got {getattr(self, name)}")
        if self.distal_end not in ("first_slice", "last_slice"):
            raise ValueError(
                f"phantom option distal_end must be 'first_slice' or 'last_slice', got {self.distal_end!r}"
            )


@dataclass(frozen=True)
class Phantom:
    """A generated phantom on its voxel grid.

    Attributes
    ----------
    hu : numpy.ndarray
        float32 ``[i, j, k]`` CT numbers, HU.
    labels : numpy.ndarray
        uint8 ``[i, j, k]``: 0 background, 1 radius, 2 ulna, 3 carpals (voxels
        more than half inside the bone).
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


def _ulna_centre_u(s_mm: np.ndarray, radius_u: Callable, o: PhantomOptions, scale: float) -> np.ndarray:
    """Ulna centre (u, mm) that keeps a ``joint_gap_mm`` space to the radius at both radioulnar joints.

    Inside the joints the ulna's lateral edge follows the radius's medial edge;
    between them the shaft runs smoothly (PCHIP) from one joint to the other.
    """
    joint_s = np.concatenate([np.linspace(*_PRUJ_S, 6), np.linspace(*_DRUJ_S, 7)]) * scale
    radius_half_width = _profile(_RADIUS_HALF_WIDTH, joint_s, scale) * _end_rounding(joint_s, 0.0, o.length_mm)
    contact_u = radius_u(joint_s) + radius_half_width + o.joint_gap_mm + _profile(_ULNA_HALF_WIDTH, joint_s, scale)
    return PchipInterpolator(joint_s, contact_u)(np.clip(s_mm, joint_s[0], joint_s[-1]))


def _carpals(o: PhantomOptions, radius_end_u: float, ulna_end_u: float, scale: float):
    """Proximal carpal row as ellipsoids ``(cu, cv, cs, au, av, as)``, mm.

    Scaphoid and lunate touch the flat distal radius face through the joint
    space; the triquetrum sits beyond the ulnar head, clear of the radius.
    """
    end = o.length_mm
    scaphoid = (radius_end_u - 7.0, 0.0, end + o.joint_gap_mm + 5.0 * scale, 7.0, 6.0, 5.0 * scale)
    lunate = (radius_end_u + 5.0, 0.0, end + o.joint_gap_mm + 5.5 * scale, 6.0, 7.0, 5.5 * scale)
    triquetrum = (ulna_end_u + 1.0, 2.0, end + 8.0 * scale, 5.0, 5.0, 5.0 * scale)
    return [scaphoid, lunate, triquetrum]


class _Painter:
    """Composes HU on sub-slices by painting nested shapes over each other with their pixel fractions.

    Each shape is evaluated only inside its bounding box, which keeps the
    small bones cheap on a large field of view.
    """

    def __init__(self, u, v, n_sub: int, pixel_mm: float):
        self.u, self.v, self.pixel_mm = u, v, pixel_mm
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
        core_hu = marrow_weight * HU_MARROW + (1.0 - marrow_weight) * trabecular_hu
        self.paint(cu, cv, *core, core_hu, 1.0 - marrow_weight)


def phantom_grid(o: PhantomOptions) -> tuple[np.ndarray, np.ndarray]:
    """Voxel grid of the phantom: array shape ``(ni, nj, nk)`` and the 4×4 voxel → LPS affine (mm).

    Positions are rounded to 1 µm so that they survive DICOM's decimal-string
    encoding exactly.
    """
    n_xy = int(round(o.fov_mm / o.pixel_mm))
    scale = o.length_mm / 240.0
    n_k = int(math.floor((_FOV_S[1] - _FOV_S[0]) * scale / o.slice_mm)) + 1
    origin = [round(c - 0.5 * (n_xy - 1) * o.pixel_mm, 6) for c in _PATIENT_CENTRE_XY_MM] + [_PATIENT_Z_LOW_MM]
    affine = np.diag([o.pixel_mm, o.pixel_mm, o.slice_mm, 1.0])
    affine[:3, 3] = origin
    return np.array([n_xy, n_xy, n_k]), affine


def forearm_phantom(seed: int = 0, **options) -> Phantom:
    """Generate the forearm CT phantom and its label volume.

    Parameters
    ----------
    seed : int
        Seed of the trabecular texture and the image noise; the anatomy is
        fixed by ``options``. Same seed and options → identical arrays.
    **options
        Fields of :class:`PhantomOptions` (e.g. ``length_mm=80, pixel_mm=2``
        for a small test phantom).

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
    known = [f.name for f in dataclasses.fields(PhantomOptions)]
    unknown = sorted(set(options) - set(known))
    if unknown:
        raise ValueError(f"unknown phantom option {', '.join(unknown)}; known: {', '.join(known)}")
    o = PhantomOptions(**options)
    shape, affine = phantom_grid(o)
    scale = o.length_mm / 240.0
    n_sub = 3  # sub-slices per slice: boxcar slice profile across the slice thickness
    k_sub = (np.arange(shape[2] * n_sub) + 0.5) / n_sub - 0.5
    s_top = _FOV_S[0] * scale + (shape[2] - 1) * o.slice_mm
    # distal at the first slice (low z): s decreases with k; otherwise s increases with k.
    if o.distal_end == "first_slice":
        s = s_top - k_sub * o.slice_mm
    else:
        s = _FOV_S[0] * scale + k_sub * o.slice_mm
    s = s[None, None, :]
    coords = (np.arange(shape[0]) - 0.5 * (shape[0] - 1)) * o.pixel_mm
    u = coords[:, None, None].astype(np.float32)
    v = coords[None, :, None].astype(np.float32)

    def radius_u(s_mm):
        return _RADIUS_U0_MM - o.bow_mm * np.sin(np.pi * np.clip(s_mm / o.length_mm, 0.0, 1.0))

    painter = _Painter(u, v, s.shape[2], o.pixel_mm)
    skin_a, skin_b = _profile(_SKIN_HALF_WIDTH, s, scale), _profile(_SKIN_HALF_DEPTH, s, scale)
    fat = _profile(_FAT_THICKNESS, s, scale)
    painter.paint(0.0, _SKIN_V0_MM, skin_a, skin_b, HU_FAT)
    painter.paint(0.0, _SKIN_V0_MM, skin_a - fat, skin_b - fat, HU_MUSCLE)

    marrow = _profile(_MARROW_WEIGHT, s, scale)

    def long_bone(u_centre, s_range, half_width, half_depth, cortex, cortex_hu, trabecular_hu, accumulate):
        # The core stops one end-cortex short of each end: a subchondral plate caps the bone.
        t = _profile(cortex, s, scale)
        cap = (cortex[0][1], cortex[-1][1])
        a, b = _profile(half_width, s, scale), _profile(half_depth, s, scale)
        outer_round = _end_rounding(s, *s_range)
        core_round = _end_rounding(s, s_range[0] + cap[0], s_range[1] - cap[1])
        painter.bone(
            u_centre,
            0.0,
            (a * outer_round, b * outer_round),
            (a * core_round - t, b * core_round - t),
            _profile(cortex_hu, s, scale),
            _profile(trabecular_hu, s, scale),
            marrow,
            accumulate,
        )

    radius = np.zeros_like(painter.hu)
    long_bone(
        radius_u(s),
        (0.0, o.length_mm),
        _RADIUS_HALF_WIDTH,
        _RADIUS_HALF_DEPTH,
        _RADIUS_CORTEX,
        _RADIUS_CORTEX_HU,
        _RADIUS_TRABECULAR_HU,
        radius,
    )
    ulna_s = (_ULNA_HALF_WIDTH[0][0] * scale, _ULNA_HALF_WIDTH[-1][0] * scale)
    ulna = np.zeros_like(painter.hu)
    long_bone(
        _ulna_centre_u(s, radius_u, o, scale),
        ulna_s,
        _ULNA_HALF_WIDTH,
        _ULNA_HALF_DEPTH,
        _ULNA_CORTEX,
        _ULNA_CORTEX_HU,
        _ULNA_TRABECULAR_HU,
        ulna,
    )
    carpal = np.zeros_like(radius)
    radius_end_u = float(radius_u(np.array(o.length_mm)))
    ulna_end_u = float(_ulna_centre_u(np.array(ulna_s[1]), radius_u, o, scale))
    for cu, cv, cs, au, av, a_s in _carpals(o, radius_end_u, ulna_end_u, scale):
        # An ellipsoid's cross-section at s is an ellipse scaled by sqrt(1 − ((s − cs)/a_s)²).
        shrink = np.sqrt(np.clip(1.0 - ((s - cs) / a_s) ** 2, 0.0, None))
        core_shrink = np.sqrt(np.clip(1.0 - ((s - cs) / (a_s - _CARPAL_CORTEX_MM)) ** 2, 0.0, None))
        painter.bone(
            cu,
            cv,
            (au * shrink, av * shrink),
            ((au - _CARPAL_CORTEX_MM) * core_shrink, (av - _CARPAL_CORTEX_MM) * core_shrink),
            _CARPAL_CORTEX_HU,
            _CARPAL_TRABECULAR_HU,
            0.0,
            carpal,
        )

    def per_slice(sub):
        return sub.reshape(shape[0], shape[1], shape[2], n_sub).mean(axis=-1)

    # a voxel belongs to the bone covering more than half of it (the 0.5 "background" wins ties)
    fractions = np.stack(
        [np.full(tuple(shape), 0.5, np.float32), per_slice(radius), per_slice(ulna), per_slice(carpal)]
    )
    labels = np.argmax(fractions, axis=0).astype(np.uint8)

    rng = np.random.default_rng(seed)
    hu = per_slice(painter.hu)
    spacing = np.array([o.pixel_mm, o.pixel_mm, o.slice_mm])
    if o.texture_hu > 0:
        # correlated over ≈ 0.6 mm, the scale of trabecular spacing, so texture is not mistaken for noise
        texture = gaussian_filter(rng.standard_normal(hu.shape, dtype=np.float32), sigma=0.6 / spacing)
        texture *= o.texture_hu / max(float(texture.std()), 1e-6)
        hu += texture * per_slice(painter.trabecular)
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
    **options
        :class:`PhantomOptions` fields.

    Returns
    -------
    Phantom
        The generated phantom (in memory).
    """
    if slice_order not in ("ascending", "descending"):
        raise ValueError(f"phantom option slice_order must be 'ascending' or 'descending', got {slice_order!r}")
    phantom = forearm_phantom(seed, **options)
    entropy = json.dumps({"seed": seed, **dataclasses.asdict(phantom.options)}, sort_keys=True)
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
