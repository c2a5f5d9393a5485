// The process-line graph at 1,000 components (issue 25: pan and zoom at 30 frames/s or more in
// headless Chromium): a generated valid model of 1,000 instances over the seven lines, opened in
// `morphomap studio`; the mouse zooms (wheel) and pans (drag) the graph for about 3 s while the
// page counts requestAnimationFrame callbacks.
//
// The browser is the harness's (Debian's chromium, headless, WebGL through SwiftShader) with one
// more flag, --disable-gpu-compositing: the page is composited in software while WebGL still runs
// on SwiftShader. With the compositor on SwiftShader too, presenting one frame of the whole page
// costs 70-170 ms on this 2-core machine whatever the page shows (measured: 9 boxes or 1,000, the
// same SkiaOutputSurfaceImplOnGpu::SwapBuffers time), so the frame rate would say nothing about
// the graph.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { createRequire } from "node:module";
import fs from "node:fs";
import path from "node:path";
import { chromiumPath, morphomapBin, startStudio, studioDir, tempDir, waitInPage } from "./studio_harness.mjs";

const { chromium } = createRequire(path.join(studioDir, "package.json"))("playwright-core");

const LINES = ["initial_geometry", "initial_clustering", "frame_updaters", "modification", "modification_update", "animation", "export"];

/** N instances: sensing chains (PairDistance -> SharedCells -> Unsew, two wires each) in
 * modification, and FramePeriods (no inputs) spread over every line. */
export function bigModel(n) {
  const components = {};
  const lines = Object.fromEntries(LINES.map((l) => [l, []]));
  let count = 0;
  for (let k = 0; count < n; k++) {
    if (n - count >= 3 && k % 2 === 0) {
      components[`sense${k}`] = { type: "core.PairDistance", params: { threshold: 1.5 } };
      components[`select${k}`] = { type: "core.SharedCells", inputs: { pairs: `sense${k}.pairs` } };
      components[`tear${k}`] = { type: "core.Unsew", inputs: { cells: `select${k}.cells` } };
      lines.modification.push(`sense${k}`, `select${k}`, `tear${k}`);
      count += 3;
    } else {
      components[`every${k}`] = { type: "core.FramePeriod", params: { period: 2 } };
      lines[LINES[k % LINES.length]].push(`every${k}`);
      count += 1;
    }
  }
  return { morphomap: 1, doc: `${n} component instances for the graph's speed test`, packs: ["core"], frames: { first: 0, last: 0, rate: 24 }, components, lines };
}

test("graph: 1,000 components pan and zoom at 30 frames/s or more", { timeout: 240000 }, async () => {
  const N = 1000;
  const dir = tempDir("morphomap-graph-perf-");
  const modelFile = path.join(dir, "model.json");
  fs.writeFileSync(modelFile, JSON.stringify(bigModel(N), null, 1));
  const valid = execFileSync(morphomapBin, ["validate", modelFile], { encoding: "utf8" });
  assert.match(valid, /valid \(1000 component instances/);

  const studio = await startStudio(modelFile);
  const userDataDir = tempDir("morphomap-graph-perf-chromium-");
  let context;
  try {
    context = await chromium.launchPersistentContext(userDataDir, {
      executablePath: chromiumPath,
      headless: true,
      viewport: { width: 1600, height: 1000 },
      args: [
        "--no-sandbox", "--headless", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
        "--disable-gpu-compositing",
        "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
        "--disable-default-apps", "--disable-extensions", "--no-default-browser-check",
      ],
    });
    const page = context.pages()[0] ?? (await context.newPage());
    const pageErrors = [];
    page.on("pageerror", (e) => pageErrors.push(e.message));
    const opened = Date.now();
    await page.goto(studio.url);
    await waitInPage(page, () => window.__studio && window.__studio.graphReady && window.__studio.graphNodeCount > 0, undefined, { timeoutMs: 60000, what: "the graph of 1,000 components" });
    const readyMs = Date.now() - opened;
    assert.equal(await page.evaluate(() => window.__studio.graphNodeCount), N, "boxes in the graph");
    const flow = await page.locator("#graph .react-flow").boundingBox();
    assert.ok(flow && flow.width > 100 && flow.height > 100, "the graph pane has a size");
    const cx = flow.x + flow.width / 2;
    const cy = flow.y + flow.height / 2;
    await page.evaluate(() => {
      window.__perf = { frames: 0, on: true };
      const tick = () => {
        if (!window.__perf.on) return;
        window.__perf.frames++;
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
    const t0 = Date.now();
    let actions = 0;
    await page.mouse.move(cx, cy);
    // zoom out, pan, zoom back in, pan back: the whole graph comes into view and out again
    while (Date.now() - t0 < 3000) {
      const phase = Math.floor(actions / 12) % 4;
      if (phase === 0 || phase === 2) await page.mouse.wheel(0, phase === 0 ? 100 : -100);
      else {
        const d = phase === 1 ? -1 : 1;
        await page.mouse.down();
        await page.mouse.move(cx + d * 120, cy + d * 60, { steps: 6 });
        await page.mouse.up();
        await page.mouse.move(cx, cy);
      }
      actions++;
    }
    const seconds = (Date.now() - t0) / 1000;
    const frames = await page.evaluate(() => {
      window.__perf.on = false;
      return window.__perf.frames;
    });
    const fps = frames / seconds;
    const drawn = await page.locator('#graph [data-testid^="box-"]').count();
    console.log(`graph perf: ${N} components, ${fps.toFixed(1)} fps pan/zoom (${frames} frames in ${seconds.toFixed(2)} s, ${actions} wheel or drag actions, ${drawn} boxes drawn at the end; the graph drawn ${readyMs} ms after the page was asked for)`);
    assert.deepEqual(pageErrors, [], "no page errors");
    assert.ok(fps >= 30, `pan/zoom at ${fps.toFixed(1)} fps, below 30`);
  } catch (e) {
    if (studio.stderr) e.message += `\n--- morphomap studio stderr ---\n${studio.stderr.slice(-4000)}`;
    throw e;
  } finally {
    await context?.close().catch(() => {});
    await studio.stop();
    fs.rmSync(userDataDir, { recursive: true, force: true });
    fs.rmSync(dir, { recursive: true, force: true });
  }
});
