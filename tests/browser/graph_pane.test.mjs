// The process-line graph in the studio (host/studio/src/graph/), on a copy of
// examples/fabric_tearing: lanes and boxes with their test ids, the live type check of a
// connection (a wrong one says why and changes nothing), a connection, a rename, copy and paste,
// a move by keyboard, a delete, an addition from the palette, a line collapsed and expanded,
// breakpoints and bypass toggled on a box through the server, the run shown while stepping, the
// watched values on the wires and an outlet inspected.
// Every edit goes through the editor (the model text the page holds), as an undoable change.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { copyExample, waitInPage, withStudio } from "./studio_harness.mjs";

const modelOf = (page) => page.evaluate(() => JSON.parse(window.__studio.text));

async function centre(page, selector) {
  const b = await page.locator(selector).boundingBox();
  assert.ok(b, `${selector} is on the page`);
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/** Drags from one port handle to another; returns the hint shown while over the target. */
async function dragPort(page, from, to) {
  const a = await centre(page, from);
  const b = await centre(page, to);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 4 });
  await page.mouse.move(b.x, b.y, { steps: 4 });
  const hint = await page.locator('#graph [data-testid="graph-hint"]').textContent({ timeout: 500 }).catch(() => null);
  await page.mouse.up();
  return hint;
}

/** A box in the middle of the view at zoom 1 (boxes out of view are not in the page). */
async function show(page, name) {
  await page.evaluate((n) => {
    const rf = window.__studio.graphFlow;
    const node = rf.getNode(n);
    return rf.setCenter(node.position.x + node.width / 2, node.position.y + node.height / 2, { zoom: 1, duration: 0 });
  }, name);
  await page.locator(`#graph [data-testid="box-${name}"] .mm-title`).waitFor();
}

/** The whole graph in view (an added box brings itself into view, which may move others out). */
async function fit(page) {
  await page.evaluate(() => window.__studio.graphFlow.fitView({ duration: 0 }));
  await page.waitForTimeout(150);
  if (process.env.GRAPH_DEBUG) console.log("fit:", await page.evaluate(() => document.querySelector("#graph .react-flow__viewport").style.transform + " " + document.querySelectorAll('#graph [data-testid^="box-"]').length));
}

/** Waits until the model text satisfies fn (the edit went through the editor and the server). */
async function waitModel(page, fn, what) {
  for (let i = 0; i < 100; i++) {
    const m = await modelOf(page).catch(() => null);
    if (m && fn(m)) return m;
    await page.waitForTimeout(100);
  }
  assert.fail(`timed out waiting for the model: ${what}`);
}

