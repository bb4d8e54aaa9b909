// The broomstick fall of the paper's Fig 7, animated: body 1 (ankle → shoulder, θ1 from the ground) and
// the arms (shoulder → hand, at θ2 to the body), the GRF arrow at the hand, and the GRF curve under it.

import { drawPlot, interpolate } from "./plot.js";

const RAD = Math.PI / 180;

export function pose(l1, l2, theta1Deg, theta2Deg) {
  const t1 = theta1Deg * RAD;
  const arm = t1 + theta2Deg * RAD - Math.PI; // absolute arm angle (pipeline.fall.figures.stick_figure)
  const shoulder = [l1 * Math.cos(t1), l1 * Math.sin(t1)];
  const hand = [shoulder[0] + l2 * Math.cos(arm), shoulder[1] + l2 * Math.sin(arm)];
  const head = [shoulder[0] + 0.12 * Math.cos(t1), shoulder[1] + 0.12 * Math.sin(t1)];
  return { shoulder, hand, head };
}

export class FallView {
  constructor(stickCanvas, plotCanvas, fall) {
    this.stick = stickCanvas;
    this.plot = plotCanvas;
    this.fall = fall;
  }

  setScenario(scenario) {
    this.scenario = scenario;
    // world window: every pose of this scenario and the ground
    const { l1_m: l1, l2_m: l2 } = this.fall;
    let xmin = -0.25;
    let xmax = 0.25;
    let ymax = 0.3;
    const n = scenario.t_s.length;
    for (let i = 0; i < n; i += Math.max(1, Math.floor(n / 200))) {
      const p = pose(l1, l2, scenario.theta1_deg[i], scenario.theta2_deg[i]);
      for (const q of [p.shoulder, p.hand, p.head]) {
        xmin = Math.min(xmin, q[0] - 0.15);
        xmax = Math.max(xmax, q[0] + 0.15);
        ymax = Math.max(ymax, q[1] + 0.15);
      }
    }
    this.world = { xmin, xmax, ymin: -0.08, ymax };
  }

  // state at time t (s from the trip)
  at(t) {
    const s = this.scenario;
    const theta1 = interpolate(s.t_s, s.theta1_deg, t);
    const theta2 = interpolate(s.t_s, s.theta2_deg, t);
    const grf = interpolate(s.t_s, s.grf_per_hand_N, t);
    return { theta1, theta2, grf, ...pose(this.fall.l1_m, this.fall.l2_m, theta1, theta2) };
  }

  draw(t) {
    const canvas = this.stick;
    const dpr = window.devicePixelRatio || 1;
    const width = canvas.clientWidth || 400;
    const height = canvas.clientHeight || 300;
    canvas.width = Math.round(width * dpr);
    canvas.height = Math.round(height * dpr);
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "#fbfbfc";
    ctx.fillRect(0, 0, width, height);
    const w = this.world;
    const scale = Math.min((width - 20) / (w.xmax - w.xmin), (height - 20) / (w.ymax - w.ymin));
    const ox = 10 + ((width - 20) - scale * (w.xmax - w.xmin)) / 2 - scale * w.xmin;
    const oy = height - 10 - ((height - 20) - scale * (w.ymax - w.ymin)) / 2 + scale * w.ymin;
    const X = (p) => ox + scale * p[0];
    const Y = (p) => oy - scale * p[1];
    ctx.strokeStyle = "#333";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(0, Y([0, 0]));
    ctx.lineTo(width, Y([0, 0]));
    ctx.stroke();
    const figure = (state, alpha, trail) => {
      ctx.globalAlpha = alpha;
      ctx.strokeStyle = trail ? "#7b8794" : "#1f3a93";
      ctx.lineCap = "round";
      ctx.lineWidth = trail ? 2 : 5;
      ctx.beginPath();
      ctx.moveTo(X([0, 0]), Y([0, 0]));
      ctx.lineTo(X(state.shoulder), Y(state.shoulder));
      ctx.stroke();
      ctx.lineWidth = trail ? 1 : 3;
      ctx.strokeStyle = trail ? "#7b8794" : "#e67e22";
      ctx.beginPath();
      ctx.moveTo(X(state.shoulder), Y(state.shoulder));
      ctx.lineTo(X(state.hand), Y(state.hand));
      ctx.stroke();
      ctx.lineWidth = trail ? 1 : 2;
      ctx.strokeStyle = trail ? "#7b8794" : "#1f3a93";
      ctx.beginPath();
      ctx.arc(X(state.head), Y(state.head), 0.1 * scale, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.globalAlpha = 1;
    };
    // Fig 7-like snapshots from the trip to the peak force, then the current pose
    const s = this.scenario;
    for (let k = 0; k < 10; k++) figure(this.at((s.t_peak_s * k) / 9), 0.28, true);
    const state = this.at(t);
    figure(state, 1, false);
    if (state.grf > 0) {
      const length = (0.25 * state.grf) / Math.max(this.fall.threshold_N, s.peak_N);
      const tip = [state.hand[0], Math.max(state.hand[1], 0)];
      ctx.strokeStyle = "#d62728";
      ctx.fillStyle = "#d62728";
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.moveTo(X(tip), Y([tip[0], tip[1] - length]));
      ctx.lineTo(X(tip), Y(tip));
      ctx.stroke();
      ctx.beginPath();
      ctx.moveTo(X(tip), Y(tip) - 8);
      ctx.lineTo(X(tip) - 5, Y(tip));
      ctx.lineTo(X(tip) + 5, Y(tip));
      ctx.fill();
    }
    ctx.fillStyle = "#222";
    ctx.font = "12px sans-serif";
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    ctx.fillText(
      `t = ${(1000 * t).toFixed(0)} ms after the trip   θ1 = ${state.theta1.toFixed(1)}°   θ2 = ${state.theta2.toFixed(1)}°` +
        `   GRF per hand = ${state.grf.toFixed(0)} N`,
      8,
      6,
    );
    this.drawCurve(t);
    return state;
  }

  drawCurve(t) {
    const s = this.scenario;
    const t0 = s.t_contact_s === null ? s.t_s[0] : Math.max(s.t_s[0], s.t_contact_s - 0.25);
    const t1 = s.t_s[s.t_s.length - 1];
    const hand = new Float32Array(s.t_s.length);
    for (let i = 0; i < s.t_s.length; i++) hand[i] = pose(this.fall.l1_m, this.fall.l2_m, s.theta1_deg[i], s.theta2_deg[i]).hand[1];
    let from = 0;
    while (from < s.t_s.length - 1 && s.t_s[from] < t0) from++;
    const cut = (a) => a.subarray(Math.max(from - 1, 0));
    drawPlot(this.plot, {
      xLabel: "time after the trip [s]",
      yLabel: "GRF per hand [N]",
      y2Label: "hand height [m]",
      xRange: [t0, t1],
      series: [
        { x: cut(s.t_s), y: cut(s.grf_per_hand_N), color: "#1f77b4", width: 2 },
        { x: cut(s.t_s), y: cut(hand), color: "#7f7f7f", width: 1, dash: [4, 3], right: true },
      ],
      hlines: [{ y: this.fall.threshold_N, color: "#d62728", label: `fracture threshold ${this.fall.threshold_N} N` }],
      vlines: s.t_contact_s === null ? [] : [{ x: s.t_contact_s, color: "#555", label: "hand contact" }],
      marker: t,
    });
  }
}
