"""Isotropic linear elasticity on tetrahedra with per-element material, vectorised over elements.

Units: coordinates mm, E MPa (N/mm²), density tonne/mm³, so stiffness is in
N/mm, mass in tonne and forces in N. DOF numbering (scikit-fem's): node ``k``
has DOFs ``3k, 3k+1, 3k+2`` (x, y, z); nodes are the mesh vertices followed,
for 10-node tets, by one node per edge.

scikit-fem supplies the mesh, the DOF numbering and the DOF locations; the
element matrices are computed here with numpy over blocks of elements, because
scikit-fem's form assembly evaluates the form once per local DOF pair (900 for
a 10-node tet) and took 113 s and most of 13.8 GB at 206k 10-node tets
(docs/decisions.md, "FE at 200k elements"). On straight-sided tets every shape
function gradient is a combination of the four barycentric gradients ∇L_k with
coefficients polynomial in L, so each element matrix is a constant reference
tensor contracted with the element's ∇L_k ⊗ ∇L_l and scaled by its volume; the
reference tensors are integrated with scikit-fem's quadrature of the degree
that makes them exact (2·(p − 1) for the stiffness, 2p for the mass), so the
matrices equal scikit-fem's assembly to round-off (tests/test_fe_assembly.py).
"""

from __future__ import annotations

import weakref
from functools import cache

import numpy as np
import scipy.sparse as sp
from skfem import Basis, ElementTetP1, ElementTetP2, ElementVector, MeshTet
from skfem.quadrature import get_quadrature
from skfem.refdom import RefTet

ELEMENTS = {4: ElementTetP1, 10: ElementTetP2}
#: elements per block of the vectorised assembly: bounds its temporaries (≈ 0.2 GB for 10-node tets)
ELEMENTS_PER_BLOCK = 20_000
#: strain components xx, yy, zz, yz, xz, xy as index pairs
STRAIN_PAIRS = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))


