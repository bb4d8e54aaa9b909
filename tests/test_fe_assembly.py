"""Large-mesh machinery (issue 12 item 3) against references.

- the vectorised stiffness, mass and strain operator against scikit-fem's own form assembly (the previous
  implementation), 4- and 10-node tets, heterogeneous E and ν, to round-off; the node-pair pattern against
  ``np.unique`` of the pairs and the DOF locations against scikit-fem's, exactly;
- the 4-node space inside the 10-node one: Pᵀ K₁₀ P = K₄ exactly;
- the two-level iterative solver (PCG + LOBPCG, used above ``dynamics.DIRECT_MAX_FREE_DOFS``) against the
  CHOLMOD factor and ARPACK on the same model;
- several load directions solved together against one solve per direction;
- block-wise strain histories, closed-form principal strains and the faster sorts of ``statistics`` against
  the dense arrays, ``np.linalg.eigvalsh`` and numpy's stable sort; the row-wise (per-step) statistics and
  ``case.step_statistics`` against the one-step functions;
- the solver's single-precision smoother copy of K in its space-filling-curve numbering, and the threaded
  products, against K itself; the modes with glibc's large blocks reused against those without;
- the VTU writer (geometry encoded once per mesh, fields stored) against meshio's writer, read back by meshio.
"""

from __future__ import annotations

import ctypes
import dataclasses

import meshio
import numpy as np
import pytest
import scipy.sparse as sp
from skfem import Basis, BilinearForm, ElementTetP0, ElementVector, MeshTet
from skfem.helpers import ddot, sym_grad, trace

from pipeline.fe import boundary, dynamics, elasticity, export, geometry, solver, statistics, strain_stress

RAYLEIGH_ALPHA_PER_S, RAYLEIGH_BETA_S = 20.0, 1e-5


@BilinearForm
def _skfem_stiffness(u, v, w):
    eps_u, eps_v = sym_grad(u), sym_grad(v)
    return 2.0 * w["mu"] * ddot(eps_u, eps_v) + w["lam"] * trace(eps_u) * trace(eps_v)


@BilinearForm
def _skfem_mass(u, v, w):
    return w["rho"] * u * v


@pytest.fixture(scope="module")
def mesh_and_materials():
    points, tets, axes = geometry.curved_tube(
        outer_radius_mm=8.0, inner_radius_mm=4.0, length_mm=40.0, bow_mm=2.0, size_mm=4.0
    )
    rng = np.random.default_rng(7)
    n = len(tets)
    mesh = MeshTet(np.ascontiguousarray(points.T), np.ascontiguousarray(tets.T.astype(np.int64)))
    return mesh, rng.uniform(600.0, 12000.0, n), rng.uniform(0.2, 0.45, n), rng.uniform(1e-9, 2e-9, n)


def relative(a, b) -> float:
    return float(abs(a - b).max() / abs(b).max())


@pytest.mark.parametrize("order", [4, 10])
def test_vectorised_assembly_equals_scikit_fem_forms(mesh_and_materials, order):
    mesh, E, nu, rho = mesh_and_materials
    element = elasticity.ELEMENTS[order]()
    reference = Basis(mesh, ElementVector(element), intorder=max(2 * (element.maxdeg - 1), 1))
    p0 = reference.with_element(ElementTetP0())
    lam, mu = elasticity.lame_parameters(E, nu)
    K_ref = _skfem_stiffness.assemble(reference, lam=p0.interpolate(lam), mu=p0.interpolate(mu))
    scalar = Basis(mesh, element, intorder=2 * element.maxdeg)
    M_ref = _skfem_mass.assemble(scalar, rho=scalar.with_element(ElementTetP0()).interpolate(rho))

    basis = elasticity.vector_basis(mesh, order)
    assert np.array_equal(basis.element_dofs, reference.element_dofs)
    K = elasticity.stiffness_matrix(basis, E, nu)
    M = elasticity.mass_matrix(basis, rho)
    assert relative(K, K_ref) < 1e-13
    for a in range(3):  # the scalar mass on each component, nothing coupling components
        assert relative(M[a::3, a::3], M_ref) < 1e-13
        assert abs(M[a::3, (a + 1) % 3 :: 3]).max() == 0.0
    assert relative(M, M.T) < 1e-14 and relative(K, K.T) < 1e-14
    # element mean strain: scikit-fem's gradients at its quadrature points, averaged with the weights
    u = np.random.default_rng(0).standard_normal(basis.N)
    grad = reference.interpolate(u).grad  # (3, 3, n_elements, n_points)
    weights = reference.dx / reference.dx.sum(axis=1, keepdims=True)
    mean = np.einsum("abeq,eq->eab", grad, weights)
    sym = 0.5 * (mean + mean.transpose(0, 2, 1))
    expected = np.stack([sym[:, a, b] for a, b in elasticity.STRAIN_PAIRS], axis=1)
    assert relative((elasticity.strain_operator(basis) @ u).reshape(-1, 6), expected) < 1e-12
    np.testing.assert_allclose(elasticity.element_volumes_mm3(basis), reference.dx.sum(axis=1), rtol=1e-13)


