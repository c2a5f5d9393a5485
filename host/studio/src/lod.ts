// Level of detail for meshes with more triangles than a software rasteriser can draw at an
// interactive rate (SwiftShader in headless Chromium draws about 0.5 M triangles a second): the
// vertices in one cell of a regular grid are grouped when the mesh's EDGES join them (so a tear,
// which leaves no edge across it, stays open), each group drawn at one representative vertex, and
// the triangles between three different groups kept. Built once per connectivity, in a worker
// (lod_builder.ts); a connectivity that only moved corners to other vertices (an unsew's) patches
// the clusters around those corners instead (IncrementalLod); each frame only the
// representatives' positions are gathered.

import { NO_FACE, triangulateFans, vertexFaces } from "./geometry_frame";

export interface Lod {
  /** representative (original) vertex of each cluster */
  reps: Uint32Array;
  /** the coarse triangles, as cluster indices */
  index: Uint32Array;
  /** cluster of each original vertex */
  clusterOf: Uint32Array;
}

const NONE = 0xffffffff;

/**
 * Clusters of the vertices: the vertices in one cell of a regular grid over `positions`, joined by
 * the mesh edges within that cell (union-find), so about `targetClusters` clusters of a surface;
 * and the triangles of `triangles` between three different clusters (duplicates dropped).
 */
export function buildLod(V: number, positions: Float32Array, faceOffsets: Uint32Array, corners: Uint32Array, triangles: Uint32Array, targetClusters: number): Lod {
  const { clusterOf, reps, coarse } = clusterMesh(V, positions, faceOffsets, corners, triangles, targetClusters);
  return { reps: Uint32Array.from(reps), index: coarse.index(), clusterOf };
}

interface Clustering {
  /** each vertex's grid cell (a number naming the cell) */
  cellOf: Float64Array;
  clusterOf: Uint32Array;
  reps: number[];
  coarse: CoarseTriangles;
}

function clusterMesh(V: number, positions: Float32Array, faceOffsets: Uint32Array, corners: Uint32Array, triangles: Uint32Array, targetClusters: number): Clustering {
  const cellOf = gridCells(V, positions, triangles, targetClusters);
  const { clusterOf, reps } = clustersInCells(V, faceOffsets, corners, cellOf);
  const coarse = new CoarseTriangles(reps.length);
  for (let t = 0; t + 2 < triangles.length; t += 3) coarse.add(clusterOf[triangles[t]!]!, clusterOf[triangles[t + 1]!]!, clusterOf[triangles[t + 2]!]!, 1);
  return { cellOf, clusterOf, reps, coarse };
}

/** Each vertex's cell of a regular grid whose cell size makes about `targetClusters` cells of the surface. */
function gridCells(V: number, positions: Float32Array, triangles: Uint32Array, targetClusters: number): Float64Array {
  // the cell size from the surface's area: area / h^2 cells are about targetClusters
  let area = 0;
  const stride = triangles.length > 300_000 ? 3 * 16 : 3; // a sample of the triangles is enough
  for (let t = 0; t + 2 < triangles.length; t += stride) {
    const a = 3 * triangles[t]!, b = 3 * triangles[t + 1]!, c = 3 * triangles[t + 2]!;
    const ux = positions[b]! - positions[a]!, uy = positions[b + 1]! - positions[a + 1]!, uz = positions[b + 2]! - positions[a + 2]!;
    const vx = positions[c]! - positions[a]!, vy = positions[c + 1]! - positions[a + 1]!, vz = positions[c + 2]! - positions[a + 2]!;
    const cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    area += 0.5 * Math.sqrt(cx * cx + cy * cy + cz * cz);
  }
  area *= stride / 3;
  let minX = Infinity, minY = Infinity, minZ = Infinity;
  for (let v = 0; v < V; ++v) {
    minX = Math.min(minX, positions[3 * v]!);
    minY = Math.min(minY, positions[3 * v + 1]!);
    minZ = Math.min(minZ, positions[3 * v + 2]!);
  }
  const h = Math.sqrt(area / Math.max(1, targetClusters)) || 1;
  const cellOf = new Float64Array(V);
  const M = 1 << 17;
  for (let v = 0; v < V; ++v) {
    const ix = Math.min(M - 1, Math.floor((positions[3 * v]! - minX) / h));
    const iy = Math.min(M - 1, Math.floor((positions[3 * v + 1]! - minY) / h));
    const iz = Math.min(M - 1, Math.floor((positions[3 * v + 2]! - minZ) / h));
    cellOf[v] = ix + M * (iy + M * iz);
  }
  return cellOf;
}

