"""CalculiX deck writer, runner and parser, verified on closed-form mechanics.

Every case writes a deck with :mod:`pipeline.calculix.inp`, runs the real
``ccx`` (Debian ``calculix-ccx``, installed by ``.ci/run``) and compares its
parsed results with beam/bar theory, so the writer (units, materials, loads,
node order, amplitude, dynamic step) is verified independently of our solver.
"""

from __future__ import annotations

import meshio
import numpy as np
import pytest
import skfem

from pipeline.calculix import inp
from pipeline.calculix.inp import (
    TET10_EDGES,
    Analysis,
    DeckError,
    LoadCase,
    mesh_deck,
    model_deck,
    write_mesh_inp,
    write_model_inp,
)
from pipeline.calculix.results import (
    CcxError,
    CcxNotFoundError,
    ccx_to_fe_order,
    element_history,
    nodal_history,
    parse_dat,
    run_ccx,
)
from pipeline.fe.strain_stress import von_mises_MPa
from pipeline.mesh.materials import write_mesh_inp_from_vtu
from pipeline.tetra import tet_volumes_mm3

TET_FACES = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])


def box_tets(length_mm: float, width_mm: float, n_long: int, n_across: int) -> tuple[np.ndarray, np.ndarray]:
    """Structured 4-node tet mesh of a bar along x (6 tets per cube), positively oriented."""
    mesh = skfem.MeshTet.init_tensor(
        np.linspace(0, length_mm, n_long + 1),
        np.linspace(0, width_mm, n_across + 1),
        np.linspace(0, width_mm, n_across + 1),
    )
    points, tets = mesh.p.T.copy(), mesh.t.T.copy()
    flip = tet_volumes_mm3(points, tets) < 0
    tets[flip] = tets[flip][:, [0, 2, 1, 3]]
    return points, tets