@pytest.mark.parametrize("order", [4, 10])
def test_node_pair_pattern_and_dof_locations_equal_direct_constructions(mesh_and_materials, order):
    mesh = mesh_and_materials[0]
    basis = elasticity.vector_basis(mesh, order)
    np.testing.assert_array_equal(basis.doflocs, Basis(mesh, ElementVector(elasticity.ELEMENTS[order]())).doflocs)
    indptr, indices, position, transpose = elasticity._node_pair_pattern(basis)
    nodes = elasticity._element_nodes(basis).T.astype(np.int64)  # (n_local, n_elements)
    n_local, n_nodes = nodes.shape[0], basis.N // 3
    pairs = np.repeat(nodes, n_local, axis=0) * n_nodes + np.tile(nodes, (n_local, 1))  # row n_local·i + j
    keys, inverse = np.unique(pairs, return_inverse=True)  # the pattern's entries in CSR order
    np.testing.assert_array_equal(position, inverse.reshape(position.shape))
    np.testing.assert_array_equal(indices, keys % n_nodes)
    np.testing.assert_array_equal(indptr, np.searchsorted(keys // n_nodes, np.arange(n_nodes + 1)))
    rows = np.repeat(np.arange(n_nodes), np.diff(indptr))
    np.testing.assert_array_equal(keys[transpose], indices * n_nodes + rows)


def test_four_node_stiffness_is_the_galerkin_projection_of_the_ten_node_one(mesh_and_materials):
    mesh, E, nu, _ = mesh_and_materials
    K10 = elasticity.stiffness_matrix(elasticity.vector_basis(mesh, 10), E, nu)
    K4 = elasticity.stiffness_matrix(elasticity.vector_basis(mesh, 4), E, nu)
    P = elasticity.vertex_prolongation(elasticity.vector_basis(mesh, 10))
    assert relative(P.T @ K10 @ P, K4) < 1e-13


def test_two_level_solver_matches_cholmod_and_arpack(tube):
    t_s = np.arange(0.0, 0.02, 2e-4)
    force_N = 2400.0 * np.sin(np.pi * np.clip(t_s / 0.01, 0.0, 1.0)) ** 2  # short: the response rings
    args = (t_s, force_N, RAYLEIGH_ALPHA_PER_S, RAYLEIGH_BETA_S, 12)
    (direct,), f_direct = dynamics._modal_cases([tube], *args, method="direct")
    (iterative,), f_iterative = dynamics._modal_cases([tube], *args, method="iterative")
    np.testing.assert_allclose(f_iterative, f_direct, rtol=1e-6)
    assert relative(iterative.vectors[:, 0], direct.vectors[:, 0]) < 1e-8  # static unit response, PCG to 1e-10
    eq_direct = strain_stress.equivalent_strain(direct.element_strains(tube.strain_op), tube.nu)
    eq_iterative = strain_stress.equivalent_strain(iterative.element_strains(tube.strain_op), tube.nu)
    # a ringing response: mode-shape errors (≈ √ of the 1e-6 eigenvalue tolerance) show, far below truncation's 0.5 %
    assert relative(eq_iterative, eq_direct) < 1e-4
    assert relative(iterative.max_displacement_mm(), direct.max_displacement_mm()) < 1e-6


def test_modes_with_reused_heap_blocks_equal_those_without(tube):
    system = dynamics._system(tube, "iterative")
    with solver.one_blas_thread():
        values, vectors = system.modes(6)  # the solver's path: inside solver.reused_heap_blocks
        plain_values, plain_vectors = type(system).modes.__wrapped__(system, 6)  # the same without it
    np.testing.assert_array_equal(values, plain_values)
    np.testing.assert_array_equal(vectors, plain_vectors)


def _own_mapping(array: np.ndarray) -> bool:
    """Whether glibc gave ``array``'s buffer a mapping of its own (mmap) rather than a chunk of its heap.

    glibc's chunk header, the word before the pointer malloc returns (numpy's data pointer for a large
    array), carries the IS_MMAPPED bit (2).
    """
    return bool(ctypes.c_size_t.from_address(array.__array_interface__["data"][0] - 8).value & 2)


@pytest.mark.skipif(solver._glibc() is None, reason="glibc's heap")
def test_reused_heap_blocks_nest_and_the_outermost_restores_the_defaults():
    """A block inside another (a phase inside a whole FE job) leaves the heap policy on for the rest of the job."""
    assert _own_mapping(np.ones(8_000_000))  # 64 MB: above glibc's largest mmap threshold (32 MB)
    with solver.reused_heap_blocks():
        with solver.reused_heap_blocks():
            inner = np.ones(8_000_000)
        after_inner = np.ones(8_000_000)
        assert not _own_mapping(inner) and not _own_mapping(after_inner)
        del inner, after_inner
    assert _own_mapping(np.ones(8_000_000))


def test_reused_heap_blocks_serve_large_arrays_and_leave_allocation_working():
    with solver.reused_heap_blocks():
        blocks = [np.full((5_000_000,), float(k)) for k in range(3)]  # 40 MB each: above glibc's mmap threshold
        del blocks[1]
        again = np.arange(5_000_000, dtype=float)  # may reuse the freed block
        assert again[-1] == 4_999_999.0 and blocks[1][0] == 2.0
    after = np.ones(5_000_000)
    assert after.sum() == 5_000_000.0


def test_load_directions_solved_together_equal_one_solve_each(tube):
    t_s = np.arange(0.0, 0.05, 4e-4)
    force_N = 2400.0 * np.sin(np.pi * np.clip(t_s / 0.04, 0.0, 1.0)) ** 2
    settings = {"method": "modal", "n_modes": 6, "rayleigh": {"alpha_per_s": 0.0, "beta_s": 0.0}}
    axes = {"long_axis": [0, 0, 1.0], "second_axis": [1.0, 0, 0]}
    models = [tube.redirected(boundary.load_direction(axes, phi, "second_axis")) for phi in (0, 45)]
    together = dynamics.solve_load_cases(models, t_s, force_N, settings)
    for model, (u_unit, response, frequencies) in zip(models, together):
        alone = dynamics.solve(model, t_s, force_N, settings)
        assert relative(u_unit, alone[0]) < 1e-12
        assert relative(response.vectors @ response.coeffs, alone[1].vectors @ alone[1].coeffs) < 1e-12
        np.testing.assert_allclose(frequencies, alone[2], rtol=1e-12)
    assert models[0].K is tube.K and abs(models[0].load_unit_N.sum() - models[1].load_unit_N.sum()) > 0
    with pytest.raises(ValueError, match="share"):
        dynamics.solve_load_cases([tube, dataclasses.replace(tube, K=tube.K.copy())], t_s, force_N, settings)


def test_strain_history_blocks_equal_the_dense_array(tube, monkeypatch):
    rng = np.random.default_rng(1)
    response = dynamics.Response(
        t_s=np.arange(7.0), vectors=rng.standard_normal((tube.basis.N, 3)), coeffs=rng.random((3, 7))
    )
    dense = np.einsum("ecv,vt->etc", (tube.strain_op @ response.vectors).reshape(-1, 6, 3), response.coeffs)
    history = response.element_strains(tube.strain_op)
    assert history.shape == dense.shape
    np.testing.assert_allclose(np.asarray(history), dense, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(history[:, 4], dense[:, 4], rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(history[5, 2:6, 1], dense[5, 2:6, 1], rtol=1e-13, atol=1e-15)
    monkeypatch.setattr(strain_stress, "BLOCK_BYTES", 8 * 6 * len(tube.E_MPa) * 2)  # blocks of 2 steps
    assert history.steps_per_block() == 2
    np.testing.assert_allclose(
        strain_stress.equivalent_strain(history, tube.nu),
        strain_stress.equivalent_strain(dense, tube.nu),
        rtol=1e-13,
    )


def test_closed_form_principal_strains_match_eigvalsh():
    rng = np.random.default_rng(2)
    strain = rng.standard_normal((5000, 6)) * 1e-3
    xx, yy, zz, yz, xz, xy = strain.T
    tensor = np.stack([np.stack([xx, xy, xz], -1), np.stack([xy, yy, yz], -1), np.stack([xz, yz, zz], -1)], -2)
    expected = np.linalg.eigvalsh(tensor)
    norm = np.linalg.norm(strain, axis=1)[:, None]
    assert np.max(np.abs(strain_stress.principal_strains(strain) - expected) / norm) < 1e-12
    special = np.array([[1, 2, 3, 0, 0, 0], [2, -1, -1, 0, 0, 0], [0, 0, 0, 1, 0, 0], [1, 1, 1, 0, 0, 0], [0] * 6])
    np.testing.assert_allclose(
        strain_stress.principal_strains(1e-3 * special.astype(float)),
        1e-3 * np.array([[1, 2, 3], [-1, -1, 2], [-1, 0, 1], [1, 1, 1], [0, 0, 0]]),
        atol=1e-11,
    )


def test_statistics_sorts_equal_numpys_stable_sort():
    rng = np.random.default_rng(4)
    for trial in range(60):
        n = int(rng.integers(1, 4000))
        values = rng.random(n)
        if trial % 3 == 0:
            values = np.round(values, 2)  # ties
        if trial % 4 == 0:
            values[rng.random(n) < 0.3] = 0.0  # the exactly zero strain inside the fixed region
        np.testing.assert_array_equal(statistics._stable_order(values), np.argsort(values, kind="stable"))
        volumes, eligible = rng.uniform(0.01, 3.0, n), rng.random(n) < 0.8
        if not eligible.any():
            continue
        v, w = values[eligible], volumes[eligible]
        for volume_mm3 in (0.5, 30.0, 1e6):
            order = np.argsort(-v, kind="stable")
            worst = order[: int(np.searchsorted(np.cumsum(w[order]), volume_mm3, side="left")) + 1]
            expected = float(np.average(v[worst], weights=w[worst]))
            statistic = {"statistic": "worst_volume", "volume_mm3": volume_mm3}
            assert statistics.robust_max(values, volumes, eligible, statistic) == expected


def _step_fields(rng, n, n_steps):
    """(n, n_steps) fields like a strain history's: ties, exact zeros, and a few steps all zero."""
    values = rng.random((n, n_steps))
    values[:, ::5] = np.round(values[:, ::5], 2)
    values[rng.random(n) < 0.2] = 0.0
    values[:, 1] = 0.0
    return values


def test_row_wise_statistics_equal_the_per_step_ones():
    rng = np.random.default_rng(11)
    for trial in range(12):
        n = int(rng.integers(5, 5000))
        values = _step_fields(rng, n, 7).T
        volumes, eligible = rng.uniform(0.01, 3.0, n), rng.random(n) < 0.8
        if trial % 2:  # the first row's largest values in tiny elements: the row-wise quantile must look further
            volumes[np.argsort(values[0])[-n // 5 :]] = 1e-4
        eligible[0] = True
        for q in (0.5, 0.9, 0.98, 0.999, 1.0):
            expected = [statistics.weighted_quantile(row, volumes, q) for row in values]
            np.testing.assert_allclose(statistics.weighted_quantiles(values, volumes, q), expected, rtol=1e-12, atol=0)
        for statistic in (
            {"statistic": "worst_volume", "volume_mm3": 0.5},
            {"statistic": "worst_volume", "volume_mm3": 30.0},
            {"statistic": "worst_volume", "volume_mm3": 1e6},
            {"statistic": "percentile", "percentile": 99.0},
        ):
            expected = [statistics.robust_max(row, volumes, eligible, statistic) for row in values]
            np.testing.assert_allclose(
                statistics.robust_maxima(values, volumes, eligible, statistic), expected, rtol=1e-12, atol=0
            )


def test_step_statistics_equal_the_per_step_evaluation(tube, monkeypatch):
    from pipeline.config import validate_config
    from pipeline.fe import case

    settings = validate_config({}, "config/schemas/fe.schema.yaml")
    rng = np.random.default_rng(12)
    n_steps = 23
    monkeypatch.setattr(case, "STEPS_PER_BLOCK", 5)  # several blocks, a short last one
    monkeypatch.setattr(case, "ELEMENTS_PER_CHUNK", 37)
    eq = 1e-2 * _step_fields(rng, tube.E_MPa.size, n_steps)
    vm = eq * tube.E_MPa[:, None]
    eligible = tube.robust_elements(settings["robust"]["end_margin_mm"])
    assert eligible.any() and not eligible.all()
    got = case.step_statistics(eq, tube, eligible, settings)
    robust, fracture, volumes = settings["robust"], settings["fracture"], tube.volumes_mm3
    for name, field in (("robust_von_mises", vm), ("robust_equiv_strain", eq)):
        expected = [statistics.robust_max(field[:, k], volumes, eligible, robust) for k in range(n_steps)]
        np.testing.assert_allclose(got[name], expected, rtol=1e-12, atol=0)
    expected = [case.critical_strain(eq[:, k], volumes, fracture) for k in range(n_steps)]
    np.testing.assert_allclose(got["critical_strain"], expected, rtol=1e-12, atol=0)
    for y in fracture["yield_strains"]:
        expected = statistics.volume_fraction_above(eq, volumes, y)
        np.testing.assert_allclose(got[f"volume_fraction_above_{y:g}"], expected, rtol=1e-12, atol=1e-15)
    nothing = case.step_statistics(eq, tube, np.zeros_like(eligible), settings)
    assert np.isnan(nothing["robust_von_mises"]).all() and np.isnan(nothing["robust_equiv_strain"]).all()


def test_smoother_copy_in_curve_order_and_threaded_products_equal_K(tube):
    K = sp.csr_matrix(tube.K)
    nodes = solver.spatial_order(tube.basis.doflocs[:, ::3].T)
    assert np.array_equal(np.sort(nodes), np.arange(K.shape[0] // 3))
    order = (3 * nodes[:, None] + np.arange(3)).ravel()
    single = solver._permuted_float32(K, order)
    assert single.dtype == np.float32 and single.indices.base is not K.indices.base
    x = np.random.default_rng(5).standard_normal((K.shape[0], 3))
    expected = (K @ x)[order]
    np.testing.assert_allclose(single @ x[order].astype(np.float32), expected, rtol=0, atol=1e-6 * abs(expected).max())
    split = solver.RowSplit(K, threads=2)
    assert len(split.parts) == 2
    np.testing.assert_array_equal(split @ x, K @ x)
    np.testing.assert_array_equal(split @ x[:, 0], K @ x[:, 0])
    assert (solver.RowSplit(single, threads=2) @ x[:, :2].astype(np.float32)).dtype == np.float32
    for matrix in (K, single):  # one vector as an (n, 1) block: the single-vector kernel gives the block kernel's sums
        column = x[:, :1].astype(matrix.dtype)
        out = np.full(column.shape, np.nan, dtype=matrix.dtype)
        np.testing.assert_array_equal(solver.RowSplit(matrix, threads=2).product(column, out=out), matrix @ column)
    strided = np.zeros((K.shape[0], 6))[:, ::2]  # the kernels would write into a copy of it: refused
    with pytest.raises(ValueError, match="out must be C-contiguous"):
        split.product(x, out=strided)


def test_v_cycle_work_arrays_carry_nothing_from_one_application_to_the_next(tube):
    """The V-cycle keeps its work arrays between applications: each result equals a fresh solver's first one."""

    def two_level():
        constrained = np.zeros(tube.basis.N, dtype=bool)
        constrained[tube.fixed] = True
        coarse_free = tube.free[tube.free < 3 * tube.basis.mesh.nvertices]
        prolongation = sp.csc_matrix(elasticity.vertex_prolongation(tube.basis))[:, coarse_free]
        order = solver.spatial_order(tube.basis.doflocs[:, ::3].T)
        return solver.TwoLevelSolver(tube.K, constrained, prolongation, node_order=order)

    reused = two_level()
    rng = np.random.default_rng(9)
    block = reused.mask(rng.standard_normal((tube.basis.N, 6)))
    for R in (block, block[:, 2].copy(), block[:, :3].copy(), 2.0 * block):
        np.testing.assert_array_equal(reused.precondition(R), two_level().precondition(R))
    # LOBPCG's way: the work arrays released after each block, the same V-cycle
    assert reused._workspace
    np.testing.assert_array_equal(reused.precondition(block, keep_workspace=False), two_level().precondition(block))
    assert not reused._workspace


def test_model_stiffness_assembled_beside_the_rest_is_the_serial_one(tube):
    """build_model assembles K on a thread beside M and the rest: the same matrix to the bit."""
    serial = elasticity.stiffness_matrix(tube.basis, tube.E_MPa, tube.nu)
    for name in ("data", "indices", "indptr"):
        np.testing.assert_array_equal(getattr(tube.K, name), getattr(serial, name))


def test_chunked_strain_and_displacement_maxima_equal_the_dense_evaluation(tube, monkeypatch):
    rng = np.random.default_rng(6)
    response = dynamics.Response(
        t_s=np.arange(9.0), vectors=rng.standard_normal((tube.basis.N, 4)), coeffs=rng.standard_normal((4, 9))
    )
    monkeypatch.setattr(strain_stress, "ELEMENTS_PER_CHUNK", 37)  # several chunks, a short last one
    monkeypatch.setattr(dynamics, "NODES_PER_CHUNK", 53)
    history = response.element_strains(tube.strain_op)
    dense = np.asarray(history)
    np.testing.assert_allclose(
        strain_stress.equivalent_strain(history, tube.nu),
        strain_stress.equivalent_strain(dense, tube.nu),
        rtol=1e-14,
    )
    u = (response.vectors @ response.coeffs).reshape(-1, 3, 9)
    np.testing.assert_allclose(response.max_displacement_mm(), np.sqrt((u**2).sum(axis=1)).max(axis=0), rtol=1e-14)


def test_vtu_frames_read_back_as_meshio_writes_them(tmp_path):
    rng = np.random.default_rng(8)
    points, tets = rng.random((40, 3)), rng.integers(0, 40, (70_000, 4))  # cells over several zlib blocks
    point_data = {"displacement_mm": rng.standard_normal((40, 3))}
    cell_data = {"von_mises_MPa": rng.random(70_000), "excluded_from_robust": rng.integers(0, 2, 70_000, np.uint8)}
    meshio.write(
        tmp_path / "meshio.vtu",
        meshio.Mesh(points, [("tetra", tets)], point_data=point_data, cell_data={k: [v] for k, v in cell_data.items()}),
    )
    export.write_vtu(tmp_path / "a.vtu", points, tets, point_data, cell_data)
    export.write_vtu(tmp_path / "b.vtu", points, tets, point_data, cell_data)  # the geometry from the cache
    export.write_vtu(tmp_path / "other.vtu", points[::-1].copy(), tets, point_data, cell_data)
    reference = meshio.read(tmp_path / "meshio.vtu")
    assert (tmp_path / "a.vtu").read_bytes() == (tmp_path / "b.vtu").read_bytes()
    for name, expected_points in (("a", points), ("other", points[::-1])):
        mesh = meshio.read(tmp_path / f"{name}.vtu")
        np.testing.assert_array_equal(mesh.points, expected_points)
        assert mesh.cells[0].type == "tetra"
        np.testing.assert_array_equal(mesh.cells[0].data, reference.cells[0].data)
        np.testing.assert_array_equal(mesh.point_data["displacement_mm"], reference.point_data["displacement_mm"])
        for key, values in reference.cell_data.items():
            assert mesh.cell_data[key][0].dtype == values[0].dtype
            np.testing.assert_array_equal(mesh.cell_data[key][0], values[0])


def _vertex_response_in_input_numbering(points, tets, E, rho, axes, load_faces):
    from pipeline.fe.model import build_model

    model = build_model(
        points, tets, E, np.full(len(tets), 0.3), rho, axes, element_order=10, fixed_length_mm=6.0,
        phi_arm_deg=30.0, load_faces=[(load_faces, 1.0)],
    )  # fmt: skip
    vertices = model.nodal(dynamics.static_unit_displacement(model))[: len(points)]
    response = np.empty_like(vertices)
    response[model.input_vertex] = vertices
    return model, response


def test_model_numbers_vertices_along_the_curve_whatever_the_input_numbering():
    """build_model renumbers the vertices (elements keep their order); answers map back through input_vertex."""
    points, tets, axes = geometry.curved_tube(
        outer_radius_mm=8.0, inner_radius_mm=4.0, length_mm=40.0, bow_mm=2.0, size_mm=4.0
    )
    rng = np.random.default_rng(7)
    E, rho = rng.uniform(600.0, 12000.0, len(tets)), rng.uniform(1000.0, 1900.0, len(tets))
    mesh = MeshTet(np.ascontiguousarray(points.T), np.ascontiguousarray(tets.T.astype(np.int64)))
    s_mm = boundary.axial_coordinate_mm(points, axes)
    boundary_faces = mesh.facets[:, mesh.boundary_facets()].T
    distal = boundary_faces[np.all(s_mm[boundary_faces] > s_mm.max() - 5.0, axis=1)]
    model, response = _vertex_response_in_input_numbering(points, tets, E, rho, axes, distal)
    assert np.array_equal(np.sort(model.input_vertex), np.arange(len(points)))
    np.testing.assert_array_equal(model.basis.mesh.p.T, points[model.input_vertex])
    np.testing.assert_array_equal(model.input_vertex, solver.spatial_order(points))
    np.testing.assert_array_equal(model.model_vertex(model.input_vertex), np.arange(len(points)))
    renumbered = np.empty_like(model.input_vertex)
    renumbered[model.input_vertex] = np.arange(len(points))
    np.testing.assert_array_equal(np.sort(model.basis.mesh.t.T, axis=1), np.sort(renumbered[tets], axis=1))
    # the same mesh given with its vertices shuffled, the load faces with them: the same answer at each vertex
    shuffle = np.random.default_rng(11).permutation(len(points))  # vertex k of the shuffled input is shuffle[k]
    position = np.empty_like(shuffle)
    position[shuffle] = np.arange(len(points))
    _, shuffled = _vertex_response_in_input_numbering(points[shuffle], position[tets], E, rho, axes, position[distal])
    assert relative(shuffled[position], response) < 1e-9


def test_two_level_solver_in_the_matrix_numbering_shares_its_index_arrays(tube):
    constrained = np.zeros(tube.basis.N, dtype=bool)
    constrained[tube.fixed] = True
    coarse_free = tube.free[tube.free < 3 * tube.basis.mesh.nvertices]
    prolongation = sp.csc_matrix(elasticity.vertex_prolongation(tube.basis))[:, coarse_free]
    own = solver.TwoLevelSolver(tube.K, constrained, prolongation)
    renumbered = solver.TwoLevelSolver(tube.K, constrained, prolongation, node_order=np.arange(tube.basis.N // 3))
    assert np.shares_memory(own.smoother_matrix.matrix.indices, tube.K.indices)
    assert not np.shares_memory(renumbered.smoother_matrix.matrix.indices, tube.K.indices)
    block = own.mask(np.random.default_rng(12).standard_normal((tube.basis.N, 4)))
    np.testing.assert_array_equal(own.precondition(block), renumbered.precondition(block))
