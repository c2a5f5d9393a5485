// Units of the studio's front end that need no browser: the binary frame decoder (the layout of
// docs/design/0016-studio.md, corner patches included), fan triangulation, the frame store's
// budget and its patched topologies, the 3D view's level of detail (a tear stays open; patched
// along a tear, it equals one built afresh) and its worker (run in a Node worker thread standing
// in for the page's Web Worker). Bundled with esbuild into temporary modules.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { createRequire } from "node:module";
import { pathToFileURL } from "node:url";
import { Worker } from "node:worker_threads";
import { studioDir, expectedFrameBytes } from "./studio_harness.mjs";

let M;
let workerFile;
let tempDir;
before(async () => {
  const require = createRequire(path.join(studioDir, "package.json"));
  const esbuild = require("esbuild");
  tempDir = fs.mkdtempSync(path.join(os.tmpdir(), "mm-front-units-"));
  const entry = path.join(tempDir, "entry.ts");
  fs.writeFileSync(entry, ["geometry_frame", "frame_store", "lod", "lod_builder", "vertex_normals"].map((m) => `export * from ${JSON.stringify(path.join(studioDir, "src", m))};`).join("\n"));
  const out = path.join(tempDir, "units.mjs");
  await esbuild.build({ entryPoints: [entry], bundle: true, format: "esm", platform: "neutral", outfile: out, logLevel: "warning" });
  M = await import(pathToFileURL(out).href);
  // the worker as built for the page, with a worker thread's port standing in for `self`
  workerFile = path.join(tempDir, "lod_worker.mjs");
  await esbuild.build({
    entryPoints: [path.join(studioDir, "src/lod_worker.ts")], bundle: true, format: "esm", platform: "neutral", outfile: workerFile, logLevel: "warning",
    banner: { js: 'import { parentPort } from "node:worker_threads"; const self = { postMessage: (m, t) => parentPort.postMessage(m, t) }; parentPort.on("message", (data) => self.onmessage({ data }));' },
  });
});
after(() => fs.rmSync(tempDir, { recursive: true, force: true }));

/**
 * A W x H quad grid's mesh. A cut at column `cut` is an unsew's result: the quads right of it
 * use vertices of their own on that line (below row `rows`: a tear that far), appended after the
 * grid's, at x moved by `gap`.
 */
function gridMesh(W, H, { cut = -1, rows = H + 1, gap = 0.3 } = {}) {
  const positions = [];
  for (let j = 0; j <= H; ++j) for (let i = 0; i <= W; ++i) positions.push(i, j, 0);
  const grid = (i, j) => j * (W + 1) + i;
  const cutVertex = (j) => (W + 1) * (H + 1) + j;
  if (cut >= 0) for (let j = 0; j <= H; ++j) positions.push(cut + gap, j, 0);
  const offsets = [0], corners = [], cluster = [], piece = [];
  for (let j = 0; j < H; ++j) for (let i = 0; i < W; ++i) {
    const side = cut >= 0 && i >= cut ? 1 : 0;
    const v = (a, b) => (side && a === cut && b < rows ? cutVertex(b) : grid(a, b));
    corners.push(v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
    offsets.push(corners.length);
    cluster.push(i < W / 2 ? 0 : 1);
    piece.push(side);
  }
  return { positions, offsets, corners, cluster, piece };
}

/**
 * A binary frame as the server encodes it: the flags follow from what is given (offsets and
 * corners: 1, cluster and piece: 2, highlight: 8, base and pairs: 16).
 */
function encodeFrame({ frame = 3, revision = 7, positions, faces = 0, offsets, corners, base, pairs, cluster, piece, highlight = [] }) {
  const V = positions.length / 3, Hn = highlight.length;
  const F = offsets ? offsets.length - 1 : cluster ? cluster.length : faces;
  const C = corners ? corners.length : pairs ? pairs.length / 2 : 0;
  const flags = (offsets ? 1 : 0) | (cluster ? 2 : 0) | (Hn ? 8 : 0) | (pairs ? 16 : 0);
  const words = [].concat(offsets ? [offsets, corners] : [], pairs ? [[base], pairs] : [], cluster ? [cluster, piece] : [], [highlight]).flat();
  const buf = new ArrayBuffer(40 + 12 * V + 4 * words.length);
  const dv = new DataView(buf);
  dv.setUint32(0, 0x314d4d46, true); dv.setUint32(4, flags, true); dv.setBigInt64(8, BigInt(frame), true);
  dv.setUint32(16, V, true); dv.setUint32(20, F, true); dv.setUint32(24, C, true); dv.setUint32(28, 0, true); dv.setUint32(32, Hn, true); dv.setUint32(36, revision, true);
  new Float32Array(buf, 40, 3 * V).set(positions);
  new Uint32Array(buf, 40 + 12 * V, words.length).set(words);
  return buf;
}

/** A W x H quad grid as the server encodes it (flags 1|2, optionally 8 with highlight). */
function gridFrame(W, H, { frame = 3, cut = -1, highlight = [] } = {}) {
  return encodeFrame({ frame, ...gridMesh(W, H, { cut }), highlight });
}

/** The pairs (corner, vertex) that turn corners `from` into `to`. */
function cornerPatch(from, to) {
  const pairs = [];
  for (let i = 0; i < to.length; ++i) if (from[i] !== to[i]) pairs.push(i, to[i]);
  return pairs;
}

/** fn() with console.error collected instead of printed. */
function collectingErrors(fn) {
  const errors = [];
  const consoleError = console.error;
  console.error = (...a) => errors.push(a.map(String).join(" "));
  try { fn(); } finally { console.error = consoleError; }
  return errors;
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
  const longer = new Uint8Array(buf.byteLength + 4); longer.set(new Uint8Array(buf));
  assert.throws(() => M.decodeGeometryFrame(longer.buffer), /header says/);
});

