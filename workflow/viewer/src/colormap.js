// Colour maps sampled from matplotlib (17 stops, sRGB) and the colour-bar legend.

const STOPS = {
  viridis: ["#440154", "#48186a", "#472d7b", "#424086", "#3b528b", "#33638d", "#2c728e", "#26828e", "#21918c",
    "#1fa088", "#28ae80", "#3fbc73", "#5ec962", "#84d44b", "#addc30", "#d8e219", "#fde725"],
  turbo: ["#30123b", "#4040a2", "#466be3", "#4294ff", "#28bceb", "#18ddc2", "#32f298", "#6dfe62", "#a4fc3c",
    "#cdec34", "#eecf3a", "#fdac34", "#fb7e21", "#eb500e", "#d02f05", "#a91601", "#7a0403"],
};

function hexRgb(hex) {
  const v = parseInt(hex.slice(1), 16);
  return [((v >> 16) & 255) / 255, ((v >> 8) & 255) / 255, (v & 255) / 255];
}

const srgbToLinear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

// 256-entry lookup table of [r, g, b] in 0..1; linear=true for WebGL vertex colours.
export function lut(name, linear = false) {
  const stops = STOPS[name].map(hexRgb);
  const table = new Float32Array(256 * 3);
  for (let i = 0; i < 256; i++) {
    const x = (i / 255) * (stops.length - 1);
    const k = Math.min(Math.floor(x), stops.length - 2);
    const f = x - k;
    for (let c = 0; c < 3; c++) {
      const v = stops[k][c] * (1 - f) + stops[k + 1][c] * f;
      table[3 * i + c] = linear ? srgbToLinear(v) : v;
    }
  }
  return table;
}

export function formatValue(value, unit) {
  const a = Math.abs(value);
  let text;
  if (a === 0) text = "0";
  else if (a >= 1000) text = value.toFixed(0);
  else if (a >= 10) text = value.toFixed(1);
  else if (a >= 0.1) text = value.toFixed(2);
  else text = value.toExponential(2);
  return unit ? `${text} ${unit}` : text;
}

// Vertical colour bar with five labelled ticks; `over` adds a "≥" to the top label.
export function drawLegend(element, { title, unit, colormap, min, max, over, note }) {
  const table = lut(colormap);
  const canvas = document.createElement("canvas");
  canvas.width = 1;
  canvas.height = 256;
  const ctx = canvas.getContext("2d");
  const image = ctx.createImageData(1, 256);
  for (let i = 0; i < 256; i++) {
    const row = 255 - i;
    for (let c = 0; c < 3; c++) image.data[4 * row + c] = Math.round(255 * table[3 * i + c]);
    image.data[4 * row + 3] = 255;
  }
  ctx.putImageData(image, 0, 0);
  const ticks = [];
  for (let k = 4; k >= 0; k--) {
    const v = min + ((max - min) * k) / 4;
    ticks.push(`<div class="tick">${k === 4 && over ? "≥ " : ""}${formatValue(v, "")}</div>`);
  }
  element.innerHTML =
    `<div class="legend-title">${title}${unit ? ` [${unit}]` : ""}</div>` +
    `<div class="legend-body"><div class="legend-ticks">${ticks.join("")}</div></div>` +
    (note ? `<div class="legend-note">${note}</div>` : "");
  canvas.className = "legend-bar";
  element.querySelector(".legend-body").prepend(canvas);
}
