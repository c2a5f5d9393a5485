// Nodes and edges from the model, its layout and the run state. A cache keeps every node, edge
// and data object as long as what it shows is the same, so a run update re-renders only the
// boxes and wires whose state changed (the custom nodes are memoised on these objects).
import { MarkerType } from "@xyflow/react";
import type { ValueSummary } from "../protocol";
import type { RunView } from "../graph_api";
import type { GraphModel } from "./model";
import { boxHandles, collapsedHandles, laneHandles, type Layout } from "./layout";
import { NO_RUN, type AnyEdge, type AnyNode, type BoxData, type BoxRun, type CollapsedData, type LaneData, type WireData, type BreakpointState } from "./types";

export interface RunIndex {
  next: string | null;
  last: string | null;
  error: string | null;
  bp: Map<string, boolean>;
  bypassed: Set<string>;
  stats: RunView["stats"];
  watches: Map<string, ValueSummary>;
}

export const EMPTY_RUN: RunIndex = { next: null, last: null, error: null, bp: new Map(), bypassed: new Set(), stats: {}, watches: new Map() };

export function indexRun(run: RunView | null): RunIndex {
  if (!run) return EMPTY_RUN;
  const pos = run.position;
  return {
    next: pos && !pos.done && pos.instance ? pos.instance : null,
    last: run.lastInstance,
    error: run.errorInstance,
    bp: new Map(run.breakpoints.map((b) => [b.instance, b.enabled] as const)),
    bypassed: new Set(run.bypassed),
    stats: run.stats ?? {},
    watches: new Map((run.watches ?? []).map((w) => [w.outlet, w] as const)),
  };
}

const SCALARS = new Set(["real", "int", "bool", "string", "vec3"]);

/** "point_pairs[12]", "real 1.25". */
export function summaryText(v: ValueSummary): string {
  if (SCALARS.has(v.type) && v.first.length > 0 && v.size <= 1) return `${v.type} ${v.first[0]}`;
  return `${v.type}[${v.size}]`;
}

function sameRun(a: BoxRun, b: BoxRun): boolean {
  if (a.next !== b.next || a.last !== b.last || a.error !== b.error || a.bp !== b.bp || a.bypassed !== b.bypassed) return false;
  const s = a.stats;
  const t = b.stats;
  if (s === t) return true;
  if (!s || !t) return false;
  return s.runs_frame === t.runs_frame && s.ms_frame === t.ms_frame && s.runs_total === t.runs_total && s.ms_total === t.ms_total;
}

function runOf(r: RunIndex, name: string): BoxRun {
  const bp: BreakpointState = r.bp.has(name) ? (r.bp.get(name) ? "on" : "off") : "none";
  const stats = r.stats[name] ?? null;
  const next = r.next === name;
  const last = r.last === name;
  const error = r.error === name;
  const bypassed = r.bypassed.has(name);
  if (!next && !last && !error && !bypassed && bp === "none" && !stats) return NO_RUN;
  return { next, last, error, bp, bypassed, stats };
}

export class GraphCache {
  private nodes = new Map<string, AnyNode>();
  private edges = new Map<string, AnyEdge>();

  /** Nodes RF changed (measured, dragged, selected) become the cached ones. */
  adoptNodes(ns: readonly AnyNode[]): void {
    for (const n of ns) this.nodes.set(n.id, n);
  }
  adoptEdges(es: readonly AnyEdge[]): void {
    for (const e of es) this.edges.set(e.id, e);
  }