/** The vertices joined by edges within their cell (union-find); each cluster's representative is its lowest vertex. */
function clustersInCells(V: number, faceOffsets: Uint32Array, corners: Uint32Array, cellOf: Float64Array): { clusterOf: Uint32Array; reps: number[] } {
  const parent = new Uint32Array(V);
  for (let v = 0; v < V; ++v) parent[v] = v;
  const find = (x: number): number => {
    while (parent[x] !== x) {
      parent[x] = parent[parent[x]!]!;
      x = parent[x]!;
    }
    return x;
  };
  const F = faceOffsets.length - 1;
  for (let f = 0; f < F; ++f) {
    const a = faceOffsets[f]!, b = faceOffsets[f + 1]!;
    for (let i = a; i < b; ++i) {
      const u = corners[i]!, w = corners[i + 1 < b ? i + 1 : a]!;
      if (u >= V || w >= V || cellOf[u] !== cellOf[w]) continue;
      const ru = find(u), rw = find(w);
      if (ru !== rw) parent[ru < rw ? rw : ru] = ru < rw ? ru : rw;
    }
  }
  const clusterOfRoot = new Uint32Array(V).fill(NONE);
  const clusterOf = new Uint32Array(V);
  const reps: number[] = [];
  for (let v = 0; v < V; ++v) {
    const r = find(v);
    if (clusterOfRoot[r] === NONE) {
      clusterOfRoot[r] = reps.length;
      reps.push(r);
    }
    clusterOf[v] = clusterOfRoot[r]!;
  }
  return { clusterOf, reps };
}

/** Cluster numbers below this make exact triangle keys however many clusters there are, so patches may add clusters. */
const KEY_BASE = 1 << 17;

interface CoarseTriangle {
  a: number;
  b: number;
  c: number;
  /** the fine triangles it stands for: a patch takes some away and adds others */
  count: number;
}

/** The triangles between three different clusters, each once (as first met), counted. */
class CoarseTriangles {
  private readonly byKey = new Map<number, CoarseTriangle>();
  constructor(private readonly clusters: number) {}

  /** Whether the keys stay exact for cluster numbers up to KEY_BASE (else a patch must build anew). */
  get patchable(): boolean {
    return this.clusters < KEY_BASE;
  }

  add(a: number, b: number, c: number, delta: 1 | -1): void {
    if (a === b || b === c || a === c) return;
    const lo = Math.min(a, b, c), hi = Math.max(a, b, c), mid = a + b + c - lo - hi;
    const K = this.clusters;
    const key = K < KEY_BASE ? (lo * KEY_BASE + mid) * KEY_BASE + hi : K < 200_000 ? (lo * K + mid) * K + hi : lo * 1e10 + mid * 1e5 + (hi % 1e5); // exact below 2^53
    const t = this.byKey.get(key);
    if (!t) {
      if (delta > 0) this.byKey.set(key, { a, b, c, count: 1 });
    } else if ((t.count += delta) <= 0) {
      this.byKey.delete(key);
    }
  }

  index(): Uint32Array {
    const out = new Uint32Array(3 * this.byKey.size);
    let k = 0;
    for (const t of this.byKey.values()) {
      out[k++] = t.a;
      out[k++] = t.b;
      out[k++] = t.c;
    }
    return out;
  }
}

/** out[i] = positions[from[i]] for 3-vectors: the drawn positions (or colours) of one frame. */
export function gatherPositions(positions: Float32Array, from: Uint32Array, out: Float32Array): void {
  for (let i = 0; i < from.length; ++i) {
    const v = 3 * from[i]!;
    out[3 * i] = positions[v]!;
    out[3 * i + 1] = positions[v + 1]!;
    out[3 * i + 2] = positions[v + 2]!;
  }
}

