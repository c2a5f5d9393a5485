// Positions: one lane per line, top to bottom in execution order, the steps of a line left to
// right. A line's step moves right of the boxes of earlier lines that feed it (so wires go
// left to right down the lanes); a long line wraps into rows instead.
import { Position, type NodeHandle } from "@xyflow/react";
import type { BoxModel, GraphModel } from "./model";
import { outerPorts, type OuterPorts } from "./collapse";

export const SIZE = {
  laneHead: 170,
  boxW: 210,
  flowW: 140,
  gapX: 100,
  header: 40,
  badges: 18,
  row: 18,
  footer: 16,
  lanePadTop: 38,
  lanePadTopNoJumps: 12,
  lanePadBottom: 12,
  laneGap: 8,
  emptyLane: 50,
  rowGap: 40,
  wrap: 12,
} as const;

export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

export interface LaneLayout extends Rect {
  name: string;
  count: number;
  collapsed: boolean;
  /** Where a jump to the end of the line arrives, relative to the lane. */
  end: { x: number; y: number };
  /** A jump goes to the end of this line (a mark is drawn there). */
  jumpsToEnd?: boolean;
}

export interface Layout {
  lanes: LaneLayout[];
  boxes: Map<string, Rect>;
  collapsed: Map<string, { rect: Rect; ports: OuterPorts }>;
  width: number;
  height: number;
}

/** The height of the state badges: one row per four badges (none without state). */
export function badgesHeight(b: BoxModel): number {
  const n = b.reads.length + b.writes.length;
  return n === 0 ? 0 : Math.ceil(n / BADGES_PER_ROW) * (SIZE.badges - 2) + 2;
}
const BADGES_PER_ROW = 4;

export function boxHeight(b: BoxModel): number {
  const rows = Math.max(b.inlets.length, b.outlets.length, 1);
  return SIZE.header + badgesHeight(b) + rows * SIZE.row + SIZE.footer;
}

export function boxWidth(b: BoxModel): number {
  return b.synthetic ? SIZE.flowW : SIZE.boxW;
}

export function portTop(b: BoxModel, i: number): number {
  return SIZE.header + badgesHeight(b) + i * SIZE.row + SIZE.row / 2;
}

export function collapsedHeight(p: OuterPorts): number {
  return SIZE.header + Math.max(p.inlets.length, p.outlets.length, 1) * SIZE.row + SIZE.footer;
}

export function layout(m: GraphModel, collapsed: ReadonlySet<string>): Layout {
  const colW = SIZE.boxW + SIZE.gapX;
  const boxes = new Map<string, Rect>();
  const col = new Map<string, number>();
  const laneOf = new Map<string, number>();
  m.lines.forEach((l, li) => l.steps.forEach((s) => laneOf.has(s) || laneOf.set(s, li)));
  const lanes: LaneLayout[] = [];
  const coll = new Map<string, { rect: Rect; ports: OuterPorts }>();
  let y = 0;
  let maxCols = 1;
  m.lines.forEach((line, li) => {
    const steps = line.steps.filter((s) => laneOf.get(s) === li);
    const wrap = steps.length > SIZE.wrap;
    const cols: number[] = [];
    let prev = -1;
    for (const s of steps) {
      let c = prev + 1;
      if (!wrap) {
        for (const w of m.wires)
          if (w.target === s) {
            const sl = laneOf.get(w.source);
            if (sl !== undefined && sl < li) c = Math.max(c, (col.get(w.source) ?? 0) + 1);
          }
      }
      cols.push(c);
      prev = c;
    }
    if (collapsed.has(line.name)) {
      // one box where its first step would be, the steps all in its column
      const ports = outerPorts(m, line.name);
      const h = collapsedHeight(ports);
      const c0 = wrap || cols.length === 0 ? 0 : cols[0]!;
      const laneH = Math.max(SIZE.emptyLane, SIZE.lanePadTopNoJumps + h + SIZE.lanePadBottom);
      const x = SIZE.laneHead + 20 + c0 * colW;
      coll.set(line.name, { rect: { x, y: y + SIZE.lanePadTopNoJumps, w: SIZE.boxW + 40, h }, ports });
      for (const st of steps) col.set(st, c0);
      maxCols = Math.max(maxCols, c0 + 1);
      lanes.push({ name: line.name, x: 0, y, w: 0, h: laneH, count: steps.length, collapsed: true, end: { x: x + SIZE.boxW + 80, y: SIZE.lanePadTopNoJumps } });
      y += laneH + SIZE.laneGap;
      return;
    }
    if (steps.length === 0) {
      lanes.push({ name: line.name, x: 0, y, w: 0, h: SIZE.emptyLane, count: 0, collapsed: false, end: { x: SIZE.laneHead + 40, y: SIZE.lanePadTopNoJumps } });
      y += SIZE.emptyLane + SIZE.laneGap;
      return;
    }
    const padTop = m.jumps.some((j) => j.line === line.name) ? SIZE.lanePadTop : SIZE.lanePadTopNoJumps;
    const rows: string[][] = [];
    steps.forEach((s, i) => {
      const r = wrap ? Math.floor(i / SIZE.wrap) : 0;
      (rows[r] = rows[r] ?? []).push(s);
      const c = wrap ? i % SIZE.wrap : cols[i]!;
      col.set(s, c);
      maxCols = Math.max(maxCols, c + 1);
    });
    let rowY = y + padTop;
    for (const row of rows) {
      let rowH = 0;
      for (const s of row) {
        const b = m.boxes.get(s)!;
        const h = boxHeight(b);
        rowH = Math.max(rowH, h);
        boxes.set(s, { x: SIZE.laneHead + 20 + col.get(s)! * colW, y: rowY, w: boxWidth(b), h });
      }
      rowY += rowH + SIZE.rowGap;
    }
    const laneH = rowY - SIZE.rowGap - y + SIZE.lanePadBottom;
    const lastRow = rows[rows.length - 1]!;
    const last = boxes.get(lastRow[lastRow.length - 1]!)!;
    lanes.push({ name: line.name, x: 0, y, w: 0, h: laneH, count: steps.length, collapsed: false, end: { x: last.x + last.w + SIZE.gapX / 2, y: last.y - y } });
    y += laneH + SIZE.laneGap;
  });
  const width = SIZE.laneHead + 20 + maxCols * colW;
  for (const l of lanes) {
    l.w = width;
    l.jumpsToEnd = m.jumps.some((j) => j.line === l.name && j.to === null);
  }
  return { lanes, boxes, collapsed: coll, width, height: y };
}

