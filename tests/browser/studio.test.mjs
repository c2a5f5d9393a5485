// The studio end to end in headless Chromium (issue 25): open it on examples/fabric_tearing,
// refuse a request without the token, one box per component, a parameter changed in the panel,
// ten frames stepped and drawn, a diagnostic at its place, save and reload. Every WebSocket frame
// is checked against the protocol schema. MORPHOMAP_STUDIO_SCREENSHOT=FILE writes a picture of
// the whole page (docs/studio.png is made this way).
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { copyExample, morphomapBin, waitInPage, withStudio } from "./studio_harness.mjs";
import { decodePng, pixelStats } from "./png.mjs";

const studioState = (page) => page.evaluate(() => {
  const s = window.__studio;
  return { status: s.status, lastFrame: s.lastFrame, framesDrawn: s.framesDrawn, framesDone: s.framesDone, valid: s.valid, dirty: s.dirty };
});

/** Places the editor's selection on the first match of `re` (group 1 if any) in its text. */
async function selectInEditor(page, source) {
  return page.evaluate((src) => {
    const view = window.__studio.editor.view;
    const text = view.state.doc.toString();
    const m = new RegExp(src).exec(text);
    if (!m) return null;
    const from = m.index + (m[1] !== undefined ? m[0].indexOf(m[1]) : 0);
    const to = from + (m[1] ?? m[0]).length;
    view.focus();
    view.dispatch({ selection: { anchor: from, head: to } });
    return { from, to, line: view.state.doc.lineAt(from).number };
  }, source);
}