/** What a level of detail is built from; a worker is given copies of its own. */
export interface LodInput {
  vertexCount: number;
  positions: Float32Array;
  faceOffsets: Uint32Array;
  corners: Uint32Array;
  targetClusters: number;
}

export interface LodOfMesh extends Lod {
  /** the face whose colour each representative takes (NO_FACE: none), so recolouring is O(reps) */
  repFace: Uint32Array;
  /** triangles of the full mesh */
  triangles: number;
  /** why the level of detail is empty (a corner names a vertex past V), else null */
  error: string | null;
  /** made by patching the previous one rather than built anew */
  patched: boolean;
  /** time taken to make it */
  ms: number;
}

/** A mesh's fans triangulated and reduced (buildLod), with each representative's face. */
export function lodOfMesh(input: LodInput): LodOfMesh {
  return IncrementalLod.build(input).lod;
}

/**
 * A level of detail kept to follow the corners of the same faces moving to other vertices (what
 * unsews do, a few thousand corners of a million): only the clusters of the cells around the
 * moved corners are found again, and only the coarse triangles of the faces around them redone.
 * It keeps its own copy of the corners.
 */
export class IncrementalLod {
  private V: number;
  private readonly faceOffsets: Uint32Array;
  private readonly corners: Uint32Array;
  private cellOf: Float64Array;
  private clusterOf: Uint32Array;
  private readonly reps: number[];
  private readonly repFace: number[];
  private readonly coarse: CoarseTriangles;
  private readonly triangles: number;
  /** the faces with a corner at each vertex of the build (CSR), made at the first patch */
  private incidence: { start: Uint32Array; faces: Uint32Array } | null = null;
  /** faces a patch gave a corner at a vertex, beyond `incidence` (entries may be stale: checked when used) */
  private readonly moreFaces = new Map<number, number[]>();
  /** marks of the faces and vertices a patch has seen (made with `incidence`) */
  private faceStamp = new Uint32Array(0);
  private vertexStamp = new Uint32Array(0);
  private stamp = 0;

  private constructor(input: LodInput, c: Clustering, triangles: number) {
    this.V = input.vertexCount;
    this.faceOffsets = input.faceOffsets;
    this.corners = input.corners;
    this.cellOf = c.cellOf;
    this.clusterOf = c.clusterOf;
    this.reps = c.reps;
    this.coarse = c.coarse;
    this.triangles = triangles;
    const faceOf = vertexFaces(this.V, input.faceOffsets, input.corners);
    this.repFace = c.reps.map((r) => faceOf[r]!);
  }

  /** A full build; `kept` can follow patches (null when it cannot: a bad corner, too many clusters). */
  static build(input: LodInput): { kept: IncrementalLod | null; lod: LodOfMesh } {
    const t0 = performance.now();
    const { vertexCount: V, positions, faceOffsets, corners } = input;
    const triangles = triangulateFans(faceOffsets, corners);
    for (let i = 0; i < triangles.length; ++i) {
      if (triangles[i]! >= V) {
        const lod: LodOfMesh = {
          reps: new Uint32Array(0), index: new Uint32Array(0), clusterOf: new Uint32Array(V), repFace: new Uint32Array(0),
          triangles: triangles.length / 3, error: `frame connectivity names vertex ${triangles[i]} of ${V}`, patched: false, ms: performance.now() - t0,
        };
        return { kept: null, lod };
      }
    }
    const kept = new IncrementalLod(input, clusterMesh(V, positions, faceOffsets, corners, triangles, input.targetClusters), triangles.length / 3);
    return { kept: kept.coarse.patchable ? kept : null, lod: kept.snapshot(t0, false) };
  }

