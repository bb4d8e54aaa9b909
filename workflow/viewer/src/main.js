// Entry point of the viewer bundle: reads the page's JSON block, builds the three panels
// (bone + transient, CT + segmentation, fall), and sets document.body.dataset.ready when drawn.

import { REVISION } from "three";

import { BoneView, PEAK_COLOURS } from "./bone.js";
import { drawLegend, formatValue } from "./colormap.js";
import { CtView } from "./ct.js";
import { decodeTree } from "./decode.js";
import { FallView } from "./fall.js";
import { drawPlot, interpolate } from "./plot.js";
import { CSS } from "./style.js";

const $ = (id) => document.getElementById(id);
const esc = (text) => String(text).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);

function layout(data) {
  const fieldOptions = Object.entries(data.fields)
    .map(([key, f]) => `<option value="${key}"${key === "von_mises_MPa" ? " selected" : ""}>${esc(f.label)}</option>`)
    .join("");
  const caseOptions = data.cases
    .map((c, i) => `<option value="${i}">${esc(c.name)} (φ_arm = ${c.phi_arm_deg}°, peak GRF ${c.peak_grf_N.toFixed(0)} N)</option>`)
    .join("");
  const scenarioOptions = data.fall.scenarios
    .map((s) => `<option value="${esc(s.name)}"${s.name === data.fall.default ? " selected" : ""}>${esc(s.name)}</option>`)
    .join("");
  $("app").innerHTML = `
<h1>Radius under a forward fall: dataset <code>${esc(data.dataset)}</code></h1>
<p class="lead">Transient FE of the radius (paper §6) under the ground reaction force of the broomstick fall
model (§3–5). Drag to rotate, scroll to zoom, right-drag to pan.</p>
<h2>Bone: fields over the transient</h2>
<div class="controls">
  <label>field <select id="field">${fieldOptions}</select></label>
  <label>case <select id="case">${caseOptions}</select></label>
  <label>deformation <select id="deform"><option value="auto" selected>auto (largest = 10 % of the bone length)</option>
    <option value="0">none</option><option value="1">true scale (×1)</option></select></label>
</div>
<div class="controls">
  <button id="play" type="button">▶ play</button>
  <label>time <input type="range" id="time" min="0" max="0" step="1" value="0"></label>
  <span id="time-readout" class="readout"></span>
</div>
<div class="bone-row"><div class="bone-wrap"><div id="bone-view"></div></div>
<div class="side"><div id="legend"></div><div id="peak-info"></div></div></div>
<canvas id="grf-plot" class="plot"></canvas>
<p class="note">Colours are element values on the boundary faces (4-node corner mesh of the 10-node model, every exported
frame). σ_vM and ε_eq are scaled from 0 to the case's robust peak (brighter than the top colour = above it, e.g. at the
fixed end). Grey box: fixed region; orange box: loaded region; arrow: GRF direction, length ∝ GRF(t).</p>
<h2>CT and segmentation</h2>
<p class="note">CT around the segmented radius (grey: ${data.ct.window_hu[0]} to ${data.ct.window_hu[1]} HU),
radius mask contour in red; click a plane to move the other two.</p>
<div id="ct-planes"></div>
<h2>Fall (paper Fig 7): stick figure and GRF</h2>
<div class="controls">
  <label>scenario <select id="scenario">${scenarioOptions}</select></label>
  <button id="fall-play" type="button">▶ play</button>
  <label>time <input type="range" id="fall-time" min="0" max="0" step="1" value="0"></label>
</div>
<div class="fall-row"><canvas id="stick"></canvas><div class="fall-plot-wrap"><canvas id="fall-plot" class="plot"></canvas></div></div>
<p class="note">Body 1 (ankle to shoulder, thick) and the arms (thin); grey: ten snapshots from the trip to the peak
GRF as in Fig 7; red arrow: GRF per hand. The slider steps through the stored samples (5 ms before contact, 0.5 ms
after it), so playback is slowed down during the impact.</p>
<footer>Self-contained page written by the radius-fall-fe workflow (rule <code>viewer</code>); rendering by three.js r${REVISION}
(MIT licence). No network access is needed or made.</footer>`;
}

