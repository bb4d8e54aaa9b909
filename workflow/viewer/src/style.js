// The page's style sheet (injected by main.js, so the bundle is the only code the page carries).
export const CSS = `
:root { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #1d2330; background: #fff; }
body { margin: 0; }
#app { max-width: 1280px; margin: 0 auto; padding: 12px 18px 30px; }
h1 { font-size: 20px; margin: 4px 0 2px; }
h2 { font-size: 16px; margin: 22px 0 6px; border-bottom: 1px solid #d8dce3; padding-bottom: 3px; }
p.lead, p.note { margin: 2px 0 8px; font-size: 13px; color: #4a5261; }
.controls { display: flex; flex-wrap: wrap; gap: 8px 16px; align-items: center; font-size: 13px; margin: 6px 0; }
.controls label { display: flex; gap: 6px; align-items: center; }
.controls input[type=range] { width: 320px; }
select, button { font: inherit; font-size: 13px; padding: 2px 6px; }
.readout { font-variant-numeric: tabular-nums; min-width: 300px; }
.bone-row { display: flex; gap: 10px; align-items: flex-start; }
.bone-wrap { position: relative; border: 1px solid #d8dce3; flex: 1; min-width: 0; }
.side { width: 240px; flex: none; display: flex; flex-direction: column; gap: 8px; }
#bone-view canvas { display: block; }
#legend { border: 1px solid #ccd; padding: 6px 8px; font-size: 12px; }
.legend-title { font-weight: 600; margin-bottom: 4px; }
.legend-body { display: flex; gap: 6px; height: 180px; }
.legend-bar { width: 18px; height: 180px; border: 1px solid #888; }
.legend-ticks { display: flex; flex-direction: column; justify-content: space-between; font-variant-numeric: tabular-nums; }
.tick { line-height: 1; }
.legend-note { margin-top: 4px; color: #555; font-size: 11px; }
#peak-info { border: 1px solid #ccd; padding: 5px 8px; font-size: 12px; line-height: 1.45; }
#peak-info .swatch { display: inline-block; width: 10px; height: 10px; border-radius: 5px; margin-right: 4px; }
.overlay-labels { position: absolute; left: 0; top: 0; pointer-events: none; }
.overlay-label { position: absolute; transform: translate(8px, -50%); font-size: 12px; white-space: nowrap;
  background: rgba(255,255,255,0.7); padding: 0 3px; border-radius: 3px; }
.overlay-label.end { transform: translate(-50%, -100%); color: #555; }
.overlay-label.peak-von_mises_MPa { color: #d81b60; font-weight: 600; transform: translate(8px, -115%); }
.overlay-label.peak-equiv_strain { color: #1e88e5; font-weight: 600; transform: translate(8px, 15%); }
canvas.plot { width: 100%; height: 150px; display: block; }
#ct-planes { display: flex; flex-wrap: wrap; gap: 14px; align-items: flex-start; }
.ct-plane { font-size: 12px; }
.ct-title { font-weight: 600; margin-bottom: 2px; }
.ct-canvas { display: block; background: #000; cursor: crosshair; }
.ct-slider { display: flex; gap: 6px; align-items: center; margin-top: 3px; }
.fall-row { display: flex; flex-wrap: wrap; gap: 12px; }
#stick { width: 460px; height: 330px; border: 1px solid #d8dce3; }
.fall-plot-wrap { flex: 1; min-width: 380px; }
#fall-plot { height: 330px; }
footer { margin-top: 26px; font-size: 11px; color: #667; }
.error { color: #b00020; font-weight: 600; }
`;
