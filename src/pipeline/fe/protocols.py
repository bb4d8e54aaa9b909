"""Load protocols: where the bone is held and where the GRF enters it (``fe.load_protocols``).

- ``radial_neck`` – the paper's §6.2 read literally: the proximal ``fixed_length_mm`` fixed (elbow), the
  GRF spread by area over a band of ``radial_neck.band_length_mm`` centred on the radial neck, the
  narrowest section distal to the radial head (:func:`pipeline.fe.sites.radial_neck`). The loaded length
  of bone is the few millimetres between head and neck: what the paper's Table 3 would measure if it is
  literal. Its Table 3 is ``table3.csv``.
- ``distal_articular`` – the same fixation with the GRF on the distal articular end (faces within
  ``load_length_mm`` of the distal end): the whole radius as a 24 cm cantilever.
- ``physiological`` – a fall on the outstretched hand as tested by Burkhart et al. (2012): the distal
  ``physiological.segment_length_mm`` of the radius, potted (nodes within ``pot_depth_mm`` of the cut
  fixed), loaded through the scaphoid and lunate fossae (``scaphoid_fraction`` of the force on the
  scaphoid fossa) located on the distal articular surface (:func:`pipeline.fe.sites.fossae`).

In every protocol the force is compressive, tilted by φ_arm from the long axis toward ``load_plane``
(:func:`pipeline.fe.boundary.load_direction`); at φ_arm = 0 the physiological protocol is Burkhart's
axial impact.
"""

from __future__ import annotations

import numpy as np

from pipeline.fe import sites
from pipeline.fe.errors import FEInputError
from pipeline.fe.model import FEModel, build_model

LOAD_PROTOCOLS = ("radial_neck", "distal_articular", "physiological")
#: The protocol that reproduces the paper's Table 3 (written to ``table3.csv``).
PAPER_LITERAL = "radial_neck"


def table3_name(load_protocol: str) -> str:
    """File stem of a protocol's Table 3: ``table3`` for the paper-literal one, ``table3_<protocol>`` else."""
    return "table3" if load_protocol == PAPER_LITERAL else f"table3_{load_protocol}"


def neck_band_mm(arrays: dict, axes: dict, neck: dict) -> tuple[dict, tuple[float, float]]:
    """The radial neck of the mesh and the axial extent (mm) of the loaded band around it.

    Parameters
    ----------
    neck : dict
        The ``fe.radial_neck`` block: ``search_pct``, ``smoothing_mm``, ``profile_step_mm``,
        ``band_length_mm``, ``offset_mm``.
    """
    s, area = sites.area_profile(arrays["points_mm"], arrays["tets"], axes, neck["profile_step_mm"])
    found = sites.radial_neck(s, area, float(axes["length_mm"]), neck["search_pct"], neck["smoothing_mm"])
    centre = found["neck_s_mm"] + neck["offset_mm"]
    return found, (centre - 0.5 * neck["band_length_mm"], centre + 0.5 * neck["band_length_mm"])


def band_load_faces(arrays: dict, axes: dict, band_mm: tuple[float, float], fixed_end_mm: float) -> np.ndarray:
    """Boundary triangles (vertex indices) lying in the axial band; the band must be clear of the fixed region."""
    if band_mm[0] <= fixed_end_mm:
        raise FEInputError(
            f"config key fe.radial_neck.offset_mm: the loaded band {band_mm[0]:.1f}–{band_mm[1]:.1f} mm from the "
            f"proximal end reaches into the fixed region (up to {fixed_end_mm:g} mm, fe.fixed_length_mm)"
        )
    faces, _ = sites.boundary_faces(arrays["points_mm"], arrays["tets"])
    chosen = sites.band_faces(faces, sites.axial_mm(arrays["points_mm"], axes), *band_mm)
    if chosen.size == 0:
        raise FEInputError(
            f"config key fe.radial_neck.band_length_mm: no boundary face lies in {band_mm[0]:.1f}–{band_mm[1]:.1f} mm"
        )
    return faces[chosen]


def protocol_model(
    arrays: dict, axes: dict, settings: dict, load_protocol: str, phi_arm_deg: float, source: str = "mesh"
) -> tuple[FEModel, dict]:
    """Assemble the model of one load protocol.

    The physiological protocol's bow (lateral side) is measured on the whole bone, before it is cut.

    Parameters
    ----------
    arrays : dict
        Mesh arrays (:func:`pipeline.fe.model.read_mesh`).
    axes : dict
        Bone frame of the whole bone (``bone_axes.json``).
    settings : dict
        The validated ``fe`` block.
    load_protocol : {"radial_neck", "distal_articular", "physiological"}
    phi_arm_deg : float

    Returns
    -------
    model : FEModel
    site : dict
        Where the load and the fixation are (mm from the proximal end), for the case summary.
    """
    common = dict(
        axes=axes,
        element_order=settings["element_order"],
        phi_arm_deg=phi_arm_deg,
        load_plane=settings["load_plane"],
        source=source,
    )
    fixed_mm = settings["fixed_length_mm"]
    if load_protocol == "distal_articular":
        model = build_model(**arrays, fixed_length_mm=fixed_mm, load_length_mm=settings["load_length_mm"], **common)
        site = {"fixed_to_mm": fixed_mm}
    elif load_protocol == "radial_neck":
        found, band = neck_band_mm(arrays, axes, settings["radial_neck"])
        faces = band_load_faces(arrays, axes, band, fixed_mm)
        model = build_model(**arrays, fixed_length_mm=fixed_mm, load_faces=[(faces, 1.0)], load_range_mm=band, **common)
        site = {"fixed_to_mm": fixed_mm, "band_from_mm": band[0], "band_to_mm": band[1], **found}
    elif load_protocol == "physiological":
        physio = settings["physiological"]
        whole_lateral, bow = sites.lateral_direction(arrays["points_mm"], arrays["tets"], axes, physio["lateral"])
        segment = sites.distal_segment(arrays, axes, physio["segment_length_mm"])
        cut = segment.pop("cut_s_mm")
        faces, normals = sites.boundary_faces(segment["points_mm"], segment["tets"])
        articular = sites.articular_faces(
            segment["points_mm"], faces, normals, axes, physio["articular_depth_mm"], physio["articular_max_angle_deg"]
        )
        found = sites.fossae(segment["points_mm"], faces, articular, axes, whole_lateral, bow)
        found["lateral_rule"] = sites.resolved_lateral_rule(axes, physio["lateral"])
        share = physio["scaphoid_fraction"]
        patches = [(faces[found["scaphoid"]], share), (faces[found["lunate"]], 1.0 - share)]
        model = build_model(
            **segment,
            fixed_length_mm=physio["pot_depth_mm"],
            fixed_from_mm=cut,
            fixed_key="fe.physiological.pot_depth_mm",
            load_faces=patches,
            **common,
        )
        site = {
            "cut_mm": cut,
            "fixed_to_mm": cut + physio["pot_depth_mm"],
            "articular_from_mm": model.load_range_mm[0],
            # the bow on record also where the ulna set the side
            "bow_mm": bow
            if np.isfinite(bow)
            else float(np.linalg.norm(sites.bow_mm(arrays["points_mm"], arrays["tets"], axes))),
            **{k: v for k, v in found.items() if k not in ("scaphoid", "lunate")},
        }
    else:
        raise FEInputError(f"config key fe.load_protocols: unknown protocol {load_protocol!r} ({LOAD_PROTOCOLS})")
    site["load_from_mm"], site["load_to_mm"] = model.load_range_mm
    return model, site
