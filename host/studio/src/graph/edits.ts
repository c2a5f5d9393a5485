// Model edits as pure functions ModelDoc -> ModelDoc. The document given is never changed: each
// edit works on a deep copy. Lines may hold control-flow blocks (objects); an edit only touches
// the arrays it removes a name from or inserts a name into, and the "instance.outlet" strings
// that name a renamed instance.
import type { ModelDoc } from "../graph_api";

type Component = NonNullable<ModelDoc["components"]>[string];
type Step = unknown;

const BODY_KEYS = ["then", "else", "test", "do"] as const;
const COND_KEYS = ["if", "while", "do_while", "foreach"] as const;

export function cloneDoc(doc: ModelDoc): ModelDoc {
  return JSON.parse(JSON.stringify(doc)) as ModelDoc;
}

/** Why a name cannot be an instance name, or null when it can. */
export function nameProblem(doc: ModelDoc, name: string, except?: string): string | null {
  if (name.length === 0) return "a name cannot be empty";
  if (!/^[A-Za-z_][A-Za-z0-9_-]*$/.test(name)) return `'${name}': use letters, digits, _ and - (not starting with a digit; no "." or "#", which name outlets and control-flow steps)`;
  if (name !== except && doc.components && Object.prototype.hasOwnProperty.call(doc.components, name))
    return `'${name}' is already the name of a component instance`;
  return null;
}

/** base, base2, base3, ... : the first not in /components nor in `taken`. */
export function uniqueName(doc: ModelDoc, base: string, taken: ReadonlySet<string> = new Set()): string {
  const used = (n: string) => taken.has(n) || (!!doc.components && Object.prototype.hasOwnProperty.call(doc.components, n));
  const stem = base.replace(/\d+$/, "") || base;
  if (!used(base)) return base;
  for (let i = 2; ; i++) if (!used(`${stem}${i}`)) return `${stem}${i}`;
}

function lineArrays(doc: ModelDoc): Record<string, Step[]> {
  if (!doc.lines || typeof doc.lines !== "object") doc.lines = {};
  return doc.lines as Record<string, Step[]>;
}

/** Every step array in a line, the line's own first, then the bodies of its blocks. */
function forEachArray(steps: Step[], fn: (arr: Step[]) => void): void {
  fn(steps);
  for (const s of steps)
    if (s && typeof s === "object" && !Array.isArray(s)) {
      const b = s as Record<string, unknown>;
      for (const k of BODY_KEYS) if (Array.isArray(b[k])) forEachArray(b[k] as Step[], fn);
    }
}

function forEachBlock(steps: Step[], fn: (block: Record<string, unknown>) => void): void {
  forEachArray(steps, (arr) => {
    for (const s of arr) if (s && typeof s === "object" && !Array.isArray(s)) fn(s as Record<string, unknown>);
  });
}

/**
 * The block a control-flow step was compiled from: "<line>#<n>:<kind>" is the n-th step the
 * compiler made in that line (host/src/line_compiler.cpp counts them in this order), a foreach's
 * Popper is named by its "as".
 */
function locateBlock(doc: ModelDoc, step: string): { line: string; arr: Step[]; index: number } | null {
  const m = /^(.+)#(\d+):\w+$/.exec(step);
  const lines = lineArrays(doc);
  const search = (line: string, want: number | null): { line: string; arr: Step[]; index: number } | null => {
    let counter = 0;
    let found: { line: string; arr: Step[]; index: number } | null = null;
    const walk = (arr: unknown): void => {
      if (!Array.isArray(arr)) return;
      arr.forEach((st, index) => {
        if (found || !st || typeof st !== "object") return;
        const b = st as Record<string, unknown>;
        const hit = (n: number) => {
          if (!found && want !== null && n === want) found = { line, arr, index };
        };
        if ("if" in b) {
          hit(++counter);
          walk(b.then);
          if ("else" in b) hit(++counter);
          walk(b.else);
        } else if ("do_while" in b) {
          walk(b.do);
          hit(++counter);
        } else if ("while" in b) {
          walk(b.test);
          hit(++counter);
          walk(b.do);
          hit(++counter);
        } else if ("foreach" in b) {
          if (want === null && b.as === step) found = { line, arr, index };
          hit(++counter);
          walk(b.do);
          hit(++counter);
        }
      });
    };
    walk(lines[line]);
    return found;
  };
  if (m) return search(m[1]!, Number(m[2]));
  for (const line of Object.keys(lines)) {
    const f = search(line, null);
    if (f) return f;
  }
  return null;
}

