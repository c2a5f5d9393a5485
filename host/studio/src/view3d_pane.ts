// The 3D view: the current frame's mesh (three.js), an orbit camera, colour by cluster, piece or
// plain, the AFS points and the last modification's vertices as overlays, and a slider over the
// frames computed so far. Renders on demand only.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import type { GeometryFrame } from "./geometry_frame";
import { triangleFaces, triangulateFans } from "./geometry_frame";
import { FrameStore, type StoredFrame, type Topology } from "./frame_store";
import { paletteColour } from "./palette";
import { flatMaterial } from "./mesh_material";
import { el } from "./dom";
import { buildLod, gatherPositions, type Lod } from "./lod";

/** Above this many triangles the view draws a level of detail (unless "full detail" is asked). */
const LOD_TRIANGLES = 200_000;
const LOD_TARGET_TRIANGLES = 24_000;

export type ColourMode = "cluster" | "piece" | "plain";

export interface View3dStats {
  framesReceived: number;
  framesDrawn: number;
  lastFrame: number;
  firstFrameMs: number | null;
  renders: number;
  bytesReceived: number;
  topologyMs: number;
  uploadMs: number;
  drawMs: number;
}

const BACKGROUND = 0x1d1f24;

export class View3dPane {
  readonly stats: View3dStats = {
    framesReceived: 0, framesDrawn: 0, lastFrame: -1, firstFrameMs: null, renders: 0,
    bytesReceived: 0, topologyMs: 0, uploadMs: 0, drawMs: 0,
  };
  readonly store = new FrameStore();
  private renderer: THREE.WebGLRenderer | null = null;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);
  private controls: OrbitControls | null = null;
  private geometry = new THREE.BufferGeometry();
  private colourMaterial = flatMaterial(true);
  private plainMaterial = flatMaterial(false);
  private mesh = new THREE.Mesh(this.geometry, this.colourMaterial);
  private pointsGeometry = new THREE.BufferGeometry();
  private points = new THREE.Points(this.pointsGeometry, new THREE.PointsMaterial({ color: 0x7fd4ff, size: 4, sizeAttenuation: false }));
  private highlightGeometry = new THREE.BufferGeometry();
  private highlight = new THREE.Points(this.highlightGeometry, new THREE.PointsMaterial({ color: 0xff2bd6, size: 5, sizeAttenuation: false }));
  private colourMode: ColourMode = "cluster";
  private shownTopologySerial = -1;
  private shownColourKey = "";
  private shownVertexCount = -1;
  private pending: StoredFrame | null = null;
  private shown: StoredFrame | null = null;
  private live: StoredFrame | null = null;
  private pendingIsLive = false;
  private followLive = true;
  private fitted = false;
  private lod: Lod | null = null;
  /** the vertex each drawn position is taken from (null: all vertices, in place) */
  private gather: Uint32Array | null = null;
  private triangleFace: Uint32Array | null = null;
  private detail: "auto" | "full" = "auto";
  private readonly detailNote: HTMLElement;
  private frameRequested = false;
  private readonly canvasHost: HTMLElement;
  private readonly slider: HTMLInputElement;
  private readonly frameLabel: HTMLElement;
  private readonly note: HTMLElement;
  private readonly showPoints: HTMLInputElement;
  private readonly showHighlight: HTMLInputElement;
  readonly webglError: string | null = null;

  constructor(container: HTMLElement) {
    container.classList.add("view3d");
    const bar = container.appendChild(el("div", { class: "view3d-bar" }));
    const mode = bar.appendChild(el("select", { title: "colour the faces by cluster, by connected piece, or plain", "data-testid": "colour-mode" })) as HTMLSelectElement;
    for (const [v, t] of [["cluster", "by cluster"], ["piece", "by piece"], ["plain", "plain"]] as const) mode.appendChild(el("option", { value: v }, t));
    mode.onchange = () => this.setColourMode(mode.value as ColourMode);
    this.showPoints = checkbox(bar, "AFS points", "show the animation functions' points", false, () => this.refreshOverlays());
    this.showHighlight = checkbox(bar, "last change", "highlight the vertices of the cells the last modification selected or created", true, () => this.refreshOverlays());
    const full = checkbox(bar, "full detail", "draw every triangle of a large mesh (slow in a software renderer); otherwise a level of detail above 200,000 triangles", false, () => {
      this.detail = full.checked ? "full" : "auto";
      this.shownTopologySerial = -1;
      if (this.shown) this.pending = this.shown;
      this.requestRender();
    });
    const fit = bar.appendChild(el("button", { title: "fit the camera to the mesh" }, "fit"));
    fit.onclick = () => this.fitCamera();
    this.slider = bar.appendChild(el("input", { type: "range", min: "0", max: "0", value: "0", class: "frame-slider", title: "frames computed so far", "data-testid": "frame-slider" })) as HTMLInputElement;
    this.slider.oninput = () => this.showFrame(Number(this.slider.value));
    this.frameLabel = bar.appendChild(el("span", { class: "frame-label" }, "no frame"));
    this.note = bar.appendChild(el("span", { class: "view3d-note" }));
    this.detailNote = bar.appendChild(el("span", { class: "view3d-detail", "data-testid": "lod-note" }));
    this.canvasHost = container.appendChild(el("div", { class: "view3d-canvas" }));

    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: false, powerPreference: "high-performance" });
    } catch (e) {
      this.webglError = `no WebGL: ${String(e)}`;
      this.canvasHost.appendChild(el("div", { class: "view3d-error" }, this.webglError));
      return;
    }
    const r = this.renderer;
    r.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    r.setClearColor(BACKGROUND);
    r.domElement.dataset["testid"] = "view3d-canvas";
    this.canvasHost.appendChild(r.domElement);
    this.controls = new OrbitControls(this.camera, r.domElement);
    this.controls.addEventListener("change", () => this.requestRender());
    this.scene.add(this.camera);
    this.mesh.frustumCulled = false;
    this.points.frustumCulled = false;
    this.highlight.frustumCulled = false;
    this.points.visible = false;
    this.scene.add(this.mesh, this.points, this.highlight);
    this.camera.position.set(0, 0, 3);
    new ResizeObserver(() => this.resize()).observe(this.canvasHost);
    this.resize();
  }

  /** A frame from the server: stored, and drawn at the next animation frame when following. */
  receive(g: GeometryFrame): void {
    this.stats.framesReceived++;
    this.stats.bytesReceived += g.byteLength;
    if (g.frame <= this.stats.lastFrame && this.live && g.frame <= this.live.frame) {
      // a rerun from frame 0 (or an earlier frame): the old frames are another run's
      this.store.clear();
    }
    const stored = this.store.add(g);
    this.stats.lastFrame = g.frame;
    this.live = stored;
    this.updateSlider();
    if (this.followLive) {
      this.pending = stored;
      this.pendingIsLive = true;
      this.requestRender();
    }
  }

  /** The run went back to before frame 0 (restart, a new model). */
  reset(): void {
    this.store.clear();
    this.live = null;
    this.stats.lastFrame = -1;
    this.followLive = true;
    this.updateSlider();
  }

  setColourMode(mode: ColourMode): void {
    this.colourMode = mode;
    this.shownColourKey = "";
    if (this.shown) this.pending = this.shown;
    this.requestRender();
  }

  private showFrame(frame: number): void {
    const live = this.live;
    this.followLive = !!live && frame >= live.frame;
    const stored = this.followLive ? live : this.store.get(frame);
    if (!stored) {
      this.note.textContent = `frame ${frame} was evicted (memory budget): showing the live frame`;
      this.pending = live;
    } else {
      this.note.textContent = "";
      this.pending = stored;
    }
    this.pendingIsLive = this.followLive;
    this.requestRender();
  }

  private updateSlider(): void {
    const lo = Number.isFinite(this.store.lowest) ? this.store.lowest : 0;
    const hi = this.live ? this.live.frame : 0;
    this.slider.min = String(lo);
    this.slider.max = String(hi);
    if (this.followLive) this.slider.value = String(hi);
  }

  requestRender(): void {
    if (this.frameRequested || !this.renderer) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      this.draw();
    });
  }

  private draw(): void {
    const r = this.renderer;
    if (!r) return;
    let newLiveFrame = false;
    if (this.pending) {
      const t0 = performance.now();
      this.apply(this.pending);
      this.stats.uploadMs += performance.now() - t0;
      newLiveFrame = this.pendingIsLive;
      this.pending = null;
    }
    const t1 = performance.now();
    r.render(this.scene, this.camera);
    this.stats.drawMs += performance.now() - t1;
    this.stats.renders++;
    if (newLiveFrame) {
      this.stats.framesDrawn++;
      if (this.stats.firstFrameMs === null) this.stats.firstFrameMs = performance.now();
    }
  }

  /**
   * Puts a stored frame into the geometry. Three ways to draw, chosen per connectivity:
   * - up to LOD_TRIANGLES triangles: every triangle with its own corners (exact face colours);
   *   each frame the corners' positions are gathered from the frame's vertices;
   * - more, "auto": a level of detail (lod.ts), its representatives' positions gathered;
   * - more, "full detail": indexed triangles, the positions copied in place.
   * The attribute's array is reused (needsUpdate) while its size is unchanged.
   */
  private apply(f: StoredFrame): void {
    const g = this.geometry;
    const V = f.vertexCount;
    const topo = f.topology;
    if (!topo || topo.serial !== this.shownTopologySerial || V !== this.shownVertexCount) this.rebuildTopology(topo, V, f.positions);
    const gather = this.gather;
    const drawn = gather ? gather.length : V;
    let pos = g.getAttribute("position") as THREE.BufferAttribute | undefined;
    if (!pos || pos.count !== drawn) {
      pos = new THREE.BufferAttribute(new Float32Array(3 * drawn), 3);
      pos.setUsage(THREE.DynamicDrawUsage);
      g.setAttribute("position", pos);
    }
    const array = pos.array as Float32Array;
    if (gather) gatherPositions(f.positions, gather, array);
    else array.set(f.positions.subarray(0, 3 * V));
    pos.needsUpdate = true;
    const colourKey = `${this.colourMode}:${this.shownTopologySerial}:${drawn}`;
    if (colourKey !== this.shownColourKey) {
      this.applyColours(topo, V);
      this.shownColourKey = colourKey;
    }
    g.setDrawRange(0, topo ? Infinity : 0);
    this.shown = f;
    this.refreshOverlays();
    this.frameLabel.textContent = `frame ${f.frame}${f === this.live ? " (live)" : ""}`;
    if (!this.fitted && V > 0) {
      this.fitCamera();
      this.fitted = true;
    }
  }

  /** A new connectivity: the triangles (fans), and a level of detail when there are too many. */
  private rebuildTopology(topo: Topology | null, V: number, positions: Float32Array): void {
    const g = this.geometry;
    this.shownTopologySerial = topo?.serial ?? -1;
    this.shownVertexCount = V;
    this.shownColourKey = "";
    this.lod = null;
    this.gather = null;
    this.triangleFace = null;
    this.detailNote.textContent = "";
    g.setIndex(null);
    if (!topo) return;
    const t0 = performance.now();
    let index = triangulateFans(topo.faceOffsets, topo.corners);
    for (let i = 0; i < index.length; ++i) {
      if (index[i]! >= V) {
        console.error(`studio: frame connectivity names vertex ${index[i]} of ${V}`);
        index = new Uint32Array(0);
        break;
      }
    }
    const triangles = index.length / 3;
    if (triangles <= LOD_TRIANGLES) {
      this.gather = index;
      this.triangleFace = triangleFaces(topo.faceOffsets, triangles);
    } else if (this.detail === "auto") {
      const lod = buildLod(V, positions, topo.faceOffsets, topo.corners, index, LOD_TARGET_TRIANGLES / 2);
      this.lod = lod;
      this.gather = lod.reps;
      g.setIndex(new THREE.BufferAttribute(lod.index, 1));
      this.detailNote.textContent = `level of detail: ${(lod.index.length / 3).toLocaleString("en")} of ${triangles.toLocaleString("en")} triangles`;
    } else {
      g.setIndex(new THREE.BufferAttribute(index, 1));
    }
    this.stats.topologyMs += performance.now() - t0;
  }

  private applyColours(topo: Topology | null, V: number): void {
    const ids = !topo ? null : this.colourMode === "cluster" ? topo.faceCluster : this.colourMode === "piece" ? topo.facePiece : null;
    if (!topo || !ids) {
      this.mesh.material = this.plainMaterial;
      this.geometry.deleteAttribute("color");
      return;
    }
    let drawn: Float32Array;
    if (this.triangleFace) {
      // every triangle its own corners: the exact colour of its face
      const tf = this.triangleFace;
      drawn = new Float32Array(9 * tf.length);
      for (let t = 0; t < tf.length; ++t) {
        const c = paletteColour(ids[tf[t]!] ?? 0xffffffff);
        for (let k = 9 * t; k < 9 * t + 9; k += 3) {
          drawn[k] = c[0];
          drawn[k + 1] = c[1];
          drawn[k + 2] = c[2];
        }
      }
    } else {
      // shared vertices: a vertex takes the colour of one of its faces
      const colours = new Float32Array(3 * V).fill(0.5);
      const { faceOffsets, corners } = topo;
      const F = faceOffsets.length - 1;
      for (let f = 0; f < F; ++f) {
        const c = paletteColour(ids[f]!);
        const r = c[0], gg = c[1], b = c[2];
        for (let i = faceOffsets[f]!, e = faceOffsets[f + 1]!; i < e; ++i) {
          const v = corners[i]!;
          if (v < V) {
            colours[3 * v] = r;
            colours[3 * v + 1] = gg;
            colours[3 * v + 2] = b;
          }
        }
      }
      drawn = colours;
      if (this.lod) {
        drawn = new Float32Array(3 * this.lod.reps.length);
        gatherPositions(colours, this.lod.reps, drawn);
      }
    }
    this.geometry.setAttribute("color", new THREE.BufferAttribute(drawn, 3));
    this.mesh.material = this.colourMaterial;
  }

  private refreshOverlays(): void {
    const f = this.shown;
    this.points.visible = this.showPoints.checked && !!f?.points;
    if (f?.points && this.points.visible) {
      this.pointsGeometry.setAttribute("position", new THREE.BufferAttribute(f.points, 3));
    }
    this.highlight.visible = this.showHighlight.checked && !!f?.highlight && f.highlight.length > 0;
    if (f?.highlight && this.highlight.visible) {
      const h = f.highlight;
      const out = new Float32Array(3 * h.length);
      for (let i = 0; i < h.length; ++i) {
        const v = h[i]!;
        if (3 * v + 2 < f.positions.length) out.set(f.positions.subarray(3 * v, 3 * v + 3), 3 * i);
      }
      this.highlightGeometry.setAttribute("position", new THREE.BufferAttribute(out, 3));
    }
    this.requestRender();
  }

  /** For measurements: one render waited for (gl.finish), in ms. */
  timeRender(variant = ""): number {
    const r = this.renderer;
    if (!r) return NaN;
    if (variant === "hide") this.mesh.visible = false;
    if (variant === "show") this.mesh.visible = true;
    if (variant === "small") this.renderer!.setSize(100, 100);
    if (variant === "full") {
      this.detail = "full";
      this.shownTopologySerial = -1;
      if (this.shown) this.apply(this.shown);
    }
    const t0 = performance.now();
    r.render(this.scene, this.camera);
    const gl = r.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    return performance.now() - t0;
  }

  fitCamera(): void {
    const pos = this.geometry.getAttribute("position");
    if (!pos || !this.controls) return;
    this.geometry.computeBoundingBox();
    const box = this.geometry.boundingBox;
    if (!box || box.isEmpty()) return;
    const size = box.getSize(new THREE.Vector3());
    const centre = box.getCenter(new THREE.Vector3());
    const vfov = THREE.MathUtils.degToRad(this.camera.fov);
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.camera.aspect);
    const extent = Math.max(size.x, size.y, size.z, 1e-3);
    // far enough for the box's width and height at this aspect, seen a little from below
    const dist = Math.max(size.y / 2 / Math.tan(vfov / 2), size.x / 2 / Math.tan(hfov / 2), extent * 0.3) * 1.25 + size.z / 2;
    this.controls.target.copy(centre);
    this.camera.position.copy(centre).add(new THREE.Vector3(0.2, -0.3, 1).normalize().multiplyScalar(dist));
    this.camera.near = dist / 1000;
    this.camera.far = dist * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.requestRender();
  }

  private resize(): void {
    const r = this.renderer;
    if (!r) return;
    const w = Math.max(1, this.canvasHost.clientWidth);
    const h = Math.max(1, this.canvasHost.clientHeight);
    r.setSize(w, h, true);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    if (this.shown) this.requestRender(); // nothing to draw before the first frame
  }

  /**
   * Compiles the mesh's shader without waiting for it (KHR_parallel_shader_compile when there),
   * so a software renderer compiles while the server computes the first frame instead of after.
   */
  warmUp(): void {
    const r = this.renderer;
    if (!r || this.warmed) return;
    this.warmed = true;
    r.compileAsync(this.mesh, this.camera).catch(() => {});
  }
  private warmed = false;
}

function checkbox(parent: HTMLElement, label: string, title: string, checked: boolean, onChange: () => void): HTMLInputElement {
  const l = parent.appendChild(el("label", { title, class: "check" }));
  const box = l.appendChild(el("input", { type: "checkbox" })) as HTMLInputElement;
  box.checked = checked;
  box.onchange = onChange;
  l.appendChild(document.createTextNode(label));
  return box;
}