  buildNodes(m: GraphModel, lay: Layout, r: RunIndex, selected: ReadonlySet<string>, selectedLine: string | null, hidden = false): AnyNode[] {
    const out: AnyNode[] = [];
    const seen = new Map<string, AnyNode>();
    // drawn by the overview canvas instead (low zoom): hidden nodes are not rendered at all
    const put = (n: AnyNode) => {
      if (!!n.hidden !== hidden) n = { ...n, hidden } as AnyNode;
      out.push(n);
      seen.set(n.id, n);
    };
    for (const lane of lay.lanes) {
      const id = `lane:${lane.name}`;
      const old = this.nodes.get(id) as (AnyNode & { type: "lane" }) | undefined;
      const sel = selectedLine === lane.name;
      const od = old?.data as LaneData | undefined;
      if (old && od && od.lane.y === lane.y && od.lane.h === lane.h && od.lane.w === lane.w && od.lane.count === lane.count && od.lane.collapsed === lane.collapsed && od.lane.end.x === lane.end.x && od.selected === sel) put(old);
      else
        put({
          id,
          type: "lane",
          position: { x: lane.x, y: lane.y },
          width: lane.w,
          height: lane.h,
          data: { lane, selected: sel },
          handles: laneHandles(lane),
          measured: { width: lane.w, height: lane.h },
          draggable: false,
          selectable: false,
          connectable: false,
          focusable: false,
          zIndex: -1,
        });
    }
    for (const [line, c] of lay.collapsed) {
      const id = `coll:${line}`;
      const inside = m.lines.find((l) => l.name === line)?.steps ?? [];
      let run: BoxRun = NO_RUN;
      if (inside.some((s) => s === r.next || s === r.error)) run = { ...NO_RUN, next: inside.includes(r.next ?? ""), error: inside.includes(r.error ?? "") };
      const stats = inside.map((s) => r.stats[s]).filter((s) => !!s);
      if (stats.length > 0)
        run = {
          ...run,
          stats: stats.reduce((a, s) => ({ runs_frame: a.runs_frame + s!.runs_frame, ms_frame: a.ms_frame + s!.ms_frame, runs_total: a.runs_total + s!.runs_total, ms_total: a.ms_total + s!.ms_total }), { runs_frame: 0, ms_frame: 0, runs_total: 0, ms_total: 0 }),
        };
      const old = this.nodes.get(id);
      const od = old?.data as CollapsedData | undefined;
      const data: CollapsedData = od && od.ports === c.ports && sameRun(od.run, run) ? od : { line, ports: c.ports, count: inside.length, run };
      if (old && old.data === data && old.position.x === c.rect.x && old.position.y === c.rect.y) put(old);
      else put({ id, type: "collapsed", position: { x: c.rect.x, y: c.rect.y }, width: c.rect.w, height: c.rect.h, data, handles: collapsedHandles(c.ports, c.rect.w), measured: { width: c.rect.w, height: c.rect.h }, draggable: false, connectable: false });
    }
    for (const [name, rect] of lay.boxes) {
      const box = m.boxes.get(name)!;
      const run = runOf(r, name);
      const old = this.nodes.get(name) as (AnyNode & { type: "box" }) | undefined;
      const od = old?.type === "box" ? (old.data as BoxData) : undefined;
      const data: BoxData = od && od.box === box && sameRun(od.run, run) ? od : { box, run };
      const sel = selected.has(name);
      if (old && old.data === data && old.position.x === rect.x && old.position.y === rect.y && !!old.selected === sel && old.width === rect.w && old.height === rect.h) put(old);
      else
        put({
          id: name,
          type: "box",
          position: { x: rect.x, y: rect.y },
          width: rect.w,
          height: rect.h,
          data,
          handles: od && od.box === box && old?.handles ? old.handles : boxHandles(box, rect.w),
          selected: sel,
          draggable: !box.synthetic,
          connectable: !box.synthetic,
          deletable: !box.synthetic,
          // the size as laid out (the box's CSS matches it), so the graph counts as measured
          // before React Flow has observed every box
          measured: { width: rect.w, height: rect.h },
        });
    }
    this.nodes = seen;
    return out;
  }

  buildEdges(m: GraphModel, lay: Layout, r: RunIndex, selectedEdges: ReadonlySet<string>): AnyEdge[] {
    const out: AnyEdge[] = [];
    const seen = new Map<string, AnyEdge>();
    const lineOf = (inst: string) => m.boxes.get(inst)?.line ?? "";
    const end = (inst: string, port: string): [string, string] => {
      const l = lineOf(inst);
      return lay.collapsed.has(l) ? [`coll:${l}`, `${inst}.${port}`] : [inst, port];
    };
    for (const w of m.wires) {
      const [source, sourceHandle] = end(w.source, w.outlet);
      const [target, targetHandle] = end(w.target, w.inlet);
      if (source === target && source.startsWith("coll:")) continue;
      const v = r.watches.get(`${w.source}.${w.outlet}`);
      const label = v ? summaryText(v) : null;
      const changed = !!v?.changed;
      const old = this.edges.get(w.id);
      const od = old?.type === "wire" ? (old.data as WireData) : undefined;
      const data: WireData = od && od.wire === w && od.label === label && od.changed === changed ? od : { wire: w, label, changed };
      const sel = selectedEdges.has(w.id);
      let e: AnyEdge;
      if (old && old.data === data && old.source === source && old.target === target && old.sourceHandle === sourceHandle && old.targetHandle === targetHandle && !!old.selected === sel) e = old;
      else e = { id: w.id, type: "wire", source, target, sourceHandle, targetHandle, data, selected: sel, zIndex: 1 };
      out.push(e);
      seen.set(e.id, e);
    }
    for (const j of m.jumps) {
      if (lay.collapsed.has(j.line)) continue;
      const old = this.edges.get(j.id);
      let e: AnyEdge;
      const target = j.to ?? `lane:${j.line}`;
      if (old && old.type === "jump" && (old.data as { jump: unknown }).jump === j) e = old;
      else
        e = {
          id: j.id,
          type: "jump",
          source: j.from,
          sourceHandle: "__jo",
          target,
          targetHandle: j.to ? "__ji" : "__end",
          data: { jump: j },
          selectable: false,
          focusable: false,
          zIndex: 1,
          markerEnd: { type: MarkerType.ArrowClosed, width: 14, height: 14, color: j.backward ? "#d77cc4" : "#9aa1ad" },
        };
      out.push(e);
      seen.set(e.id, e);
    }
    this.edges = seen;
    return out;
  }
}
