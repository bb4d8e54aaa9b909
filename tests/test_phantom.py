"""The forearm phantom against the anatomy and imaging numbers it must reproduce (issue 3).

References: adult radius dimensions and CT numbers from the issue (length ≈ 240 mm, shaft
12–15 mm with a 2–3 mm cortex, bow 5–10 mm, distal end ≈ 30 × 20 mm with ≈ 1 mm cortex,
radial head ≈ 20 mm; cortex 1200–1800 HU, trabecular 150–450, marrow 0–50, muscle 40–60,
fat ≈ −100, air −1000; blur ≈ 1 mm, noise σ ≈ 20 HU) and the paper's voxel size
(0.977 mm pixels, 1.5 mm slices).
"""

import numpy as np
import pytest
from scipy import ndimage

from pipeline.ct.phantom import LABEL_CARPAL, LABEL_RADIUS, LABEL_ULNA, ends_on_slice_centres, forearm_phantom

PIXEL, SLICE = 0.977, 1.5


@pytest.fixture(scope="module")
def clean():
    """Default geometry without noise, texture or blur: exact partial-volume values."""
    return forearm_phantom(0, noise_hu=0, texture_hu=0, blur_fwhm_mm=0)


@pytest.fixture(scope="module")
def realistic():
    return forearm_phantom(0)


def radius_slice(phantom, s_mm):
    """Slice index at axial position s (0 = radial head top, 240 = distal surface); distal is the first slice."""
    ks = np.flatnonzero((phantom.labels == LABEL_RADIUS).any(axis=(0, 1)))
    return int(ks[0] + round((240.0 - s_mm) / SLICE))


def extents_mm(mask2d):
    """Width of a 2-D mask along i and along j, mm."""
    return (np.flatnonzero(mask2d.any(axis=1)).size * PIXEL, np.flatnonzero(mask2d.any(axis=0)).size * PIXEL)


def wall_mm(profile_hu, inner_hu, wall_hu):
    """Partial-volume-aware thickness of a wall along a pixel line, mm."""
    return float(np.clip((profile_hu - inner_hu) / (wall_hu - inner_hu), 0, 1).sum() * PIXEL)


def test_grid_is_the_papers_voxel_size_and_fast_fov(realistic):
    assert np.allclose(np.diag(realistic.affine)[:3], [PIXEL, PIXEL, SLICE])
    assert realistic.hu.dtype == np.float32 and realistic.labels.dtype == np.uint8
    assert 95 <= realistic.hu.shape[0] * PIXEL <= 105
    assert set(np.unique(realistic.labels)) == {0, LABEL_RADIUS, LABEL_ULNA, LABEL_CARPAL}


def test_radius_length_bow_and_cross_sections(clean):
    radius = clean.labels == LABEL_RADIUS
    ks = np.flatnonzero(radius.any(axis=(0, 1)))
    assert abs((ks[-1] - ks[0] + 1) * SLICE - 240.0) <= 3 * SLICE

    head_w, head_d = extents_mm(radius[:, :, radius_slice(clean, 5)])
    assert 18 <= head_w <= 22 and 18 <= head_d <= 22
    shaft = radius[:, :, radius_slice(clean, 120)]
    shaft_w, shaft_d = extents_mm(shaft)
    assert 12 <= shaft_w <= 15.5 and 12 <= shaft_d <= 15.5
    distal_w, distal_d = extents_mm(radius[:, :, radius_slice(clean, 230)])
    assert 28 <= distal_w <= 32 and 18 <= distal_d <= 22

    def centroid_x(s):
        return ndimage.center_of_mass(radius[:, :, radius_slice(clean, s)])[0] * PIXEL

    chord = 0.5 * (centroid_x(3) + centroid_x(237))
    # lateral is −x (towards the patient's right for a right arm at the side)
    assert 5 <= chord - centroid_x(120) <= 10


def test_cortex_marrow_and_trabecular_bone(clean):
    k_mid = radius_slice(clean, 120)
    ci, cj = (int(round(c)) for c in ndimage.center_of_mass(clean.labels[:, :, k_mid] == LABEL_RADIUS))
    line = clean.hu[: ci + 1, cj, k_mid][::-1]  # centre → lateral surface
    assert 0 <= line[0] <= 50  # marrow canal
    cortex_peak = line.max()
    assert 1200 <= cortex_peak <= 1800
    assert 2.0 <= wall_mm(line, line[0], cortex_peak) <= 3.0

    k_distal = radius_slice(clean, 225)
    ci, cj = (int(round(c)) for c in ndimage.center_of_mass(clean.labels[:, :, k_distal] == LABEL_RADIUS))
    line = clean.hu[: ci + 1, cj, k_distal][::-1]
    assert 150 <= line[0] <= 450  # trabecular metaphysis
    # a 1 mm cortex on 0.977 mm pixels never fills a pixel, so its peak is below the material's HU
    assert 700 <= line.max() <= 1800
    assert 0.6 <= wall_mm(line, line[0], 1500.0) <= 1.5  # against the middle of the cortical HU range


