// The studio's component editor end to end (issue 23): MorphoMap installed into a scratch prefix
// (a pack builds against an installed SDK, as `morphomap pack build` does), the studio opened on a
// copy of examples/smoke whose model already names a component that does not exist yet; the
// component created in the page, a compile error shown at its snippet line, fixed, built and
// loaded; the model becomes valid and runs with the new code, then a rebuild with other code
// restarts it from frame 0 with that code. Every WebSocket frame is checked against the
// protocol's schema. MORPHOMAP_COMPONENT_SCREENSHOT=PREFIX writes PREFIX-error.png (the compile
// error at its line) and PREFIX-run.png (the model run with the built component).
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { copyExample, morphomapBin, tempDir, waitInPage, withStudio } from "./studio_harness.mjs";

const BUILD_MS = 600000; // a pack build on a loaded 2-core machine: configure + three files

/** `cmake --install` of the build tree the tests run from, into a scratch prefix. */
function installPrefix() {
  const buildDir = process.env.MORPHOMAP_BUILD_DIR ?? path.resolve(path.dirname(morphomapBin), "..");
  const prefix = tempDir("morphomap-prefix-");
  execFileSync("cmake", ["--install", buildDir, "--prefix", prefix], { stdio: "pipe" });
  return prefix;
}

/** The 1-based line of the first line of `text` containing `needle`. */
function lineOf(text, needle) {
  const i = text.split("\n").findIndex((l) => l.includes(needle));
  assert.ok(i >= 0, `'${needle}' in the text`);
  return i + 1;
}

async function build(page) {
  const before = await page.evaluate(() => window.__studio.components.lastBuild);
  await page.locator('[data-testid="component-build"]').click();
  return waitInPage(page, (b) => {
    const now = window.__studio.components.lastBuild;
    return now && now !== b && JSON.stringify(now) !== JSON.stringify(b) ? now : null;
  }, before, { timeoutMs: BUILD_MS, what: "the build's result" });
}

/** probe.count's value at the current frame, read through the graph's outlet and the inspector. */
async function inspectCount(page, check) {
  check.last.outlet_value = undefined;
  await page.locator('[data-testid="port-probe-out-count"]').click();
  for (let i = 0; i < 100 && !check.last.outlet_value; i++) await page.waitForTimeout(100);
  assert.ok(check.last.outlet_value, "an outlet_value for probe.count");
  await page.locator('[data-testid="outlet-value"]').waitFor({ timeout: 10000 });
  return Number(check.last.outlet_value.value.first[0]);
}

async function screenshot(page, name) {
  const prefix = process.env.MORPHOMAP_COMPONENT_SCREENSHOT;
  if (!prefix) return;
  await page.screenshot({ path: `${prefix}-${name}.png` });
  console.log(`component editor screenshot: ${prefix}-${name}.png`);
}

async function runToTheEnd(page) {
  await waitInPage(page, () => window.__studio.valid && window.__studio.status !== "running", undefined, { timeoutMs: 60000, what: "a valid model, not running" });
  await page.locator('[data-testid="run"]').click();
  await waitInPage(page, () => window.__studio.status === "done", undefined, { timeoutMs: 120000, what: "the run's end" });
}

