// What the graph draws, computed once per model: the lines in order with their steps, each
// box's ports (from its spec, or from its wires when the type is unknown), the wires and the
// jumps. Pure; every object here is reused by the nodes and edges as long as the model stays.
import type { ComponentSpec, Structure, StructureInstance } from "../protocol";
import type { ModelDoc } from "../graph_api";
import { findPort, stateList, type SpecIndex } from "./specs";
import { structureFromDoc } from "./compile_lines";

export interface PortView {
  name: string;
  type: string;
  optional: boolean;
  doc: string;
}

export interface BoxModel {
  /** The instance name; also the node id of its first occurrence. */
  name: string;
  type: string;
  family: string;
  synthetic: boolean;
  spec: ComponentSpec | undefined;
  inlets: PortView[];
  outlets: PortView[];
  reads: string[];
  writes: string[];
  line: string;
  index: number;
}

export interface Wire {
  id: string;
  source: string;
  outlet: string;
  target: string;
  inlet: string;
  type: string;
  /** The outlet's type differs from the inlet's (a model with a problem). */
  mismatch: boolean;
}

export interface JumpModel {
  id: string;
  line: string;
  from: string;
  /** The box it jumps to, or null: the end of the line. */
  to: string | null;
  backward: boolean;
}

export interface LineModel {
  name: string;
  steps: string[];
}

export interface GraphModel {
  lines: LineModel[];
  boxes: Map<string, BoxModel>;
  wires: Wire[];
  jumps: JumpModel[];
  /** Instances of /components (not synthetic), for counting and naming. */
  componentCount: number;
}

export const UNPLACED_LINE = "(not in a line)";

export function splitRef(ref: string): [string, string] | null {
  const dot = ref.indexOf(".");
  if (dot <= 0 || dot === ref.length - 1) return null;
  return [ref.slice(0, dot), ref.slice(dot + 1)];
}

function syntheticPortType(inlet: string): string {
  return inlet === "list" ? "ints" : inlet === "condition" ? "bool" : "?";
}

type Instances = Map<string, StructureInstance>;
type Placement = Map<string, { line: string; index: number }>;

/** The structure's instances, and those of /components it does not know (a model with problems). */
function instancesOf(doc: ModelDoc, structure: Structure, specs: SpecIndex): Instances {
  const insts = new Map(structure.instances.map((i) => [i.name, i] as const));
  for (const [name, c] of Object.entries(doc.components ?? {})) {
    if (insts.has(name) || !c || typeof c !== "object") continue;
    const inputs: Record<string, string> = {};
    for (const [k, v] of Object.entries(c.inputs ?? {})) if (typeof v === "string") inputs[k] = v;
    const type = typeof c.type === "string" ? c.type : "?";
    insts.set(name, { name, type, family: specs.get(type)?.family ?? "unknown", synthetic: false, inputs });
  }
  return insts;
}

/** The lanes in execution order (then the model's own lines, then what no line runs), and where each box sits. */
function lanesOf(structure: Structure, insts: Instances): { lines: LineModel[]; placed: Placement } {
  const lines: LineModel[] = [];
  const placed: Placement = new Map();
  for (const line of structure.line_order) {
    const steps = (structure.lines[line] ?? []).filter((s) => insts.has(s));
    steps.forEach((s, index) => {
      if (!placed.has(s)) placed.set(s, { line, index });
    });
    lines.push({ name: line, steps });
  }
  for (const line of Object.keys(structure.lines)) {
    if (structure.line_order.includes(line)) continue;
    const steps = (structure.lines[line] ?? []).filter((s) => insts.has(s));
    steps.forEach((s, index) => placed.has(s) || placed.set(s, { line, index }));
    lines.push({ name: line, steps });
  }
  const unplaced = [...insts.keys()].filter((n) => !placed.has(n));
  if (unplaced.length > 0) {
    unplaced.forEach((s, index) => placed.set(s, { line: UNPLACED_LINE, index }));
    lines.push({ name: UNPLACED_LINE, steps: unplaced });
  }
  return { lines, placed };
}

