// The bone surface in three.js: coloured by a field, deformed by a frame's displacement, with the robust
// peak sites, the GRF arrow at the distal end and the fixed proximal region.
// Bone frame (pipeline.viewer.data.bone_frame): x along the bone from the proximal end, y, z across it.

import {
  AmbientLight,
  ArrowHelper,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

import { lut } from "./colormap.js";

export const PEAK_COLOURS = { von_mises_MPa: 0xd81b60, equiv_strain: 0x1e88e5 };

export class BoneView {
  constructor(container, lengthMm, height = 420) {
    this.container = container;
    this.length = lengthMm;
    this.height = height;
    this.surface = null;

    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(this.renderer.domElement);
    this.scene = new Scene();
    this.scene.background = new Color(0xf4f5f7);
    this.geometry = new BufferGeometry();
    this.mesh = new Mesh(this.geometry, new MeshLambertMaterial({ vertexColors: true, side: DoubleSide }));
    this.scene.add(this.mesh);
    const box = (colour) => {
      const mesh = new Mesh(
        new BoxGeometry(1, 1, 1),
        new MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.22, depthWrite: false }),
      );
      this.scene.add(mesh);
      return mesh;
    };
    this.fixedBox = box(0x555555);
    this.loadBox = box(0xff8c00);

    this.markers = {};
    for (const [field, colour] of Object.entries(PEAK_COLOURS)) {
      const marker = new Mesh(
        new SphereGeometry(Math.max(lengthMm * 0.012, 1.5), 20, 12),
        new MeshBasicMaterial({ color: colour, depthTest: false, transparent: true, opacity: 0.95 }),
      );
      marker.renderOrder = 10;
      this.scene.add(marker);
      this.markers[field] = marker;
    }
    this.arrow = new ArrowHelper(new Vector3(-1, 0, 0), new Vector3(), 10, 0x222222, 8, 5);
    for (const part of [this.arrow.line, this.arrow.cone]) {
      part.material.depthTest = false;
      part.material.transparent = true;
      part.renderOrder = 11;
    }
    this.scene.add(this.arrow);

    this.camera = new PerspectiveCamera(30, 2.5, 1, 10000);
    this.camera.up.set(0, 1, 0);
    this.scene.add(this.camera);
    this.scene.add(new AmbientLight(0xffffff, 1.2));
    const light = new DirectionalLight(0xffffff, 2.2);
    light.position.set(0.3, 0.6, 1);
    this.camera.add(light);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.render());
    this.labels = document.createElement("div");
    this.labels.className = "overlay-labels";
    container.appendChild(this.labels);
    this.resize();
    window.addEventListener("resize", () => {
      this.resize();
      this.render();
    });
  }

  // A case's surface (a load protocol may cut the bone) and where it is held (grey) and loaded (orange).
  setSurface(surface, fixedMm, loadMm) {
    if (this.surface !== surface) {
      this.surface = surface;
      const nTriangles = surface.triangles.length / 3;
      this.positions = new Float32Array(nTriangles * 9);
      this.colours = new Float32Array(nTriangles * 9);
      this.current = new Float32Array(surface.vertices_mm.length);
      this.geometry.setAttribute("position", new BufferAttribute(this.positions, 3));
      this.geometry.setAttribute("color", new BufferAttribute(this.colours, 3));
      const v = surface.vertices_mm;
      const lo = [Infinity, Infinity, Infinity];
      const hi = [-Infinity, -Infinity, -Infinity];
      for (let i = 0; i < v.length; i++) {
        lo[i % 3] = Math.min(lo[i % 3], v[i]);
        hi[i % 3] = Math.max(hi[i % 3], v[i]);
      }
      this.lo = lo;
      this.hi = hi;
      if (!this.fitted) {
        this.fit();
        this.fitted = true;
      }
    }
    const place = (box, range) => {
      const width = Math.max(range[1] - range[0], 0.5);
      box.scale.set(width, this.hi[1] - this.lo[1] + 6, this.hi[2] - this.lo[2] + 6);
      box.position.set(range[0] + width / 2, (this.lo[1] + this.hi[1]) / 2, (this.lo[2] + this.hi[2]) / 2);
    };
    place(this.fixedBox, fixedMm);
    place(this.loadBox, loadMm);
    this.loaded = [];
    const v = surface.vertices_mm;
    for (let i = 0; i < v.length / 3; i++) if (v[3 * i] >= loadMm[0] - 0.5 && v[3 * i] <= loadMm[1] + 0.5) this.loaded.push(i);
    this.ends = { fixed: (fixedMm[0] + fixedMm[1]) / 2, load: (loadMm[0] + loadMm[1]) / 2 };
  }

  resize() {
    const width = Math.max(this.container.clientWidth, 200);
    this.renderer.setSize(width, this.height);
    this.camera.aspect = width / this.height;
    this.camera.updateProjectionMatrix();
  }

  // Look at the bone from +z, the whole bone horizontal (proximal left, distal right), margin for deformation.
  fit() {
    const centre = new Vector3(this.length / 2, (this.lo[1] + this.hi[1]) / 2, (this.lo[2] + this.hi[2]) / 2);
    const halfWidth = 0.58 * this.length;
    const halfHeight = 0.5 * (this.hi[1] - this.lo[1]) + 0.15 * this.length;
    const tan = Math.tan((this.camera.fov * Math.PI) / 360);
    const distance = Math.max(halfHeight / tan, halfWidth / (tan * this.camera.aspect)) + (this.hi[2] - this.lo[2]);
    this.camera.position.set(centre.x, centre.y, centre.z + distance);
    this.controls.target.copy(centre);
    this.controls.update();
  }

  /**
   * Show one state. state: {values (per triangle), colormap, min, max, displacement (per vertex, mm, or null),
   * scale, sites: {field: [x, y, z] displaced}, grf: {direction, fraction}}
   */
  show(state) {
    const base = this.surface.vertices_mm;
    const u = state.displacement;
    for (let i = 0; i < base.length; i++) this.current[i] = base[i] + (u ? state.scale * u[i] : 0);
    const triangles = this.surface.triangles;
    this.nTriangles = triangles.length / 3;
    const table = lut(state.colormap, true);
    const span = state.max > state.min ? state.max - state.min : 1;
    for (let t = 0; t < this.nTriangles; t++) {
      const level = Math.min(255, Math.max(0, Math.round(((state.values[t] - state.min) / span) * 255)));
      for (let corner = 0; corner < 3; corner++) {
        const v = triangles[3 * t + corner];
        for (let c = 0; c < 3; c++) {
          this.positions[9 * t + 3 * corner + c] = this.current[3 * v + c];
          this.colours[9 * t + 3 * corner + c] = table[3 * level + c];
        }
      }
    }
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.attributes.color.needsUpdate = true;
    this.geometry.computeVertexNormals();
    this.geometry.computeBoundingSphere();

    this.sites = state.sites;
    for (const [field, marker] of Object.entries(this.markers)) {
      const site = state.sites[field];
      marker.visible = !!site;
      if (site) marker.position.set(site[0], site[1], site[2]);
    }
    // GRF arrow ending at the centre of the loaded surface
    const tip = new Vector3();
    for (const v of this.loaded) tip.add(new Vector3(this.current[3 * v], this.current[3 * v + 1], this.current[3 * v + 2]));
    tip.divideScalar(Math.max(this.loaded.length, 1));
    const direction = new Vector3(...state.grf.direction).normalize();
    const arrowLength = 0.3 * this.length * state.grf.fraction;
    this.arrow.visible = arrowLength > 1;
    if (this.arrow.visible) {
      this.arrow.position.copy(tip.clone().addScaledVector(direction, -arrowLength));
      this.arrow.setDirection(direction);
      this.arrow.setLength(arrowLength, Math.min(12, arrowLength * 0.4), Math.min(7, arrowLength * 0.25));
    }
    this.render();
  }

  render() {
    if (!this.ends) return; // not shown yet
    this.renderer.render(this.scene, this.camera);
    const width = this.renderer.domElement.clientWidth;
    const parts = [];
    const label = (position, text, cls) => {
      const p = position.clone().project(this.camera);
      if (p.z > 1) return;
      const x = ((p.x + 1) / 2) * width;
      const y = ((1 - p.y) / 2) * this.height;
      parts.push(`<div class="overlay-label ${cls}" style="left:${x.toFixed(1)}px;top:${y.toFixed(1)}px">${text}</div>`);
    };
    for (const [field, marker] of Object.entries(this.markers)) {
      if (marker.visible) label(marker.position, field === "von_mises_MPa" ? "σ_vM peak" : "ε_eq peak", `peak-${field}`);
    }
    label(new Vector3(0, this.hi[1] + 10, 0), "proximal", "end");
    label(new Vector3(this.length, this.hi[1] + 10, 0), "distal", "end");
    label(new Vector3(this.ends.fixed, this.lo[1] - 10, 0), "fixed", "end");
    label(new Vector3(this.ends.load, this.lo[1] - 10, 0), "loaded", "end");
    this.labels.innerHTML = parts.join("");
  }
}
