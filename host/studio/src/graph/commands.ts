// What the keys and the context menu of a box do: each command makes one model edit (through
// `edit`, which becomes GraphHost.applyEdit) or calls the host. The clipboard of copied
// components lives here, shared by the keys and the menu.
import type { GraphHost, ModelDoc } from "../graph_api";
import type { Condition } from "../protocol";
import type { GraphModel } from "./model";
import { UNPLACED_LINE } from "./model";
import type { RunIndex } from "./overlay";
import type { MenuItem } from "./menu";
import * as edits from "./edits";

export interface CommandContext {
  doc: ModelDoc;
  model: GraphModel;
  run: RunIndex;
  host: GraphHost;
  /** Applies an edit; `select`: the boxes to select once the model has them. */
  edit(next: ModelDoc, label: string, select?: string[]): void;
}

let clipboard: edits.Clip | null = null;

export function copy(ctx: CommandContext, boxes: readonly string[]): void {
  if (boxes.length === 0) return;
  clipboard = edits.copyComponents(ctx.doc, boxes, (n) => ctx.model.boxes.get(n)?.line);
  try {
    // the system clipboard too, as JSON, for the editor or another model
    void navigator.clipboard?.writeText(JSON.stringify(clipboard.components, null, 2)).catch(() => {});
  } catch {
    /* the system clipboard is optional */
  }
}

export function paste(ctx: CommandContext, line: string | null, clip: edits.Clip | null = clipboard): void {
  if (!clip) return;
  const { doc, names } = edits.pasteComponents(ctx.doc, clip, line && line !== UNPLACED_LINE ? line : null);
  ctx.edit(doc, `paste ${names.join(", ")}`, names);
}

/**
 * Components pasted as text (what Ctrl+C put on the system clipboard, from this model or
 * another): {"name": {"type": "pack.Component", ...}, ...}. Null when the text is not that.
 */
export function clipFromText(text: string): edits.Clip | null {
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch {
    return null;
  }
  if (!v || typeof v !== "object" || Array.isArray(v)) return null;
  const entries = Object.entries(v as Record<string, unknown>);
  if (entries.length === 0) return null;
  const clip: edits.Clip = { components: {}, order: [], lines: {} };
  for (const [name, c] of entries) {
    if (!c || typeof c !== "object" || typeof (c as { type?: unknown }).type !== "string") return null;
    clip.components[name] = c as edits.Clip["components"][string];
    clip.order.push(name);
  }
  return clip;
}

export function remove(ctx: CommandContext, boxes: readonly string[]): void {
  if (boxes.length > 0) ctx.edit(edits.deleteInstances(ctx.doc, boxes), `delete ${boxes.join(", ")}`);
}

export function disconnect(ctx: CommandContext, wireIds: readonly string[]): void {
  let next = ctx.doc;
  for (const id of wireIds) {
    const w = ctx.model.wires.find((x) => x.id === id);
    if (w) next = edits.disconnect(next, w.target, w.inlet);
  }
  if (next !== ctx.doc) ctx.edit(next, "disconnect");
}

export function shift(ctx: CommandContext, box: string, delta: -1 | 1): void {
  const next = edits.shiftStep(ctx.doc, box, delta);
  if (next) ctx.edit(next, `move ${box} ${delta < 0 ? "earlier" : "later"}`, [box]);
}

/**
 * The graph's keys: Delete / Backspace (the selected boxes, else the selected wires), Ctrl+C,
 * Ctrl+X, Ctrl+V, Alt+Up / Alt+Down (Left / Right too) to move the selected step in its line.
 * Returns whether the key was one of them.
 */
