// The studio's speed (issue 25): how soon the fabric example shows the graph and frame 0 after
// navigation (goal: 2 s); whether the 3D view of a 1000 x 1000 quad cloth keeps up with the run
// (frames received and drawn per second). Measured in the page and printed as `studio perf: ...`
// lines; the goals are reported, not asserted (house rule: speed is a benchmark's business).
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { copyExample, repoRoot, startStudio, tempDir, waitInPage, withStudio } from "./studio_harness.mjs";
import { withPlainChromium } from "./plain_chromium.mjs";

/** Frame 0 drawn: the page asks for it on opening (one step). */
async function firstFrame(page, timeoutMs) {
  await waitInPage(page, () => window.__studio && window.__studio.firstFrameMs !== null, undefined, { timeoutMs, what: "frame 0 drawn" });
}

test("fabric_tearing: the graph and frame 0 are shown, and how soon is printed", { timeout: 120000 }, async () => {
  const dir = copyExample("fabric_tearing");
  await withStudio(path.join(dir, "model.json"), async ({ studio, page, check, pageErrors }) => {
    await page.goto(studio.url);
    await firstFrame(page, 20000);
    await waitInPage(page, () => window.__studio.graphReady && window.__studio.graphReadyMs !== null, undefined, { what: "the graph" });
    const t = await page.evaluate(() => ({ graph: window.__studio.graphReadyMs, frame0: window.__studio.firstFrameMs, timing: window.__studio.timing }));
    console.log(`studio perf: page timing (ms after navigation): ${JSON.stringify(Object.fromEntries(Object.entries(t.timing).map(([k, v]) => [k, Math.round(v)])))}`);
    console.log(`studio perf: fabric_tearing graph shown ${t.graph.toFixed(0)} ms, frame 0 drawn ${t.frame0.toFixed(0)} ms after navigation`);
    // The 2 s goal is reported, not asserted (as the 1000 x 1000 figure below): a timed assertion
    // fails on a loaded machine (CI's own second build ran beside it once) without any change.
    const shown = Math.max(t.graph, t.frame0);
    console.log(`studio perf: graph and frame 0 within 2 s ${shown <= 2000 ? "met" : "NOT met"} (${shown.toFixed(0)} ms)`);
    if (process.env.MORPHOMAP_STUDIO_PERF_STRICT === "1") assert.ok(shown <= 2000, `graph and frame 0 within 2 s: ${JSON.stringify(t)}`);
    assert.deepEqual(pageErrors, []);
    assert.deepEqual(check.violations, []);
  });
});