function boneApp(data) {
  const view = new BoneView($("bone-view"), data.bone.length_mm);
  const state = { field: $("field").value, caseIndex: 0, frame: 0, deform: "auto" };
  let values = null;
  let displacement = null;
  const currentCase = () => data.cases[state.caseIndex];
  const deformScale = (c) => {
    if (state.deform === "auto") return c.max_displacement_mm > 0 ? (0.1 * view.length) / c.max_displacement_mm : 0;
    return Number(state.deform);
  };

  function update() {
    const c = currentCase();
    const k = state.frame;
    const surface = c.surface;
    const nTriangles = surface.triangles.length / 3;
    const nVertices = surface.vertices_mm.length / 3;
    if (!values || values.length !== nTriangles) values = new Float32Array(nTriangles);
    if (!displacement || displacement.length !== 3 * nVertices) displacement = new Float32Array(3 * nVertices);
    view.setSurface(surface, c.fixed_mm, c.load_mm);
    const fieldInfo = data.fields[state.field];
    let min;
    let max;
    let over = false;
    if (state.field === "E_MPa") {
      values.set(surface.E_MPa);
      [min, max] = [Infinity, -Infinity];
      for (const e of surface.E_MPa) [min, max] = [Math.min(min, e), Math.max(max, e)];
    } else {
      const f = c.fields[state.field];
      for (let t = 0; t < nTriangles; t++) values[t] = f.q[k * nTriangles + t] * f.scale;
      [min, max, over] = [0, c.peaks[state.field].value, true];
    }
    const u = c.displacement;
    for (let i = 0; i < nVertices * 3; i++) displacement[i] = u.q[k * nVertices * 3 + i] * u.scale;
    const scale = deformScale(c);
    const sites = {};
    for (const [field, peak] of Object.entries(c.peaks)) {
      sites[field] = [0, 1, 2].map((a) => peak.site_mm[a] + scale * peak.displacement_mm[3 * k + a]);
    }
    const t = c.t_s[k];
    const grf = interpolate(c.history.t_s, c.history.grf_N, t);
    view.show({
      values,
      colormap: fieldInfo.colormap,
      min,
      max,
      displacement,
      scale,
      sites,
      grf: { direction: c.load_direction, fraction: c.peak_grf_N > 0 ? grf / c.peak_grf_N : 0 },
    });
    drawLegend($("legend"), {
      title: fieldInfo.label,
      unit: fieldInfo.unit,
      colormap: fieldInfo.colormap,
      min,
      max,
      over,
      note: over
        ? `top colour: ${c.peaks[state.field].robust ? "robust peak" : "peak"} of ${c.name}`
        : "per element (eq. 6.1)",
    });
    $("time-readout").textContent =
      `t = ${(1000 * t).toFixed(1)} ms after hand contact · GRF ${grf.toFixed(0)} N · deformation ×${+scale.toPrecision(2)}`;
    const vm = c.peaks.von_mises_MPa;
    const eq = c.peaks.equiv_strain;
    const swatch = (field) => `<span class="swatch" style="background:#${PEAK_COLOURS[field].toString(16).padStart(6, "0")}"></span>`;
    const where = (p) =>
      `${(1000 * p.t_s).toFixed(1)} ms` + (p.site_pct === null ? "" : `, ${p.site_pct.toFixed(0)} % from the distal end`) +
      (p.region ? ` (${esc(p.region)})` : "");
    const frequency = c.first_frequency_Hz === null ? "" : `; first mode ${c.first_frequency_Hz.toFixed(0)} Hz`;
    $("peak-info").innerHTML =
      `<b>${esc(c.name)}</b>, φ_arm = ${c.phi_arm_deg}°<br>${vm.robust ? "robust peaks (away from the fixed and loaded regions)" : "peaks"}:<br>` +
      `${swatch("von_mises_MPa")}σ_vM ${formatValue(vm.value, "MPa")} at ${where(vm)}<br>` +
      `${swatch("equiv_strain")}ε_eq ${formatValue(eq.value, "")} at ${where(eq)}<br>` +
      `element maximum σ_vM ${formatValue(vm.raw_value, "MPa")}${frequency}<br>` +
      `t = ${(1000 * t).toFixed(1)} ms (frame ${k + 1} of ${c.t_s.length})`;
    drawPlot($("grf-plot"), {
      xLabel: "time after hand contact [ms]",
      yLabel: "GRF per hand [N]",
      xRange: [c.history.t_s[0], c.history.t_s[c.history.t_s.length - 1]],
      xScale: 1000,
      series: [{ x: c.history.t_s, y: c.history.grf_N, color: "#1f77b4", width: 2 }],
      vlines: [{ x: vm.t_s, color: "#d81b60", label: "robust σ_vM peak" }],
      marker: t,
    });
  }

  function setCase(index) {
    state.caseIndex = index;
    const c = currentCase();
    const slider = $("time");
    slider.max = String(c.t_s.length - 1);
    state.frame = Math.min(state.frame, c.t_s.length - 1);
    slider.value = String(state.frame);
    update();
  }

  $("field").addEventListener("change", () => {
    state.field = $("field").value;
    update();
  });
  $("case").addEventListener("change", () => setCase(Number($("case").value)));
  $("deform").addEventListener("change", () => {
    state.deform = $("deform").value;
    update();
  });
  $("time").addEventListener("input", () => {
    state.frame = Number($("time").value);
    update();
  });
  let timer = null;
  $("play").addEventListener("click", () => {
    if (timer) {
      clearInterval(timer);
      timer = null;
      $("play").textContent = "▶ play";
      return;
    }
    $("play").textContent = "❚❚ pause";
    timer = setInterval(() => {
      state.frame = (state.frame + 1) % currentCase().t_s.length;
      $("time").value = String(state.frame);
      update();
    }, 120);
  });
  window.addEventListener("resize", () => update());
  // the frame nearest the robust σ_vM peak of the current case
  function showPeak() {
    const c = currentCase();
    const t = c.peaks.von_mises_MPa.t_s;
    let best = 0;
    for (let k = 0; k < c.t_s.length; k++) if (Math.abs(c.t_s[k] - t) < Math.abs(c.t_s[best] - t)) best = k;
    state.frame = best;
    $("time").value = String(best);
    update();
  }
  setCase(0);
  showPeak();
  return { view, state, update, setCase, showPeak };
}