def lame_parameters(E_MPa: np.ndarray, nu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Lamé parameters λ, μ (MPa) from Young's modulus (MPa) and Poisson's ratio."""
    E_MPa = np.asarray(E_MPa, dtype=float)
    nu = np.asarray(nu, dtype=float)
    return E_MPa * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), E_MPa / (2.0 * (1.0 + nu))


def vector_basis(mesh: MeshTet, element_order: int) -> Basis:
    """Vector-valued Lagrange basis: ``element_order`` 4 (linear) or 10 (quadratic tets).

    It carries the DOF numbering (``element_dofs``, ``N``) and the DOF
    locations (``doflocs``) and no quadrature points: the matrices of this
    module integrate exactly with their own reference tensors, and scikit-fem's
    basis function values at 4 points per element would take 2.3 GB at 200k
    10-node tets (0.6 GB at one point). To assemble other forms with scikit-fem,
    build a :class:`skfem.Basis` with the needed ``intorder``.
    """
    if element_order not in ELEMENTS:
        raise ValueError(f"config key fe.element_order: {element_order} is not 4 or 10")
    no_points = (np.zeros((3, 0)), np.zeros(0))
    basis = Basis(mesh, ElementVector(ELEMENTS[element_order]()), quadrature=no_points, disable_doflocs=True)
    basis.doflocs = _dof_locations(basis, element_order)
    return basis


def _dof_locations(basis: Basis, element_order: int) -> np.ndarray:
    """``doflocs`` (3, n_dofs, mm) as scikit-fem computes them, node by node instead of DOF by DOF.

    Each local node's reference position through the elements' affine maps, a node shared by elements
    taking the value written last, as in scikit-fem (the same numbers: the reference coordinates are 0,
    ½ or 1, at most two non-zero, so no summation order changes a sum), without its (3, n_elements, 30)
    temporary and 90 scatters: 0.3 s instead of 3.8 s at 206k 10-node tets.
    """
    A, b = basis.mapping.A, basis.mapping.b  # (3, 3, n_elements), (3, n_elements)
    nodes = basis.element_dofs[::3] // 3
    at_nodes = np.zeros((3, basis.N // 3))
    for local, reference in enumerate(ELEMENTS[element_order]().doflocs):
        at_nodes[:, nodes[local]] = np.einsum("ije,j->ie", A, reference) + b
    return np.repeat(at_nodes, 3, axis=1)


def _barycentric_nodes(element_order: int) -> list[tuple[int, ...]]:
    """Per local node: its vertex ``(i,)`` or the vertices ``(i, j)`` of its edge (from scikit-fem's DOF locations)."""
    xyz = ELEMENTS[element_order]().doflocs
    barycentric = np.column_stack([1.0 - xyz.sum(axis=1), xyz])
    return [tuple(int(k) for k in np.flatnonzero(b > 0.0)) for b in barycentric]


def _gradient_coefficients(element_order: int, L: np.ndarray) -> np.ndarray:
    """C (n_local, 4) with ∇N_a = Σ_k C[a, k] ∇L_k at barycentric point ``L`` (4,).

    Vertex node of P1: N = L_i; of P2: N = L_i (2 L_i − 1); edge node: N = 4 L_i L_j.
    """
    nodes = _barycentric_nodes(element_order)
    C = np.zeros((len(nodes), 4))
    for a, vertices in enumerate(nodes):
        if len(vertices) == 1 and element_order == 4:
            C[a, vertices[0]] = 1.0
        elif len(vertices) == 1:
            C[a, vertices[0]] = 4.0 * L[vertices[0]] - 1.0
        else:
            i, j = vertices
            C[a, i], C[a, j] = 4.0 * L[j], 4.0 * L[i]
    return C


def _shape_values(element_order: int, L: np.ndarray) -> np.ndarray:
    values = []
    for vertices in _barycentric_nodes(element_order):
        if len(vertices) == 1:
            i = vertices[0]
            values.append(L[i] if element_order == 4 else L[i] * (2.0 * L[i] - 1.0))
        else:
            values.append(4.0 * L[vertices[0]] * L[vertices[1]])
    return np.array(values)


def _quadrature(degree: int) -> tuple[np.ndarray, np.ndarray]:
    """Barycentric points (n_q, 4) and weights summing to 1 (volume fractions) of scikit-fem's tet rule."""
    xyz, weights = get_quadrature(RefTet, degree)
    return np.column_stack([1.0 - xyz.sum(axis=0), xyz.T]), weights / weights.sum()


@cache
def _stiffness_reference(element_order: int) -> np.ndarray:
    """R (n²·… reshaped to (n·n, 16)): ∫ ∂_a N_i ∂_c N_j dV = V Σ_kl R[ij, kl] ∂_a L_k ∂_c L_l, exactly."""
    p = 1 if element_order == 4 else 2
    points, weights = _quadrature(max(2 * (p - 1), 1))
    n = len(_barycentric_nodes(element_order))
    R = np.zeros((n, 4, n, 4))
    for L, w in zip(points, weights):
        C = _gradient_coefficients(element_order, L)
        R += w * np.einsum("ik,jl->ikjl", C, C)
    return np.ascontiguousarray(R.transpose(0, 2, 1, 3).reshape(n * n, 16))


@cache
def _mass_reference(element_order: int) -> np.ndarray:
    """Mref (n, n): ∫ N_i N_j dV = V Mref[i, j], exactly (quadrature of degree 2p)."""
    p = 1 if element_order == 4 else 2
    points, weights = _quadrature(2 * p)
    return sum(
        w * np.outer(_shape_values(element_order, L), _shape_values(element_order, L)) for L, w in zip(points, weights)
    )


def element_order_of(basis: Basis) -> int:
    """4 or 10: nodes per element of a basis from :func:`vector_basis`."""
    return basis.element_dofs.shape[0] // 3


def _element_nodes(basis: Basis) -> np.ndarray:
    """Global node of each local node, (n_elements, n_local)."""
    return np.ascontiguousarray(basis.element_dofs[::3].T // 3)


def _barycentric_gradients(mesh: MeshTet, elements: slice) -> tuple[np.ndarray, np.ndarray]:
    """∇L_k (b, 4, 3) (1/mm) and volume (b,) (mm³) of a block of straight-sided tets."""
    X = mesh.p[:, mesh.t[:, elements]]  # (3, 4, b)
    J = np.moveaxis(X[:, 1:] - X[:, :1], -1, 0)  # (b, 3, 3): column a = vertex a+1 − vertex 0
    J_inv = np.linalg.inv(J)  # row a = ∇ξ_a = ∇L_{a+1}
    gradients = np.concatenate([-J_inv.sum(axis=1, keepdims=True), J_inv], axis=1)
    return gradients, np.abs(np.linalg.det(J)) / 6.0


def _blocks(n: int):
    for start in range(0, n, ELEMENTS_PER_BLOCK):
        yield slice(start, min(start + ELEMENTS_PER_BLOCK, n))


def _node_pair_pattern(basis: Basis) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Sparsity of the node-pair (3 × 3 block) coupling and where each element's node pair lands in it.

    The coupled node pairs are the non-zeros of EᵀE, E the element–node incidence (scipy's C++ sparse
    product), and each element's pairs are looked up in that pattern numbered 0 … nnz − 1 (scipy's
    C++ lookup, a binary search within a row): 2 s at 206k 10-node tets, where sorting the 20.6 M
    pairs took 10 s.

    Returns
    -------
    indptr, indices : ndarray
        CSR structure of the (n_nodes × n_nodes) node coupling, sorted.
    position : ndarray of int, shape (n_local², n_elements)
        Index into ``indices`` of element e's local pair (i, j), row ``n_local·i + j``.
    transpose : ndarray of int, shape (nnz,)
        Index of entry (c, r) for entry (r, c) (the pattern is symmetric).
    """
    nodes = _element_nodes(basis)  # (n_elements, n_local)
    n_elements, n_local = nodes.shape
    n_nodes = basis.N // 3
    incidence = sp.csr_matrix(
        (np.ones(nodes.size), nodes.ravel(), np.arange(0, nodes.size + 1, n_local)), shape=(n_elements, n_nodes)
    )
    coupling = sp.csr_matrix(incidence.T.tocsr() @ incidence)
    coupling.sort_indices()
    # float values hold the entry numbers exactly (below 2⁵³); scipy's lookup takes float data
    numbered = sp.csr_matrix((np.arange(coupling.nnz, dtype=float), coupling.indices, coupling.indptr), coupling.shape)
    rows = np.repeat(nodes.T, n_local, axis=0).ravel()  # pair (i, j) at row n_local·i + j
    cols = np.tile(nodes.T, (n_local, 1)).ravel()
    index_type = np.int32 if coupling.nnz < 2**31 else np.int64
    position = np.asarray(numbered[rows, cols]).ravel().astype(index_type)
    transpose = numbered.tocsc().data.astype(index_type)
    return coupling.indptr, coupling.indices, position.reshape(n_local * n_local, -1), transpose


# one pattern per basis, shared by the stiffness and the mass (the sorts are the costliest step of the assembly)
_PATTERNS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def node_pair_pattern(basis: Basis) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    if basis not in _PATTERNS:
        _PATTERNS[basis] = _node_pair_pattern(basis)
    return _PATTERNS[basis]


def _scatter_add(position: np.ndarray, values: np.ndarray, size: int) -> np.ndarray:
    """Sum of ``values`` per ``position`` (bincount: 10–50× faster than np.add.at on 20 M entries)."""
    return np.bincount(position.ravel(), weights=values.ravel(), minlength=size)


def _all_gradients(mesh: MeshTet) -> tuple[np.ndarray, np.ndarray]:
    blocks = [_barycentric_gradients(mesh, block) for block in _blocks(mesh.nelements)]
    return np.concatenate([g for g, _ in blocks]), np.concatenate([v for _, v in blocks])


def stiffness_matrix(basis: Basis, E_MPa: np.ndarray, nu: np.ndarray) -> sp.csr_matrix:
    """Assemble the stiffness matrix (N/mm) with element-wise E (MPa) and ν.

    K_(ia)(jc) = ∫ λ ∂_a N_i ∂_c N_j + μ (∂_c N_i ∂_a N_j + δ_ac ∇N_i·∇N_j) dV,
    exact for element-wise constant material on straight-sided tets. With
    ∇N_i = Σ_k C_ik(L) ∇L_k this is V · R @ Q_e for each component (a, c), R the
    reference tensor (n_local², 16) and Q_e[kl] = λ ∂_a L_k ∂_c L_l + μ (∂_c L_k
    ∂_a L_l + δ_ac ∇L_k·∇L_l): one (n_local² × 16) · (16 × n_elements) product per
    component. Components (c, a) are taken from (a, c) of the transposed node pair.
    """
    lam, mu = lame_parameters(E_MPa, nu)
    R = _stiffness_reference(element_order_of(basis))
    indptr, indices, position, transpose = node_pair_pattern(basis)
    gradients, volume = _all_gradients(basis.mesh)
    dot = np.einsum("ekd,eld->ekl", gradients, gradients).reshape(-1, 16)
    data = np.empty((indices.size, 3, 3))
    for a in range(3):
        for c in range(a, 3):
            ac = (gradients[:, :, None, a] * gradients[:, None, :, c]).reshape(-1, 16)
            ca = (gradients[:, :, None, c] * gradients[:, None, :, a]).reshape(-1, 16)
            Q = lam[:, None] * ac + mu[:, None] * (ca + dot if a == c else ca)
            Q *= volume[:, None]
            data[:, a, c] = _scatter_add(position, R @ Q.T, indices.size)
            if c != a:
                data[:, c, a] = data[transpose, a, c]
    return sp.bsr_matrix((data, indices, indptr), shape=(basis.N, basis.N)).tocsr()


def _kron_identity3(scalar_data: np.ndarray, indices: np.ndarray, indptr: np.ndarray) -> sp.csr_matrix:
    """CSR of kron(S, I₃) for a CSR S, without the 9× block fill of a BSR detour."""
    n = indptr.size - 1
    lengths = np.diff(indptr)
    row = np.repeat(np.arange(n), lengths)
    offset = np.arange(indices.size) - indptr[row]
    out_indices = np.empty(3 * indices.size, dtype=indices.dtype)
    out_data = np.empty(3 * indices.size)
    out_indptr = np.empty(3 * n + 1, dtype=indptr.dtype)
    out_indptr[:-1] = (3 * indptr[:-1, None] + np.arange(3) * lengths[:, None]).ravel()
    out_indptr[-1] = 3 * indices.size
    for a in range(3):
        at = 3 * indptr[row] + a * lengths[row] + offset
        out_indices[at] = 3 * indices + a
        out_data[at] = scalar_data
    return sp.csr_matrix((out_data, out_indices, out_indptr), shape=(3 * n, 3 * n))


def mass_matrix(basis: Basis, density_t_mm3: np.ndarray) -> sp.csr_matrix:
    """Assemble the consistent mass matrix (tonne) with element-wise density (tonne/mm³).

    The vector mass is the scalar mass ρ ∫ N_i N_j dV repeated on each of x,
    y, z (nodes numbered alike); the reference integral is exact (degree 2p).
    """
    Mref = _mass_reference(element_order_of(basis)).reshape(-1, 1)
    indptr, indices, position, _ = node_pair_pattern(basis)
    _, volume = _all_gradients(basis.mesh)
    data = _scatter_add(position, Mref * (np.asarray(density_t_mm3, dtype=float) * volume), indices.size)
    return _kron_identity3(data, indices, indptr)


def mean_gradient_coefficients(element_order: int) -> np.ndarray:
    """C̄ (n_local, 4): element-mean ∇N_a = Σ_k C̄[a, k] ∇L_k.

    C is linear in L, so its mean is its value at the centroid: exactly 0 for
    the vertex nodes of 10-node tets, 1 on the two vertices of an edge node.
    """
    return _gradient_coefficients(element_order, np.full(4, 0.25))


def strain_operator(basis: Basis) -> sp.csr_matrix:
    """Sparse map from the DOF vector to each element's volume-averaged strain.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (6 · n_elements, n_dofs)
        Row ``6e + c`` gives component ``c`` of element ``e``'s mean strain in
        the order xx, yy, zz, yz, xz, xy (tensor shear components, not γ).
        Averaging the linear strain of 10-node tets over the element makes the
        element value comparable with the constant strain of 4-node tets.
        Only structurally non-zero entries are stored (the vertex nodes of a
        10-node tet do not enter its mean strain): 54 per 10-node element
        instead of 180.
    """
    order = element_order_of(basis)
    C = mean_gradient_coefficients(order)
    active = np.flatnonzero(np.abs(C).sum(axis=1) > 0.0)
    nodes = _element_nodes(basis)[:, active]
    # u = N_i e_a gives ε_pq = ½(δ_pa ∂_q N_i + δ_qa ∂_p N_i): (component, direction a, derivative, weight)
    entries = []
    for c, (p, q) in enumerate(STRAIN_PAIRS):
        entries += [(c, p, p, 1.0)] if p == q else [(c, p, q, 0.5), (c, q, p, 0.5)]
    rows_out, cols_out, values_out = [], [], []
    for block in _blocks(basis.nelems):
        gradients, _ = _barycentric_gradients(basis.mesh, block)
        mean_grad = np.einsum("ik,ekd->eid", C[active], gradients)  # (b, n_active, 3)
        element = np.arange(block.start, block.stop)
        for c, a, derivative, weight in entries:
            rows_out.append(np.repeat(6 * element + c, nodes.shape[1]))
            cols_out.append((3 * nodes[block] + a).ravel())
            values_out.append((weight * mean_grad[:, :, derivative]).ravel())
    rows, cols, values = np.concatenate(rows_out), np.concatenate(cols_out), np.concatenate(values_out)
    return sp.csr_matrix((values, (rows, cols)), shape=(6 * basis.nelems, basis.N))


def element_volumes_mm3(basis: Basis) -> np.ndarray:
    """Volume (mm³) of each element."""
    return _all_gradients(basis.mesh)[1]


def vertex_prolongation(basis: Basis) -> sp.csr_matrix:
    """Interpolation of a field given on the mesh vertices onto every node of ``basis``, DOF-wise.

    Node ``k < n_vertices`` is vertex ``k`` (scikit-fem numbers the vertex
    nodes first); an edge node of a 10-node tet takes the mean of its edge's
    two vertices. The 4-node space is a subspace of the 10-node one, so with
    ``P`` this matrix the 4-node stiffness of the same mesh and material is
    exactly ``Pᵀ K P`` (the coarse level of :class:`pipeline.fe.solver.TwoLevelSolver`).

    Returns
    -------
    scipy.sparse.csr_matrix, shape (n_dofs, 3 · n_vertices)
    """
    n_vertices, n_nodes = basis.mesh.nvertices, basis.N // 3
    nodes = _element_nodes(basis)
    parent = np.full((n_nodes, 2), -1, dtype=np.int64)
    parent[:n_vertices] = np.arange(n_vertices)[:, None]
    for a, vertices in enumerate(_barycentric_nodes(element_order_of(basis))):
        if len(vertices) == 2:
            parent[nodes[:, a]] = nodes[:, list(vertices)]
    if np.any(parent < 0):
        raise ValueError("a node of the basis is neither a vertex nor an edge node")
    rows = np.repeat(np.arange(basis.N), 2)
    cols = (3 * parent[np.arange(basis.N) // 3] + (np.arange(basis.N) % 3)[:, None]).ravel()
    return sp.csr_matrix((np.full(rows.size, 0.5), (rows, cols)), shape=(basis.N, 3 * n_vertices))