test("1000 x 1000 quad cloth: the 3D view keeps up with the run", { timeout: 900000 }, async () => {
  // examples/smoke at 1000 x 1000 quads over the same square: a waving cloth torn along a row by
  // a scripted modifier, so the engine makes frames fast (tens of ms) and what is measured is the
  // stream and the view; the tear runs over a few frames (each a new connectivity), every other
  // frame moves 1M vertices
  const model = JSON.parse(fs.readFileSync(path.join(repoRoot, "examples/smoke/model.json"), "utf8"));
  const n = 1000;
  const grid = model.components.grid;
  assert.equal(grid.type, "core.QuadGrid");
  const scale = grid.params.width / n;
  grid.params.width = n;
  grid.params.height = n;
  grid.params.cell_size *= scale;
  Object.assign(model.components.tear.params, { row: n / 2, grid_width: n, start_frame: 10, edges_per_frame: n / 4 });
  model.components.wave.params.split_y = (n / 2 + 1) * grid.params.cell_size;  // the torn row's line
  model.frames.last = 60;
  delete model.components[model.lines.export[0]];
  model.lines.export = [];
  const dir = tempDir("morphomap-perf-");
  const file = path.join(dir, "cloth1000.model.json");
  fs.writeFileSync(file, JSON.stringify(model, null, 2));

  // the page has no test driver attached (plain_chromium.mjs: Playwright's would copy every
  // frame to this process); page errors are collected in the page itself
  const studio = await startStudio(file);
  try {
    await withPlainChromium("about:blank", async (page) => {
      await page.send("Page.enable");  // for the script below; the Network domain stays off
      await page.send("Page.addScriptToEvaluateOnNewDocument", { source: `
        window.__errors = [];
        addEventListener("error", (e) => window.__errors.push(String(e.message)));
        addEventListener("unhandledrejection", (e) => window.__errors.push(String(e.reason)));
        const consoleError = console.error.bind(console);
        console.error = (...a) => { window.__errors.push(a.map(String).join(" ")); consoleError(...a); };` });
      await page.send("Page.navigate", { url: studio.url });
      // opening computes frame 0 (the initial lines on a million quads take a while): then run
      await page.waitFor(() => window.__studio && window.__studio.valid && window.__studio.firstFrameMs !== null && window.__studio.status === "paused", undefined, { timeoutMs: 300000, what: "frame 0 shown, paused" });
      const t0 = Date.now();
      await page.evaluate(() => document.querySelector('[data-testid="run"]').click());
      // sample in the page: frames received and drawn over the run
      const r = await page.evaluate(async (lastFrame) => {
        const s = window.__studio;
        const samples = [];
        const start = performance.now();
        let firstAt = null;
        let firstReceived = 0, firstDrawn = 0;
        let lastChange = start, lastCounts = "";
        let lastReceivedAt = start, lastDrawnAt = start;
        for (;;) {
          await new Promise((res) => setTimeout(res, 50));
          const now = performance.now();
          if (firstAt === null && s.framesReceived > 0) { firstAt = now; firstReceived = s.framesReceived; firstDrawn = s.framesDrawn; }
          const counts = `${s.framesReceived}/${s.framesDrawn}`;
          if (counts !== lastCounts) {
            const [r0, d0] = lastCounts.split("/").map(Number);
            if (s.framesReceived !== r0) lastReceivedAt = now;
            if (s.framesDrawn !== d0) lastDrawnAt = now;
            lastCounts = counts;
            lastChange = now;
          }
          samples.push([now - start, s.framesReceived, s.framesDrawn]);
          // the run's end: done (or failed), its last frame in, nothing new for a while
          if ((s.status === "done" || s.status === "failed") && s.framesDrawn > 0 && now - lastChange > 2000) break;
          if (now - start > 800000) break;
        }
        const end = Math.max(lastReceivedAt, lastDrawnAt);
        return { firstAt: firstAt - start, end: end - start, lastFrameSeen: s.lastFrame, lastFrame, received: s.framesReceived, drawn: s.framesDrawn, firstReceived, firstDrawn, status: s.status, stats: s.stats };
      }, model.frames.last);
      const span = (r.end - r.firstAt) / 1000;
      const recvFps = (r.received - r.firstReceived) / span;
      const drawFps = (r.drawn - r.firstDrawn) / span;
      const st = r.stats;
      console.log(`studio perf: 1000 x 1000 quads: ${r.received} frames received, ${r.drawn} drawn; after the first frame ${recvFps.toFixed(2)} fps received, ${drawFps.toFixed(2)} fps drawn over ${span.toFixed(1)} s (run clicked to end ${(Date.now() - t0) / 1000} s, first frame after ${(r.firstAt / 1000).toFixed(1)} s)`);
      console.log(`studio perf: the last frame received: ${r.lastFrameSeen} (the run's last: ${r.lastFrame})${r.lastFrameSeen === r.lastFrame ? "" : " — the server dropped the final frames' geometry"}`);
      console.log(`studio perf: page time per drawn frame: upload ${(st.uploadMs / Math.max(1, r.drawn)).toFixed(1)} ms, draw ${(st.drawMs / Math.max(1, st.renders)).toFixed(1)} ms; ${(st.bytesReceived / Math.max(1, r.received) / 1e6).toFixed(1)} MB a frame`);
      // the view alone: the live frame's positions fed again as positions-only frames at 20 a
      // second (in the page, no server): how many it draws, and the time each takes
      const fed = await page.evaluate(async () => {
        const s = window.__studio, v = s.view3d;
        const live = v.store.get(s.lastFrame);
        if (!live) return null;
        const drawn0 = s.framesDrawn, up0 = v.stats.uploadMs, t0 = performance.now();
        const n = 60;
        // two position sets, alternated (the feeding is not what is measured)
        const sets = [new Float32Array(live.positions), new Float32Array(live.positions)];
        for (let i = 2; i < sets[1].length; i += 3) sets[1][i] += 0.002;
        for (let k = 1; k <= n; ++k) {
          const positions = sets[k % 2];
          v.receive({ frame: live.frame + k, flags: 0, topologyRevision: 0, vertexCount: live.vertexCount, positions,
            faceOffsets: null, corners: null, faceCluster: null, facePiece: null, points: null, highlight: null, byteLength: positions.byteLength + 40 });
          await new Promise((r) => setTimeout(r, 50));
        }
        await new Promise((r) => setTimeout(r, 500));
        const secs = (performance.now() - t0) / 1000;
        const drawn = s.framesDrawn - drawn0;
        return { fed: n, drawn, secs, fps: drawn / secs, msPerFrame: (v.stats.uploadMs - up0) / Math.max(1, drawn) };
      });
      if (fed) console.log(`studio perf: the view alone at 1000 x 1000: ${fed.drawn} of ${fed.fed} positions-only frames drawn, ${fed.fps.toFixed(1)} fps (fed at 20 fps), ${fed.msPerFrame.toFixed(1)} ms each to update`);
      if (process.env.MORPHOMAP_STUDIO_PERF_SCREENSHOT) {
        const shot = await page.send("Page.captureScreenshot", { format: "png" });
        fs.writeFileSync(process.env.MORPHOMAP_STUDIO_PERF_SCREENSHOT, Buffer.from(shot.data, "base64"));
      }
      assert.equal(r.status, "done");
      assert.ok(r.drawn >= 2, "frames drawn");
      // the figure: 10 frames a second or more, received and drawn (the tear's frames
      // included); a shared machine is reported, not failed, below that (MORPHOMAP_STUDIO_PERF_STRICT=1
      // makes it an assertion)
      const meets = recvFps >= 10 && drawFps >= 10;
      console.log(`studio perf: 10 fps at 1000 x 1000 ${meets ? "met" : "NOT met"}: ${recvFps.toFixed(2)} received, ${drawFps.toFixed(2)} drawn`);
      if (process.env.MORPHOMAP_STUDIO_PERF_STRICT === "1") assert.ok(meets, "10 fps received and drawn");
      assert.equal(r.lastFrameSeen, r.lastFrame, "the run's last frame reaches the page");
      assert.deepEqual(await page.evaluate(() => window.__errors), []);
    });
  } finally {
    await studio.stop();
  }
});