/** Outlets read by someone, per instance: shown even where the spec does not list them. */
function readOutlets(insts: Instances): Map<string, Set<string>> {
  const extraOutlets = new Map<string, Set<string>>();
  for (const inst of insts.values())
    for (const ref of Object.values(inst.inputs)) {
      const r = splitRef(ref);
      if (!r) continue;
      let set = extraOutlets.get(r[0]);
      if (!set) extraOutlets.set(r[0], (set = new Set()));
      set.add(r[1]);
    }
  return extraOutlets;
}

function boxesOf(insts: Instances, specs: SpecIndex, placed: Placement): Map<string, BoxModel> {
  const extraOutlets = readOutlets(insts);
  const boxes = new Map<string, BoxModel>();
  for (const inst of insts.values()) {
    const spec = specs.get(inst.type);
    const inlets: PortView[] = (spec?.inlets ?? []).map((p) => ({ name: p.name, type: p.type, optional: !!p.optional, doc: p.doc }));
    for (const inlet of Object.keys(inst.inputs))
      if (!inlets.some((p) => p.name === inlet))
        inlets.push({ name: inlet, type: inst.synthetic ? syntheticPortType(inlet) : "?", optional: false, doc: "" });
    const outlets: PortView[] = (spec?.outlets ?? []).map((p) => ({ name: p.name, type: p.type, optional: false, doc: p.doc }));
    for (const o of extraOutlets.get(inst.name) ?? [])
      if (!outlets.some((p) => p.name === o)) outlets.push({ name: o, type: "?", optional: false, doc: "" });
    const where = placed.get(inst.name)!;
    boxes.set(inst.name, {
      name: inst.name,
      type: inst.type,
      family: spec?.family ?? inst.family,
      synthetic: inst.synthetic,
      spec,
      inlets,
      outlets,
      reads: stateList(spec?.state.reads),
      writes: stateList(spec?.state.writes),
      line: where.line,
      index: where.index,
    });
  }
  return boxes;
}

function wiresOf(insts: Instances, boxes: Map<string, BoxModel>): Wire[] {
  const wires: Wire[] = [];
  for (const inst of insts.values())
    for (const [inlet, ref] of Object.entries(inst.inputs)) {
      const r = splitRef(ref);
      if (!r) continue;
      const src = boxes.get(r[0]);
      if (!src) continue;
      const tgt = boxes.get(inst.name)!;
      const outType = findPort(src.outlets, r[1])?.type ?? "?";
      const inType = findPort(tgt.inlets, inlet)?.type ?? "?";
      wires.push({
        id: `w:${inst.name}.${inlet}`,
        source: r[0],
        outlet: r[1],
        target: inst.name,
        inlet,
        type: outType,
        mismatch: outType !== "?" && inType !== "?" && outType !== inType,
      });
    }
  return wires;
}

function jumpsOf(structure: Structure): JumpModel[] {
  const jumps: JumpModel[] = [];
  for (const j of structure.jumps) {
    const steps = structure.lines[j.line] ?? [];
    const from = steps[j.from];
    if (from === undefined) continue;
    const to = j.to < steps.length ? steps[j.to]! : null;
    jumps.push({ id: `j:${j.line}:${j.from}:${j.to}`, line: j.line, from, to, backward: j.to <= j.from });
  }
  return jumps;
}

export function buildModel(doc: ModelDoc, given: Structure | null, specs: SpecIndex): GraphModel {
  const structure = given ?? structureFromDoc(doc, specs);
  const insts = instancesOf(doc, structure, specs);
  const { lines, placed } = lanesOf(structure, insts);
  const boxes = boxesOf(insts, specs, placed);
  let componentCount = 0;
  for (const b of boxes.values()) if (!b.synthetic) componentCount++;
  return { lines, boxes, wires: wiresOf(insts, boxes), jumps: jumpsOf(structure), componentCount };
}

/** Every wired outlet, "instance.outlet", sorted, for GraphHost.watchOutlets. */
export function wiredOutlets(m: GraphModel): string[] {
  const set = new Set<string>();
  for (const w of m.wires) set.add(`${w.source}.${w.outlet}`);
  return [...set].sort();
}