test("component editor: create, a compile error at its line, fix, build, load, run, rebuild", { timeout: 1400000 }, async () => {
  const prefix = installPrefix();
  const dir = copyExample("smoke");
  const modelFile = path.join(dir, "model.json");
  const model = JSON.parse(fs.readFileSync(modelFile, "utf8"));
  model.packs.push("lab");
  model.components.probe = { type: "lab.Probe", params: { gain: 3 } };
  model.lines.modification.push("probe");
  fs.writeFileSync(modelFile, JSON.stringify(model, null, 2) + "\n");

  const options = { bin: path.join(prefix, "bin", "morphomap") };
  await withStudio(modelFile, async ({ page, check, pageErrors, studio }) => {
    await page.goto(studio.url);
    await waitInPage(page, () => window.__studio && window.__studio.revision >= 0, undefined, { what: "the first model" });
    // the model names a pack that is not built yet: invalid, and it says which
    assert.equal(await page.evaluate(() => window.__studio.valid), false);
    assert.match(JSON.stringify(check.last.model.problems), /lab/);

    // a new component from the page
    await page.locator('[data-testid="tab-components"]').click();
    await page.locator('[data-testid="component-new"]').click();
    await page.locator('[data-testid="component-pack"]').fill("lab");
    await page.locator('[data-testid="component-name"]').fill("Probe");
    await page.locator('[data-testid="component-family"]').selectOption("sensor");
    await page.locator('[data-testid="component-create"]').click();
    await waitInPage(page, () => window.__studio.components.openComponent === "lab.Probe", undefined, { what: "lab.Probe open" });
    const specFile = path.join(dir, "packs/lab/component_specs/lab/Probe.xml");
    const snippetFile = path.join(dir, "packs/lab/component_specs/lab/Probe.cpp");
    assert.equal(await page.evaluate(() => window.__studio.components.specText), fs.readFileSync(specFile, "utf8"));
    const scaffold = await page.evaluate(() => window.__studio.components.snippetText);
    assert.equal(scaffold, fs.readFileSync(snippetFile, "utf8"));
    // the names in scope for the scaffold's spec (one parameter, one outlet, gmap and frame read)
    const scope = await page.locator('[data-testid="scope-list"]').innerText();
    for (const name of ["param.gain", "out.count", "gmap()", "frame()", "context()"]) assert.ok(scope.includes(name), `${name} listed in scope: ${scope}`);
    assert.ok(!scope.includes("motion()"), "motion() is not in scope when the spec does not read it");

    // completion in the snippet: `param.` offers the spec's parameter
    await page.evaluate(() => {
      const view = window.__studio.components.snippet;
      const at = view.state.doc.toString().indexOf("param.gain") + "param.".length;
      view.focus();
      view.dispatch({ selection: { anchor: at, head: at } });
    });
    await page.keyboard.press("Control+Space");
    const list = page.locator(".cm-tooltip-autocomplete");
    await list.waitFor({ timeout: 5000 });
    assert.match(await list.innerText(), /gain/);
    await page.keyboard.press("Escape");

    // a compile error: a parameter that does not exist
    const broken = scaffold.replace("param.gain", "param.gian");
    const brokenLine = lineOf(broken, "param.gian");
    await page.evaluate((t) => window.__studio.components.setSnippet(t), broken);
    const failed = await build(page);
    assert.equal(failed.ok, false, "a snippet that does not compile fails the build");
    const problems = await page.evaluate(() => window.__studio.components.problems);
    const atLine = problems.find((p) => p.file === "snippet" && p.severity === "error" && p.line === brokenLine);
    assert.ok(atLine, `an error at the snippet's line ${brokenLine}: ${JSON.stringify(problems)}`);
    assert.match(atLine.message, /gian/);
    await page.locator('[data-testid="snippet-editor"] .cm-lintRange-error').first().waitFor({ timeout: 5000 });
    await screenshot(page, "error");
    assert.equal(fs.readFileSync(snippetFile, "utf8"), broken, "Build saved the snippet as edited");
    assert.ok(!fs.existsSync(path.join(dir, "packs/lab/build/morphomap_pack_lab.so")), "no library after a failed build");
    assert.equal(await page.evaluate(() => window.__studio.valid), false, "the model still waits for lab");

    // fixed: built, loaded, in the palette; the model becomes valid and shows frame 0
    await page.evaluate((t) => window.__studio.components.setSnippet(t), scaffold);
    const built = await build(page);
    assert.equal(built.ok, true, `the fixed component builds: ${JSON.stringify(built)}`);
    assert.ok(check.last.components.components.some((c) => c.name === "lab.Probe"), "lab.Probe among the components");
    await waitInPage(page, () => window.__studio.valid, undefined, { timeoutMs: 30000, what: "the model valid with lab loaded" });
    await page.locator('[data-testid="palette-search"]').fill("Probe").catch(() => {});

    // it runs with the new code: count = darts x gain (gain 3 in the model)
    await runToTheEnd(page);
    const darts = check.last.frame_done.darts;
    assert.equal(await inspectCount(page, check), darts * 3);
    await screenshot(page, "run");

    // other code, rebuilt: the model restarts from frame 0 and runs with it
    const doubled = scaffold.replace("* param.gain", "* param.gain * 2.0");
    assert.notEqual(doubled, scaffold);
    await page.locator('[data-testid="tab-components"]').click();
    await page.evaluate((t) => window.__studio.components.setSnippet(t), doubled);
    const rebuilt = await build(page);
    assert.equal(rebuilt.ok, true, `the rebuilt component: ${JSON.stringify(rebuilt)}`);
    await waitInPage(page, () => window.__studio.framesDone <= 1 && window.__studio.status !== "running", undefined, { timeoutMs: 60000, what: "restarted from frame 0" });
    await runToTheEnd(page);
    assert.equal(await inspectCount(page, check), check.last.frame_done.darts * 6);

    assert.deepEqual(check.violations, [], "every message fits the protocol schema");
    assert.deepEqual(pageErrors, []);
  }, options);
});
