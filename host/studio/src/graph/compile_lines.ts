// A Structure computed from the model document alone, for when the server gave none (a model
// with problems): the same compilation of control-flow blocks as host/src/line_compiler.cpp
// (steps named "<line>#<n>:<kind>", forward and backward jumps), without its checks.
import type { Structure, StructureInstance } from "../protocol";
import type { ModelDoc } from "../graph_api";
import type { SpecIndex } from "./specs";

export const PAPER_LINES = [
  "initial_geometry",
  "initial_clustering",
  "frame_updaters",
  "modification",
  "modification_update",
  "animation",
  "export",
] as const;

type Block = Record<string, unknown>;

function isRef(v: unknown): v is string {
  return typeof v === "string" && v.includes(".");
}

export function lineOrder(doc: ModelDoc): string[] {
  const order: string[] = [...PAPER_LINES];
  for (const l of Object.keys(doc.lines ?? {})) if (!order.includes(l)) order.push(l);
  return order;
}

export function structureFromDoc(doc: ModelDoc, specs: SpecIndex): Structure {
  const instances: StructureInstance[] = [];
  const comps = doc.components ?? {};
  for (const [name, c] of Object.entries(comps)) {
    if (!c || typeof c !== "object") continue;
    const type = typeof c.type === "string" ? c.type : "?";
    const inputs: Record<string, string> = {};
    for (const [k, v] of Object.entries(c.inputs ?? {})) if (typeof v === "string") inputs[k] = v;
    instances.push({ name, type, family: specs.get(type)?.family ?? "unknown", synthetic: false, inputs });
  }
  const lines: Record<string, string[]> = {};
  const jumps: Structure["jumps"] = [];
  const order = lineOrder(doc);
  for (const line of order) {
    const raw = doc.lines?.[line];
    const out: string[] = [];
    const offsets: { at: number; offset: number }[] = [];
    let counter = 0;
    const add = (kind: string, type: string, offset: number | null, inputs: Record<string, string>, name?: string): string => {
      const n = name ?? `${line}#${++counter}:${kind}`;
      instances.push({ name: n, type, family: "control_flow", synthetic: true, inputs });
      if (offset !== null) offsets.push({ at: -1, offset });
      return n;
    };
    const push = (name: string, offset: number | null) => {
      out.push(name);
      if (offset !== null) offsets[offsets.length - 1]!.at = out.length - 1;
    };
    const steps = (list: unknown): string[] => {
      const before = out.length;
      if (Array.isArray(list)) for (const s of list) step(s);
      return out.slice(before);
    };
    // Blocks are compiled in place: bodies are appended to `out` as they are met, so the
    // jump's offset is fixed once the body's length is known.
    const step = (s: unknown) => {
      if (typeof s === "string") {
        if (comps[s]) out.push(s);
        return;
      }
      if (!s || typeof s !== "object") return;
      const b = s as Block;
      if (isRef(b.if)) {
        const head = add("if", "flow.If", 0, { condition: b.if });
        push(head, 0);
        const rec = offsets[offsets.length - 1]!;
        const thenSteps = steps(b.then);
        const hasElse = "else" in b;
        rec.offset = thenSteps.length + (hasElse ? 2 : 1);
        if (hasElse) {
          const g = add("else", "flow.Goto", 0, {});
          push(g, 0);
          const grec = offsets[offsets.length - 1]!;
          grec.offset = steps(b.else).length + 1;
        }
      } else if (isRef(b.do_while)) {
        const body = steps(b.do);
        const n = add("do_while", "flow.DoWhile", -body.length, { condition: b.do_while });
        push(n, 0);
      } else if (isRef(b.while)) {
        const test = steps(b.test);
        const head = add("while", "flow.WhileDo", 0, { condition: b.while });
        push(head, 0);
        const rec = offsets[offsets.length - 1]!;
        const body = steps(b.do);
        rec.offset = body.length + 2;
        const g = add("loop", "flow.Goto", -(body.length + 1 + test.length), {});
        push(g, 0);
      } else if (isRef(b.foreach) && typeof b.as === "string" && b.as.length > 0) {
        const pop = add("pop", "flow.Popper", null, { list: b.foreach }, b.as);
        out.push(pop);
        const head = add("foreach", "flow.ForEach", 0, { condition: `${b.as}.has_element` });
        push(head, 0);
        const rec = offsets[offsets.length - 1]!;
        const body = steps(b.do);
        rec.offset = body.length + 2;
        const g = add("loop", "flow.Goto", -(body.length + 2), {});
        push(g, 0);
      }
    };
    steps(raw);
    lines[line] = out;
    for (const o of offsets) if (o.at >= 0 && o.offset !== 0) jumps.push({ line, from: o.at, to: Math.max(0, Math.min(out.length, o.at + o.offset)) });
  }
  return { instances, lines, line_order: order, jumps };
}
