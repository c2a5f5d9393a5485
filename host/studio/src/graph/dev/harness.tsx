// Dev only (not bundled into the app): the graph pane alone, fed with a model file and specs
// the page is given (window.__harness), a host that applies edits at once and records every
// call, and a fake run state. Built and opened by dev/build_harness.mjs.
import { createGraphPane } from "../index";
import type { GraphHost, ModelDoc, RunView } from "../../graph_api";
import type { ComponentSpec } from "../../protocol";

type Harness = { model: ModelDoc; specs: ComponentSpec[] };
const w = window as unknown as {
  __harness: Harness;
  __calls: unknown[][];
  __doc: ModelDoc;
  __pane: ReturnType<typeof createGraphPane>;
  __setRun: (r: Partial<RunView>) => void;
};
w.__calls = [];
const el = document.getElementById("graph")!;
let doc = w.__harness.model;
const host: GraphHost = {
  applyEdit(next, label) {
    w.__calls.push(["applyEdit", label]);
    doc = next;
    w.__doc = next;
    pane.setModel(next, null);
  },
  select: (i) => w.__calls.push(["select", i]),
  inspectOutlet: (i, o) => w.__calls.push(["inspectOutlet", i, o]),
  undo: () => w.__calls.push(["undo"]),
  redo: () => w.__calls.push(["redo"]),
  setBreakpoint: (i, e, r) => {
    w.__calls.push(["setBreakpoint", i, e, r]);
    const bps = run.breakpoints.filter((b) => b.instance !== i);
    if (!r) bps.push({ instance: i, enabled: e });
    setRun({ breakpoints: bps });
  },
  setBypass: (i, e) => {
    w.__calls.push(["setBypass", i, e]);
    setRun({ bypassed: e ? [...run.bypassed, i] : run.bypassed.filter((x) => x !== i) });
  },
  watchOutlets: (o) => w.__calls.push(["watchOutlets", o]),
};
let run: RunView = { position: null, lastInstance: null, stats: {}, watches: [], breakpoints: [], bypassed: [], errorInstance: null };
function setRun(r: Partial<RunView>) {
  run = { ...run, ...r };
  pane.setRun(run);
}
const pane = createGraphPane(el, w.__harness.specs, host);
w.__pane = pane;
w.__doc = doc;
w.__setRun = setRun;
pane.setModel(doc, null);