/** The lane at a flow y, and the step of that lane a box dropped at flow x goes before. */
export function dropTarget(m: GraphModel, lay: Layout, x: number, y: number, moving: string | null): { line: string; before: string | null } | null {
  const lane = lay.lanes.find((l) => y >= l.y && y < l.y + l.h + SIZE.laneGap);
  if (!lane || lane.collapsed) return lane ? { line: lane.name, before: null } : null;
  const steps = m.lines.find((l) => l.name === lane.name)?.steps ?? [];
  let before: string | null = null;
  let best = Infinity;
  for (const s of steps) {
    if (s === moving) continue;
    const r = lay.boxes.get(s);
    if (!r) continue;
    if (y < r.y - SIZE.rowGap || y > r.y + r.h + SIZE.rowGap) continue;
    const mid = r.x + r.w / 2;
    if (x < mid && mid - x < best) {
      best = mid - x;
      before = s;
    }
  }
  return { line: lane.name, before };
}

/**
 * Where a box's handles are, for React Flow's `handles`: the wires of a box not in the page
 * (out of view, or hidden under the overview canvas) are drawn from these; a box in the page is
 * measured from its elements (full handles, or the simplified box's StaticHandles at these same
 * places). Must match the CSS (.mm-handle 10 px, centred on the box's border).
 */
export function boxHandles(b: BoxModel, w: number): NodeHandle[] {
  const hs: NodeHandle[] = [];
  b.inlets.forEach((p, i) => hs.push({ id: p.name, type: "target", position: Position.Left, x: -5, y: portTop(b, i) - 5, width: 10, height: 10 }));
  b.outlets.forEach((p, i) => hs.push({ id: p.name, type: "source", position: Position.Right, x: w - 5, y: portTop(b, i) - 5, width: 10, height: 10 }));
  hs.push({ id: "__jo", type: "source", position: Position.Top, x: w * 0.7 - 2, y: -2, width: 4, height: 4 });
  hs.push({ id: "__ji", type: "target", position: Position.Top, x: w * 0.3 - 2, y: -2, width: 4, height: 4 });
  return hs;
}

export function collapsedHandles(p: OuterPorts, w: number): NodeHandle[] {
  const top = (i: number) => SIZE.header + i * SIZE.row + SIZE.row / 2;
  const hs: NodeHandle[] = [];
  p.inlets.forEach((q, i) => hs.push({ id: q.id, type: "target", position: Position.Left, x: -5, y: top(i) - 5, width: 10, height: 10 }));
  p.outlets.forEach((q, i) => hs.push({ id: q.id, type: "source", position: Position.Right, x: w - 5, y: top(i) - 5, width: 10, height: 10 }));
  return hs;
}

export function laneHandles(lane: LaneLayout): NodeHandle[] {
  return [{ id: "__end", type: "target", position: Position.Top, x: lane.end.x - 2, y: lane.end.y, width: 4, height: 4 }];
}
