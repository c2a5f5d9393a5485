// The 3D view: the current frame's mesh (three.js), an orbit camera, colour by cluster, piece or
// plain, the AFS points and the last modification's vertices as overlays, and a slider over the
// frames computed so far. Renders on demand only. A large mesh's level of detail is built in a
// worker (lod_builder.ts): meanwhile the previous one is drawn, so frames keep coming and showing.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import type { GeometryFrame } from "./geometry_frame";
import { fanTriangleCount, NO_CLUSTER, NO_FACE, sameFaceOffsets, triangleFaces, triangulateFans, vertexFaces } from "./geometry_frame";
import { FrameStore, type StoredFrame, type Topology } from "./frame_store";
import { paletteColour } from "./palette";
import { meshMaterial } from "./mesh_material";
import { computeVertexNormals } from "./vertex_normals";
import { el } from "./dom";
import { gatherPositions, type LodOfMesh } from "./lod";
import { LodBuilder } from "./lod_builder";

/** Above this many triangles the view draws a level of detail (unless "full detail" is asked). */
const LOD_TRIANGLES = 200_000;
const LOD_TARGET_TRIANGLES = 24_000;

export type ColourMode = "cluster" | "piece" | "plain";

/**
 * How the shown connectivity is drawn: not at all (none yet, or its first level of detail is
 * being built); every triangle with its own corners (small meshes: exact face colours); a level
 * of detail; every triangle, indexed ("full detail").
 */
type Drawing = "nothing" | "exact" | "lod" | "full";

/** The connectivity a level of detail is asked for; `seq` orders the requests. */
interface LodRequest {
  topology: Topology;
  vertexCount: number;
  seq: number;
}

interface InstalledLod {
  build: LodOfMesh;
  request: LodRequest;
  /** the highest representative: the frames it can be drawn with have more vertices */
  maxRep: number;
  /** its triangles, one attribute for as long as it is drawn (one buffer uploaded once) */
  index: THREE.BufferAttribute;
}

export interface View3dStats {
  framesReceived: number;
  framesDrawn: number;
  lastFrame: number;
  firstFrameMs: number | null;
  renders: number;
  bytesReceived: number;
  /** main-thread time taking new connectivity in (triangulating, copying for the worker) */
  topologyMs: number;
  /** main-thread time putting frames into the geometry (topologyMs included) */
  uploadMs: number;
  drawMs: number;
  /** levels of detail made (lodPatches of them by patching the one before), and the time they took (in the worker) */
  lodBuilds: number;
  lodPatches: number;
  lodMs: number;
}

const BACKGROUND = 0x1d1f24;

