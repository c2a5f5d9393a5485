// The studio's library pane in headless Chromium (issue 17): a library of the starter bundle,
// searched, an entry previewed as a small graph, inserted into a copy of the fabric example whose
// tearing line was removed (the model becomes valid again with the entry's components), the edit's
// draft listed with the drafts box, a line published and listed. Every WebSocket frame is checked
// against the protocol schema. MORPHOMAP_LIBRARY_SCREENSHOT=FILE writes a picture of the page.
import { test } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { copyExample, morphomapBin, repoRoot, tempDir, waitInPage, withStudio } from "./studio_harness.mjs";

const entryNames = (page) => page.evaluate(() => [...document.querySelectorAll('[data-testid^="library-entry-"]')].map((e) => e.getAttribute("data-testid").slice("library-entry-".length)));

test("library pane: search, preview, insert, drafts and publish", { timeout: 240000 }, async () => {
  const library = path.join(tempDir("morphomap-library-"), "library.sqlite");
  execFileSync(morphomapBin, ["--library", library, "library", "import", path.join(repoRoot, "examples/library/starter.bundle.json")], { stdio: "pipe" });
  const dir = copyExample("fabric_tearing");
  const modelFile = path.join(dir, "model.json");
  const original = JSON.parse(fs.readFileSync(modelFile, "utf8"));
  // the model without its tearing line (regroup still reads tear.created: not valid), what the entry gives back
  const without = structuredClone(original);
  for (const c of ["sense", "select", "tear"]) delete without.components[c];
  without.lines.modification = [];
  fs.writeFileSync(modelFile, JSON.stringify(without, null, 2) + "\n");

  await withStudio(modelFile, async ({ studio, page, check, pageErrors }) => {
    await page.goto(studio.url);
    await waitInPage(page, () => window.__studio && window.__studio.graphReady, undefined, { what: "the graph's boxes" });
    await page.locator('[data-testid="tab-library"]').click();
    await waitInPage(page, () => window.__studio.library.lastEntries.length > 0, undefined, { what: "the library's entries" });
    const starter = JSON.parse(fs.readFileSync(path.join(repoRoot, "examples/library/starter.bundle.json"), "utf8"));
    assert.deepEqual((await entryNames(page)).sort(), [...new Set(starter.entries.map((e) => e.name))].sort(), "one row per entry of the bundle");

    // search: names, docs and component types
    await page.locator('[data-testid="library-search"]').fill("Unsew");
    await waitInPage(page, () => window.__studio.library.lastEntries.every((e) => e.types.includes("core.Unsew")) && document.querySelector('[data-testid="library-entry-fabric_tear"]'), undefined, { what: "the search for Unsew" });
    const withUnsew = starter.entries.filter((e) => JSON.stringify(e.content.components).includes("core.Unsew")).map((e) => e.name);
    assert.deepEqual((await entryNames(page)).sort(), [...new Set(withUnsew)].sort(), "the entries that use core.Unsew");
    await page.locator('[data-testid="library-search"]').fill("");

    // preview: the line as boxes in step order, wired inside, its outlet read outside
    await page.locator('[data-testid="library-entry-fabric_tear"]').click();
    await page.locator('[data-testid="library-preview"]').waitFor({ timeout: 10000 });
    for (const box of ["sense", "select", "tear"]) assert.equal(await page.locator(`[data-testid="preview-box-${box}"]`).count(), 1, `preview box ${box}`);
    assert.equal(await page.locator('[data-testid="preview-wire-sense-select"]').count(), 1, "sense.pairs -> select");
    assert.equal(await page.locator('[data-testid="preview-wire-select-tear"]').count(), 1, "select.cells -> tear");
    assert.equal(await page.locator('[data-testid="preview-out-tear.created"]').count(), 1, "tear.created read outside");
    const ys = await page.evaluate(() => ["sense", "select", "tear"].map((n) => document.querySelector(`[data-testid="preview-box-${n}"] rect`).getBoundingClientRect().top));
    assert.ok(ys[0] < ys[1] && ys[1] < ys[2], `boxes in step order, top to bottom: ${ys}`);

    // insert into the line it came from: the model is whole again
    assert.equal(await page.locator('[data-testid="library-insert-line"]').inputValue(), "modification", "the line it came from is offered first");
    await page.locator('[data-testid="library-insert"]').click();
    await waitInPage(page, () => window.__studio.valid && window.__studio.text.includes('"tear"'), undefined, { what: "the inserted line, valid" });
    const inserted = JSON.parse(await page.evaluate(() => window.__studio.text));
    assert.deepEqual(inserted.lines.modification, original.lines.modification);
    for (const c of ["sense", "select", "tear"]) assert.deepEqual(inserted.components[c], original.components[c], `component ${c} as in the example`);
    await waitInPage(page, () => document.querySelector('[data-testid="box-tear"]'), undefined, { what: "the tear box in the graph" });

    // the insert edited the line: its draft is listed with the drafts box
    await page.locator('[data-testid="library-drafts"]').check();
    const draftName = `${path.basename(dir)}/model/modification`;
    await waitInPage(page, (n) => window.__studio.library.lastEntries.some((e) => e.name === n && e.draft), draftName, { what: `the draft ${draftName}` });

    // publish a line of the model
    await page.locator('[data-testid="library-publish-line"]').selectOption("modification");
    await page.locator('[data-testid="library-publish-name"]').fill("my_tear");
    await page.locator('[data-testid="library-publish-doc"]').fill("the fabric's tear, from the studio");
    await page.locator('[data-testid="library-publish"]').click();
    await waitInPage(page, () => window.__studio.library.lastEntries.some((e) => e.name === "my_tear" && !e.draft), undefined, { what: "my_tear listed" });
    await page.locator('[data-testid="library-entry-my_tear"]').click();
    await waitInPage(page, () => window.__studio.library.lastShown?.name === "my_tear", undefined, { what: "my_tear previewed" });

    if (process.env.MORPHOMAP_LIBRARY_SCREENSHOT) {
      await page.locator('[data-testid="library-detail"]').scrollIntoViewIfNeeded();
      await page.screenshot({ path: process.env.MORPHOMAP_LIBRARY_SCREENSHOT });
      console.log(`library pane screenshot: ${process.env.MORPHOMAP_LIBRARY_SCREENSHOT}`);
    }
    assert.deepEqual(check.violations, [], "every frame fits the protocol schema");
    assert.deepEqual(check.errors.map((e) => e.message), [], "no error from the server");
    assert.deepEqual(pageErrors, [], "no error in the page");
  }, { extraArgs: ["--library", library] });

  // the command line sees what the studio wrote
  const listed = JSON.parse(execFileSync(morphomapBin, ["--library", library, "library", "list", "--json", "--drafts"], { encoding: "utf8" }));
  assert.ok(listed.some((e) => e.name === "my_tear" && e.source.line === "modification"), "my_tear in `library list`");
  assert.ok(listed.some((e) => e.draft === true), "the draft in `library list --drafts`");
});
