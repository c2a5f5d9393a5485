// What the graph pane draws from a model document (host/studio/src/graph/): the lines compiled
// as the host compiles them when the server gives no structure (a model with problems: steps
// named "<line>#<n>:<kind>", the jumps of if/else, while, do_while and foreach), the boxes'
// ports from their specs, the wires, and a collapsed line's outer ports. Bundled with esbuild.
import { test, before } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { createRequire } from "node:module";
import { fileURLToPath, pathToFileURL } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
const studio = path.join(root, "host/studio");
let C, M, P;

before(async () => {
  const esbuild = createRequire(path.join(studio, "package.json"))("esbuild");
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "mm-graph-model-"));
  const load = async (name) => {
    const out = path.join(dir, `${name}.mjs`);
    await esbuild.build({ entryPoints: [path.join(studio, `src/graph/${name}.ts`)], bundle: true, format: "esm", platform: "neutral", outfile: out, logLevel: "warning" });
    return import(pathToFileURL(out).href);
  };
  C = await load("compile_lines");
  M = await load("model");
  P = await load("collapse");
  fs.rmSync(dir, { recursive: true, force: true });
});

const spec = (name, inlets = [], outlets = [], family = "sensor") => ({
  name, family, doc: "", params: [], state: { reads: "frame", writes: "" },
  inlets: inlets.map(([n, t, optional]) => ({ name: n, type: t, doc: "", optional: !!optional })),
  outlets: outlets.map(([n, t]) => ({ name: n, type: t, doc: "" })),
});
const specs = new Map([
  ["core.FramePeriod", spec("core.FramePeriod", [], [["now", "bool"]])],
  ["core.PairDistance", spec("core.PairDistance", [["candidates", "point_pairs", true]], [["pairs", "point_pairs"], ["max_stretch", "real"]])],
  ["core.SharedCells", spec("core.SharedCells", [["pairs", "point_pairs"]], [["cells", "cells"]], "cell_selector")],
  ["core.Unsew", spec("core.Unsew", [["cells", "cells"]], [["created", "cells"], ["unsewn", "darts"]], "topological_modifier")],
]);
const fp = { type: "core.FramePeriod" };

test("blocks compile to the host's flow steps and jumps", () => {
  const doc = {
    components: { a: fp, b: fp, c: fp, d: fp, e: fp, f: fp, g: fp, h: fp },
    lines: {
      modification: ["a", { if: "a.now", then: ["b"], else: ["c"] }, { while: "d.now", test: ["d"], do: ["e"] }, { do_while: "f.now", do: ["f"] }, { foreach: "g.ids", as: "it", do: ["h"] }],
      export: [{ if: "a.now", then: ["h"] }],
      mine: ["g"],
    },
  };
  const s = C.structureFromDoc(doc, specs);
  assert.deepEqual(s.line_order, ["initial_geometry", "initial_clustering", "frame_updaters", "modification", "modification_update", "animation", "export", "mine"]);
  // the names `morphomap graph` prints for the same model
  assert.deepEqual(s.lines.modification, [
    "a", "modification#1:if", "b", "modification#2:else", "c",
    "d", "modification#3:while", "e", "modification#4:loop",
    "f", "modification#5:do_while",
    "it", "modification#6:foreach", "h", "modification#7:loop",
  ]);
  assert.deepEqual(s.lines.export, ["export#1:if", "h"]);
  const jumps = s.jumps.filter((j) => j.line === "modification").map((j) => [j.from, j.to]);
  assert.deepEqual(jumps, [[1, 4], [3, 5], [6, 9], [8, 5], [10, 9], [12, 15], [14, 11]]);
  assert.deepEqual(s.jumps.filter((j) => j.line === "export"), [{ line: "export", from: 0, to: 2 }]);
  const inst = new Map(s.instances.map((i) => [i.name, i]));
  assert.deepEqual(inst.get("modification#1:if"), { name: "modification#1:if", type: "flow.If", family: "control_flow", synthetic: true, inputs: { condition: "a.now" } });
  assert.deepEqual(inst.get("it").inputs, { list: "g.ids" });
  assert.deepEqual(inst.get("modification#6:foreach").inputs, { condition: "it.has_element" });
  assert.equal(inst.get("a").synthetic, false);
});

test("the model: boxes with their spec's ports, wires with their type, jumps between boxes", () => {
  const doc = JSON.parse(fs.readFileSync(path.join(root, "examples/fabric_tearing/model.json"), "utf8"));
  doc.components.tear.inputs.cells = "sense.pairs"; // a wrong type, as a model with a problem has
  doc.components.stray = { type: "core.FramePeriod" };
  const m = M.buildModel(doc, null, specs);
  assert.equal(m.componentCount, 10);
  const sense = m.boxes.get("sense");
  assert.deepEqual(sense.inlets.map((p) => [p.name, p.type, p.optional]), [["candidates", "point_pairs", true]]);
  assert.deepEqual(sense.outlets.map((p) => p.name), ["pairs", "max_stretch"]);
  assert.deepEqual(sense.reads, ["frame"]);
  assert.equal(sense.line, "modification");
  assert.equal(sense.index, 0);
  // a type without a spec gets the ports its wires name
  assert.deepEqual(m.boxes.get("regroup").inlets.map((p) => [p.name, p.type]), [["created", "?"]]);
  const wires = new Map(m.wires.map((w) => [w.id, w]));
  assert.deepEqual({ ...wires.get("w:select.pairs") }, { id: "w:select.pairs", source: "sense", outlet: "pairs", target: "select", inlet: "pairs", type: "point_pairs", mismatch: false });
  assert.equal(wires.get("w:tear.cells").mismatch, true);
  assert.deepEqual(M.wiredOutlets(m), ["sense.pairs", "tear.created"]); // select.cells is read by nothing now
  // an instance in no line is shown in a lane of its own
  assert.deepEqual(m.lines.at(-1), { name: M.UNPLACED_LINE, steps: ["stray"] });
  // jumps name the boxes they go from and to (null: the end of the line)
  const j = M.buildModel({ components: { a: fp, b: fp }, lines: { export: ["a", { if: "a.now", then: ["b"] }] } }, null, specs).jumps;
  assert.deepEqual(j.map((x) => [x.from, x.to, x.backward]), [["export#1:if", null, false]]);
});

test("a collapsed line's outer ports: inlets fed from outside, outlets read outside", () => {
  const doc = JSON.parse(fs.readFileSync(path.join(root, "examples/fabric_tearing/model.json"), "utf8"));
  doc.components.sense.inputs = { candidates: "cluster.neighbour_pairs" };
  const m = M.buildModel(doc, null, specs);
  const p = P.outerPorts(m, "modification");
  assert.deepEqual(p.inlets.map((x) => x.id), ["sense.candidates"]);
  assert.deepEqual(p.outlets.map((x) => x.id), ["tear.created"]);
  assert.deepEqual(P.outerPorts(m, "animation"), { inlets: [], outlets: [] });
});
