// The CT in three orthogonal planes with the segmentation contour (pipeline.viewer.data.ct_view).
// Volume index i + ni (j + nj k); a plane fixes one voxel axis and shows the other two.

const PLANES = [
  { id: "axial", name: "axial", fixed: 2, h: 0, v: 1 },
  { id: "coronal", name: "coronal", fixed: 1, h: 0, v: 2 },
  { id: "sagittal", name: "sagittal", fixed: 0, h: 1, v: 2 },
];

// Screen convention: patient right / anterior on the left, superior / anterior on top.
const LEFT = new Set(["R", "A"]);
const TOP = new Set(["S", "A"]);

export class CtView {
  constructor(container, ct, displayHeight = 380, maxWidth = 360) {
    this.ct = ct;
    this.position = [...ct.centre];
    this.displayHeight = displayHeight;
    const [ni, nj] = ct.shape;
    this.strides = [1, ni, ni * nj];
    this.planes = PLANES.map((plane) => {
      const wrap = document.createElement("div");
      wrap.className = "ct-plane";
      const n = ct.shape[plane.fixed];
      wrap.innerHTML =
        `<div class="ct-title">${plane.name}</div>` +
        `<canvas id="ct-${plane.id}" class="ct-canvas"></canvas>` +
        `<label class="ct-slider">slice <input type="range" id="ct-${plane.id}-slice" min="0" max="${n - 1}" step="1"` +
        ` value="${this.position[plane.fixed]}"> <span class="ct-index"></span></label>`;
      container.appendChild(wrap);
      const canvas = wrap.querySelector("canvas");
      const slider = wrap.querySelector("input");
      slider.addEventListener("input", () => {
        this.position[plane.fixed] = Number(slider.value);
        this.draw();
      });
      canvas.addEventListener("click", (event) => this.click(plane, canvas, event));
      const flipH = LEFT.has(ct.letters[plane.h][1]);
      const flipV = !TOP.has(ct.letters[plane.v][0]);
      // physical size (mm) → display pixels
      const widthMm = ct.shape[plane.h] * ct.spacing_mm[plane.h];
      const heightMm = ct.shape[plane.v] * ct.spacing_mm[plane.v];
      return { ...plane, canvas, slider, index: wrap.querySelector(".ct-index"), flipH, flipV, widthMm, heightMm };
    });
    for (const plane of this.planes) {
      plane.scale = Math.min(displayHeight / plane.heightMm, maxWidth / plane.widthMm);
      plane.width = Math.round(plane.widthMm * plane.scale);
      plane.height = Math.round(plane.heightMm * plane.scale);
    }
    this.draw();
  }

  // voxel (a, b) of a plane → display pixel of its top-left corner
  toDisplay(plane, a, b) {
    const nh = this.ct.shape[plane.h];
    const nv = this.ct.shape[plane.v];
    const x = (plane.flipH ? nh - a : a) * this.ct.spacing_mm[plane.h] * plane.scale;
    const y = (plane.flipV ? nv - b : b) * this.ct.spacing_mm[plane.v] * plane.scale;
    return [x, y];
  }

  click(plane, canvas, event) {
    const rect = canvas.getBoundingClientRect();
    const x = ((event.clientX - rect.left) / rect.width) * plane.width;
    const y = ((event.clientY - rect.top) / rect.height) * plane.height;
    const nh = this.ct.shape[plane.h];
    const nv = this.ct.shape[plane.v];
    let a = Math.floor(x / (this.ct.spacing_mm[plane.h] * plane.scale));
    let b = Math.floor(y / (this.ct.spacing_mm[plane.v] * plane.scale));
    if (plane.flipH) a = nh - 1 - a;
    if (plane.flipV) b = nv - 1 - b;
    this.position[plane.h] = Math.min(Math.max(a, 0), nh - 1);
    this.position[plane.v] = Math.min(Math.max(b, 0), nv - 1);
    for (const p of this.planes) p.slider.value = this.position[p.fixed];
    this.draw();
  }

  draw() {
    for (const plane of this.planes) this.drawPlane(plane);
  }

