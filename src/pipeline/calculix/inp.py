"""CalculiX/Abaqus input decks: the mesh with its materials, and the full fall model.

Node and element numbers in a deck are the 0-based array indices plus one, so
a result parsed back from ``ccx`` lines up with the arrays that wrote it.
10-node tetrahedra are taken in meshio/VTK order (corners 0–3, then the
midside nodes of edges 0-1, 1-2, 2-0, 0-3, 1-3, 2-3), which is also the
Abaqus C3D10 order and scikit-fem's P2 order, so no permutation is applied;
the writer checks it instead (a gmsh-ordered tet10, with the last two midside
nodes swapped, is rejected rather than silently giving a wrong stiffness).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from pipeline.atomic import write_text
from pipeline.tetra import tet_volumes_mm3

#: ``ccx`` reads at most 20 characters per field; 13 significant digits fit,
#: including a sign and a three-digit exponent.
FLOAT_FMT = "{:.12e}"
#: Abaqus allows at most 16 entries on a data line.
PER_LINE = 16
ELEMENT_TYPES = {4: "C3D4", 10: "C3D10"}
#: Midside node k of a VTK/Abaqus tet10 sits on the edge between these corners.
TET10_EDGES = np.array([[0, 1], [1, 2], [2, 0], [0, 3], [1, 3], [2, 3]])
#: A midside node may leave its edge's midpoint (curved boundary) by at most
#: this fraction of the edge length. A node placed on a neighbouring edge of
#: the same face is half the face's third edge away: ≈ 0.5 of an edge length
#: in any tet fit for analysis.
MIDSIDE_TOLERANCE = 0.25
#: Nodal forces below this fraction of the largest are quadrature round-off
#: (corner nodes of quadratic faces carry no uniform-traction load) and are
#: not written, which keeps the ``*CLOAD`` list to the nodes really loaded.
LOAD_ROUNDOFF = 1e-12


class DeckError(ValueError):
    """The arrays given to a deck writer are inconsistent; the message says which."""


@dataclass(frozen=True)
class LoadCase:
    """Boundary conditions and the load of the fall model.

    Attributes
    ----------
    fixed_nodes : ndarray of int, shape (k,)
        0-based nodes fixed in all three directions (the proximal end).
    nodal_force_N : ndarray, shape (n_nodes, 3)
        Nodal force vector of the distal load pattern for a unit GRF, in N per
        N of GRF (its resultant has unit magnitude along the load direction).
    time_s : ndarray, shape (n,)
        GRF history times from hand contact, s, strictly increasing, from 0.
    grf_N : ndarray, shape (n,)
        GRF per hand at ``time_s``, N; scales ``nodal_force_N`` in time.
    """

    fixed_nodes: np.ndarray
    nodal_force_N: np.ndarray
    time_s: np.ndarray
    grf_N: np.ndarray


@dataclass(frozen=True)
class Analysis:
    """Steps of the ``ccx`` deck, set to match ``pipeline.fe.dynamics`` (same Δt, steps, damping).

    Attributes
    ----------
    dt_s : float
        Fixed time increment, s.
    n_steps : int
        Number of increments; the dynamic step ends at ``n_steps * dt_s``.
    rayleigh_alpha_per_s : float
        Mass-proportional Rayleigh coefficient α (C = αM + βK), 1/s.
    rayleigh_beta_s : float
        Stiffness-proportional Rayleigh coefficient β, s.
    static_grf_N : float
        GRF of the static step (the peak), N.
    output_every : int
        Print displacements and stresses every this many increments.
    """

    dt_s: float
    n_steps: int
    rayleigh_alpha_per_s: float = 0.0
    rayleigh_beta_s: float = 0.0
    static_grf_N: float = 0.0
    output_every: int = 1


#: rows per %-format in :func:`_rows_text` (bounds its temporary Python objects to a few MB)
ROWS_PER_FORMAT = 32768


def _f(x: float) -> str:
    return FLOAT_FMT.format(float(x))


def _id_lines(ids: np.ndarray) -> list[str]:
    ids = np.asarray(ids, dtype=np.int64)
    return [", ".join(map(str, ids[i : i + PER_LINE])) for i in range(0, ids.size, PER_LINE)]


def _rows_text(row_format: str, rows: np.ndarray) -> str:
    """``row_format % tuple(row)`` for every row of ``rows`` (2-D), concatenated.

    One %-format over a chunk of rows: the formatting runs in C, where a format call per number took
    5–7 s for the 206k-element benchmark deck. ``%d`` prints an integer-valued float as the integer, so
    ids may share a float array with coordinates; ``%.12e`` is :data:`FLOAT_FMT`.
    """
    rows = np.asarray(rows)
    return "".join(
        (row_format * len(chunk)) % tuple(chunk.ravel().tolist())
        for chunk in (rows[i : i + ROWS_PER_FORMAT] for i in range(0, len(rows), ROWS_PER_FORMAT))
    )


def _id_sets(header: str, ids: np.ndarray, starts: np.ndarray) -> str:
    """Text of the sets ``ids[starts[k]:starts[k + 1]]`` (none empty), each led by ``header % (k + 1)`` (one ``%d``).

    The same lines as ``header`` then :func:`_id_lines` per set (:data:`PER_LINE` ids a line), from one
    %-format (the benchmark deck has 206k single-element material sets).
    """
    ids = np.asarray(ids, dtype=np.int64)
    sizes = np.diff(starts)
    position = np.arange(ids.size) - np.repeat(starts[:-1], sizes)
    first = position == 0
    last = (position % PER_LINE == PER_LINE - 1) | (position == np.repeat(sizes, sizes) - 1)
    pieces = np.where(first, header + "\n%d", "%d")
    template = "".join(np.strings.add(pieces, np.where(last, "\n", ", ")).tolist())
    return template % tuple(np.insert(ids, starts[:-1], np.arange(1, sizes.size + 1)).tolist())


def check_mesh(points_mm, cells, E_MPa, nu, density_t_mm3) -> None:
    """Raise :class:`DeckError` unless the mesh and materials can be written as a valid deck.

    Checks shapes, finite coordinates, node indices in range, positive corner
    volumes, the VTK/Abaqus midside order of 10-node tets, E > 0, −1 < ν < 0.5
    and density > 0 (tonne/mm³).
    """
    points_mm = np.asarray(points_mm, dtype=float)
    cells = np.asarray(cells)
    if points_mm.ndim != 2 or points_mm.shape[1] != 3 or not np.all(np.isfinite(points_mm)):
        raise DeckError(f"points_mm must be a finite (n, 3) array, got shape {points_mm.shape}")
    if cells.ndim != 2 or cells.shape[1] not in ELEMENT_TYPES or cells.shape[0] == 0:
        raise DeckError(f"cells must be (m, 4) or (m, 10) tetrahedra, got shape {cells.shape}")
    if cells.min() < 0 or cells.max() >= len(points_mm):
        raise DeckError(f"cells refer to nodes outside 0..{len(points_mm) - 1}")
    for name, values in (("E_MPa", E_MPa), ("nu", nu), ("density_t_mm3", density_t_mm3)):
        if np.shape(values) != (len(cells),) or not np.all(np.isfinite(values)):
            raise DeckError(f"{name} must be finite with one value per element ({len(cells)})")
    bad = np.flatnonzero(np.asarray(E_MPa) <= 0)
    if bad.size:
        raise DeckError(f"E_MPa <= 0 in {bad.size} elements (first: element {bad[0] + 1})")
    bad = np.flatnonzero((np.asarray(nu) <= -1) | (np.asarray(nu) >= 0.5))
    if bad.size:
        raise DeckError(f"nu outside (-1, 0.5) in {bad.size} elements (first: element {bad[0] + 1})")
    bad = np.flatnonzero(np.asarray(density_t_mm3) <= 0)
    if bad.size:
        raise DeckError(f"density_t_mm3 <= 0 in {bad.size} elements (first: element {bad[0] + 1})")
    bad = np.flatnonzero(tet_volumes_mm3(points_mm, cells) <= 0)
    if bad.size:
        raise DeckError(
            f"{bad.size} inverted or flat tetrahedra (first: element {bad[0] + 1}); "
            "Abaqus needs corners 1-2-3 counter-clockwise seen from corner 4"
        )
    if cells.shape[1] == 10:
        corners = points_mm[cells[:, TET10_EDGES]]
        edge_mm = np.linalg.norm(corners[:, :, 1] - corners[:, :, 0], axis=2)
        offset_mm = np.linalg.norm(points_mm[cells[:, 4:]] - corners.mean(axis=2), axis=2)
        bad = np.flatnonzero(np.any(offset_mm > MIDSIDE_TOLERANCE * edge_mm, axis=1))
        if bad.size:
            raise DeckError(
                f"{bad.size} 10-node tets whose midside nodes are not on edges "
                "0-1, 1-2, 2-0, 0-3, 1-3, 2-3 in that order (VTK/Abaqus order; gmsh swaps "
                f"the last two) (first: element {bad[0] + 1})"
            )


def material_groups(E_MPa, nu, density_t_mm3) -> tuple[np.ndarray, np.ndarray]:
    """Group elements by identical (E, ν, density).

    Returns
    -------
    table : ndarray, shape (g, 3)
        Distinct ``(E_MPa, nu, density_t_mm3)`` rows, sorted (deterministic).
    group : ndarray of int, shape (m,)
        Row of ``table`` for each element.
    """
    rows = np.column_stack([E_MPa, nu, density_t_mm3]).astype(float)
    table, group = np.unique(rows, axis=0, return_inverse=True)
    return table, group.reshape(-1)


def mesh_deck(
    points_mm,
    cells,
    E_MPa,
    nu,
    density_t_mm3,
    *,
    rayleigh_alpha_per_s: float = 0.0,
    rayleigh_beta_s: float = 0.0,
    heading: str = "radius FE mesh",
) -> str:
    """Model-definition text: nodes, elements, one material and section per distinct material.

    Parameters
    ----------
    points_mm : ndarray, shape (n, 3)
        Node coordinates, mm.
    cells : ndarray of int, shape (m, 4) or (m, 10)
        0-based connectivity, VTK/Abaqus order; written as C3D4 or C3D10.
    E_MPa, nu, density_t_mm3 : ndarray, shape (m,)
        Young's modulus (MPa), Poisson's ratio and density (tonne/mm³) per element.
    rayleigh_alpha_per_s, rayleigh_beta_s : float
        Rayleigh damping C = αM + βK written as ``*DAMPING`` in every material
        (the same coefficients everywhere, hence global), 1/s and s.
    heading : str
        ``*HEADING`` text.

    Returns
    -------
    str
        Deck text with sets ``NALL`` (all nodes), ``EALL`` (all elements) and
        ``EMATk``/``MATk`` per material, k from 1 in sorted (E, ν, ρ) order.
    """
    check_mesh(points_mm, cells, E_MPa, nu, density_t_mm3)
    points_mm = np.asarray(points_mm, dtype=float)
    cells = np.asarray(cells, dtype=np.int64)
    table, group = material_groups(E_MPa, nu, density_t_mm3)
    ids = np.arange(1, len(points_mm) + 1)
    text = [
        f"*HEADING\n{heading}\n** units: mm, N, MPa, tonne, s\n*NODE, NSET=NALL\n",
        _rows_text("%d, %.12e, %.12e, %.12e\n", np.column_stack([ids, points_mm])),
        f"*ELEMENT, TYPE={ELEMENT_TYPES[cells.shape[1]]}, ELSET=EALL\n",
        _rows_text("%d" + ", %d" * cells.shape[1] + "\n", np.column_stack([np.arange(1, len(cells) + 1), cells + 1])),
    ]
    order = np.argsort(group, kind="stable")
    starts = np.searchsorted(group[order], np.arange(len(table) + 1))
    text.append(_id_sets("*ELSET, ELSET=EMAT%d", order + 1, starts))
    damping = rayleigh_alpha_per_s != 0.0 or rayleigh_beta_s != 0.0
    damping_line = f"*DAMPING, ALPHA={_f(rayleigh_alpha_per_s)}, BETA={_f(rayleigh_beta_s)}\n" if damping else ""
    material = "*MATERIAL, NAME=MAT%d\n*ELASTIC\n%.12e, %.12e\n*DENSITY\n%.12e\n"
    material += damping_line + "*SOLID SECTION, ELSET=EMAT%d, MATERIAL=MAT%d\n"
    number = np.arange(1, len(table) + 1)
    text.append(_rows_text(material, np.column_stack([number, table, number, number])))
    return "".join(text)


def write_mesh_inp(path: str | os.PathLike, points_mm, cells, E_MPa, nu, density_t_mm3) -> None:
    """Write the mesh with its per-element materials as an Abaqus/CalculiX ``.inp``.

    The file holds model data only (no step), for ``*INCLUDE`` in a user's
    own deck or import into Abaqus/CAE, PrePoMax or cgx. Same arguments as
    :func:`mesh_deck`; written atomically, byte-identical for identical input.
    """
    write_text(path, mesh_deck(points_mm, cells, E_MPa, nu, density_t_mm3))


def _check_load_case(load: LoadCase, analysis: Analysis, n_nodes: int) -> None:
    fixed = np.asarray(load.fixed_nodes)
    if fixed.size == 0:
        raise DeckError("fixed_nodes is empty: the model would be free to move")
    if fixed.min() < 0 or fixed.max() >= n_nodes:
        raise DeckError(f"fixed_nodes outside 0..{n_nodes - 1}")
    force = np.asarray(load.nodal_force_N, dtype=float)
    if force.shape != (n_nodes, 3) or not np.all(np.isfinite(force)):
        raise DeckError(f"nodal_force_N must be finite with shape ({n_nodes}, 3), got {force.shape}")
    if not np.any(force):
        raise DeckError("nodal_force_N is zero everywhere: no loaded nodes")
    t, grf = np.asarray(load.time_s, dtype=float), np.asarray(load.grf_N, dtype=float)
    if t.ndim != 1 or t.shape != grf.shape or t.size < 2:
        raise DeckError("time_s and grf_N must be 1-D arrays of the same length (>= 2)")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(grf))) or np.any(np.diff(t) <= 0):
        raise DeckError("time_s must be finite and strictly increasing and grf_N finite")
    if not (analysis.dt_s > 0 and analysis.n_steps >= 1 and analysis.output_every >= 1):
        raise DeckError("analysis needs dt_s > 0, n_steps >= 1 and output_every >= 1")


def _fixed_lines(fixed_nodes) -> list[str]:
    return (
        ["*NSET, NSET=FIXED"]
        + _id_lines(np.unique(np.asarray(fixed_nodes, dtype=np.int64)) + 1)
        + ["*BOUNDARY", "FIXED, 1, 3"]
    )


def frequency_deck(points_mm, cells, E_MPa, nu, density_t_mm3, fixed_nodes, n_modes: int) -> str:
    """Deck of the lowest ``n_modes`` natural frequencies of the mesh with ``fixed_nodes`` fixed.

    A separate deck because ccx refuses a ``*FREQUENCY`` step before a
    nonlinear-procedure ``*DYNAMIC`` step, and after it would print every mode
    shape through the output requests carried over from the earlier steps.
    """
    if len(fixed_nodes) == 0 or n_modes < 1:
        raise DeckError("a frequency deck needs fixed nodes and n_modes >= 1")
    lines = [
        mesh_deck(points_mm, cells, E_MPa, nu, density_t_mm3, heading="radius FE natural frequencies").rstrip("\n")
    ]
    lines += _fixed_lines(fixed_nodes) + ["*STEP", "*FREQUENCY", str(int(n_modes)), "*END STEP"]
    return "\n".join(lines) + "\n"


def model_deck(points_mm, cells, E_MPa, nu, density_t_mm3, load: LoadCase, analysis: Analysis) -> str:
    """Full fall model: mesh, materials, fixed nodes, GRF amplitude, *DYNAMIC then *STATIC.

    Step 1 (``*DYNAMIC, DIRECT, ALPHA=0``) starts at rest at hand contact and
    integrates ``analysis.n_steps`` fixed increments of ``dt_s`` with the
    trapezoidal rule (HHT with α = 0 is Newmark average acceleration, the
    scheme of our solver), loads ``nodal_force_N × GRF(t)`` through the
    amplitude ``GRF`` (step time = time from contact). Step 2 (``*STATIC``)
    applies ``nodal_force_N × static_grf_N``; it comes second because a linear
    static solution does not depend on the state it starts from, whereas the
    dynamic step must start at rest. Both steps print nodal ``U`` for
    ``NALL``, element ``S`` at integration points for ``EALL`` (.dat) and the
    total reaction force on ``FIXED``, and write ``U`` and ``S`` to the .frd.

    Parameters
    ----------
    points_mm, cells, E_MPa, nu, density_t_mm3
        As in :func:`mesh_deck`.
    load : LoadCase
        Fixed nodes, unit-GRF nodal force pattern (N/N) and the GRF history.
    analysis : Analysis
        Increment, number of increments, Rayleigh damping, static GRF, output rate.

    Returns
    -------
    str
        Deck text that ``ccx`` (and Abaqus/Standard) runs as is.
    """
    n_nodes = len(points_mm)
    _check_load_case(load, analysis, n_nodes)
    lines = [
        mesh_deck(
            points_mm,
            cells,
            E_MPa,
            nu,
            density_t_mm3,
            rayleigh_alpha_per_s=analysis.rayleigh_alpha_per_s,
            rayleigh_beta_s=analysis.rayleigh_beta_s,
            heading="radius FE fall model: dynamic step (GRF history), then static step at peak GRF",
        ).rstrip("\n")
    ]
    lines += _fixed_lines(load.fixed_nodes)
    pairs = [f"{_f(t)}, {_f(g)}" for t, g in zip(load.time_s, load.grf_N)]
    lines.append("*AMPLITUDE, NAME=GRF")
    lines += [", ".join(pairs[i : i + 4]) for i in range(0, len(pairs), 4)]
    force = np.asarray(load.nodal_force_N, dtype=float)
    node, dof = np.nonzero(np.abs(force) > LOAD_ROUNDOFF * np.abs(force).max())

    def cload(scale: float) -> list[str]:
        return [f"{n + 1}, {d + 1}, {_f(force[n, d] * scale)}" for n, d in zip(node, dof)]

    def outputs(every: int) -> list[str]:
        return [
            f"*NODE PRINT, NSET=NALL, FREQUENCY={every}",
            "U",
            f"*NODE PRINT, NSET=FIXED, TOTALS=ONLY, FREQUENCY={every}",
            "RF",
            f"*EL PRINT, ELSET=EALL, FREQUENCY={every}",
            "S",
            f"*NODE FILE, FREQUENCY={every}",
            "U",
            f"*EL FILE, FREQUENCY={every}",
            "S",
        ]

    end_s = analysis.n_steps * analysis.dt_s
    lines += [
        f"*STEP, INC={analysis.n_steps + 1}",
        "*DYNAMIC, DIRECT, ALPHA=0",
        f"{_f(analysis.dt_s)}, {_f(end_s)}",
        "*CLOAD, AMPLITUDE=GRF",
    ] + cload(1.0)
    lines += outputs(analysis.output_every) + ["*END STEP"]
    lines += ["*STEP", "*STATIC", "1., 1.", "*CLOAD, OP=NEW"] + cload(analysis.static_grf_N)
    lines += outputs(1) + ["*END STEP"]
    return "\n".join(lines) + "\n"


def write_model_inp(
    path: str | os.PathLike, points_mm, cells, E_MPa, nu, density_t_mm3, load: LoadCase, analysis: Analysis
) -> None:
    """Write the full fall model (:func:`model_deck`) to ``path``, atomically."""
    write_text(path, model_deck(points_mm, cells, E_MPa, nu, density_t_mm3, load, analysis))