def test_soft_tissue_and_air(clean):
    k = radius_slice(clean, 120)
    assert clean.hu[0, 0, k] == pytest.approx(-1000.0)
    row = clean.hu[:, clean.hu.shape[1] // 2, k]
    assert 40 <= np.median(row[(row > 0) & (row < 100)]) <= 60  # muscle
    assert row.min() == pytest.approx(-1000.0)
    fat = row[(row > -130) & (row < -70)]
    assert fat.size >= 4 and abs(np.median(fat) + 100) <= 10


def test_at_ends_on_slice_centres_a_hundredth_of_a_slice_moves_the_truths_end_by_a_slice():
    """The 240 mm radius is 160 slices: both its ends lie on slice centres, and the label volume's length is only
    known to a slice there. Moving the grid by 1 % of a slice adds a slice at one end (the dome's tip: a few voxels)."""
    ends, ties = {}, {}
    for shift_mm in (-0.015, 0.0, 0.015):
        p = forearm_phantom(0, variant="thin_ends", axial_shift_mm=shift_mm)
        k = np.flatnonzero((p.labels == LABEL_RADIUS).any(axis=(0, 1)))
        ends[shift_mm], ties[shift_mm] = (int(k[0]), int(k[-1])), ends_on_slice_centres(p.options)
    assert ties == {-0.015: (False, False), 0.0: (True, True), 0.015: (False, False)}
    distal, proximal = ends[0.0]  # distal at the first slice
    assert ends[-0.015] == (distal - 1, proximal) and ends[0.015] == (distal, proximal + 1)


def test_ulna_and_carpals_touch_the_radius_through_sub_voxel_joints(clean, realistic):
    for s in (6, 228):  # proximal and distal radioulnar joints
        k = radius_slice(clean, s)
        radius, ulna = clean.labels[:, :, k] == LABEL_RADIUS, clean.labels[:, :, k] == LABEL_ULNA
        assert (ndimage.binary_dilation(radius) & ulna).any(), f"ulna not against radius at s={s}"
        # the joint space is visible as a dip below cortex but stays above a bone threshold
        j = int(round(ndimage.center_of_mass(radius)[1]))
        i_edge = np.flatnonzero(radius[:, j]).max()
        dip = clean.hu[i_edge - 1 : i_edge + 3, j, k].min()
        assert 300 < dip < 1100
    # carpals lie against the distal surface: within one 1.5 mm slice of the radius labels
    near_radius = ndimage.binary_dilation(clean.labels == LABEL_RADIUS, iterations=2)
    assert (near_radius & (clean.labels == LABEL_CARPAL)).any()

    # on the realistic image a plain threshold joins the bones (what segmentation must undo)
    components, _ = ndimage.label(realistic.hu > 300)
    radius_component = np.bincount(components[realistic.labels == LABEL_RADIUS]).argmax()
    for label in (LABEL_ULNA, LABEL_CARPAL):
        assert (components[realistic.labels == label] == radius_component).mean() > 0.3


def test_blur_and_noise(clean, realistic):
    noise = realistic.hu - forearm_phantom(0, noise_hu=0).hu
    assert noise.std() == pytest.approx(20.0, rel=0.03)

    # blur: the line-spread variance across the skin edge grows by σ² of the PSF (variances add)
    blurred = forearm_phantom(0, noise_hu=0, texture_hu=0)
    k = radius_slice(clean, 120)

    def lsf_variance_mm2(hu, j):
        row = hu[: hu.shape[0] // 2, j, k].astype(float)  # air → skin → muscle
        edge = slice(0, int(np.argmax(row > -150)) + 3)
        rise = np.clip(np.diff(row[edge]), 0, None)
        x = (np.arange(rise.size) + 0.5) * PIXEL
        mean = (rise * x).sum() / rise.sum()
        return (rise * (x - mean) ** 2).sum() / rise.sum()

    centre = clean.hu.shape[1] // 2
    added = np.mean(
        [lsf_variance_mm2(blurred.hu, j) - lsf_variance_mm2(clean.hu, j) for j in range(centre - 6, centre + 7)]
    )
    fwhm_mm = 2.0 * np.sqrt(2.0 * np.log(2.0) * added)
    assert 0.6 <= fwhm_mm <= 1.4  # ≈ 1 mm (a Gaussian of σ < 1 pixel is only approximately sampled)


def test_deterministic_options_and_errors(realistic):
    again = forearm_phantom(0)
    assert np.array_equal(again.hu, realistic.hu) and np.array_equal(again.labels, realistic.labels)
    other = forearm_phantom(1)
    assert np.array_equal(other.labels, realistic.labels) and not np.array_equal(other.hu, realistic.hu)

    flipped = forearm_phantom(0, distal_end="last_slice")
    assert np.array_equal(flipped.labels, realistic.labels[:, :, ::-1])
    assert np.array_equal(flipped.affine, realistic.affine)

    small = forearm_phantom(3, length_mm=80, pixel_mm=2.0, slice_mm=3.0, fov_mm=60)
    ks = np.flatnonzero((small.labels == LABEL_RADIUS).any(axis=(0, 1)))
    assert small.hu.shape[:2] == (30, 30)
    assert abs((ks[-1] - ks[0] + 1) * 3.0 - 80) <= 6

    with pytest.raises(ValueError, match="unknown phantom option lenght_mm"):
        forearm_phantom(0, lenght_mm=10)
    with pytest.raises(ValueError, match="distal_end"):
        forearm_phantom(0, distal_end="top")
    with pytest.raises(ValueError, match="hand and elbow are for the forearm, not anatomy 'lower_leg'"):
        forearm_phantom(0, variant="lower_leg", hand=True)
