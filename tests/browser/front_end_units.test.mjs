// Units of the studio's front end that need no browser: the binary frame decoder (the layout of
// docs/design/0016-studio.md), fan triangulation, the frame store's budget and the 3D view's
// level of detail (a tear stays open). Bundled with esbuild into a temporary module.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { createRequire } from "node:module";
import { pathToFileURL } from "node:url";
import { studioDir } from "./studio_harness.mjs";

let M;
before(async () => {
  const require = createRequire(path.join(studioDir, "package.json"));
  const esbuild = require("esbuild");
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "mm-front-units-"));
  const entry = path.join(dir, "entry.ts");
  fs.writeFileSync(entry, ["geometry_frame", "frame_store", "lod"].map((m) => `export * from ${JSON.stringify(path.join(studioDir, "src", m))};`).join("\n"));
  const out = path.join(dir, "units.mjs");
  await esbuild.build({ entryPoints: [entry], bundle: true, format: "esm", platform: "neutral", outfile: out, logLevel: "warning" });
  M = await import(pathToFileURL(out).href);
  fs.rmSync(dir, { recursive: true, force: true });
});

/** A W x H quad grid as the server encodes it (flags 1|2, optionally 8 with highlight). */
function gridFrame(W, H, { frame = 3, cut = -1, highlight = [] } = {}) {
  const positions = [];
  const vertex = new Map();
  const vid = (i, j, side) => {
    const key = `${i},${j},${side}`;
    if (!vertex.has(key)) { vertex.set(key, positions.length / 3); positions.push(i + (side ? 0.3 : 0), j, 0); }
    return vertex.get(key);
  };
  const offsets = [0], corners = [], cluster = [], piece = [];
  for (let j = 0; j < H; ++j) for (let i = 0; i < W; ++i) {
    // a cut at column `cut`: the quads right of it use their own vertices on that line
    const side = cut >= 0 && i >= cut ? 1 : 0;
    const v = (a, b) => vid(a, b, a === cut ? side : 0);
    corners.push(v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
    offsets.push(corners.length);
    cluster.push(i < W / 2 ? 0 : 1);
    piece.push(side);
  }
  const V = positions.length / 3, F = W * H, C = corners.length, Hn = highlight.length;
  const flags = 1 | 2 | (Hn ? 8 : 0);
  const bytes = 40 + 12 * V + 4 * (F + 1) + 4 * C + 8 * F + 4 * Hn;
  const buf = new ArrayBuffer(bytes);
  const dv = new DataView(buf);
  dv.setUint32(0, 0x314d4d46, true); dv.setUint32(4, flags, true); dv.setBigInt64(8, BigInt(frame), true);
  dv.setUint32(16, V, true); dv.setUint32(20, F, true); dv.setUint32(24, C, true); dv.setUint32(28, 0, true); dv.setUint32(32, Hn, true); dv.setUint32(36, 7, true);
  let o = 40;
  new Float32Array(buf, o, 3 * V).set(positions); o += 12 * V;
  new Uint32Array(buf, o, F + 1).set(offsets); o += 4 * (F + 1);
  new Uint32Array(buf, o, C).set(corners); o += 4 * C;
  new Uint32Array(buf, o, F).set(cluster); o += 4 * F;
  new Uint32Array(buf, o, F).set(piece); o += 4 * F;
  new Uint32Array(buf, o, Hn).set(highlight);
  return buf;
}

test("the binary frame decodes with zero-copy views", () => {
  const buf = gridFrame(3, 2, { frame: 5, highlight: [0, 4] });
  const g = M.decodeGeometryFrame(buf);
  assert.equal(g.frame, 5);
  assert.equal(g.vertexCount, 12);
  assert.equal(g.topologyRevision, 7);
  assert.equal(g.positions.buffer, buf, "positions are a view, not a copy");
  assert.equal(g.faceOffsets.length, 7);
  assert.equal(g.corners.length, 24);
  assert.deepEqual([...g.faceCluster], [0, 0, 1, 0, 0, 1]);
  assert.deepEqual([...g.highlight], [0, 4]);
  assert.equal(g.points, null);
  assert.throws(() => M.decodeGeometryFrame(buf.slice(0, 100)), /layout needs/);
  const bad = buf.slice(0); new DataView(bad).setUint32(0, 1, true);
  assert.throws(() => M.decodeGeometryFrame(bad), /magic/);
});

test("polygons triangulate as fans, with their faces", () => {
  const off = Uint32Array.from([0, 3, 7, 12]);
  const cor = Uint32Array.from([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]);
  const t = M.triangulateFans(off, cor);
  assert.deepEqual([...t], [0, 1, 2, 3, 4, 5, 3, 5, 6, 7, 8, 9, 7, 9, 10, 7, 10, 11]);
  assert.deepEqual([...M.triangleFaces(off, t.length / 3)], [0, 1, 1, 2, 2, 2]);
});

test("the frame store keeps frames within its budget and says which were evicted", () => {
  const one = gridFrame(10, 10).byteLength;
  const store = new M.FrameStore(one * 3.5);
  for (let f = 0; f < 6; ++f) store.add(M.decodeGeometryFrame(gridFrame(10, 10, { frame: f })));
  assert.equal(store.count, 3);
  assert.ok(store.usedBytes <= one * 3.5);
  assert.deepEqual([...store.evicted].sort(), [0, 1, 2]);
  assert.ok(store.get(5) && !store.get(0));
  assert.ok(store.get(5).topology.faceOffsets.length === 101);
});

test("the level of detail reduces a large grid and keeps a tear open", () => {
  const W = 200, H = 200, cut = 100;
  const g = M.decodeGeometryFrame(gridFrame(W, H, { cut }));
  const tris = M.triangulateFans(g.faceOffsets, g.corners);
  const lod = M.buildLod(g.vertexCount, g.positions, g.faceOffsets, g.corners, tris, 2000);
  const T = lod.index.length / 3;
  assert.ok(T < tris.length / 3 / 5 && T > 500, `coarse triangles ${T} of ${tris.length / 3}`);
  // no coarse triangle joins a cluster left of the cut to one right of it
  // left of the cut: x <= cut; the right side's vertices on the cut line sit at cut + 0.3, within
  // one cell of the left ones (cells are about 4.5 wide here), so only the edges keep them apart
  const side = (v) => (g.positions[3 * v] > cut + 0.1 ? 1 : 0);
  const sideOf = (c) => side(lod.reps[c]);
  let across = 0;
  for (let t = 0; t < lod.index.length; t += 3) {
    const s = new Set([sideOf(lod.index[t]), sideOf(lod.index[t + 1]), sideOf(lod.index[t + 2])]);
    if (s.size > 1) ++across;
  }
  assert.equal(across, 0, "triangles across the tear");
  // every vertex belongs to a cluster whose representative is on its side
  for (let v = 0; v < g.vertexCount; ++v) {
    if (sideOf(lod.clusterOf[v]) !== side(v)) assert.fail(`vertex ${v} at x=${g.positions[3 * v]} clustered across the tear`);
  }
});