function fallApp(data) {
  const fall = data.fall;
  if (!fall.scenarios.length) return null;
  const view = new FallView($("stick"), $("fall-plot"), fall);
  const slider = $("fall-time");
  let scenario = null;
  const draw = () => view.draw(scenario.t_s[Number(slider.value)]);
  const select = () => {
    scenario = fall.scenarios.find((s) => s.name === $("scenario").value) || fall.scenarios[0];
    view.setScenario(scenario);
    slider.max = String(scenario.t_s.length - 1);
    showPeak();
  };
  const showPeak = () => {
    let peak = 0;
    for (let i = 0; i < scenario.t_s.length; i++) if (scenario.grf_per_hand_N[i] > scenario.grf_per_hand_N[peak]) peak = i;
    slider.value = String(peak);
    draw();
  };
  $("scenario").addEventListener("change", select);
  slider.addEventListener("input", draw);
  let timer = null;
  $("fall-play").addEventListener("click", () => {
    if (timer) {
      clearInterval(timer);
      timer = null;
      $("fall-play").textContent = "▶ play";
      return;
    }
    $("fall-play").textContent = "❚❚ pause";
    timer = setInterval(() => {
      slider.value = String((Number(slider.value) + 2) % scenario.t_s.length);
      draw();
    }, 30);
  });
  window.addEventListener("resize", draw);
  select();
  return { view, select, showPeak };
}

async function main() {
  const style = document.createElement("style");
  style.textContent = CSS;
  document.head.appendChild(style);
  const data = await decodeTree(JSON.parse($("viewer-data").textContent));
  layout(data);
  const bone = boneApp(data);
  const ct = new CtView($("ct-planes"), data.ct);
  const fall = fallApp(data);
  window.viewer = { data, bone, ct, fall };
  document.body.dataset.ready = "true";
}

main().catch((error) => {
  console.error(error);
  const app = $("app");
  if (app) app.insertAdjacentHTML("afterbegin", `<p class="error">The viewer failed: ${esc(error.message)}</p>`);
});
