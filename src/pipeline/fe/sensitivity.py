"""How the paper-literal (radial-neck) results depend on the loaded band: shifted and resized, static.

The band is located on the geometry (:func:`pipeline.fe.protocols.neck_band_mm`); this table shows how
much σ_vM and ε_eq move when it is shifted by ``fe.radial_neck.sensitivity_offsets_mm`` or given the
lengths ``sensitivity_band_lengths_mm``. Static at the peak GRF: the cases are quasi-static (dynamic
amplification < 1 %), and one factorisation serves every band and direction.
"""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np
import pandas as pd

from pipeline.fe import boundary, loads, protocols, statistics
from pipeline.fe import model as fe_model
from pipeline.fe.errors import FEInputError
from pipeline.fe.solver import factorize, one_blas_thread
from pipeline.fe.strain_stress import equivalent_strain
from pipeline.io import write_csv

log = logging.getLogger(__name__)


def band_variants(neck: dict) -> list[tuple[float, float]]:
    """(offset, band length) pairs: each offset at the configured length, each length at the configured offset.

    Examples
    --------
    >>> band_variants({"offset_mm": 0.0, "band_length_mm": 10.0, "sensitivity_offsets_mm": [-5, 0, 5],
    ...                "sensitivity_band_lengths_mm": [5, 10]})
    [(0.0, 10.0), (-5.0, 10.0), (5.0, 10.0), (0.0, 5.0)]
    """
    base = (float(neck["offset_mm"]), float(neck["band_length_mm"]))
    out = [base]
    for offset in neck["sensitivity_offsets_mm"]:
        out.append((base[0] + float(offset), base[1]))
    for length in neck["sensitivity_band_lengths_mm"]:
        out.append((base[0], float(length)))
    return list(dict.fromkeys(out))


def band_sensitivity(arrays: dict, axes: dict, settings: dict, peaks_N: dict[float, float]) -> pd.DataFrame:
    """Static raw and robust σ_vM and ε_eq maxima per band variant and φ_arm.

    Parameters
    ----------
    arrays, axes : dict
        Mesh arrays and bone frame.
    settings : dict
        The validated ``fe`` block.
    peaks_N : dict
        φ_arm (degrees) → peak per-hand GRF (N) that loads it.

    Returns
    -------
    DataFrame
        One row per variant and angle; ``*_change`` relative to the configured band at the same angle.
    """
    model, _ = protocols.protocol_model(arrays, axes, settings, "radial_neck", 0.0)
    neck, _ = protocols.neck_band_mm(arrays, axes, settings["radial_neck"])
    margin = settings["robust"]["end_margin_mm"]
    rows = []
    with one_blas_thread():
        solve = factorize(model.K[model.free][:, model.free])
        for offset, length in band_variants(settings["radial_neck"]):
            centre = neck["neck_s_mm"] + offset
            band = (centre - 0.5 * length, centre + 0.5 * length)
            try:
                faces = protocols.band_load_faces(arrays, axes, band, model.fixed_end_mm)
            except FEInputError as err:
                log.warning("band shift %+g mm, length %g mm skipped: %s", offset, length, err)
                continue
            facets = boundary.facets_of_faces(model.basis.mesh, model.model_vertex(faces))
            banded = replace(model, load_patches=((facets, 1.0),), load_range_mm=band, load_facets=facets)
            for phi, peak_N in peaks_N.items():
                variant = banded.redirected(boundary.load_direction(axes, phi, settings["load_plane"]))
                eligible = variant.robust_elements(margin)
                u = np.zeros(model.basis.N)
                u[model.free] = peak_N * solve(variant.load_unit_N[model.free])
                eq = equivalent_strain((model.strain_op @ u).reshape(-1, 6), model.nu)
                vm = eq * model.E_MPa
                e_vm, e_eq = int(np.argmax(vm)), int(np.argmax(eq))
                rows.append(
                    {
                        "offset_mm": offset - settings["radial_neck"]["offset_mm"],
                        "band_length_mm": length,
                        "band_from_mm": band[0],
                        "band_to_mm": band[1],
                        "phi_arm_deg": float(phi),
                        "peak_grf_N": peak_N,
                        "max_von_mises_MPa": float(vm[e_vm]),
                        "von_mises_site_mm": float(model.length_mm - model.axial_mm[e_vm]),
                        "max_equiv_strain": float(eq[e_eq]),
                        "equiv_strain_site_mm": float(model.length_mm - model.axial_mm[e_eq]),
                        "robust_von_mises_MPa": (
                            statistics.robust_max(vm, model.volumes_mm3, eligible, settings["robust"])
                            if eligible.any()
                            else np.nan
                        ),
                    }
                )
    table = pd.DataFrame(rows)
    base = table[(table["offset_mm"] == 0.0) & (table["band_length_mm"] == settings["radial_neck"]["band_length_mm"])]
    for name in ("von_mises", "equiv_strain"):
        column = "max_von_mises_MPa" if name == "von_mises" else "max_equiv_strain"
        reference = table["phi_arm_deg"].map(dict(zip(base["phi_arm_deg"], base[column])))
        table[f"{name}_change"] = table[column] / reference - 1.0
    return table


def write_sensitivity(
    mesh_vtu: str, bone_axes_json: str, grf_csvs: list[str], phi_arm_deg: list[float], settings: dict, table_csv: str
) -> pd.DataFrame:
    """Read the mesh, axes and the GRF of each angle, write :func:`band_sensitivity` as CSV.

    Parameters
    ----------
    grf_csvs, phi_arm_deg : list
        The GRF file loading each angle, in the same order.
    """
    logging.getLogger("skfem").setLevel(logging.WARNING)
    arrays = fe_model.read_mesh(mesh_vtu)
    axes = fe_model.read_axes(bone_axes_json)
    peaks = {}
    for path, phi in zip(grf_csvs, phi_arm_deg, strict=True):
        _, force_N = loads.read_grf(path)
        peaks[float(phi)] = float(np.max(np.abs(force_N)))
    table = band_sensitivity(arrays, axes, settings, peaks)
    write_csv(table_csv, table)
    return table