  /**
   * Corners set to other vertices (pairs corner, vertex; the faces the same), the mesh having
   * `vertexCount` vertices now: the level of detail of the changed mesh, or null when this one
   * cannot follow (fewer vertices, a pair out of range, too many clusters): then build anew, as
   * this one may be left half patched. A vertex first met here takes the cell of the vertex
   * whose corner it took (an unsew's new vertex starts where the old one is).
   */
  patch(pairs: Uint32Array, vertexCount: number): LodOfMesh | null {
    const t0 = performance.now();
    if (vertexCount < this.V) return null;
    for (let k = 0; k + 1 < pairs.length; k += 2) if (pairs[k]! >= this.corners.length || pairs[k + 1]! >= vertexCount) return null;
    this.ensureIncidence();
    const oldV = this.V;
    this.grow(vertexCount);
    const { corners, clusterOf, reps } = this; // after grow(), which may replace clusterOf
    const faceMark = this.nextStamp();
    const redone: number[] = []; // faces whose coarse triangles are taken out now and put back at the end
    const takeOut = (f: number): void => {
      if (this.faceStamp[f] === faceMark) return;
      this.faceStamp[f] = faceMark;
      redone.push(f);
      this.faceTriangles(f, -1);
    };
    // the faces of the moved corners go out with their old corners; then the corners move
    const seeds: number[] = [];
    for (let k = 0; k + 1 < pairs.length; k += 2) if (corners[pairs[k]!] !== pairs[k + 1]) takeOut(this.faceOfCorner(pairs[k]!));
    for (let k = 0; k + 1 < pairs.length; k += 2) {
      const corner = pairs[k]!, w = pairs[k + 1]!, u = corners[corner]!;
      if (u === w) continue;
      corners[corner] = w;
      seeds.push(u, w);
      if (Number.isNaN(this.cellOf[w])) this.cellOf[w] = this.cellOf[u]!;
      const more = this.moreFaces.get(w);
      if (more) more.push(this.faceOfCorner(corner));
      else this.moreFaces.set(w, [this.faceOfCorner(corner)]);
    }
    // every cluster that may have split or joined holds a moved corner's old or new vertex (an
    // edge changed only at them): its vertices are those reached from them within their cells
    const parts: number[][] = [];
    const vertexMark = this.stamp;
    for (const s of seeds) {
      if (this.vertexStamp[s] === vertexMark) continue;
      this.vertexStamp[s] = vertexMark;
      const part = [s];
      for (let q = 0; q < part.length; ++q) {
        this.forEachNeighbourInCell(part[q]!, (n) => {
          if (this.vertexStamp[n] === vertexMark) return;
          this.vertexStamp[n] = vertexMark;
          part.push(n);
        });
      }
      parts.push(part);
    }
    // the faces around them go out with their old clusters, then the parts are numbered. Each
    // is represented by its lowest vertex, as a build afresh would have it: a part whose lowest
    // vertex represented a cluster keeps that cluster, the others are new clusters (a cluster
    // whose representative went to another part is left empty: nothing is drawn of it)
    for (const part of parts) for (const v of part) this.forEachFaceAt(v, takeOut);
    const renumbered: number[] = [];
    for (const part of parts) {
      let lowest = part[0]!;
      for (const v of part) lowest = Math.min(lowest, v);
      let id = clusterOf[lowest]!;
      if (id === NONE || reps[id] !== lowest) {
        id = reps.length;
        reps.push(lowest);
        this.repFace.push(NO_FACE);
      }
      for (const v of part) clusterOf[v] = id;
      renumbered.push(id);
    }
    for (let v = oldV; v < vertexCount; ++v) {
      if (clusterOf[v] !== NONE) continue; // a vertex no corner names yet: a cluster of its own, as in a build
      clusterOf[v] = reps.length;
      reps.push(v);
      this.repFace.push(NO_FACE);
    }
    if (reps.length >= KEY_BASE) return null;
    for (const id of renumbered) this.repFace[id] = this.lastFaceAt(reps[id]!);
    for (const f of redone) this.faceTriangles(f, 1);
    return this.snapshot(t0, true);
  }

  private snapshot(t0: number, patched: boolean): LodOfMesh {
    return {
      reps: Uint32Array.from(this.reps), index: this.coarse.index(), clusterOf: this.clusterOf.slice(0, this.V),
      repFace: Uint32Array.from(this.repFace), triangles: this.triangles, error: null, patched, ms: performance.now() - t0,
    };
  }

  /** The coarse triangles of face f's fan, counted in (1) or out (-1). */
  private faceTriangles(f: number, delta: 1 | -1): void {
    const { faceOffsets, corners, clusterOf } = this;
    const a = faceOffsets[f]!, b = faceOffsets[f + 1]!;
    const first = clusterOf[corners[a]!]!;
    for (let i = a + 1; i + 1 < b; ++i) this.coarse.add(first, clusterOf[corners[i]!]!, clusterOf[corners[i + 1]!]!, delta);
  }