  drawPlane(plane) {
    const { ct } = this;
    const nh = ct.shape[plane.h];
    const nv = ct.shape[plane.v];
    const fixedIndex = this.position[plane.fixed];
    const sh = this.strides[plane.h];
    const sv = this.strides[plane.v];
    const base = fixedIndex * this.strides[plane.fixed];
    const dpr = window.devicePixelRatio || 1;
    const canvas = plane.canvas;
    canvas.style.width = `${plane.width}px`;
    canvas.style.height = `${plane.height}px`;
    canvas.width = Math.round(plane.width * dpr);
    canvas.height = Math.round(plane.height * dpr);
    // the slice at voxel resolution in screen orientation, then scaled
    const image = new ImageData(nh, nv);
    for (let b = 0; b < nv; b++) {
      for (let a = 0; a < nh; a++) {
        const grey = ct.grey[base + a * sh + b * sv];
        const x = plane.flipH ? nh - 1 - a : a;
        const y = plane.flipV ? nv - 1 - b : b;
        const o = 4 * (y * nh + x);
        image.data[o] = image.data[o + 1] = image.data[o + 2] = grey;
        image.data[o + 3] = 255;
      }
    }
    const slice = document.createElement("canvas");
    slice.width = nh;
    slice.height = nv;
    slice.getContext("2d").putImageData(image, 0, 0);
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.imageSmoothingEnabled = true;
    ctx.drawImage(slice, 0, 0, plane.width, plane.height);
    // segmentation contour: voxel edges between inside and outside
    const inside = (a, b) => a >= 0 && b >= 0 && a < nh && b < nv && ct.mask[base + a * sh + b * sv] > 0;
    ctx.strokeStyle = "#ff3b30";
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    for (let b = 0; b <= nv; b++) {
      for (let a = 0; a <= nh; a++) {
        const here = inside(a, b);
        if (here !== inside(a - 1, b)) {
          const [x0, y0] = this.toDisplay(plane, a, b);
          const [x1, y1] = this.toDisplay(plane, a, b + 1);
          ctx.moveTo(x0, y0);
          ctx.lineTo(x1, y1);
        }
        if (here !== inside(a, b - 1)) {
          const [x0, y0] = this.toDisplay(plane, a, b);
          const [x1, y1] = this.toDisplay(plane, a + 1, b);
          ctx.moveTo(x0, y0);
          ctx.lineTo(x1, y1);
        }
      }
    }
    ctx.stroke();
    // where the other two planes cut this one
    ctx.strokeStyle = "rgba(255, 214, 10, 0.7)";
    ctx.lineWidth = 1;
    ctx.beginPath();
    const [cx, cy] = this.toDisplay(plane, this.position[plane.h] + 0.5, this.position[plane.v] + 0.5);
    ctx.moveTo(cx, 0);
    ctx.lineTo(cx, plane.height);
    ctx.moveTo(0, cy);
    ctx.lineTo(plane.width, cy);
    ctx.stroke();
    // orientation letters
    ctx.fillStyle = "#ffd60a";
    ctx.font = "bold 12px sans-serif";
    const [hLow, hHigh] = ct.letters[plane.h];
    const [vLow, vHigh] = ct.letters[plane.v];
    ctx.textBaseline = "middle";
    ctx.textAlign = "left";
    ctx.fillText(plane.flipH ? hHigh : hLow, 3, plane.height / 2);
    ctx.textAlign = "right";
    ctx.fillText(plane.flipH ? hLow : hHigh, plane.width - 3, plane.height / 2);
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    ctx.fillText(plane.flipV ? vHigh : vLow, plane.width / 2, 3);
    ctx.textBaseline = "bottom";
    ctx.fillText(plane.flipV ? vLow : vHigh, plane.width / 2, plane.height - 3);
    const original = ct.offset_voxels[plane.fixed] + fixedIndex * ct.step;
    plane.index.textContent = `${fixedIndex + 1} / ${ct.shape[plane.fixed]} (voxel ${original} of the CT)`;
  }
}
