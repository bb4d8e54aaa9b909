"""Files for ParaView, CalculiX and people: VTU/PVD series, ``ccx`` decks of the model, Fig 12/13-like figures."""

from __future__ import annotations

import base64
import hashlib
import os
import sys
import zlib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

from pipeline.atomic import atomic_path, write_text  # noqa: E402
from pipeline.calculix.inp import Analysis, LoadCase, frequency_deck, write_model_inp  # noqa: E402
from pipeline.fe.loads import LoadHistory  # noqa: E402
from pipeline.fe.model import FEModel  # noqa: E402
from pipeline.io import save_figure  # noqa: E402

#: zlib level of a VTU's geometry (points, connectivity, offsets, cell types), encoded once per mesh: the
#: connectivity compresses to 0.34 of its size
GEOMETRY_ZLIB_LEVEL = 6
#: zlib level of the fields: float64 fields shrink by 8 % at ≈ 40 MB/s (level 1 and 6 alike), so they are stored
#: (level 0, still a valid zlib stream) — 36 frames of a 206k-element case took 23 s of compression before
FIELD_ZLIB_LEVEL = 0
#: uncompressed bytes per zlib block (meshio's and VTK's default)
VTU_BLOCK_BYTES = 32768
_VTU_TYPES = {
    np.dtype(np.float64): "Float64",
    np.dtype(np.float32): "Float32",
    np.dtype(np.int64): "Int64",
    np.dtype(np.int32): "Int32",
    np.dtype(np.uint8): "UInt8",
}
#: the last mesh's encoded geometry, by a digest of its points and tets: frames of a series share it
_GEOMETRY: dict[bytes, bytes] = {}


def _data_array(name: str, values: np.ndarray, level: int) -> bytes:
    """One ``<DataArray>`` in VTK's zlib-compressed inline binary format (as meshio writes and reads it)."""
    values = np.ascontiguousarray(values)
    data = values.astype(values.dtype.newbyteorder("="), copy=False).tobytes()
    blocks = [zlib.compress(data[i : i + VTU_BLOCK_BYTES], level) for i in range(0, len(data), VTU_BLOCK_BYTES)]
    header = np.array(
        [len(blocks), VTU_BLOCK_BYTES, len(data) - (len(blocks) - 1) * VTU_BLOCK_BYTES] + [len(b) for b in blocks],
        dtype=np.uint32,
    )
    components = f' NumberOfComponents="{values.shape[1]}"' if values.ndim == 2 else ""
    return (
        f'<DataArray type="{_VTU_TYPES[values.dtype]}" Name="{name}"{components} format="binary">\n'.encode()
        + base64.b64encode(header.tobytes())
        + base64.b64encode(b"".join(blocks))
        + b"\n</DataArray>\n"
    )


def _geometry(points_mm: np.ndarray, tets: np.ndarray) -> bytes:
    points_mm, tets = np.ascontiguousarray(points_mm), np.ascontiguousarray(tets)
    key = hashlib.blake2b(points_mm.tobytes() + tets.tobytes() + str((points_mm.dtype, tets.shape)).encode()).digest()
    if key not in _GEOMETRY:
        cells = tets.ravel()
        _GEOMETRY.clear()
        _GEOMETRY[key] = (
            b"<Points>\n"
            + _data_array("Points", points_mm, GEOMETRY_ZLIB_LEVEL)
            + b"</Points>\n<Cells>\n"
            + _data_array("connectivity", cells, GEOMETRY_ZLIB_LEVEL)
            + _data_array("offsets", 4 * np.arange(1, len(tets) + 1, dtype=cells.dtype), GEOMETRY_ZLIB_LEVEL)
            + _data_array("types", np.full(len(tets), 10, dtype=np.int64), GEOMETRY_ZLIB_LEVEL)  # VTK_TETRA
            + b"</Cells>\n"
        )
    return _GEOMETRY[key]


def write_vtu(path: str | Path, points_mm: np.ndarray, tets: np.ndarray, point_data: dict, cell_data: dict) -> None:
    """Write a 4-node-tet VTU (inline binary, zlib) with point and cell fields.

    The layout is meshio's (``meshio.read`` and ParaView read it); the geometry is
    compressed once per mesh and reused by every later file of the same mesh (a
    series' frames), the fields are stored uncompressed inside the zlib format
    (:data:`FIELD_ZLIB_LEVEL`). Byte-identical for identical input.
    """
    tets = np.asarray(tets)
    if tets.ndim != 2 or tets.shape[1] != 4:
        raise ValueError(f"write_vtu writes 4-node tets, got cells of shape {tets.shape}")
    byte_order = "LittleEndian" if sys.byteorder == "little" else "BigEndian"
    parts = [
        b'<?xml version="1.0"?>\n',
        f'<VTKFile type="UnstructuredGrid" version="0.1" byte_order="{byte_order}" '
        'compressor="vtkZLibDataCompressor">\n<UnstructuredGrid>\n'
        f'<Piece NumberOfPoints="{len(points_mm)}" NumberOfCells="{len(tets)}">\n'.encode(),
        _geometry(points_mm, tets),
    ]
    for tag, fields in (("PointData", point_data), ("CellData", cell_data)):
        if fields:
            parts.append(f"<{tag}>\n".encode())
            parts += [_data_array(name, np.asarray(values), FIELD_ZLIB_LEVEL) for name, values in fields.items()]
            parts.append(f"</{tag}>\n".encode())
    parts.append(b"</Piece>\n</UnstructuredGrid>\n</VTKFile>\n")
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as f:
            f.writelines(parts)


