"""Files for ParaView, CalculiX and people: VTU/PVD series, ``ccx`` decks of the model, Fig 12/13-like figures."""

from __future__ import annotations

import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

from pipeline.atomic import atomic_path, write_text  # noqa: E402
from pipeline.calculix.inp import Analysis, LoadCase, frequency_deck, write_model_inp  # noqa: E402
from pipeline.fe.loads import LoadHistory  # noqa: E402
from pipeline.fe.model import FEModel  # noqa: E402
from pipeline.io import save_figure  # noqa: E402


def write_vtu(path: str | Path, points_mm: np.ndarray, tets: np.ndarray, point_data: dict, cell_data: dict) -> None:
    """Write a 4-node-tet VTU (binary, zlib) with point and cell fields."""
    mesh = meshio.Mesh(
        points_mm,
        [("tetra", tets)],
        point_data=point_data,
        cell_data={name: [np.asarray(values)] for name, values in cell_data.items()},
    )
    with atomic_path(path) as tmp:
        meshio.write(tmp, mesh, file_format="vtu")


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