/** The array holding `name` (first occurrence, lines in document order) and its index. */
function locate(doc: ModelDoc, name: string): { line: string; arr: Step[]; index: number } | null {
  for (const [line, steps] of Object.entries(lineArrays(doc))) {
    if (!Array.isArray(steps)) continue;
    let found: { line: string; arr: Step[]; index: number } | null = null;
    forEachArray(steps, (arr) => {
      if (found) return;
      const i = arr.indexOf(name);
      if (i >= 0) found = { line, arr, index: i };
    });
    if (found) return found;
  }
  return null;
}

export function addComponent(doc: ModelDoc, type: string, line: string, name: string): ModelDoc {
  const next = cloneDoc(doc);
  next.components = next.components ?? {};
  next.components[name] = { type };
  const lines = lineArrays(next);
  if (!Array.isArray(lines[line])) lines[line] = [];
  lines[line]!.push(name);
  return next;
}

/** Wires inlet of target to "source.outlet", replacing the wire the inlet had. */
export function connect(doc: ModelDoc, target: string, inlet: string, sourceRef: string): ModelDoc {
  const next = cloneDoc(doc);
  const c = next.components?.[target];
  if (!c) return next;
  c.inputs = { ...(c.inputs ?? {}), [inlet]: sourceRef };
  return next;
}

export function disconnect(doc: ModelDoc, target: string, inlet: string): ModelDoc {
  const next = cloneDoc(doc);
  const c = next.components?.[target];
  if (!c?.inputs) return next;
  delete c.inputs[inlet];
  if (Object.keys(c.inputs).length === 0) delete c.inputs;
  return next;
}

/**
 * Moves a step to another place: before `before` (in the array that holds it, which may be a
 * block's body; before a control-flow step: before the block it was compiled from), or at the
 * end of `toLine` when `before` is null.
 */
export function moveStep(doc: ModelDoc, name: string, toLine: string, before: string | null): ModelDoc {
  if (before === name) return cloneDoc(doc);
  const next = cloneDoc(doc);
  const from = locate(next, name);
  if (from) from.arr.splice(from.index, 1);
  const at = before !== null ? (locate(next, before) ?? locateBlock(next, before)) : null;
  if (at) at.arr.splice(at.index, 0, name);
  else {
    const lines = lineArrays(next);
    if (!Array.isArray(lines[toLine])) lines[toLine] = [];
    lines[toLine]!.push(name);
  }
  return next;
}

/** Alt+Up / Alt+Down: one place earlier (-1) or later (+1) in the array that holds the step. */
export function shiftStep(doc: ModelDoc, name: string, delta: -1 | 1): ModelDoc | null {
  const next = cloneDoc(doc);
  const at = locate(next, name);
  if (!at) return null;
  const j = at.index + delta;
  if (j < 0 || j >= at.arr.length) return null;
  const other = at.arr[j];
  at.arr[j] = name;
  at.arr[at.index] = other;
  return next;
}

/** Removes instances from /components, from every line (blocks' bodies too) and every wire from their outlets. */
export function deleteInstances(doc: ModelDoc, names: readonly string[]): ModelDoc {
  const next = cloneDoc(doc);
  const gone = new Set(names);
  for (const n of gone) if (next.components) delete next.components[n];
  for (const steps of Object.values(lineArrays(next)))
    if (Array.isArray(steps))
      forEachArray(steps, (arr) => {
        for (let i = arr.length - 1; i >= 0; i--) if (typeof arr[i] === "string" && gone.has(arr[i] as string)) arr.splice(i, 1);
      });
  for (const c of Object.values(next.components ?? {})) {
    if (!c?.inputs) continue;
    for (const [inlet, ref] of Object.entries(c.inputs)) {
      const dot = typeof ref === "string" ? ref.indexOf(".") : -1;
      if (dot > 0 && gone.has(ref.slice(0, dot))) delete c.inputs[inlet];
    }
    if (Object.keys(c.inputs).length === 0) delete c.inputs;
  }
  return next;
}