test("studio on fabric_tearing: boxes, parameters, stepping, 3D view, diagnostics, save and reload", { timeout: 240000 }, async () => {
  const dir = copyExample("fabric_tearing");
  const modelFile = path.join(dir, "model.json");
  const model = JSON.parse(fs.readFileSync(modelFile, "utf8"));

  await withStudio(modelFile, async ({ studio, page, check, pageErrors }) => {
    // every request needs the token
    const refused = await fetch(studio.base);
    assert.equal(refused.status, 403, "GET / without the token");
    const ws = await fetch(`${studio.base}ws`);
    assert.equal(ws.status, 403, "GET /ws without the token");
    const allowed = await fetch(studio.url);
    assert.equal(allowed.status, 200, "GET / with the token");

    await page.goto(studio.url);
    await waitInPage(page, () => window.__studio && window.__studio.graphReady, undefined, { what: "the graph's boxes" });

    // one box per component
    for (const name of Object.keys(model.components)) {
      assert.equal(await page.locator(`[data-testid="box-${name}"]`).count(), 1, `box of ${name}`);
    }

    // level 1: PairDistance's threshold in the parameter panel
    await page.locator('[data-testid="box-sense"]').click();
    const field = page.locator('#side-top [data-testid="param-threshold"]');
    await field.waitFor({ timeout: 10000 });
    await field.fill("1.05");
    await field.press("Enter"); // commits the field: change, set_param
    await waitInPage(page, () => /"threshold":\s*1\.05/.test(window.__studio.text), undefined, { what: "set_param's new text in the editor" });
    // the server reruns from frame 0; let that rerun end, then start again and step
    await waitInPage(page, () => window.__studio.status !== "running" && window.__studio.status !== null, undefined, { timeoutMs: 60000, what: "the rerun's end" });
    await page.locator('[data-testid="restart"]').click();
    await waitInPage(page, () => window.__studio.framesDone === 0 && window.__studio.status !== "running", undefined, { what: "restarted" });

    // ten frames, stepped
    await waitInPage(page, () => window.__studio.valid && !document.querySelector('[data-testid="step-frame"]').disabled, undefined, { what: "stepping enabled" });
    const framesBefore = await page.evaluate(() => window.__studio.framesReceived);
    for (let i = 0; i < 10; ++i) {
      await page.locator('[data-testid="step-frame"]').click();
      await waitInPage(page, (n) => window.__studio.framesDone >= n && window.__studio.status !== "running", i + 1, { what: `frame ${i + 1} stepped` });
    }
    await waitInPage(page, (n) => window.__studio.lastFrame === 9 && window.__studio.framesReceived >= n + 10, framesBefore, { what: "ten frames received, the last one frame 9" });
    await page.waitForTimeout(300);
    const st = await studioState(page);
    assert.ok(st.framesDrawn >= 1 && st.lastFrame >= 9, `frames drawn ${JSON.stringify(st)}`);

    // the 3D canvas is not blank
    const canvas = page.locator('[data-testid="view3d-canvas"]');
    const stats = pixelStats(decodePng(await canvas.screenshot()));
    console.log(`studio canvas: ${stats.width}x${stats.height}, ${stats.distinctColours} colours, ${(100 * stats.foregroundFraction).toFixed(1)} % not background`);
    assert.ok(stats.distinctColours >= 8, `distinct colours ${stats.distinctColours}`);
    assert.ok(stats.foregroundFraction > 0.02 && stats.foregroundFraction < 0.98, `foreground fraction ${stats.foregroundFraction}`);

    if (process.env.MORPHOMAP_STUDIO_SCREENSHOT) {
      await page.screenshot({ path: process.env.MORPHOMAP_STUDIO_SCREENSHOT });
      console.log(`studio screenshot: ${process.env.MORPHOMAP_STUDIO_SCREENSHOT}`);
    }

    // an outlet's value: click the outlet in the graph, read it in the inspector
    await page.locator('[data-testid="port-sense-out-pairs"]').click();
    const value = page.locator('[data-testid="outlet-value"]');
    await value.waitFor({ timeout: 10000 });
    assert.match(await value.innerText(), /sense\.pairs[\s\S]*point_pairs/);

    // completion from the packs' specs: component types, and the parameters of sense's type
    const at = await selectInEditor(page, '"type":\\s*"core\\.Pair(Distance)');
    assert.ok(at);
    await page.keyboard.press("ArrowLeft"); // the cursor after "core.Pair
    await page.keyboard.press("Control+Space");
    const list = page.locator(".cm-tooltip-autocomplete");
    await list.waitFor({ timeout: 5000 });
    assert.match(await list.innerText(), /core\.PairDistance/);
    await page.keyboard.press("Escape");

    // an error typed in the editor: a parameter of the wrong type
    const sel = await selectInEditor(page, '"threshold":\\s*(1\\.05)');
    assert.ok(sel, "threshold in the editor");
    await page.keyboard.type('"oops"');
    await waitInPage(page, () => window.__studio.diagnostics.length > 0, undefined, { what: "a diagnostic" });
    const diags = await page.evaluate(() => window.__studio.diagnostics);
    const brokenText = await page.evaluate(() => window.__studio.text);
    assert.match(brokenText, /"threshold":\s*"oops"/);
    // the same messages as `morphomap validate`
    const brokenFile = path.join(dir, "broken.model.json");
    fs.writeFileSync(brokenFile, brokenText);
    let validateOut = "";
    try { execFileSync(morphomapBin, ["validate", brokenFile], { encoding: "utf8", stdio: "pipe" }); }
    catch (e) { validateOut = `${e.stdout}${e.stderr}`; }
    fs.rmSync(brokenFile);
    assert.ok(validateOut.length > 0, "morphomap validate rejects the broken text");
    const diag = diags.find((d) => validateOut.includes(d.message.replace(/ \(at [^)]*\)$/, "")));
    assert.ok(diag, `a diagnostic with validate's message: ${JSON.stringify(diags)} vs ${validateOut}`);
    assert.equal(diag.line, sel.line, `diagnostic on the threshold's line: ${JSON.stringify(diag)}`);
    // shown in the text: the marked range's tooltip carries the message
    const mark = page.locator('[data-testid="tab-body-model"] .cm-lintRange-error').first();
    await mark.hover();
    const tip = page.locator(".cm-tooltip-lint");
    await tip.waitFor({ timeout: 5000 });
    assert.ok((await tip.innerText()).includes(diag.message), "the lint tooltip says the server's message");
    // a model with problems cannot run, and says why
    const run = page.locator('[data-testid="run"]');
    assert.ok(await run.isDisabled(), "run disabled on an invalid model");
    assert.match(await run.getAttribute("title"), /cannot run: .*problem/);

    // save (Ctrl+S) with the error, then reload: the file has it, a .bak exists, the editor shows it
    await page.locator('[data-testid="tab-body-model"] .cm-content').click();
    await page.keyboard.press("Control+s");
    await waitInPage(page, () => !window.__studio.dirty, undefined, { what: "saved (the dirty mark gone)" });
    const onDisk = fs.readFileSync(modelFile, "utf8");
    assert.equal(onDisk, brokenText, "the file on disk is the editor's text");
    assert.ok(fs.existsSync(`${modelFile}.bak`), "a .bak beside the model");
    assert.deepEqual(JSON.parse(fs.readFileSync(`${modelFile}.bak`, "utf8")).components.sense, model.components.sense, "the .bak is the previous version");
    await page.reload();
    await waitInPage(page, (t) => window.__studio && window.__studio.text === t, onDisk, { what: "the saved text after a reload" });

    // another editor changes the file: no unsaved edits, so the editor follows it
    const theirs = onDisk.replace(/"last":\s*47/, '"last": 46');
    assert.notEqual(theirs, onDisk);
    fs.writeFileSync(modelFile, theirs);
    await waitInPage(page, (t) => window.__studio.text === t && !window.__studio.dirty, theirs, { timeoutMs: 20000, what: "the file changed on disk, reloaded" });
    // with unsaved edits: a conflict banner, the edits kept
    await selectInEditor(page, '"last":\\s*(46)');
    await page.keyboard.type("45");
    const mine = await page.evaluate(() => window.__studio.text);
    fs.writeFileSync(modelFile, theirs.replace(/"rate":\s*24/, '"rate": 25'));
    await page.locator('[data-testid="conflict"]').waitFor({ timeout: 20000 });
    assert.equal(await page.evaluate(() => window.__studio.text), mine, "unsaved edits kept");

    console.log(`studio protocol: ${JSON.stringify({ sent: check.sent, received: check.received, binary: check.binary, errors: check.errors })}`);
    assert.deepEqual(pageErrors, [], "no errors in the page");
    assert.deepEqual(check.violations, [], "every WebSocket frame fits the protocol");
    console.log(`studio page: ${JSON.stringify(await page.evaluate(() => window.__studio.stats))}`);
    assert.ok(check.binary >= 10, `binary frames received: ${check.binary}`);
    assert.ok((check.received.model ?? 0) >= 2 && (check.received.hello ?? 0) >= 2, "hello and model on each connection");

  });
});
