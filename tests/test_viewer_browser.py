"""The viewer page of a real workflow run in a real headless browser (Debian chromium, software WebGL).

The page is that of the session's clean run of the whole workflow on the reduced config (conftest.py's
``reduced_run``, which test_workflow_e2e.py checks too); it is opened from ``file://`` by Chromium through
playwright. ``VIEWER_HTML=<page>`` tests an existing page instead
(e.g. ``results/phantom/viewer.html`` of the default run) and ``VIEWER_SCREENSHOT=<png>`` keeps the
full-page screenshot (the README's ``docs/images/viewer.png`` is made so).
"""

from __future__ import annotations

import io
import os
import shutil
import time
from pathlib import Path

import matplotlib.image
import numpy as np
import pytest

pytestmark = pytest.mark.e2e

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--use-gl=angle",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
]
PAGE = "results/phantom/viewer.html"
MAX_PAGE_BYTES = 20_000_000
BACKGROUND = np.array([0xF4, 0xF5, 0xF7]) / 255.0


def _need_browser():
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        reason = "playwright is not installed (pip install -e '.[test]')"
    else:
        if Path(CHROMIUM).exists():
            return
        reason = f"{CHROMIUM} missing (apt-get install chromium; install.sh does)"
    if os.environ.get("CI"):
        pytest.fail(reason)
    pytest.skip(reason)


@pytest.fixture(scope="module")
def page_path(request) -> Path:
    _need_browser()
    given = os.environ.get("VIEWER_HTML")
    if given:
        return Path(given).resolve()
    return request.getfixturevalue("reduced_run") / PAGE


@pytest.fixture(scope="module")
def browser_page(page_path, tmp_path_factory):
    """The loaded page, with every console message, page error and request it produced."""
    from playwright.sync_api import sync_playwright

    log = {"console": [], "errors": [], "requests": []}
    with sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(
            str(tmp_path_factory.mktemp("chromium-profile")),
            executable_path=CHROMIUM,
            headless=True,
            args=CHROMIUM_ARGS,
            viewport={"width": 1280, "height": 900},
        )
        try:
            page = context.new_page()
            page.on("console", lambda m: log["console"].append((m.type, m.text)))
            page.on("pageerror", lambda e: log["errors"].append(str(e)))
            page.on("request", lambda r: log["requests"].append(r.url))
            started = time.perf_counter()
            page.goto(page_path.as_uri())
            page.wait_for_selector("body[data-ready=true]", state="attached", timeout=60_000)
            log["load_s"] = time.perf_counter() - started
            yield page, log
        finally:
            context.close()


def _pixels(locator) -> np.ndarray:
    return matplotlib.image.imread(io.BytesIO(locator.screenshot()), format="png")[..., :3]


def test_page_is_self_contained_and_small(page_path):
    text = page_path.read_text(encoding="utf-8")
    assert page_path.stat().st_size < MAX_PAGE_BYTES
    assert "Content-Security-Policy" in text and "default-src 'none'" in text
    for marker in ("http://", "https://"):
        # only inside licence comments or the CSP, never a resource the page would load
        assert f'src="{marker}' not in text and f'href="{marker}' not in text


def test_loads_without_console_error_or_network(browser_page, page_path):
    page, log = browser_page
    errors = [text for kind, text in log["console"] if kind == "error"] + log["errors"]
    assert errors == []
    assert set(log["requests"]) == {page_path.as_uri()}
    assert log["load_s"] < 30


def test_bone_canvas_is_drawn(browser_page):
    page, _ = browser_page
    pixels = _pixels(page.locator("#bone-view canvas"))
    differs = np.abs(pixels - BACKGROUND).max(axis=-1) > 0.04
    assert differs.mean() > 0.05, "the 3-D view is (nearly) blank"
    colours = np.unique((pixels[differs] * 255).round().astype(int), axis=0)
    assert len(colours) > 50