def to_tet10(points: np.ndarray, tets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Add one midside node per edge, in VTK/Abaqus C3D10 order."""
    edges = np.sort(tets[:, TET10_EDGES], axis=2).reshape(-1, 2)
    unique, inverse = np.unique(edges, axis=0, return_inverse=True)
    points10 = np.vstack([points, points[unique].mean(axis=1)])
    return points10, np.hstack([tets, len(points) + inverse.reshape(-1, 6)])


def face_load(points: np.ndarray, cells: np.ndarray, on_face, traction_MPa) -> np.ndarray:
    """Consistent nodal forces (N) of a uniform traction on the boundary faces where ``on_face`` holds.

    Linear triangles: a third of the face force per corner. Quadratic
    triangles: nothing on the corners, a third on each midside node.
    """
    force = np.zeros_like(points)
    corners = cells[:, TET_FACES]
    selected = np.all(on_face(points[corners]), axis=2)
    for e, f in zip(*np.nonzero(selected)):
        a, b, c = corners[e, f]
        area = 0.5 * np.linalg.norm(np.cross(points[b] - points[a], points[c] - points[a]))
        if cells.shape[1] == 4:
            nodes = [a, b, c]
        else:
            face = set(TET_FACES[f])
            nodes = [cells[e, 4 + k] for k, edge in enumerate(TET10_EDGES) if set(edge) <= face]
        force[nodes] += np.asarray(traction_MPa) * area / 3.0
    return force


def static_only(n_steps: int = 1) -> Analysis:
    return Analysis(dt_s=1e-6, n_steps=n_steps, static_grf_N=1.0)


def constant_load(fixed, force) -> LoadCase:
    return LoadCase(fixed_nodes=fixed, nodal_force_N=force, time_s=np.array([0.0, 1.0]), grf_N=np.array([1.0, 1.0]))


def test_layered_axial_bar_c3d4_stress_is_F_over_A_and_elongation_sums_layers(tmp_path):
    length, width, layers, force_N = 100.0, 10.0, 20, 500.0
    points, tets = box_tets(length, width, layers, 2)
    layer = np.floor(points[tets].mean(axis=1)[:, 0] / (length / layers)).astype(int)
    E_layer = 2000.0 * (1.0 + np.arange(layers) / layers)  # 20 distinct materials, 2000–3900 MPa
    E = E_layer[layer]
    tip = lambda x: np.isclose(x[..., 0], length)  # noqa: E731
    force = face_load(points, tets, tip, [force_N / width**2, 0, 0])
    fixed = np.flatnonzero(np.isclose(points[:, 0], 0.0))
    deck = tmp_path / "bar.inp"
    # ν = 0: layers of different E then contract alike, so the series formula is exact for 4-node tets
    write_model_inp(
        deck,
        points,
        tets,
        E,
        np.zeros(len(tets)),
        np.full(len(tets), 1.8e-9),
        constant_load(fixed, force),
        static_only(),
    )
    run = run_ccx(deck)
    _, u = nodal_history(run.blocks, n_nodes=len(points))
    _, s = element_history(run.blocks, len(tets))
    middle = (layer >= 8) & (layer < 12)
    assert s[-1, middle, 0, 0].mean() == pytest.approx(force_N / width**2, rel=1e-5)  # equilibrium, exact
    expected_tip = force_N / width**2 * np.sum((length / layers) / E_layer)
    np.testing.assert_allclose(u[-1, tip(points), 0], expected_tip, rtol=1e-5)
    reaction = [b.values[0] for b in run.blocks if b.name == "total force"][-1]
    np.testing.assert_allclose(reaction, [-force_N, 0, 0], atol=1e-3)


def test_cantilever_c3d10_tip_deflection_matches_timoshenko(tmp_path):
    length, width, E, nu, force_N = 100.0, 10.0, 1000.0, 0.3, 2.0
    points, cells = to_tet10(*box_tets(length, width, 20, 2))
    tip = lambda x: np.isclose(x[..., 0], length)  # noqa: E731
    force = face_load(points, cells, tip, [0, force_N / width**2, 0])
    np.testing.assert_allclose(force.sum(axis=0), [0, force_N, 0], rtol=1e-12)
    fixed = np.flatnonzero(np.isclose(points[:, 0], 0.0))
    n = len(cells)
    deck = tmp_path / "cantilever.inp"
    write_model_inp(
        deck,
        points,
        cells,
        np.full(n, E),
        np.full(n, nu),
        np.full(n, 1.8e-9),
        constant_load(fixed, force),
        static_only(),
    )
    _, u = nodal_history(run_ccx(deck).blocks, n_nodes=len(points))
    inertia_mm4 = width**4 / 12.0
    shear_factor = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu)  # rectangle (Cowper)
    shear_modulus_MPa = E / (2.0 * (1.0 + nu))
    timoshenko_mm = force_N * length**3 / (3.0 * E * inertia_mm4) + force_N * length / (
        shear_factor * shear_modulus_MPa * width**2
    )
    centre = np.flatnonzero(tip(points) & np.isclose(points[:, 1], width / 2) & np.isclose(points[:, 2], width / 2))
    assert u[-1, centre[0], 1] == pytest.approx(timoshenko_mm, rel=0.02)


def test_suddenly_applied_axial_load_peaks_at_twice_static_after_half_period(tmp_path):
    """Step load on a fixed–free rod: tip peak 2 u_static at t = 2L/c, c = sqrt(E/ρ)."""
    length, width, E, rho, force_N = 100.0, 5.0, 1000.0, 1e-9, 25.0
    points, tets = box_tets(length, width, 40, 1)
    n = len(tets)
    tip = lambda x: np.isclose(x[..., 0], length)  # noqa: E731
    force = face_load(points, tets, tip, [1.0 / width**2, 0, 0])
    fixed = np.flatnonzero(np.isclose(points[:, 0], 0.0))
    half_period_s = 2.0 * length / np.sqrt(E / rho)
    dt = half_period_s / 100.0
    load = LoadCase(
        fixed_nodes=fixed, nodal_force_N=force, time_s=np.array([0.0, 1.0]), grf_N=np.array([force_N, force_N])
    )
    deck = tmp_path / "step.inp"
    write_model_inp(
        deck,
        points,
        tets,
        np.full(n, E),
        np.zeros(n),
        np.full(n, rho),
        load,
        Analysis(dt_s=dt, n_steps=150, static_grf_N=force_N),
    )
    t, u = nodal_history(run_ccx(deck).blocks, n_nodes=len(points))
    tip_history = u[:, tip(points), 0].mean(axis=1)
    dynamic, static = tip_history[:-1], tip_history[-1]
    assert static == pytest.approx(force_N * length / (E * width**2), rel=1e-3)
    assert dynamic.max() == pytest.approx(2.0 * static, rel=0.02)
    assert t[np.argmax(dynamic)] == pytest.approx(half_period_s, rel=0.02)


def test_deck_is_deterministic_and_groups_materials(tmp_path):
    points, tets = box_tets(10.0, 2.0, 4, 1)
    E = np.where(np.arange(len(tets)) % 2 == 0, 500.0, 900.0)
    args = (points, tets, E, np.full(len(tets), 0.3), np.full(len(tets), 1e-9))
    write_mesh_inp(tmp_path / "a.inp", *args)
    write_mesh_inp(tmp_path / "b.inp", *args)
    text = (tmp_path / "a.inp").read_text()
    assert text == (tmp_path / "b.inp").read_text()
    assert text.count("*MATERIAL") == 2 and "TYPE=C3D4" in text
    assert max(len(field) for line in text.splitlines() for field in line.split(",")) <= 20


def _mesh_deck_line_by_line(points_mm, cells, E_MPa, nu, density_t_mm3, alpha, beta, heading):
    """The deck writer before its text was formatted in blocks (one format call per number, one line per item)."""
    table, group = inp.material_groups(E_MPa, nu, density_t_mm3)
    f = inp._f
    lines = ["*HEADING", heading, "** units: mm, N, MPa, tonne, s", "*NODE, NSET=NALL"]
    lines += [f"{i + 1}, {f(x)}, {f(y)}, {f(z)}" for i, (x, y, z) in enumerate(points_mm)]
    lines.append(f"*ELEMENT, TYPE={inp.ELEMENT_TYPES[cells.shape[1]]}, ELSET=EALL")
    lines += [f"{i + 1}, " + ", ".join(map(str, row)) for i, row in enumerate(cells + 1)]
    order = np.argsort(group, kind="stable")
    starts = np.searchsorted(group[order], np.arange(len(table) + 1))
    for k in range(len(table)):
        lines.append(f"*ELSET, ELSET=EMAT{k + 1}")
        lines += inp._id_lines(order[starts[k] : starts[k + 1]] + 1)
    for k, (E, v, rho) in enumerate(table):
        lines += [f"*MATERIAL, NAME=MAT{k + 1}", "*ELASTIC", f"{f(E)}, {f(v)}", "*DENSITY", f(rho)]
        if alpha != 0.0 or beta != 0.0:
            lines.append(f"*DAMPING, ALPHA={f(alpha)}, BETA={f(beta)}")
        lines.append(f"*SOLID SECTION, ELSET=EMAT{k + 1}, MATERIAL=MAT{k + 1}")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("tet10", [False, True])
def test_block_formatted_deck_equals_the_line_by_line_text(tet10, monkeypatch):
    monkeypatch.setattr(inp, "ROWS_PER_FORMAT", 7)  # several chunks, a short last one
    points, cells = box_tets(10.0, 2.0, 5, 2)
    if tet10:
        points, cells = to_tet10(points, cells)
    points = points - np.array([3.0, 1.0, 0.0]) + 1e-7 * np.sin(np.arange(points.size)).reshape(points.shape)
    n = len(cells)
    rng = np.random.default_rng(3)
    # materials in sets of 1 to 40 elements (lines of 16 ids and their remainders), and one per element
    for E in (rng.choice([500.0, 700.0, 900.0, 1234.5678901234567], n), rng.uniform(600.0, 12000.0, n)):
        nu, rho = np.full(n, 0.3), np.where(np.arange(n) % 3 == 0, 1.9e-9, 1e-9)
        for alpha, beta in ((0.0, 0.0), (20.0, 1e-5)):
            expected = _mesh_deck_line_by_line(points, cells, E, nu, rho, alpha, beta, "a heading")
            got = mesh_deck(
                points, cells, E, nu, rho, rayleigh_alpha_per_s=alpha, rayleigh_beta_s=beta, heading="a heading"
            )
            assert got == expected


def test_mesh_inp_from_vtu_round_trips_through_meshio(tmp_path):
    points, cells = to_tet10(*box_tets(10.0, 2.0, 4, 1))
    n = len(cells)
    E = np.linspace(600.0, 12000.0, n)
    vtu = tmp_path / "radius_tet10.vtu"
    meshio.write(
        vtu,
        meshio.Mesh(
            points,
            [("tetra10", cells)],
            cell_data={
                "E_MPa": [E],
                "nu": [np.full(n, 0.3)],
                "density_kg_m3": [np.full(n, 1800.0)],
                "hu": [np.zeros(n)],
            },
        ),
    )
    inp = tmp_path / "radius.inp"
    write_mesh_inp_from_vtu(vtu, inp)
    back = meshio.read(inp, file_format="abaqus")
    np.testing.assert_allclose(back.points, points, rtol=1e-12)
    np.testing.assert_array_equal(back.cells_dict["tetra10"], cells)
    text = inp.read_text()
    assert text.count("*MATERIAL") == n and "1.800000000000e-09" in text


def test_mesh_deck_is_usable_through_include_in_a_users_own_deck(tmp_path):
    """The mesh stage's radius.inp holds model data only; a user adds BCs and a step around it."""
    length, width, E, force_N = 50.0, 4.0, 800.0, 40.0
    points, tets = box_tets(length, width, 10, 1)
    n = len(tets)
    write_mesh_inp(tmp_path / "radius.inp", points, tets, np.full(n, E), np.zeros(n), np.full(n, 1e-9))
    tip = np.flatnonzero(np.isclose(points[:, 0], length))
    fixed = np.flatnonzero(np.isclose(points[:, 0], 0.0))
    force = face_load(points, tets, lambda x: np.isclose(x[..., 0], length), [force_N / width**2, 0, 0])
    driver = [f"*INCLUDE, INPUT={tmp_path / 'radius.inp'}", "*BOUNDARY"] + [f"{i + 1}, 1, 3" for i in fixed]
    driver += ["*STEP", "*STATIC", "*CLOAD"] + [f"{i + 1}, 1, {float(force[i, 0])!r}" for i in tip]
    driver += ["*NODE PRINT, NSET=NALL", "U", "*END STEP"]
    (tmp_path / "user.inp").write_text("\n".join(driver) + "\n")
    _, u = nodal_history(run_ccx(tmp_path / "user.inp").blocks, n_nodes=len(points))
    np.testing.assert_allclose(u[-1, tip, 0], force_N * length / (E * width**2), rtol=1e-5)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda p, c, E: (p, c[:, [0, 2, 1, 3, 6, 5, 4, 7, 9, 8]], E), "inverted"),
        (lambda p, c, E: (p, c[:, [0, 1, 2, 3, 4, 5, 6, 7, 9, 8]], E), "gmsh swaps"),
        (
            lambda p, c, E: (p, c, np.where(np.arange(len(E)) == 3, 0.0, E)),
            r"E_MPa <= 0 in 1 elements \(first: element 4\)",
        ),
    ],
)
def test_bad_meshes_are_refused_with_the_reason(tmp_path, change, message):
    points, cells = to_tet10(*box_tets(10.0, 2.0, 2, 1))
    p, c, E = change(points, cells, np.full(len(cells), 1000.0))
    with pytest.raises(DeckError, match=message):
        write_mesh_inp(tmp_path / "bad.inp", p, c, E, np.full(len(c), 0.3), np.full(len(c), 1e-9))
    assert not list(tmp_path.iterdir())