function renameRef(ref: unknown, from: string, to: string): unknown {
  return typeof ref === "string" && ref.startsWith(from + ".") ? to + ref.slice(from.length) : ref;
}

/** Renames in /components, in every line and in every "instance.outlet" (inputs and block conditions). */
export function renameInstance(doc: ModelDoc, from: string, to: string): ModelDoc {
  const problem = nameProblem(doc, to, from);
  if (problem) throw new Error(problem);
  const next = cloneDoc(doc);
  if (from === to || !next.components?.[from]) return next;
  // keep the key order of /components
  const comps: Record<string, Component> = {};
  for (const [k, v] of Object.entries(next.components)) comps[k === from ? to : k] = v;
  next.components = comps;
  for (const c of Object.values(comps))
    if (c?.inputs) for (const [inlet, ref] of Object.entries(c.inputs)) c.inputs[inlet] = renameRef(ref, from, to) as string;
  for (const steps of Object.values(lineArrays(next)))
    if (Array.isArray(steps)) {
      forEachArray(steps, (arr) => {
        for (let i = 0; i < arr.length; i++) if (arr[i] === from) arr[i] = to;
      });
      forEachBlock(steps, (b) => {
        for (const k of COND_KEYS) if (k in b) b[k] = renameRef(b[k], from, to);
      });
    }
  return next;
}

/** What Ctrl+C keeps: the components (parameters and inputs as they are) and the line of each. */
export interface Clip {
  components: Record<string, Component>;
  order: string[];
  lines: Record<string, string>;
}

export function copyComponents(doc: ModelDoc, names: readonly string[], lineOf: (name: string) => string | undefined): Clip {
  const clip: Clip = { components: {}, order: [], lines: {} };
  for (const n of names) {
    const c = doc.components?.[n];
    if (!c) continue;
    clip.components[n] = JSON.parse(JSON.stringify(c)) as Component;
    clip.order.push(n);
    const l = lineOf(n);
    if (l !== undefined) clip.lines[n] = l;
  }
  return clip;
}

/**
 * Pastes a clip: names made unique, wires between pasted components renamed to the copies,
 * wires to anything else kept as they were. Each copy goes at the end of `line`, or, when null,
 * of the line its original was in.
 */
export function pasteComponents(doc: ModelDoc, clip: Clip, line: string | null): { doc: ModelDoc; names: string[] } {
  const next = cloneDoc(doc);
  next.components = next.components ?? {};
  const taken = new Set<string>();
  const renamed = new Map<string, string>();
  for (const n of clip.order) {
    const fresh = uniqueName(next, n, taken);
    taken.add(fresh);
    renamed.set(n, fresh);
  }
  const lines = lineArrays(next);
  for (const n of clip.order) {
    const c = JSON.parse(JSON.stringify(clip.components[n])) as Component;
    if (c.inputs)
      for (const [inlet, ref] of Object.entries(c.inputs)) {
        const dot = typeof ref === "string" ? ref.indexOf(".") : -1;
        const src = dot > 0 ? renamed.get(ref.slice(0, dot)) : undefined;
        if (src !== undefined) c.inputs[inlet] = src + ref.slice(dot);
      }
    const fresh = renamed.get(n)!;
    next.components[fresh] = c;
    const target = line ?? clip.lines[n] ?? "modification";
    if (!Array.isArray(lines[target])) lines[target] = [];
    lines[target]!.push(fresh);
  }
  return { doc: next, names: clip.order.map((n) => renamed.get(n)!) };
}
