// Small 2-D line plots on a canvas: a curve (or two, on a left and a right axis) and a moving marker.

function niceStep(range, target) {
  const raw = range / target;
  const p = 10 ** Math.floor(Math.log10(raw));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

function ticks(lo, hi, target = 5) {
  if (!(hi > lo)) return [lo];
  const step = niceStep(hi - lo, target);
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 * step ? 0 : v);
  return out;
}

// Value of a polyline (x ascending) at x, linear between samples, clamped at the ends.
export function interpolate(xs, ys, x) {
  const n = xs.length;
  if (x <= xs[0]) return ys[0];
  if (x >= xs[n - 1]) return ys[n - 1];
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= x) lo = mid;
    else hi = mid;
  }
  const f = (x - xs[lo]) / (xs[hi] - xs[lo]);
  return ys[lo] * (1 - f) + ys[hi] * f;
}

function extent(values) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const v of values) {
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  return [lo, hi];
}

/**
 * Draw a plot. spec: {xLabel, yLabel, y2Label?, xRange, yRange?, y2Range?, xScale (display factor of x),
 *   series: [{x, y, color, width?, dash?, right?}], hlines: [{y, color, label}], vlines: [{x, color, label}],
 *   marker: x or null}
 */
export function drawPlot(canvas, spec) {
  const dpr = window.devicePixelRatio || 1;
  const width = canvas.clientWidth || 600;
  const height = canvas.clientHeight || 150;
  if (canvas.width !== Math.round(width * dpr) || canvas.height !== Math.round(height * dpr)) {
    canvas.width = Math.round(width * dpr);
    canvas.height = Math.round(height * dpr);
  }
  const ctx = canvas.getContext("2d");
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.clearRect(0, 0, width, height);
  const hasRight = spec.series.some((s) => s.right);
  const pad = { left: 56, right: hasRight ? 56 : 14, top: 10, bottom: 34 };
  const plotW = width - pad.left - pad.right;
  const plotH = height - pad.top - pad.bottom;
  const [x0, x1] = spec.xRange;
  const rangeOf = (right) => {
    const given = right ? spec.y2Range : spec.yRange;
    if (given) return given;
    let lo = 0;
    let hi = -Infinity;
    for (const s of spec.series.filter((s) => !!s.right === right)) {
      const [a, b] = extent(s.y);
      lo = Math.min(lo, a);
      hi = Math.max(hi, b);
    }
    for (const h of (spec.hlines || []).filter(() => !right)) hi = Math.max(hi, h.y);
    return [lo, hi > lo ? hi * 1.05 : lo + 1];
  };
  const yl = rangeOf(false);
  const yr = hasRight ? rangeOf(true) : null;
  const px = (x) => pad.left + ((x - x0) / (x1 - x0)) * plotW;
  const py = (y, right) => {
    const [lo, hi] = right ? yr : yl;
    return pad.top + plotH - ((y - lo) / (hi - lo)) * plotH;
  };
  const xScale = spec.xScale || 1;
  ctx.font = "11px sans-serif";
  ctx.strokeStyle = "#d0d4da";
  ctx.fillStyle = "#444";
  ctx.lineWidth = 1;
  ctx.textAlign = "center";
  ctx.textBaseline = "top";
  for (const t of ticks(x0 * xScale, x1 * xScale, Math.max(3, Math.floor(plotW / 80)))) {
    const x = px(t / xScale);
    ctx.beginPath();
    ctx.moveTo(x, pad.top);
    ctx.lineTo(x, pad.top + plotH);
    ctx.stroke();
    ctx.fillText(String(+t.toPrecision(6)), x, pad.top + plotH + 3);
  }
  ctx.fillText(spec.xLabel, pad.left + plotW / 2, height - 14);
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  for (const t of ticks(yl[0], yl[1], 4)) {
    const y = py(t, false);
    ctx.beginPath();
    ctx.moveTo(pad.left, y);
    ctx.lineTo(pad.left + plotW, y);
    ctx.stroke();
    ctx.fillText(String(+t.toPrecision(6)), pad.left - 4, y);
  }
  if (hasRight) {
    ctx.textAlign = "left";
    for (const t of ticks(yr[0], yr[1], 4)) ctx.fillText(String(+t.toPrecision(6)), pad.left + plotW + 4, py(t, true));
  }
  ctx.save();
  ctx.translate(12, pad.top + plotH / 2);
  ctx.rotate(-Math.PI / 2);
  ctx.textAlign = "center";
  ctx.fillStyle = spec.series[0].color;
  ctx.fillText(spec.yLabel, 0, 0);
  ctx.restore();
  if (hasRight) {
    ctx.save();
    ctx.translate(width - 10, pad.top + plotH / 2);
    ctx.rotate(Math.PI / 2);
    ctx.textAlign = "center";
    ctx.fillStyle = spec.series.find((s) => s.right).color;
    ctx.fillText(spec.y2Label, 0, 0);
    ctx.restore();
  }
  ctx.strokeStyle = "#888";
  ctx.strokeRect(pad.left, pad.top, plotW, plotH);
  ctx.save();
  ctx.beginPath();
  ctx.rect(pad.left, pad.top, plotW, plotH);
  ctx.clip();
  for (const h of spec.hlines || []) {
    ctx.strokeStyle = h.color;
    ctx.setLineDash([5, 4]);
    ctx.beginPath();
    ctx.moveTo(pad.left, py(h.y, false));
    ctx.lineTo(pad.left + plotW, py(h.y, false));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = h.color;
    ctx.textAlign = "left";
    ctx.textBaseline = "bottom";
    ctx.fillText(h.label, pad.left + 4, py(h.y, false) - 2);
  }
  for (const v of spec.vlines || []) {
    ctx.strokeStyle = v.color;
    ctx.setLineDash([2, 3]);
    ctx.beginPath();
    ctx.moveTo(px(v.x), pad.top);
    ctx.lineTo(px(v.x), pad.top + plotH);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = v.color;
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    ctx.fillText(v.label, px(v.x) + 3, pad.top + 2);
  }
  for (const s of spec.series) {
    ctx.strokeStyle = s.color;
    ctx.lineWidth = s.width || 1.5;
    ctx.setLineDash(s.dash || []);
    ctx.beginPath();
    let started = false;
    for (let i = 0; i < s.x.length; i++) {
      const x = px(s.x[i]);
      const y = py(s.y[i], s.right);
      if (!started) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
      started = true;
    }
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (spec.marker !== null && spec.marker !== undefined) {
    const xm = Math.min(Math.max(spec.marker, x0), x1);
    ctx.strokeStyle = "#d62728";
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(px(xm), pad.top);
    ctx.lineTo(px(xm), pad.top + plotH);
    ctx.stroke();
    for (const s of spec.series) {
      ctx.fillStyle = s.color;
      ctx.beginPath();
      ctx.arc(px(xm), py(interpolate(s.x, s.y, spec.marker), s.right), 4, 0, 2 * Math.PI);
      ctx.fill();
    }
  }
  ctx.restore();
}