test("graph pane on fabric_tearing: lanes, boxes, ports, type-checked connections and edits", { timeout: 240000 }, async () => {
  const dir = copyExample("fabric_tearing");
  const model = JSON.parse(fs.readFileSync(path.join(dir, "model.json"), "utf8"));
  await withStudio(path.join(dir, "model.json"), async ({ studio, page, pageErrors, check }) => {
    await page.goto(studio.url);
    await waitInPage(page, () => window.__studio && window.__studio.graphReady, undefined, { what: "the graph" });
    const g = "#graph ";

    // one lane per line in execution order, one box per component, a handle per port
    const lanes = await page.locator(`${g}[data-testid^="lane-"]`).evaluateAll((els) => els.map((e) => [e.dataset.testid, e.getBoundingClientRect().top]));
    const order = lanes.sort((a, b) => a[1] - b[1]).map((l) => l[0]);
    assert.deepEqual(order, ["initial_geometry", "initial_clustering", "frame_updaters", "modification", "modification_update", "animation", "export"].map((l) => `lane-${l}`));
    assert.equal(await page.locator(`${g}[data-testid^="box-"]`).count(), Object.keys(model.components).length);
    assert.equal(await page.evaluate(() => window.__studio.graphNodeCount), Object.keys(model.components).length);
    for (const id of ["port-sense-out-pairs", "port-select-in-pairs", "port-select-out-cells", "port-tear-in-cells", "port-regroup-in-created", "port-cluster-out-neighbour_pairs"])
      assert.equal(await page.locator(`${g}[data-testid="${id}"]`).count(), 1, id);
    assert.equal(await page.locator(`${g}.react-flow__edge`).count(), 3, "three wires");
    assert.equal(await page.locator(`${g}[data-testid="palette"]`).count(), 1);

    // a wrong type cannot be connected and says why
    const hint = await dragPort(page, `${g}[data-testid="port-sense-out-pairs"]`, `${g}[data-testid="port-tear-in-cells"]`);
    assert.match(hint ?? "", /point_pairs cannot feed cells/);
    await page.waitForTimeout(300);
    assert.equal((await modelOf(page)).components.tear.inputs.cells, "select.cells", "the wrong connection changed nothing");

    // a right one is made (the inlet had no wire)
    await dragPort(page, `${g}[data-testid="port-cluster-out-neighbour_pairs"]`, `${g}[data-testid="port-sense-in-candidates"]`);
    await waitModel(page, (m) => m.components.sense.inputs?.candidates === "cluster.neighbour_pairs", "sense.candidates wired");

    // rename: double-click the title; every reference follows
    await show(page, "select");
    await page.locator(`${g}[data-testid="box-select"] .mm-title`).dblclick();
    const input = page.locator(`${g}[data-testid="rename-select"]`);
    await input.fill("pick");
    await input.press("Enter");
    let m = await waitModel(page, (x) => !!x.components.pick, "select renamed to pick");
    assert.equal(m.components.select, undefined);
    assert.equal(m.components.tear.inputs.cells, "pick.cells");
    assert.deepEqual(m.lines.modification, ["sense", "pick", "tear"]);
    await page.locator(`${g}[data-testid="box-pick"]`).waitFor();

    // copy and paste: parameters and the wiring kept
    await show(page, "tear");
    await page.locator(`${g}[data-testid="box-tear"] .mm-title`).click();
    await page.keyboard.press("Control+c");
    await page.keyboard.press("Control+v");
    m = await waitModel(page, (x) => !!x.components.tear2, "tear pasted as tear2");
    assert.deepEqual(m.components.tear2, m.components.tear);
    assert.deepEqual(m.lines.modification, ["sense", "pick", "tear", "tear2"]);

    // the pasted box is selected: one place earlier, then deleted
    await page.locator(`${g}[data-testid="box-tear2"]`).waitFor();
    await page.keyboard.press("Alt+ArrowUp");
    m = await waitModel(page, (x) => x.lines.modification.join() === "sense,pick,tear2,tear", "tear2 moved before tear");
    await page.keyboard.press("Delete");
    m = await waitModel(page, (x) => !x.components.tear2, "tear2 deleted");
    assert.deepEqual(m.lines.modification, ["sense", "pick", "tear"]);
    // undo and redo from the graph: the editor's one history
    await page.keyboard.press("Control+z");
    m = await waitModel(page, (x) => !!x.components.tear2, "the delete undone from the graph");
    assert.deepEqual(m.lines.modification, ["sense", "pick", "tear2", "tear"]);
    await page.keyboard.press("Control+Shift+z");
    m = await waitModel(page, (x) => !x.components.tear2, "the delete redone from the graph");
    assert.deepEqual(m.lines.modification, ["sense", "pick", "tear"]);

    // a conditional breakpoint from the box's menu
    await show(page, "tear");
    page.once("dialog", (d) => d.accept("sense.pairs size > 0"));
    await page.locator(`${g}[data-testid="box-tear"] .mm-title`).click({ button: "right" });
    await page.locator('[data-testid="menu-break-when"]').click();
    const deadline = Date.now() + 10000;
    const conditional = () => (check.last.state?.breakpoints ?? []).find((b) => b.instance === "tear");
    while (!conditional()?.condition && Date.now() < deadline) await new Promise((r) => setTimeout(r, 100));
    assert.deepEqual(conditional(), { instance: "tear", enabled: true, condition: { outlet: "sense.pairs", measure: "size", op: ">", value: 0 } });
    await show(page, "tear"); // the condition widened the box: centred again, its badge clear of the palette
    await page.locator(`${g}[data-testid="bp-tear"]`).click({ modifiers: ["Shift"] });

    await fit(page);
    // palette: search and add (at the end of the selected box's line)
    await show(page, "animate");
    await page.locator(`${g}[data-testid="box-animate"] .mm-title`).click();
    await page.locator(`${g}[data-testid="palette-search"]`).fill("wave");
    await page.locator(`${g}[data-testid="palette-add-core.Wave"]`).click();
    m = await waitModel(page, (x) => !!x.components.wave, "a Wave added");
    assert.deepEqual(m.components.wave, { type: "core.Wave" });
    assert.deepEqual(m.lines.animation, ["animate", "wave"]);
    await page.locator(`${g}[data-testid="box-wave"]`).waitFor();

    await fit(page);
    // collapse a line to one box with its outer ports, then expand it
    await page.locator(`${g}[data-testid="collapse-modification"]`).click();
    await page.locator(`${g}[data-testid="collapsed-modification"]`).waitFor();
    assert.equal(await page.locator(`${g}[data-testid="box-sense"]`).count(), 0);
    const outer = await page.locator(`${g}[data-testid="collapsed-modification"] .mm-port-label`).allTextContents();
    assert.deepEqual(outer.sort(), ["sense.candidates", "tear.created"]);
    await page.locator(`${g}[data-testid="collapse-modification"]`).click();
    await page.locator(`${g}[data-testid="box-sense"]`).waitFor();

    await fit(page);
    // breakpoints: click sets, click disables (kept, hollow), shift-click removes
    await show(page, "sense");
    const bp = page.locator(`${g}[data-testid="bp-sense"]`);
    const bpState = () => bp.getAttribute("class");
    await bp.click();
    await waitInPage(page, () => document.querySelector('#graph [data-testid="bp-sense"]').classList.contains("mm-bp-on"), undefined, { what: "breakpoint on" });
    await bp.click();
    await waitInPage(page, () => document.querySelector('#graph [data-testid="bp-sense"]').classList.contains("mm-bp-off"), undefined, { what: "breakpoint disabled" });
    await bp.click({ modifiers: ["Shift"] });
    await waitInPage(page, () => document.querySelector('#graph [data-testid="bp-sense"]').classList.contains("mm-bp-none"), undefined, { what: "breakpoint removed" });
    assert.match(await bpState(), /mm-bp-none/);

    await fit(page);
    // bypass: the box is drawn bypassed, and again not
    await show(page, "animate");
    await page.locator(`${g}[data-testid="bypass-animate"]`).click();
    await waitInPage(page, () => document.querySelector('#graph [data-testid="box-animate"]').classList.contains("mm-bypassed"), undefined, { what: "animate bypassed" });
    await page.locator(`${g}[data-testid="bypass-animate"]`).click();
    await waitInPage(page, () => !document.querySelector('#graph [data-testid="box-animate"]').classList.contains("mm-bypassed"), undefined, { what: "animate not bypassed" });

    await fit(page);
    // stepping: the component that runs next is highlighted, the one that ran is marked, with its time
    await show(page, "sense");
    await page.locator(`${g}[data-testid="box-sense"] .mm-title`).click();
    await page.keyboard.press("F10");
    await fit(page);
    await waitInPage(page, () => document.querySelector("#graph .mm-box.mm-last") !== null, undefined, { what: "a box marked as the last that ran" });
    await page.keyboard.press("F10");
    await waitInPage(page, () => document.querySelectorAll("#graph .mm-box.mm-next").length === 1, undefined, { what: "the next box highlighted" });
    await fit(page);
    const last = (await page.locator(`${g}.mm-box.mm-last`).getAttribute("data-testid")).replace(/^box-/, "");
    await show(page, last);
    assert.match(await page.locator(`${g}[data-testid="box-${last}"] .mm-foot`).textContent(), /\d+× [0-9.]+ ms · Σ 1× [0-9.]+ ms/);

    await fit(page);
    // a frame: the watched outlets' values on their wires; an outlet clicked is inspected
    await page.keyboard.press("F6");
    await waitInPage(page, () => /^point_pairs\[\d+\]$/.test(document.querySelector('#graph [data-testid="watch-sense.pairs"] text')?.textContent ?? ""), undefined, { what: "the value of sense.pairs on its wire" });
    await show(page, "sense");
    await page.locator(`${g}[data-testid="box-sense"] .mm-port.mm-out`, { hasText: "pairs" }).first().click();
    for (let i = 0; i < 50 && !check.sent.inspect; i++) await page.waitForTimeout(100);
    assert.ok(check.sent.inspect >= 1, "an inspect request for the outlet clicked");
    assert.ok(check.sent.watch >= 1 && check.sent.breakpoint >= 3 && check.sent.bypass >= 2, JSON.stringify(check.sent));
    assert.deepEqual(check.violations, [], "every frame fits the protocol");

    assert.deepEqual(pageErrors, [], "no page errors");
  });
});