  private faceOfCorner(corner: number): number {
    // the last face starting at or before the corner (an empty face starts where the next does)
    let lo = 0, hi = this.faceOffsets.length - 2;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.faceOffsets[mid]! <= corner) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  /** fn(f) for the faces that may have a corner at v (a superset: each caller looks at the corners). */
  private forEachFaceAt(v: number, fn: (f: number) => void): void {
    const inc = this.incidence!;
    if (v + 1 < inc.start.length) for (let k = inc.start[v]!, e = inc.start[v + 1]!; k < e; ++k) fn(inc.faces[k]!);
    const more = this.moreFaces.get(v);
    if (more) for (const f of more) fn(f);
  }

  /** fn(n) for each vertex joined to v by an edge, in v's cell. */
  private forEachNeighbourInCell(v: number, fn: (n: number) => void): void {
    const { faceOffsets, corners, cellOf } = this;
    const cell = cellOf[v];
    this.forEachFaceAt(v, (f) => {
      const a = faceOffsets[f]!, b = faceOffsets[f + 1]!;
      for (let i = a; i < b; ++i) {
        if (corners[i] !== v) continue;
        const before = corners[i > a ? i - 1 : b - 1]!, after = corners[i + 1 < b ? i + 1 : a]!;
        if (cellOf[before] === cell) fn(before);
        if (cellOf[after] === cell) fn(after);
      }
    });
  }

  /** The last face with a corner at v (the one whose colour it takes, as vertexFaces says), NO_FACE for none. */
  private lastFaceAt(v: number): number {
    let last = -1;
    this.forEachFaceAt(v, (f) => {
      if (f <= last) return;
      for (let i = this.faceOffsets[f]!, e = this.faceOffsets[f + 1]!; i < e; ++i) {
        if (this.corners[i] === v) {
          last = f;
          return;
        }
      }
    });
    return last < 0 ? NO_FACE : last;
  }

  private ensureIncidence(): void {
    if (this.incidence) return;
    const { V, corners, faceOffsets } = this;
    const start = new Uint32Array(V + 1);
    for (let i = 0; i < corners.length; ++i) if (corners[i]! < V) start[corners[i]! + 1]!++;
    for (let v = 0; v < V; ++v) start[v + 1]! += start[v]!;
    const fill = start.slice(0, V);
    const faces = new Uint32Array(start[V]!);
    for (let f = 0; f + 1 < faceOffsets.length; ++f) {
      for (let i = faceOffsets[f]!, e = faceOffsets[f + 1]!; i < e; ++i) {
        const v = corners[i]!;
        if (v < V) faces[fill[v]!++] = f;
      }
    }
    this.incidence = { start, faces };
    this.faceStamp = new Uint32Array(faceOffsets.length - 1);
    this.vertexStamp = new Uint32Array(V);
  }

  /** Room for `vertexCount` vertices; the new ones have no cell and no cluster yet. */
  private grow(vertexCount: number): void {
    if (vertexCount > this.cellOf.length) {
      const capacity = Math.max(vertexCount, Math.ceil(this.cellOf.length * 1.25));
      const cellOf = new Float64Array(capacity).fill(NaN);
      cellOf.set(this.cellOf.subarray(0, this.V));
      this.cellOf = cellOf;
      const clusterOf = new Uint32Array(capacity).fill(NONE);
      clusterOf.set(this.clusterOf.subarray(0, this.V));
      this.clusterOf = clusterOf;
      const vertexStamp = new Uint32Array(capacity);
      vertexStamp.set(this.vertexStamp.subarray(0, this.V));
      this.vertexStamp = vertexStamp;
    } else {
      this.cellOf.fill(NaN, this.V, vertexCount);
      this.clusterOf.fill(NONE, this.V, vertexCount);
    }
    this.V = vertexCount;
  }

  /** A new mark for the face and vertex stamps (cleared when the counter wraps). */
  private nextStamp(): number {
    if (++this.stamp === 0xffffffff) {
      this.faceStamp.fill(0);
      this.vertexStamp.fill(0);
      this.stamp = 1;
    }
    return this.stamp;
  }
}