def test_model_without_fixed_nodes_is_refused():
    points, tets = box_tets(10.0, 2.0, 2, 1)
    force = np.zeros_like(points)
    force[-1, 0] = 1.0
    n = len(tets)
    with pytest.raises(DeckError, match="fixed_nodes is empty"):
        model_deck(
            points,
            tets,
            np.full(n, 1e3),
            np.full(n, 0.3),
            np.full(n, 1e-9),
            constant_load(np.array([], dtype=int), force),
            static_only(),
        )


def test_ccx_error_names_the_deck_and_quotes_ccx(tmp_path):
    deck = tmp_path / "broken.inp"
    deck.write_text("*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D4, ELSET=E\n1, 1, 2, 3, 4\n*STEP\n*STATIC\n*END STEP\n")
    with pytest.raises(CcxError, match=r"ccx failed on .*broken\.inp.*\*ERROR") as err:
        run_ccx(deck)
    assert "\n" not in str(err.value)


def test_missing_ccx_is_reported(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(CcxNotFoundError, match="calculix-ccx"):
        run_ccx(tmp_path / "any.inp")


def test_parser_reads_fortran_exponents_and_integration_points(tmp_path):
    dat = tmp_path / "job.dat"
    dat.write_text(
        "\n displacements (vx,vy,vz) for set NALL and time  0.1000000E+01\n\n"
        "         1  1.000000E+00  2.5-100  -3.000000E-01\n         2  0.000000E+00  0.000000E+00  4.000000E+00\n"
        "\n stresses (elem, integ.pnt.,sxx,syy,szz,sxy,sxz,syz) for set EALL and time  0.1000000E+01\n\n"
        "         1   1  1.0E+02  0.0E+00  0.0E+00  0.0E+00  0.0E+00  0.0E+00\n"
        "         1   2  0.0E+00  0.0E+00  0.0E+00  1.0E+01  0.0E+00  0.0E+00\n"
    )
    blocks = parse_dat(dat)
    t, u = nodal_history(blocks)
    np.testing.assert_allclose(u[0], [[1.0, 2.5e-100, -0.3], [0, 0, 4.0]])
    _, s = element_history(blocks, 1)
    np.testing.assert_allclose(von_mises_MPa(ccx_to_fe_order(s[0, 0])), [100.0, np.sqrt(3.0) * 10.0])
    assert t.tolist() == [1.0]
