// The graph pane's model edits (host/studio/src/graph/edits.ts): pure functions ModelDoc ->
// ModelDoc, bundled with esbuild into a temporary module and tested with node --test.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { createRequire } from "node:module";
import { fileURLToPath, pathToFileURL } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const studio = path.join(root, "host/studio");
let E;

before(async () => {
  const require = createRequire(path.join(studio, "package.json"));
  const esbuild = require("esbuild");
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "mm-graph-edits-"));
  const out = path.join(dir, "edits.mjs");
  await esbuild.build({ entryPoints: [path.join(studio, "src/graph/edits.ts")], bundle: true, format: "esm", platform: "neutral", outfile: out, logLevel: "warning" });
  E = await import(pathToFileURL(out).href);
  fs.rmSync(dir, { recursive: true, force: true });
});

const fabric = () => JSON.parse(fs.readFileSync(path.join(root, "examples/fabric_tearing/model.json"), "utf8"));
const withBlocks = () => ({
  morphomap: 1,
  components: {
    every: { type: "core.FramePeriod", params: { period: 8 } },
    save: { type: "core.MeshSequence", params: { format: "obj" } },
    sense: { type: "core.PairDistance", params: { threshold: 1.5 } },
    select: { type: "core.SharedCells", inputs: { pairs: "sense.pairs" } },
    tear: { type: "core.Unsew", inputs: { cells: "select.cells" } },
  },
  lines: {
    modification: ["sense", { if: "sense.any", then: ["select", "tear"], else: [] }],
    export: ["every", { if: "every.now", then: ["save"] }],
  },
});
const frozen = (d) => JSON.stringify(d);

test("rename updates components, lines, inputs and block conditions, and not the given doc", () => {
  const d = withBlocks();
  const before = frozen(d);
  const n = E.renameInstance(d, "sense", "probe");
  assert.equal(frozen(d), before);
  assert.deepEqual(Object.keys(n.components), ["every", "save", "probe", "select", "tear"]);
  assert.equal(n.components.select.inputs.pairs, "probe.pairs");
  assert.equal(n.lines.modification[0], "probe");
  assert.equal(n.lines.modification[1].if, "probe.any");
  const m = E.renameInstance(d, "select", "pick");
  assert.deepEqual(m.lines.modification[1].then, ["pick", "tear"]);
  assert.equal(m.components.tear.inputs.cells, "pick.cells");
  assert.throws(() => E.renameInstance(d, "sense", "tear"), /already/);
  assert.throws(() => E.renameInstance(d, "sense", "a.b"), /letters/);
});

test("delete removes the instance from components, every line and every wire from it", () => {
  const d = fabric();
  const n = E.deleteInstances(d, ["select"]);
  assert.equal(n.components.select, undefined);
  assert.deepEqual(n.lines.modification, ["sense", "tear"]);
  assert.equal(n.components.tear.inputs, undefined);
  assert.equal(d.components.tear.inputs.cells, "select.cells");
  const b = E.deleteInstances(withBlocks(), ["tear"]);
  assert.deepEqual(b.lines.modification[1], { if: "sense.any", then: ["select"], else: [] });
});

test("connect sets the inlet's one wire, replacing the one it had; disconnect removes it", () => {
  const d = fabric();
  const n = E.connect(d, "select", "pairs", "cluster.neighbour_pairs");
  assert.equal(n.components.select.inputs.pairs, "cluster.neighbour_pairs");
  assert.equal(Object.keys(n.components.select.inputs).length, 1);
  assert.equal(d.components.select.inputs.pairs, "sense.pairs");
  const m = E.connect(d, "sense", "candidates", "cluster.neighbour_pairs");
  assert.deepEqual(m.components.sense.inputs, { candidates: "cluster.neighbour_pairs" });
  const x = E.disconnect(d, "select", "pairs");
  assert.equal(x.components.select.inputs, undefined);
});

