"""``results/<dataset>/viewer.html``: one page holding its data and the viewer's JavaScript bundle.

The page loads nothing: the data is a JSON block in the page (arrays gzip + base64, see
:mod:`pipeline.viewer.encode`), the code is the bundle built from ``workflow/viewer/`` (three.js,
MIT, bundled by esbuild; docs/decisions.md, "Viewer"), and a Content-Security-Policy forbids every
fetch, so it works from ``file://`` without a network.
"""

from __future__ import annotations

import json
import logging
import time
from pathlib import Path

from pipeline.atomic import atomic_path
from pipeline.fe.model import read_axes
from pipeline.viewer.data import FIELDS, ct_view, fall_view, fe_case_view

log = logging.getLogger(__name__)

#: Nothing may be fetched: inline script and style, images only from data/blob URLs made by the page.
CSP = "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:"

TEMPLATE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="{csp}">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
</head>
<body>
<div id="app"><p id="loading">Loading the viewer… (it needs JavaScript and WebGL)</p></div>
<script id="viewer-data" type="application/json">{data}</script>
<script>{bundle}</script>
</body>
</html>
"""


def page_data(
    dataset: str,
    bone_axes_json: str | Path,
    volume_nrrd: str | Path,
    mask_nrrd: str | Path,
    cases: dict[str, dict[str, str | Path]],
    grf_csvs: dict[str, str | Path],
    subject: dict,
    fracture_threshold_N: float,
    fe_settings: dict,
) -> dict:
    """Everything the page shows, as one JSON-ready dict (arguments as in :func:`write_viewer`)."""
    axes = read_axes(bone_axes_json)
    case_views = []
    for name, files in cases.items():
        summary = json.loads(Path(files["summary"]).read_text())
        case_views.append(
            fe_case_view(name, summary, files["history"], files["series"], files["peaks"], axes, fe_settings)
        )
        log.info("case %s: %d frames", name, case_views[-1]["t_s"]["shape"][0])
    if not case_views:
        raise ValueError("the viewer needs at least one FE case (config key fe.phi_arm_deg is empty)")
    return {
        "dataset": dataset,
        "fields": {
            key: {"label": label, "unit": unit, "colormap": cmap} for key, (label, unit, cmap) in FIELDS.items()
        },
        "bone": {"length_mm": float(axes["length_mm"])},
        "cases": case_views,
        "ct": ct_view(volume_nrrd, mask_nrrd),
        "fall": fall_view(grf_csvs, subject, fracture_threshold_N, default=fe_settings.get("paper_scenario")),
    }


def render_page(data: dict, bundle: str) -> str:
    """The HTML text: ``data`` as an inline JSON block, ``bundle`` as an inline script."""
    if "</script" in bundle.lower():
        raise ValueError("the viewer bundle contains '</script' and cannot be inlined")
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    title = f"radius-fall-fe viewer: {data['dataset']}"
    return TEMPLATE.format(csp=CSP, title=title, data=text, bundle=bundle.strip())


def write_viewer(
    html: str | Path,
    dataset: str,
    bone_axes_json: str | Path,
    volume_nrrd: str | Path,
    mask_nrrd: str | Path,
    cases: dict[str, dict[str, str | Path]],
    grf_csvs: dict[str, str | Path],
    subject: dict,
    fracture_threshold_N: float,
    fe_settings: dict,
    bundle_js: str | Path,
) -> int:
    """Write the viewer page of one dataset.

    Parameters
    ----------
    html : path
        ``results/<dataset>/viewer.html``.
    dataset : str
        Dataset name (page title).
    bone_axes_json : path
        ``mesh/bone_axes.json`` (the bone frame the page draws in).
    volume_nrrd, mask_nrrd : path
        ``ct/volume.nrrd`` and ``segmentation/radius_mask.nrrd``.
    cases : dict
        FE case name → ``{"summary", "history", "series", "peaks"}`` paths of its outputs, in the
        order the selector lists them. Each case's surface and E come from its ``peaks.vtu``.
    grf_csvs : dict
        Fall scenario name → ``grf.csv``.
    subject : dict
        ``fall.subject`` (segment lengths of the stick figure).
    fracture_threshold_N : float
        ``fall.fracture_threshold_per_hand_N``.
    fe_settings : dict
        The ``fe`` block (``load_plane``, ``fixed_length_mm``, ``load_length_mm``, ``paper_scenario``).
    bundle_js : path
        ``workflow/viewer/dist/viewer.js``.

    Returns
    -------
    int
        Size of the page in bytes.
    """
    started = time.perf_counter()
    data = page_data(
        dataset,
        bone_axes_json,
        volume_nrrd,
        mask_nrrd,
        cases,
        grf_csvs,
        subject,
        fracture_threshold_N,
        fe_settings,
    )
    text = render_page(data, Path(bundle_js).read_text(encoding="utf-8"))
    encoded = text.encode("utf-8")
    with atomic_path(html) as tmp:
        tmp.write_bytes(encoded)
    size = len(encoded)
    log.info("%s: %.2f MB written in %.1f s", html, size / 1e6, time.perf_counter() - started)
    return size
