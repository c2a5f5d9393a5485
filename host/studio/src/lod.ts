// Level of detail for meshes with more triangles than a software rasteriser can draw at an
// interactive rate (SwiftShader in headless Chromium draws about 0.5 M triangles a second): the
// vertices in one cell of a regular grid are grouped when the mesh's EDGES join them (so a tear,
// which leaves no edge across it, stays open), each group drawn at one representative vertex, and
// the triangles between three different groups kept. Built once per connectivity (lodOfMesh, in
// a worker: lod_worker.ts); each frame only the representatives' positions are gathered.

import { triangulateFans, vertexFaces } from "./geometry_frame";

export interface Lod {
  /** representative (original) vertex of each cluster */
  reps: Uint32Array;
  /** the coarse triangles, as cluster indices */
  index: Uint32Array;
  /** cluster of each original vertex */
  clusterOf: Uint32Array;
}

/**
 * Clusters of the vertices: the vertices in one cell of a regular grid over `positions`, joined by
 * the mesh edges within that cell (union-find), so about `targetClusters` clusters of a surface;
 * and the triangles of `triangles` between three different clusters (duplicates dropped).
 */
export function buildLod(V: number, positions: Float32Array, faceOffsets: Uint32Array, corners: Uint32Array, triangles: Uint32Array, targetClusters: number): Lod {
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
  const NONE = 0xffffffff;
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
  const seen = new Set<number>();
  const out: number[] = [];
  const K = reps.length;
  for (let t = 0; t + 2 < triangles.length; t += 3) {
    const a = clusterOf[triangles[t]!]!, b = clusterOf[triangles[t + 1]!]!, c = clusterOf[triangles[t + 2]!]!;
    if (a === b || b === c || a === c) continue;
    const lo = Math.min(a, b, c), hi = Math.max(a, b, c), mid = a + b + c - lo - hi;
    const key = K < 200_000 ? (lo * K + mid) * K + hi : lo * 1e10 + mid * 1e5 + (hi % 1e5); // exact below 2^53
    if (seen.has(key)) continue;
    seen.add(key);
    out.push(a, b, c);
  }
  return { reps: Uint32Array.from(reps), index: Uint32Array.from(out), clusterOf };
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
  /** time taken to build it */
  ms: number;
}

/** A mesh's fans triangulated and reduced (buildLod), with each representative's face. */
export function lodOfMesh(input: LodInput): LodOfMesh {
  const t0 = performance.now();
  const { vertexCount: V, positions, faceOffsets, corners } = input;
  const triangles = triangulateFans(faceOffsets, corners);
  let error: string | null = null;
  for (let i = 0; i < triangles.length; ++i) {
    if (triangles[i]! >= V) {
      error = `frame connectivity names vertex ${triangles[i]} of ${V}`;
      break;
    }
  }
  const lod = error === null ? buildLod(V, positions, faceOffsets, corners, triangles, input.targetClusters)
    : { reps: new Uint32Array(0), index: new Uint32Array(0), clusterOf: new Uint32Array(V) };
  const faceOf = vertexFaces(V, faceOffsets, corners);
  const repFace = new Uint32Array(lod.reps.length);
  for (let i = 0; i < repFace.length; ++i) repFace[i] = faceOf[lod.reps[i]!]!;
  return { ...lod, repFace, triangles: triangles.length / 3, error, ms: performance.now() - t0 };
}