test("move within and between lines keeps the other lines and the blocks intact", () => {
  const d = withBlocks();
  const n = E.moveStep(d, "every", "modification", "sense");
  assert.deepEqual(n.lines.modification, ["every", "sense", { if: "sense.any", then: ["select", "tear"], else: [] }]);
  assert.deepEqual(n.lines.export, [{ if: "every.now", then: ["save"] }]);
  const f = fabric();
  const m = E.moveStep(f, "sense", "modification", null);
  assert.deepEqual(m.lines.modification, ["select", "tear", "sense"]);
  for (const l of Object.keys(f.lines)) if (l !== "modification") assert.deepEqual(m.lines[l], f.lines[l]);
  const s = E.shiftStep(f, "tear", -1);
  assert.deepEqual(s.lines.modification, ["sense", "tear", "select"]);
  assert.equal(E.shiftStep(f, "sense", -1), null);
  // a shift past a block moves over the block as one step, the block untouched
  const b = E.shiftStep(withBlocks(), "sense", 1);
  assert.deepEqual(b.lines.modification, [{ if: "sense.any", then: ["select", "tear"], else: [] }, "sense"]);
  // before a control-flow step: before the block it was compiled from
  const pre = E.moveStep(withBlocks(), "sense", "export", "export#1:if");
  assert.deepEqual(pre.lines.export, ["every", "sense", { if: "every.now", then: ["save"] }]);
  const nested = { components: { a: {}, b: {}, c: {}, x: {} }, lines: { modification: ["a", { while: "a.more", test: ["b"], do: [{ if: "b.ok", then: ["c"] }] }], export: ["x"] } };
  const n2 = E.moveStep(nested, "x", "modification", "modification#2:if");
  assert.deepEqual(n2.lines.modification[1].do, ["x", { if: "b.ok", then: ["c"] }]);
  const n3 = E.moveStep(nested, "x", "modification", "modification#3:loop");
  assert.deepEqual(n3.lines.modification, ["a", "x", { while: "a.more", test: ["b"], do: [{ if: "b.ok", then: ["c"] }] }]);
  // into a block's body, before one of its steps
  const into = E.moveStep(withBlocks(), "every", "modification", "tear");
  assert.deepEqual(into.lines.modification[1].then, ["select", "every", "tear"]);
});

test("add names the instance uniquely and puts it at the end of the line", () => {
  const d = fabric();
  assert.equal(E.uniqueName(d, "pairdistance"), "pairdistance");
  const a = E.addComponent(d, "core.PairDistance", "modification", "pairdistance");
  assert.equal(E.uniqueName(a, "pairdistance"), "pairdistance2");
  assert.equal(E.uniqueName(a, "sense"), "sense2");
  assert.deepEqual(a.lines.modification, ["sense", "select", "tear", "pairdistance"]);
  assert.deepEqual(a.components.pairdistance, { type: "core.PairDistance" });
  const b = E.addComponent({}, "core.Wave", "animation", "wave");
  assert.deepEqual(b, { components: { wave: { type: "core.Wave" } }, lines: { animation: ["wave"] } });
});

test("paste keeps the parameters and the inner wiring renamed, and outside wires as they were", () => {
  const d = fabric();
  const clip = E.copyComponents(d, ["select", "tear"], (n) => (n === "select" || n === "tear" ? "modification" : undefined));
  const { doc: n, names } = E.pasteComponents(d, clip, null);
  assert.deepEqual(names, ["select2", "tear2"]);
  assert.equal(n.components.select2.inputs.pairs, "sense.pairs");
  assert.equal(n.components.tear2.inputs.cells, "select2.cells");
  assert.deepEqual(n.components.tear2.params, { alpha: 2 });
  assert.deepEqual(n.lines.modification, ["sense", "select", "tear", "select2", "tear2"]);
  const again = E.pasteComponents(n, clip, "export");
  assert.deepEqual(again.names, ["select3", "tear3"]);
  assert.deepEqual(again.doc.lines.export, ["save", "select3", "tear3"]);
  assert.equal(frozen(d), frozen(fabric()));
});

test("paste into a given line: every copy goes there, names made unique against the model", () => {
  const d = fabric();
  const clip = { components: { sense: { type: "core.PairDistance", params: { threshold: 2 } }, probe: { type: "core.Wave" } }, order: ["sense", "probe"], lines: {} };
  const { doc: n, names } = E.pasteComponents(d, clip, "animation");
  assert.deepEqual(names, ["sense2", "probe"]);
  assert.deepEqual(n.lines.animation, ["animate", "sense2", "probe"]);
  assert.deepEqual(n.components.sense2.params, { threshold: 2 });
});

test("edits leave control-flow blocks they do not touch exactly as they were", () => {
  const d = withBlocks();
  const exportBlock = frozen(d.lines.export[1]);
  for (const n of [
    E.renameInstance(d, "sense", "probe"),
    E.deleteInstances(d, ["select"]),
    E.moveStep(d, "sense", "export", null),
    E.addComponent(d, "core.Wave", "export", "wave"),
    E.connect(d, "tear", "cells", "select.cells"),
  ])
    assert.equal(frozen(n.lines.export[1]), exportBlock);
});