def write_pvd(path: str | Path, frames: list[tuple[float, str]]) -> None:
    """Write a ParaView collection listing (time in s, relative VTU path) frames."""
    lines = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="0.1">', "  <Collection>"]
    lines += [f'    <DataSet timestep="{t:.9g}" part="0" file="{name}"/>' for t, name in frames]
    lines += ["  </Collection>", "</VTKFile>", ""]
    write_text(path, "\n".join(lines))


def boundary_triangles(tets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Boundary faces of a tet mesh and the element each belongs to.

    Returns
    -------
    faces : ndarray, shape (n_faces, 3)
    owner : ndarray, shape (n_faces,)
    """
    local = np.array([[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]])
    faces = tets[:, local].reshape(-1, 3)
    owner = np.repeat(np.arange(tets.shape[0]), 4)
    keys = np.sort(faces, axis=1)
    _, index, counts = np.unique(keys, axis=0, return_index=True, return_counts=True)
    single = np.sort(index[counts == 1])
    return faces[single], owner[single]


def surface_figure(
    path: str | Path,
    points_mm: np.ndarray,
    tets: np.ndarray,
    panels: list[tuple[str, np.ndarray]],
    view_axis: np.ndarray,
    long_axis: np.ndarray,
    colorbar_label: str,
) -> None:
    """Bone surface coloured by an element field, one panel per case, each with its own colour scale.

    The panels' peaks differ by an order of magnitude between protocols and angles, so one scale for all
    would leave the smaller ones blank. Each panel's scale spans its surface values; the element holding
    the panel's peak (anywhere in the bone, inside or on the surface) is marked with a star and its value
    is in the panel title.

    Parameters
    ----------
    panels : list of (title, element values)
    view_axis : ndarray, shape (3,)
        Direction the viewer looks along (the load plane's normal shows bending).
    long_axis : ndarray, shape (3,)
        Drawn vertical.
    """
    faces, owner = boundary_triangles(tets)
    up = np.asarray(long_axis, dtype=float)
    right = np.cross(up, view_axis)
    right /= np.linalg.norm(right)
    frame = np.column_stack([right, view_axis, up])
    centre = points_mm.mean(axis=0)
    local = (points_mm - centre) @ frame
    centroids = (points_mm[tets[:, :4]].mean(axis=1) - centre) @ frame
    cmap = plt.get_cmap("jet")
    # Orthographic side view drawn in 2-D, far triangles first (painter's algorithm): a 3-D axes
    # would shrink a bone ten times longer than wide to a sliver of the panel.
    order = np.argsort(-local[faces, 1].mean(axis=1), kind="stable")
    outline = local[faces[order]][:, :, [0, 2]]
    fig, axes = plt.subplots(
        1, len(panels), figsize=(2.6 * len(panels) + 0.6, 8.0), squeeze=False, layout="constrained"
    )
    for ax, (title, values) in zip(axes[0], panels):
        surface = values[owner]
        norm = matplotlib.colors.Normalize(vmin=float(surface.min()), vmax=float(surface.max()))
        ax.add_collection(PolyCollection(outline, facecolors=cmap(norm(surface[order])), linewidths=0))
        peak = int(np.argmax(values))
        ax.plot(*centroids[peak, [0, 2]], marker="*", markersize=16, color="white", markeredgecolor="black")
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.set_title(f"{title}\npeak {values[peak]:.3g} (★)\n(distal end up)", fontsize=9)
        fig.colorbar(
            matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax, shrink=0.6, label=colorbar_label, pad=0.02
        )
    save_figure(fig, path)


def write_fe_model_inp(
    path: str | os.PathLike,
    model: FEModel,
    history: LoadHistory,
    *,
    rayleigh_alpha_per_s: float = 0.0,
    rayleigh_beta_s: float = 0.0,
    output_every: int = 1,
) -> None:
    """Export our solver's model and load history as the ``ccx`` deck of :func:`model_deck`.

    Parameters
    ----------
    model : pipeline.fe.model.FEModel
        Assembled model: its nodes, C3D4/C3D10 cells, materials, fixed DOFs
        (all three of each fixed node) and unit-GRF load vector are written.
    history : pipeline.fe.loads.LoadHistory
        The resampled GRF on the solver's time grid (so ccx sees the same
        piecewise-linear load at the same instants) and its peak for the static step.
    rayleigh_alpha_per_s, rayleigh_beta_s : float
        Rayleigh coefficients of C = αM + βK, 1/s and s.
    output_every : int
        Print rate of the dynamic step, increments.
    """
    load = LoadCase(
        fixed_nodes=np.unique(model.fixed // 3),
        nodal_force_N=model.nodal(model.load_unit_N),
        time_s=history.t_s,
        grf_N=history.force_N,
    )
    analysis = Analysis(
        dt_s=history.dt_s,
        n_steps=len(history.t_s) - 1,
        rayleigh_alpha_per_s=rayleigh_alpha_per_s,
        rayleigh_beta_s=rayleigh_beta_s,
        static_grf_N=history.peak_N,
        output_every=output_every,
    )
    write_model_inp(path, model.node_coords_mm, model.cells, model.E_MPa, model.nu, model.density_t_mm3, load, analysis)


def write_fe_frequency_inp(path: str | os.PathLike, model: FEModel, n_modes: int) -> None:
    """Export our solver's model as the ``*FREQUENCY`` deck of :func:`frequency_deck`."""
    write_text(
        path,
        frequency_deck(
            model.node_coords_mm,
            model.cells,
            model.E_MPa,
            model.nu,
            model.density_t_mm3,
            np.unique(model.fixed // 3),
            n_modes,
        ),
    )