def test_time_slider_changes_the_colours(browser_page):
    page, _ = browser_page
    page.select_option("#field", "von_mises_MPa")
    page.select_option("#deform", "0")  # undeformed: only the colours can change
    # frame of the robust σ_vM peak of the shown case: the slider is moved there from the start, by keyboard
    peak = page.evaluate(
        """() => { const c = window.viewer.data.cases[window.viewer.bone.state.caseIndex];
        const t = c.peaks.von_mises_MPa.t_s; let best = 0;
        c.t_s.forEach((s, k) => { if (Math.abs(s - t) < Math.abs(c.t_s[best] - t)) best = k; }); return best; }"""
    )
    assert peak > 0
    page.locator("#time").focus()
    page.keyboard.press("Home")
    first = _pixels(page.locator("#bone-view canvas"))
    readout_first = page.locator("#time-readout").inner_text()
    for _ in range(peak):
        page.keyboard.press("ArrowRight")
    assert page.locator("#time").input_value() == str(peak)
    at_peak = _pixels(page.locator("#bone-view canvas"))
    assert page.locator("#time-readout").inner_text() != readout_first
    bone = np.abs(first - BACKGROUND).max(axis=-1) > 0.04
    changed = np.abs(first - at_peak).max(axis=-1) > 0.1
    assert changed[bone].mean() > 0.01, "moving the time slider did not change the rendered colours"


def test_switching_the_field_changes_the_legend(browser_page):
    page, _ = browser_page
    page.select_option("#field", "von_mises_MPa")
    stress = page.locator("#legend").inner_text()
    page.select_option("#field", "E_MPa")
    modulus = page.locator("#legend").inner_text()
    page.select_option("#field", "equiv_strain")
    strain = page.locator("#legend").inner_text()
    assert "von Mises" in stress and "Young" in modulus and "strain" in strain
    assert len({stress, modulus, strain}) == 3


def test_case_selector_lists_every_case(browser_page, page_path):
    page, _ = browser_page
    options = page.locator("#case option").all_inner_texts()
    folders = sorted(p.parent.name for p in (page_path.parent / "fe").glob("*/summary.json"))
    names = [option.split(" ")[0] for option in options]
    if folders:  # a page beside its results (not a copy elsewhere)
        assert sorted(names) == folders
    page.select_option("#case", str(len(names) - 1))
    assert page.locator("#peak-info").inner_text().startswith(names[-1])
    page.select_option("#case", "0")


def test_ct_planes_show_the_ct_and_the_contour(browser_page):
    page, _ = browser_page
    for plane in ("axial", "coronal", "sagittal"):
        pixels = _pixels(page.locator(f"#ct-{plane}"))
        grey = np.abs(pixels[..., 0] - pixels[..., 1]) < 0.02
        assert pixels[grey].std() > 0.05, f"{plane}: no CT"
        red = (pixels[..., 0] > 0.8) & (pixels[..., 1] < 0.4) & (pixels[..., 2] < 0.4)
        assert red.sum() > 20, f"{plane}: no segmentation contour"


def test_fall_stick_figure_moves_with_its_slider(browser_page):
    page, _ = browser_page
    stick = page.locator("#stick")
    page.locator("#fall-time").focus()
    page.keyboard.press("Home")
    start = _pixels(stick)
    page.keyboard.press("End")
    end = _pixels(stick)
    assert (np.abs(start - end).max(axis=-1) > 0.1).mean() > 0.005
    scenarios = page.locator("#scenario option").all_inner_texts()
    assert len(scenarios) >= 2


def test_full_page_screenshot(browser_page, tmp_path):
    page, _ = browser_page
    page.select_option("#field", "von_mises_MPa")
    page.select_option("#deform", "auto")
    # the whole-bone cantilever at 15° where there is one (the README's picture), else the first case
    names = [option.split(" ")[0] for option in page.locator("#case option").all_inner_texts()]
    shown = next((i for i, name in enumerate(names) if "distal_articular" in name and name.endswith("15")), 0)
    page.select_option("#case", str(shown))
    page.evaluate("window.viewer.bone.showPeak(); window.viewer.fall.showPeak(); document.activeElement.blur()")
    shot = tmp_path / "viewer.png"
    page.screenshot(path=str(shot), full_page=True)
    assert shot.stat().st_size > 50_000
    keep = os.environ.get("VIEWER_SCREENSHOT")
    if keep:
        shutil.copyfile(shot, keep)