test("a corner patch and colours without connectivity decode", () => {
  const { positions, cluster, piece } = gridMesh(3, 2, { cut: 1 });
  const patch = encodeFrame({ frame: 6, revision: 9, positions, faces: 6, base: 8, pairs: [1, 12, 6, 13], highlight: [2] });
  assert.equal(expectedFrameBytes(Buffer.from(patch)), patch.byteLength, "the harness's layout agrees");
  const g = M.decodeGeometryFrame(patch);
  assert.equal(g.flags, 16 | 8);
  assert.equal(g.faceCount, 6);
  assert.equal(g.topologyRevision, 9);
  assert.equal(g.patchBase, 8);
  assert.deepEqual([...g.patchPairs], [1, 12, 6, 13]);
  assert.equal(g.faceOffsets, null);
  assert.equal(g.corners, null);
  assert.deepEqual([...g.highlight], [2]);

  const colours = encodeFrame({ frame: 7, positions, cluster, piece });
  assert.equal(expectedFrameBytes(Buffer.from(colours)), colours.byteLength);
  const c = M.decodeGeometryFrame(colours);
  assert.equal(c.flags, 2);
  assert.equal(c.faceOffsets, null);
  assert.deepEqual([...c.faceCluster], cluster);
  assert.deepEqual([...c.facePiece], piece);
  assert.equal(c.patchPairs, null);

  const both = patch.slice(0); new DataView(both).setUint32(4, 16 | 1, true);
  assert.throws(() => M.decodeGeometryFrame(both), /both full connectivity and a corner patch/);
  const offsetsOff = gridFrame(2, 2); // 9 vertices, 4 quads: the last face offset says 15 of the 16 corners
  new DataView(offsetsOff).setUint32(40 + 12 * 9 + 4 * 4, 15, true);
  assert.throws(() => M.decodeGeometryFrame(offsetsOff), /face offsets run from 0 to 15, not 0 to 16 corners/);
});

test("a corner patch applied by the store gives the corners of the patched connectivity", () => {
  const W = 6, H = 4, cut = 3;
  const whole = gridMesh(W, H), torn = gridMesh(W, H, { cut });
  const store = new M.FrameStore();
  const first = store.add(M.decodeGeometryFrame(encodeFrame({ frame: 0, revision: 7, ...whole })));
  const firstCorners = first.topology.corners.slice();
  const pairs = cornerPatch(whole.corners, torn.corners);
  assert.ok(pairs.length > 0 && pairs.length / 2 < torn.corners.length / 4, "a patch is a few corners");
  const patchFrame = encodeFrame({ frame: 1, revision: 8, positions: torn.positions, faces: W * H, base: 7, pairs });
  const patched = store.add(M.decodeGeometryFrame(patchFrame));
  const full = M.decodeGeometryFrame(encodeFrame({ frame: 1, revision: 8, ...torn }));
  assert.deepEqual([...patched.topology.corners], [...full.corners]);
  assert.equal(patched.topology.revision, 8);
  assert.equal(patched.topology.faceOffsets, first.topology.faceOffsets, "the faces are shared");
  assert.deepEqual([...patched.topology.faceCluster], whole.cluster, "without colours in the patch, the previous ones");
  assert.notEqual(patched.topology.serial, first.topology.serial);
  assert.deepEqual([...first.topology.corners], [...firstCorners], "the older frame keeps its own corners");
  assert.deepEqual([...store.get(0).topology.corners], [...firstCorners]);
  assert.equal(patched.bytes, patchFrame.byteLength + 4 * torn.corners.length, "the stored frame counts the corners it owns");
  // a patch with its colours takes them; one applied again from a newer revision still fits (cumulative, absolute)
  const recoloured = store.add(M.decodeGeometryFrame(encodeFrame({ frame: 2, revision: 9, positions: torn.positions, base: 7, pairs, cluster: torn.piece, piece: torn.piece })));
  assert.deepEqual([...recoloured.topology.corners], [...full.corners]);
  assert.deepEqual([...recoloured.topology.faceCluster], torn.piece);
  // then a positions-only frame keeps the topology as it is
  const moved = store.add(M.decodeGeometryFrame(encodeFrame({ frame: 3, revision: 9, positions: torn.positions })));
  assert.equal(moved.topology, recoloured.topology);
});

