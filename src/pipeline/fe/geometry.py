"""Reference geometries meshed with gmsh, for the verification tests and benchmarks only (no rule imports this).

Each generator returns the arrays :func:`pipeline.fe.model.build_model`
takes plus a bone frame in the ``bone_axes.json`` layout, so a test or a
benchmark runs the same code path as the real radius.
"""

from __future__ import annotations

import numpy as np


def _tetrahedralise(build, size_mm: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    import gmsh

    gmsh.initialize(interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.option.setNumber("Mesh.RandomSeed", seed)
        gmsh.model.add("fe_geometry")
        build(gmsh.model.occ)
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMin", size_mm)
        gmsh.option.setNumber("Mesh.MeshSizeMax", size_mm)
        gmsh.option.setNumber("Mesh.Algorithm3D", 1)
        gmsh.model.mesh.generate(3)
        node_tags, coords, _ = gmsh.model.mesh.getNodes()
        _, elem_nodes = gmsh.model.mesh.getElementsByType(4)
    finally:
        gmsh.finalize()
    order = np.argsort(node_tags)
    index = np.empty(int(node_tags.max()) + 1, dtype=np.int64)
    index[node_tags[order]] = np.arange(node_tags.size)
    points = coords.reshape(-1, 3)[order]
    tets = index[elem_nodes.astype(np.int64)].reshape(-1, 4)
    used = np.unique(tets)
    remap = np.full(points.shape[0], -1, dtype=np.int64)
    remap[used] = np.arange(used.size)
    return points[used], remap[tets]


def _straight_axes(length_mm: float) -> dict:
    return {
        "centroid_mm": [0.0, 0.0, length_mm / 2.0],
        "long_axis": [0.0, 0.0, 1.0],
        "second_axis": [1.0, 0.0, 0.0],
        "third_axis": [0.0, 1.0, 0.0],
        "proximal_point_mm": [0.0, 0.0, 0.0],
        "distal_point_mm": [0.0, 0.0, length_mm],
        "length_mm": length_mm,
        "distal_end": "last_slice",
    }


def cylinder(radius_mm: float, length_mm: float, size_mm: float, inner_radius_mm: float = 0.0, seed: int = 1):
    """Straight (optionally hollow) cylinder along +z from z = 0 (proximal) to ``length_mm``.

    Returns
    -------
    points_mm : ndarray, shape (n, 3)
    tets : ndarray of int, shape (m, 4)
    axes : dict
        Bone frame: long axis +z, second axis +x.
    """

    def build(occ):
        outer = occ.addCylinder(0, 0, 0, 0, 0, length_mm, radius_mm)
        if inner_radius_mm > 0.0:
            inner = occ.addCylinder(0, 0, 0, 0, 0, length_mm, inner_radius_mm)
            occ.cut([(3, outer)], [(3, inner)])

    points, tets = _tetrahedralise(build, size_mm, seed)
    return points, tets, _straight_axes(length_mm)


def box(size_xyz_mm: tuple[float, float, float], size_mm: float, seed: int = 1):
    """Rectangular bar [0, a] × [0, b] × [0, c] (long axis +z), e.g. a cantilever."""
    a, b, c = size_xyz_mm

    def build(occ):
        occ.addBox(0, 0, 0, a, b, c)

    points, tets = _tetrahedralise(build, size_mm, seed)
    axes = _straight_axes(c)
    axes["proximal_point_mm"] = [a / 2.0, b / 2.0, 0.0]
    axes["centroid_mm"] = [a / 2.0, b / 2.0, c / 2.0]
    axes["distal_point_mm"] = [a / 2.0, b / 2.0, c]
    return points, tets, axes


def curved_tube(
    outer_radius_mm: float = 12.5,
    inner_radius_mm: float = 6.0,
    length_mm: float = 250.0,
    bow_mm: float = 10.0,
    size_mm: float = 4.0,
    seed: int = 1,
):
    """Hollow tube bowed in x by ``bow_mm`` at mid-length: a radius-like test shaft.

    The centre line is a circular arc through (0, 0, 0), (bow, 0, L/2), (0, 0, L);
    the bone frame is the chord (+z) with the bow direction (+x) as second axis.
    """
    half = length_mm / 2.0
    arc_radius = (half**2 + bow_mm**2) / (2.0 * bow_mm)
    start_angle = np.arcsin(half / arc_radius)

    def build(occ):
        centre = occ.addPoint(bow_mm - arc_radius, 0, half)
        p0 = occ.addPoint(0, 0, 0)
        p1 = occ.addPoint(0, 0, length_mm)
        mid = occ.addPoint(bow_mm, 0, half)
        arcs = [occ.addCircleArc(p0, centre, mid), occ.addCircleArc(mid, centre, p1)]
        wire = occ.addWire(arcs)
        outer = occ.addDisk(0, 0, 0, outer_radius_mm, outer_radius_mm)
        inner = occ.addDisk(0, 0, 0, inner_radius_mm, inner_radius_mm)
        ring, _ = occ.cut([(2, outer)], [(2, inner)])
        occ.rotate(ring, 0, 0, 0, 0, 1, 0, start_angle)
        occ.addPipe(ring, wire)
        occ.remove(ring, recursive=True)

    points, tets = _tetrahedralise(build, size_mm, seed)
    return points, tets, _straight_axes(length_mm)


def axial_modulus_MPa(points_mm: np.ndarray, tets: np.ndarray, length_mm: float) -> np.ndarray:
    """Element moduli (MPa) varying smoothly along z, from 11000 at z = 0 to 1000 at z = ``length_mm``.

    E = 6000 + 5000 cos(π z / L) at each centroid: a heterogeneous material
    that every mesh of the same geometry samples alike, unlike a random
    per-element field, so that mesh-convergence studies converge.
    """
    z_mm = np.asarray(points_mm)[np.asarray(tets)].mean(axis=1)[:, 2]
    return 6000.0 + 5000.0 * np.cos(np.pi * z_mm / length_mm)


#: Radius-like profile for a 240 mm bone: (s from the proximal end mm, half width mm, half depth mm).
_RADIUS_LIKE_SECTIONS = [
    (0.0, 9.0, 9.0),
    (6.0, 10.0, 10.0),
    (13.0, 8.0, 8.0),
    (22.0, 6.5, 6.5),
    (40.0, 7.0, 6.8),
    (120.0, 7.5, 7.0),
    (180.0, 9.0, 7.5),
    (210.0, 13.0, 9.0),
    (240.0, 14.0, 9.5),
]


def radius_like(length_mm: float = 240.0, bow_mm: float = 7.0, size_mm: float = 4.0, seed: int = 1):
    """Solid radius-like bone along +z: radial head, neck (narrowest at 22/240 of the length), shaft bowed
    toward +x by ``bow_mm`` (lateral), flared distal end wider in x (mediolateral) than in y.

    Elliptical sections through the :data:`_RADIUS_LIKE_SECTIONS` knots (scaled with ``length_mm``), joined
    by a ruled loft (a smooth one overshoots between unevenly spaced sections). Proximal end at z = 0.

    Returns
    -------
    points_mm, tets, axes
        As :func:`cylinder`; the neck's narrowest knot is at ``22 / 240 · length_mm``.
    """
    scale = length_mm / 240.0

    def build(occ):
        loops = []
        for s, a, b in _RADIUS_LIKE_SECTIONS:
            z = s * scale
            x = bow_mm * np.sin(np.pi * z / length_mm)
            curve = occ.addEllipse(x, 0.0, z, a, b) if a > b else occ.addCircle(x, 0.0, z, a)
            loops.append(occ.addCurveLoop([curve]))
        occ.addThruSections(loops, makeSolid=True, makeRuled=True)

    points, tets = _tetrahedralise(build, size_mm, seed)
    axes = _straight_axes(length_mm)
    z = points[:, 2]
    axes["proximal_point_mm"] = [0.0, 0.0, float(z.min())]
    axes["distal_point_mm"] = [0.0, 0.0, float(z.max())]
    axes["length_mm"] = float(z.max() - z.min())
    return points, tets, axes