export function onKey(
  ctx: CommandContext,
  e: { key: string; ctrlKey: boolean; metaKey: boolean; altKey: boolean; shiftKey?: boolean },
  boxes: readonly string[],
  wires: readonly string[],
  line: string | null,
): boolean {
  const mod = e.ctrlKey || e.metaKey;
  const k = e.key.toLowerCase();
  if (mod && (k === "z" || k === "y")) {
    // the editor holds the one history of text and graph edits
    if (k === "y" || e.shiftKey) ctx.host.redo();
    else ctx.host.undo();
    return true;
  }
  if (e.key === "Delete" || e.key === "Backspace") {
    if (boxes.length > 0) remove(ctx, boxes);
    else if (wires.length > 0) disconnect(ctx, wires);
    else return false;
    return true;
  }
  if (mod && k === "c") {
    if (boxes.length === 0) return false;
    copy(ctx, boxes);
    return true;
  }
  if (mod && k === "x") {
    if (boxes.length === 0) return false;
    copy(ctx, boxes);
    ctx.edit(edits.deleteInstances(ctx.doc, boxes), `cut ${boxes.join(", ")}`);
    return true;
  }
  if (mod && k === "v") {
    if (!clipboard) return false;
    paste(ctx, line);
    return true;
  }
  if (e.altKey && (e.key === "ArrowUp" || e.key === "ArrowDown" || e.key === "ArrowLeft" || e.key === "ArrowRight")) {
    if (boxes.length !== 1) return false;
    shift(ctx, boxes[0]!, e.key === "ArrowUp" || e.key === "ArrowLeft" ? -1 : 1);
    return true;
  }
  return false;
}

/** The context menu of a box. `rename` asks for the new name and makes the edit. */
export function boxMenu(ctx: CommandContext, name: string, rename: () => void): MenuItem[] {
  const box = ctx.model.boxes.get(name);
  if (!box) return [];
  const editable = !box.synthetic && !!ctx.doc.components?.[name];
  const hasBp = ctx.run.bp.has(name);
  const bypassed = ctx.run.bypassed.has(name);
  return [
    { label: "Rename…", testid: "menu-rename", disabled: !editable, run: rename },
    { label: "Copy (Ctrl+C)", testid: "menu-copy", disabled: !editable, run: () => copy(ctx, [name]) },
    { label: "Delete (Del)", testid: "menu-delete", disabled: !editable, run: () => remove(ctx, [name]) },
    { label: "Move earlier (Alt+Up)", testid: "menu-earlier", disabled: !editable, run: () => shift(ctx, name, -1) },
    { label: "Move later (Alt+Down)", testid: "menu-later", disabled: !editable, run: () => shift(ctx, name, 1) },
    {
      label: "Move to line",
      children: ctx.model.lines
        .filter((x) => x.name !== UNPLACED_LINE && x.name !== box.line)
        .map((x) => ({ label: x.name, testid: `menu-move-${x.name}`, disabled: !editable, run: () => ctx.edit(edits.moveStep(ctx.doc, name, x.name, null), `move ${name} to ${x.name}`, [name]) })),
    },
    { label: hasBp ? "Remove breakpoint" : "Add breakpoint", testid: "menu-breakpoint", run: () => (hasBp ? ctx.host.setBreakpoint(name, false, true) : ctx.host.setBreakpoint(name, true)) },
    { label: "Break when…", testid: "menu-break-when", run: () => askCondition(ctx, name) },
    { label: bypassed ? "Stop bypassing" : "Bypass", testid: "menu-bypass", disabled: box.synthetic, run: () => ctx.host.setBypass(name, !bypassed) },
  ];
}

const CONDITION = /^\s*([^\s.]+\.\S+)\s+(size|value|min|max)\s*(>=|<=|==|!=|>|<)\s*(-?[0-9.eE+-]+)\s*$/;

/**
 * A conditional breakpoint: pause before `name` runs only when an outlet's value meets a
 * condition, written "instance.outlet measure op number" (e.g. "sense.pairs size > 0").
 */
export function askCondition(ctx: CommandContext, name: string): void {
  const answer = window.prompt(
    `Pause before ${name} only when (instance.outlet size|value|min|max op number), e.g. "sense.pairs size > 0"; empty: always`,
    "",
  );
  if (answer === null) return;
  if (answer.trim() === "") {
    ctx.host.setBreakpoint(name, true, false, null);
    return;
  }
  const m = CONDITION.exec(answer);
  if (!m) {
    window.alert(`"${answer}" is not a condition: write instance.outlet, one of size value min max, one of > >= < <= == !=, then a number`);
    return;
  }
  const condition: Condition = { outlet: m[1]!, measure: m[2] as Condition["measure"], op: m[3] as Condition["op"], value: Number(m[4]) };
  ctx.host.setBreakpoint(name, true, false, condition);
}