test("a patch the page's connectivity is too old for is refused, the old topology kept", () => {
  const whole = gridMesh(4, 2), torn = gridMesh(4, 2, { cut: 2 });
  const pairs = cornerPatch(whole.corners, torn.corners);
  const patchFrame = (base) => M.decodeGeometryFrame(encodeFrame({ frame: 1, revision: 12, positions: torn.positions, faces: 8, base, pairs }));
  const empty = new M.FrameStore();
  const noTopology = collectingErrors(() => empty.add(patchFrame(7)));
  assert.equal(empty.topology, null);
  assert.match(noTopology.join("\n"), /corner patch .*not applied .*no connectivity/);

  const store = new M.FrameStore();
  const first = store.add(M.decodeGeometryFrame(encodeFrame({ frame: 0, revision: 7, ...whole })));
  const before = first.topology.corners.slice();
  let stale;
  const errors = collectingErrors(() => { stale = store.add(patchFrame(9)); });
  assert.equal(errors.length, 1);
  assert.match(errors[0], /revision 7, older than the patch's base/);
  assert.equal(store.topology, first.topology);
  assert.equal(stale.topology, first.topology);
  assert.deepEqual([...first.topology.corners], [...before]);
  // and one that names a corner past the connectivity's
  const wrong = collectingErrors(() => store.add(M.decodeGeometryFrame(encodeFrame({ frame: 2, revision: 12, positions: torn.positions, faces: 8, base: 7, pairs: [1000, 0] }))));
  assert.match(wrong.join("\n"), /sets corner 1000 of 32/);
  assert.equal(store.topology, first.topology);
});

// An independent oracle: a sphere's vertex normals point away from its centre. A tessellated
// sphere (latitude-longitude quads as two triangles, outward winding) is enough.
test("vertex normals are unit, outward on a sphere, and area-weighted", () => {
  const rings = 24, segments = 48, positions = [], index = [];
  for (let i = 0; i <= rings; ++i) {
    const theta = (Math.PI * i) / rings;
    for (let j = 0; j < segments; ++j) {
      const phi = (2 * Math.PI * j) / segments;
      positions.push(Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta));
    }
  }
  const at = (i, j) => i * segments + (j % segments);
  for (let i = 0; i < rings; ++i)
    for (let j = 0; j < segments; ++j) index.push(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1));
  const p = Float32Array.from(positions), n = new Float32Array(p.length).fill(7);
  M.computeVertexNormals(Uint32Array.from(index), p, n);
  let worst = 1;
  for (let v = segments; v < p.length / 3 - segments; ++v) {  // the poles' rings are degenerate
    const len = Math.hypot(n[3 * v], n[3 * v + 1], n[3 * v + 2]);
    assert.ok(Math.abs(len - 1) < 1e-5, `unit length at ${v}: ${len}`);
    worst = Math.min(worst, n[3 * v] * p[3 * v] + n[3 * v + 1] * p[3 * v + 1] + n[3 * v + 2] * p[3 * v + 2]);
  }
  assert.ok(worst > 0.99, `every normal within 8 degrees of the radius: worst cosine ${worst}`);
  // one big and one small triangle sharing a vertex: the big one's normal dominates
  const q = Float32Array.from([0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 0, 0.1, 0, 0.1, 0.1]);
  const m = new Float32Array(15);
  M.computeVertexNormals([0, 1, 2, 0, 3, 4], q, m);  // z-normal (area 50) and x-normal (area 0.005)
  assert.ok(m[2] > 0.99 && Math.abs(m[0]) < 0.01, `area weighted: ${Array.from(m.slice(0, 3))}`);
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

/** A Node worker thread running the bundled lod_worker, in the shape LodBuilder drives. */
function nodeLodWorker(file) {
  const thread = new Worker(file);
  const like = {
    onmessage: null, onerror: null,
    postMessage: (job, transfer) => thread.postMessage(job, transfer),
    terminate: () => thread.terminate(),
  };
  thread.on("message", (data) => like.onmessage?.({ data }));
  thread.on("error", (e) => like.onerror?.(e));
  return like;
}

test("the worker builds the same level of detail as buildLod does on the main thread", async () => {
  const W = 120, H = 90;
  const g = M.decodeGeometryFrame(gridFrame(W, H, { cut: 40 }));
  const triangles = M.triangulateFans(g.faceOffsets, g.corners);
  const expected = M.buildLod(g.vertexCount, g.positions, g.faceOffsets, g.corners, triangles, 800);
  let worker;
  const results = [];
  let resolveNext = null;
  const builder = new M.LodBuilder((lod, context) => { results.push({ lod, context }); resolveNext?.(); }, () => (worker = nodeLodWorker(workerFile)));
  const next = (input, context) => new Promise((resolve, reject) => {
    resolveNext = resolve;
    builder.request(input, context);
    setTimeout(() => reject(new Error("no level of detail from the worker in 20 s")), 20000).unref();
  }).then(() => results.at(-1));
  const built = await next({ vertexCount: g.vertexCount, positions: g.positions, faceOffsets: g.faceOffsets, corners: g.corners, targetClusters: 800 }, "grid");
  assert.equal(built.context, "grid");
  assert.equal(built.lod.error, null);
  assert.equal(built.lod.patched, false);
  assert.equal(built.lod.triangles, W * H * 2);
  assert.deepEqual([...built.lod.reps], [...expected.reps]);
  assert.deepEqual([...built.lod.index], [...expected.index]);
  assert.deepEqual([...built.lod.clusterOf], [...expected.clusterOf]);
  // each representative takes the colour of a face it is a corner of
  const faceOf = M.vertexFaces(g.vertexCount, g.faceOffsets, g.corners);
  assert.deepEqual([...built.lod.repFace], [...expected.reps].map((r) => faceOf[r]));
  assert.equal(g.positions.length, 3 * g.vertexCount, "the page's arrays are not the ones transferred");

  // the same faces with a few corners moved: the worker patches what it kept
  const torn = M.decodeGeometryFrame(gridFrame(W, H, { cut: 80 }));
  const patched = await next({ vertexCount: torn.vertexCount, positions: torn.positions, faceOffsets: g.faceOffsets, corners: torn.corners, targetClusters: 800 }, "torn");
  await worker.terminate();
  assert.equal(patched.context, "torn");
  assert.equal(patched.lod.patched, true);
  assert.ok(patched.lod.index.length / 3 > 500);
});

/** A level of detail as vertex sets: each vertex's representative, and the coarse triangles as sorted representative triples. */
function lodShape(lod) {
  const repOf = [...lod.clusterOf].map((c) => lod.reps[c]);
  const triangles = [];
  for (let t = 0; t < lod.index.length; t += 3) triangles.push([lod.reps[lod.index[t]], lod.reps[lod.index[t + 1]], lod.reps[lod.index[t + 2]]].sort((a, b) => a - b).join(","));
  return { repOf, triangles: triangles.sort() };
}

test("a level of detail patched along a tear equals one built afresh for the torn mesh", () => {
  const W = 60, H = 40, cut = 23, target = 300;
  // the new vertices sit where the old ones are (an unsew moves nothing), so a build afresh puts
  // them in the same cells as the patch does
  const whole = gridMesh(W, H);
  const halfway = gridMesh(W, H, { cut, rows: H / 2, gap: 0 });
  const through = gridMesh(W, H, { cut, gap: 0 });
  const input = (mesh, positions = mesh.positions) => ({
    vertexCount: positions.length / 3, positions: Float32Array.from(positions), faceOffsets: Uint32Array.from(whole.offsets),
    corners: Uint32Array.from(mesh.corners), targetClusters: target,
  });
  const { kept, lod: first } = M.IncrementalLod.build(input(whole));
  assert.ok(kept, "a grid's level of detail can be patched");
  assert.equal(first.patched, false);
  // the tear halfway (the cut's vertices all there, the upper ones unused yet), then through
  let corners = whole.corners;
  for (const mesh of [halfway, through]) {
    const pairs = Uint32Array.from(cornerPatch(corners, mesh.corners));
    const lod = kept.patch(pairs, mesh.positions.length / 3);
    assert.ok(lod && lod.patched);
    const fresh = M.lodOfMesh(input(mesh));
    assert.deepEqual(lodShape(lod), lodShape(fresh));
    const faceOf = M.vertexFaces(fresh.clusterOf.length, Uint32Array.from(whole.offsets), Uint32Array.from(mesh.corners));
    for (let c = 0; c < lod.reps.length; ++c) {
      if (lod.clusterOf[lod.reps[c]] === c) assert.equal(lod.repFace[c], faceOf[lod.reps[c]], `cluster ${c}'s colour face`);
    }
    assert.ok(lod.ms < fresh.ms * 10 + 50);
    corners = mesh.corners;
  }
  // nothing joins the two sides of the tear
  const final = kept.patch(new Uint32Array(0), through.positions.length / 3);
  const side = (v) => (v >= (W + 1) * (H + 1) || v % (W + 1) > cut ? 1 : v % (W + 1) < cut ? 0 : -1);
  for (let t = 0; t < final.index.length; t += 3) {
    const sides = new Set([0, 1, 2].map((k) => side(final.reps[final.index[t + k]])).filter((s) => s >= 0));
    assert.ok(sides.size <= 1, `coarse triangle ${t / 3} across the tear`);
  }
  assert.equal(kept.patch(Uint32Array.from([0, 1]), 3), null, "fewer vertices than it has: build anew");
});

test("the level-of-detail builder keeps one build in flight and only the newest request waiting", async () => {
  const posted = [];
  const fake = { onmessage: null, onerror: null, postMessage: (job) => posted.push(job), terminate: () => {} };
  const done = [];
  const builder = new M.LodBuilder((build, context) => done.push(context), () => fake);
  const mesh = M.decodeGeometryFrame(gridFrame(4, 4));
  const input = { vertexCount: mesh.vertexCount, positions: mesh.positions, faceOffsets: mesh.faceOffsets, corners: mesh.corners, targetClusters: 4 };
  for (const name of ["a", "b", "c"]) builder.request(input, name);
  assert.equal(posted.length, 1, "one in flight");
  assert.equal(posted[0].kind, "build");
  assert.notEqual(posted[0].input.corners, mesh.corners, "a copy is posted");
  assert.ok(builder.busy);
  const runner = new M.LodJobRunner();
  const reply = (job) => fake.onmessage({ data: runner.run(job) });
  reply(posted[0]);
  assert.equal(posted.length, 2, "the newest waiting one is sent next");
  assert.equal(posted[1].kind, "patch", "the same mesh again: a patch");
  assert.equal(posted[1].pairs.length, 0);
  reply(posted[1]);
  assert.deepEqual(done, ["a", "c"], "b was replaced by c before it started");
  assert.ok(!builder.busy);
  // other faces: a build; a patch the runner cannot follow: built anew
  const other = M.decodeGeometryFrame(gridFrame(5, 4));
  builder.request({ vertexCount: other.vertexCount, positions: other.positions, faceOffsets: other.faceOffsets, corners: other.corners, targetClusters: 4 }, "e");
  assert.equal(posted.at(-1).kind, "build");
  reply(posted.at(-1));
  const moved = other.corners.slice(); moved[0] = 1;
  builder.request({ vertexCount: other.vertexCount, positions: other.positions, faceOffsets: other.faceOffsets, corners: moved, targetClusters: 4 }, "f");
  assert.equal(posted.at(-1).kind, "patch");
  assert.deepEqual([...posted.at(-1).pairs], [0, 1]);
  fake.onmessage({ data: { ticket: posted.at(-1).ticket, lod: null } });
  assert.equal(posted.at(-1).kind, "build", "sent again whole");
  reply(posted.at(-1));
  assert.deepEqual(done, ["a", "c", "e", "f"]);

  // a worker that cannot start: the builds go on, on the main thread, and the console says so
  let fallback;
  const errors = collectingErrors(() => {
    fallback = new M.LodBuilder((build, context) => done.push(context), () => { throw new Error("no workers here"); });
    fallback.request(input, "d");
  });
  assert.match(errors.join("\n"), /level-of-detail worker failed .*no workers here/);
  await new Promise((r) => setTimeout(r, 20));
  assert.deepEqual(done, ["a", "c", "e", "f", "d"]);
});