export class View3dPane {
  readonly stats: View3dStats = {
    framesReceived: 0, framesDrawn: 0, lastFrame: -1, firstFrameMs: null, renders: 0,
    bytesReceived: 0, topologyMs: 0, uploadMs: 0, drawMs: 0, lodBuilds: 0, lodPatches: 0, lodMs: 0,
  };
  readonly store = new FrameStore();
  private renderer: THREE.WebGLRenderer | null = null;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(40, 1, 0.001, 1000);
  private controls: OrbitControls | null = null;
  private geometry = new THREE.BufferGeometry();
  private readonly materials = {
    flat: { colour: meshMaterial(true, "flat"), plain: meshMaterial(false, "flat") },
    vertex: { colour: meshMaterial(true, "vertex"), plain: meshMaterial(false, "vertex") },
  };
  private mesh = new THREE.Mesh(this.geometry, this.materials.flat.colour);
  private pointsGeometry = new THREE.BufferGeometry();
  private points = new THREE.Points(this.pointsGeometry, new THREE.PointsMaterial({ color: 0x7fd4ff, size: 4, sizeAttenuation: false }));
  private highlightGeometry = new THREE.BufferGeometry();
  private highlight = new THREE.Points(this.highlightGeometry, new THREE.PointsMaterial({ color: 0xff2bd6, size: 5, sizeAttenuation: false }));
  private colourMode: ColourMode = "cluster";
  /** the connectivity drawn (its corners array: a new one exactly when it changed) */
  private shownCorners: Uint32Array | null = null;
  private shownTopology: Topology | null = null;
  private shownColourKey = "";
  private shownVertexCount = -1;
  private drawing: Drawing = "nothing";
  private pending: StoredFrame | null = null;
  private shown: StoredFrame | null = null;
  private live: StoredFrame | null = null;
  private pendingIsLive = false;
  /** the live frame was put in while its level of detail was being built: it counts as drawn once that is shown */
  private liveAwaitingLod = false;
  private followLive = true;
  private fitted = false;
  private readonly lodBuilder = new LodBuilder<LodRequest>((lod, request) => this.lodBuilt(lod, request));
  /** the level of detail drawn, and the newest one asked for */
  private lod: InstalledLod | null = null;
  private lodWanted: LodRequest | null = null;
  private lodRequests = 0;
  /** the vertex each drawn position is taken from (null: all vertices, in place) */
  private gather: Uint32Array | null = null;
  private triangleFace: Uint32Array | null = null;
  /** "full detail": the face whose colour each vertex takes, made when first coloured */
  private fullVertexFace: Uint32Array | null = null;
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
      this.shownCorners = null;
      this.redrawShown();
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
    this.redrawShown();
  }

  /** The shown frame again (a new colouring or level of detail): not a newly drawn frame, unless it waited for its level of detail. */
  private redrawShown(): void {
    if (!this.pending && this.shown) {
      this.pending = this.shown;
      this.pendingIsLive = this.liveAwaitingLod && this.shown === this.live;
    }
    this.liveAwaitingLod = false;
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
      this.pendingIsLive = false;
    }
    const t1 = performance.now();
    r.render(this.scene, this.camera);
    this.stats.drawMs += performance.now() - t1;
    this.stats.renders++;
    if (newLiveFrame && this.drawing === "lod" && !this.lod) this.liveAwaitingLod = true;
    else if (newLiveFrame) {
      this.stats.framesDrawn++;
      if (this.stats.firstFrameMs === null) this.stats.firstFrameMs = performance.now();
    }
  }

  /**
   * Puts a stored frame into the geometry. Four ways to draw (Drawing), chosen per connectivity:
   * - up to LOD_TRIANGLES triangles: every triangle with its own corners (exact face colours);
   *   each frame the corners' positions are gathered from the frame's vertices;
   * - more, "auto": a level of detail (lod.ts, built in a worker), its representatives'
   *   positions gathered; nothing until the first one is built;
   * - more, "full detail": indexed triangles, the positions copied in place.
   * The attribute's array is reused (needsUpdate) while its size is unchanged, so a frame of
   * positions only costs as much as the vertices drawn.
   */
  private apply(f: StoredFrame): void {
    const g = this.geometry;
    const V = f.vertexCount;
    const topo = f.topology;
    if ((topo?.corners ?? null) !== this.shownCorners || V !== this.shownVertexCount) this.takeConnectivity(topo, V, f.positions);
    this.shownTopology = topo;
    if (this.drawing === "lod") this.useInstalledLod();
    const gather = this.gather;
    const visible = this.drawing !== "nothing" && !(this.drawing === "lod" && !this.lod);
    if (visible) {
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
      if (this.litPerVertex()) this.updateNormals(drawn, array);
      const colourKey = `${this.colourMode}:${topo?.serial}:${this.lod?.request.seq}`;
      if (colourKey !== this.shownColourKey) {
        this.applyColours(topo, V);
        this.shownColourKey = colourKey;
      }
    }
    g.setDrawRange(0, visible ? Infinity : 0);
    this.shown = f;
    this.refreshOverlays();
    this.frameLabel.textContent = `frame ${f.frame}${f === this.live ? " (live)" : ""}`;
    if (!this.fitted && visible && V > 0) {
      this.fitCamera();
      this.fitted = true;
    }
  }

  /** A new connectivity: the triangles (fans), or a level of detail asked for when there are too many. */
  private takeConnectivity(topo: Topology | null, V: number, positions: Float32Array): void {
    const g = this.geometry;
    this.shownCorners = topo?.corners ?? null;
    this.shownVertexCount = V;
    this.shownColourKey = "";
    this.gather = null;
    this.triangleFace = null;
    this.fullVertexFace = null;
    this.lodWanted = null;
    this.setDetailNote("");
    g.setIndex(null);
    if (!topo) {
      this.drawing = "nothing";
      return;
    }
    const t0 = performance.now();
    const triangles = fanTriangleCount(topo.faceOffsets);
    if (triangles > LOD_TRIANGLES && this.detail === "auto") {
      this.drawing = "lod";
      const request: LodRequest = { topology: topo, vertexCount: V, seq: ++this.lodRequests };
      this.lodWanted = request;
      // the level of detail drawn so far goes on being drawn while the new one is built, with
      // this frame's positions, when its representatives are vertices of the same faces
      if (this.lod && !this.lodFits(this.lod, topo, V)) this.lod = null;
      this.lodBuilder.request({ vertexCount: V, positions, faceOffsets: topo.faceOffsets, corners: topo.corners, targetClusters: LOD_TARGET_TRIANGLES / 2 }, request);
    } else {
      let index = triangulateFans(topo.faceOffsets, topo.corners);
      for (let i = 0; i < index.length; ++i) {
        if (index[i]! >= V) {
          console.error(`studio: frame connectivity names vertex ${index[i]} of ${V}`);
          index = new Uint32Array(0);
          break;
        }
      }
      if (index.length / 3 <= LOD_TRIANGLES) {
        this.drawing = "exact";
        this.gather = index;
        this.triangleFace = triangleFaces(topo.faceOffsets, index.length / 3);
      } else {
        this.drawing = "full";
        g.setIndex(new THREE.BufferAttribute(index, 1));
      }
    }
    this.stats.topologyMs += performance.now() - t0;
  }

  /** Whether a level of detail can be drawn with frames of this connectivity: the same faces, and its representatives among the vertices. */
  private lodFits(lod: InstalledLod, topo: Topology, V: number): boolean {
    return lod.maxRep < V && sameFaceOffsets(lod.request.topology.faceOffsets, topo.faceOffsets);
  }

  /** The installed level of detail into the geometry (when it is not there yet), and the note that says what is drawn. */
  private useInstalledLod(): void {
    const lod = this.lod;
    const g = this.geometry;
    if ((g.getIndex() ?? null) !== (lod?.index ?? null)) {
      g.setIndex(lod?.index ?? null);
      this.gather = lod ? lod.build.reps : null;
      this.shownColourKey = "";
    }
    if (!lod) {
      this.setDetailNote("building level of detail…");
      return;
    }
    // the same words while a newer one is built: a longer note could wrap the bar, and resizing
    // the canvas in a software renderer stalls the page for hundreds of milliseconds
    this.setDetailNote(`level of detail: ${(lod.build.index.length / 3).toLocaleString("en")} of ${lod.build.triangles.toLocaleString("en")} triangles`);
  }

  /**
   * A level of detail from the worker: drawn when it is the newest asked for, or newer than the
   * one drawn and fitting the shown faces (a run that changes connectivity every frame, faster
   * than builds take, still sees them).
   */
  private lodBuilt(build: LodOfMesh, request: LodRequest): void {
    this.stats.lodBuilds++;
    if (build.patched) this.stats.lodPatches++;
    this.stats.lodMs += build.ms;
    if (build.error) console.error(`studio: ${build.error}`);
    const shown = this.shownTopology;
    if (this.drawing !== "lod" || !shown) return;
    let maxRep = -1;
    for (let i = 0; i < build.reps.length; ++i) maxRep = Math.max(maxRep, build.reps[i]!);
    const candidate: InstalledLod = { build, request, maxRep, index: new THREE.BufferAttribute(build.index, 1) };
    const newest = request === this.lodWanted;
    if (newest || ((this.lod?.request.seq ?? 0) < request.seq && this.lodFits(candidate, shown, this.shownVertexCount))) {
      this.lod = candidate;
      this.redrawShown();
    }
  }

  private setDetailNote(text: string): void {
    if (this.detailNote.textContent !== text) this.detailNote.textContent = text;
  }

  private applyColours(topo: Topology | null, V: number): void {
    const ids = !topo ? null : this.colourMode === "cluster" ? topo.faceCluster : this.colourMode === "piece" ? topo.facePiece : null;
    const materials = this.litPerVertex() ? this.materials.vertex : this.materials.flat;
    if (!topo || !ids) {
      this.mesh.material = materials.plain;
      this.geometry.deleteAttribute("color");
      return;
    }
    let drawn: Float32Array;
    if (this.drawing === "exact" && this.triangleFace) {
      // every triangle its own corners: the exact colour of its face
      const tf = this.triangleFace;
      drawn = new Float32Array(9 * tf.length);
      for (let t = 0; t < tf.length; ++t) {
        const c = paletteColour(ids[tf[t]!] ?? NO_CLUSTER);
        for (let k = 9 * t; k < 9 * t + 9; k += 3) {
          drawn[k] = c[0];
          drawn[k + 1] = c[1];
          drawn[k + 2] = c[2];
        }
      }
    } else if (this.drawing === "lod" && this.lod) {
      // each representative's face was found by the worker: as many colours as representatives
      drawn = faceColours(ids, this.lod.build.repFace);
    } else {
      // shared vertices: a vertex takes the colour of one of its faces
      this.fullVertexFace ??= vertexFaces(V, topo.faceOffsets, topo.corners);
      drawn = faceColours(ids, this.fullVertexFace);
    }
    this.geometry.setAttribute("color", new THREE.BufferAttribute(drawn, 3));
    this.mesh.material = materials.colour;
  }

  private updateNormals(drawn: number, positions: Float32Array): void {
    const index = this.geometry.getIndex();
    if (!index) return;
    let normal = this.geometry.getAttribute("normal") as THREE.BufferAttribute | undefined;
    if (!normal || normal.count !== drawn) {
      normal = new THREE.BufferAttribute(new Float32Array(3 * drawn), 3);
      normal.setUsage(THREE.DynamicDrawUsage);
      this.geometry.setAttribute("normal", normal);
    }
    computeVertexNormals(index.array, positions, normal.array as Float32Array);
    normal.needsUpdate = true;
  }

  /** Indexed drawing (a level of detail, or every triangle on asking) is lit per vertex. */
  private litPerVertex(): boolean {
    return this.drawing === "lod" || this.drawing === "full";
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
      this.shownCorners = null;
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
    const size = r.getSize(new THREE.Vector2());
    if (size.x === w && size.y === h) return; // a new drawing buffer is costly: only for a new size
    r.setSize(w, h, true);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    if (this.shown) this.requestRender(); // nothing to draw before the first frame
  }

  /**
   * Compiles the shaders of the mesh (both materials) and of the overlays without waiting for
   * them (KHR_parallel_shader_compile when there), then draws each once with nothing in it: a
   * program's first use asks the GPU process about it and waits for the answer, which behind a
   * busy software renderer takes hundreds of milliseconds (a run's first highlighted vertices
   * stalled the view so). Done while the server computes the first frame.
   */
  warmUp(): void {
    const r = this.renderer;
    if (!r || this.warmed) return;
    this.warmed = true;
    const empty = new THREE.BufferGeometry();
    empty.setAttribute("position", new THREE.BufferAttribute(new Float32Array(0), 3));
    const warm = new THREE.Scene();
    const { flat, vertex } = this.materials;
    for (const material of [flat.colour, flat.plain, vertex.colour, vertex.plain]) warm.add(new THREE.Mesh(empty, material));
    for (const overlay of [this.points, this.highlight]) warm.add(new THREE.Points(empty, overlay.material));
    for (const o of warm.children) o.frustumCulled = false;
    r.compileAsync(warm, this.camera)
      .then(() => {
        r.render(warm, this.camera);
        if (this.shown) this.requestRender(); // what was shown, again
      })
      .catch(() => {});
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

/** The faces' palette colours at the drawn vertices, by the face each takes its colour from (NO_FACE: grey). */
function faceColours(ids: Uint32Array, faceOf: Uint32Array): Float32Array {
  const out = new Float32Array(3 * faceOf.length).fill(0.5);
  for (let i = 0; i < faceOf.length; ++i) {
    const f = faceOf[i]!;
    if (f === NO_FACE) continue;
    const c = paletteColour(ids[f] ?? NO_CLUSTER);
    out[3 * i] = c[0];
    out[3 * i + 1] = c[1];
    out[3 * i + 2] = c[2];
  }
  return out;
}

