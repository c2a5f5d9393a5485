// At low zoom the whole graph is drawn on one canvas instead of a thousand DOM boxes: lanes,
// boxes (family colour, run state), wires and jumps. React Flow's nodes are hidden meanwhile
// (GraphView sets `hidden`), so a pan or a zoom redraws the canvas and touches no React tree.
import { memo, useEffect, useRef } from "react";
import { useStoreApi } from "@xyflow/react";
import type { GraphModel } from "./model";
import { portTop, SIZE, type Layout } from "./layout";
import { familyColour, portColour } from "./specs";
import type { RunIndex } from "./overlay";

/** Below this zoom the graph is drawn by this canvas. */
export const CANVAS_ZOOM = 0.3;

interface Props {
  model: GraphModel;
  lay: Layout;
  run: RunIndex;
  selected: ReadonlySet<string>;
  active: boolean;
}

export const Overview = memo(function Overview({ model, lay, run, selected, active }: Props) {
  const canvas = useRef<HTMLCanvasElement>(null);
  const store = useStoreApi();
  const props = useRef({ model, lay, run, selected, active });
  props.current = { model, lay, run, selected, active };
  const drawRef = useRef<() => void>(() => {});

  useEffect(() => {
    const c = canvas.current!;
    let last: readonly number[] | null = null;
    let size = { w: 0, h: 0, dpr: 1 };
    const draw = () => {
      const p = props.current;
      const ctx = c.getContext("2d");
      if (!ctx) return;
      const [tx, ty, k] = store.getState().transform;
      last = [tx, ty, k];
      const { w, h, dpr } = size;
      if (c.width !== Math.round(w * dpr) || c.height !== Math.round(h * dpr)) {
        c.width = Math.round(w * dpr);
        c.height = Math.round(h * dpr);
      }
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, c.width, c.height);
      if (!p.active) return;
      ctx.setTransform(dpr * k, 0, 0, dpr * k, dpr * tx, dpr * ty);
      // the visible part of the flow
      const x0 = -tx / k;
      const y0 = -ty / k;
      const x1 = x0 + w / k;
      const y1 = y0 + h / k;
      const visible = (x: number, y: number, rw: number, rh: number) => x + rw >= x0 && x <= x1 && y + rh >= y0 && y <= y1;
      ctx.lineWidth = 1 / k;
      for (const l of p.lay.lanes) {
        if (!visible(l.x, l.y, l.w, l.h)) continue;
        ctx.fillStyle = "rgba(255,255,255,0.025)";
        ctx.fillRect(l.x, l.y, l.w, l.h);
        ctx.fillStyle = "#1d2026";
        ctx.fillRect(l.x, l.y, SIZE.laneHead, l.h);
        ctx.strokeStyle = "#30343c";
        ctx.strokeRect(l.x, l.y, l.w, l.h);
      }
      // wires
      ctx.lineWidth = 2 / k;
      for (const wire of p.model.wires) {
        const s = p.lay.boxes.get(wire.source);
        const t = p.lay.boxes.get(wire.target);
        if (!s || !t) continue;
        const sb = p.model.boxes.get(wire.source)!;
        const tb = p.model.boxes.get(wire.target)!;
        const sx = s.x + s.w;
        const sy = s.y + portTop(sb, Math.max(0, sb.outlets.findIndex((o) => o.name === wire.outlet)));
        const ex = t.x;
        const ey = t.y + portTop(tb, Math.max(0, tb.inlets.findIndex((i) => i.name === wire.inlet)));
        if (!visible(Math.min(sx, ex) - 50, Math.min(sy, ey), Math.abs(ex - sx) + 100, Math.abs(ey - sy) + 1)) continue;
        const dx = Math.max(40, Math.abs(ex - sx) / 2);
        ctx.strokeStyle = wire.mismatch ? "#d03030" : portColour(wire.type);
        ctx.beginPath();
        ctx.moveTo(sx, sy);
        ctx.bezierCurveTo(sx + dx, sy, ex - dx, ey, ex, ey);
        ctx.stroke();
      }
      // jumps
      ctx.strokeStyle = "#9aa1ad";
      for (const j of p.model.jumps) {
        const s = p.lay.boxes.get(j.from);
        if (!s) continue;
        const t = j.to ? p.lay.boxes.get(j.to) : undefined;
        const lane = p.lay.lanes.find((l) => l.name === j.line);
        const ex = t ? t.x + t.w * 0.3 : lane ? lane.x + lane.end.x : s.x;
        const ey = t ? t.y : lane ? lane.y + lane.end.y : s.y;
        const sx = s.x + s.w * 0.7;
        ctx.beginPath();
        ctx.moveTo(sx, s.y);
        ctx.bezierCurveTo(sx, s.y - 40, ex, ey - 40, ex, ey);
        ctx.stroke();
      }
      // boxes
      ctx.lineWidth = 1.5 / k;
      for (const [name, r] of p.lay.boxes) {
        if (!visible(r.x, r.y, r.w, r.h)) continue;
        const b = p.model.boxes.get(name)!;
        ctx.fillStyle = p.run.error === name ? "#3a2024" : b.synthetic ? "#1f2228" : "#252830";
        ctx.fillRect(r.x, r.y, r.w, r.h);
        ctx.fillStyle = familyColour(b.family);
        ctx.fillRect(r.x, r.y, 8, r.h);
        ctx.globalAlpha = 0.35;
        ctx.fillRect(r.x, r.y, r.w, SIZE.header - 18);
        ctx.globalAlpha = 1;
        const hot = p.run.next === name ? "#f5b301" : p.run.error === name ? "#ff6b6b" : p.selected.has(name) ? "#5fb3ff" : null;
        ctx.strokeStyle = hot ?? "#3d424d";
        ctx.lineWidth = (hot ? 5 : 1.5) / k;
        ctx.strokeRect(r.x, r.y, r.w, r.h);
        ctx.lineWidth = 1.5 / k;
        if (p.run.bypassed.has(name)) {
          ctx.fillStyle = "rgba(23,25,30,0.6)";
          ctx.fillRect(r.x, r.y, r.w, r.h);
        }
      }
      for (const c0 of p.lay.collapsed.values()) {
        const r = c0.rect;
        ctx.fillStyle = "#2b2f38";
        ctx.fillRect(r.x, r.y, r.w, r.h);
        ctx.strokeStyle = "#7a8190";
        ctx.strokeRect(r.x, r.y, r.w, r.h);
      }
      // lane names and, while they fit, box names: in screen space so they stay readable
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      if (k >= 0.14) {
        const names: [string, number, number, number][] = [];
        for (const [name, r] of p.lay.boxes) if (visible(r.x, r.y, r.w, r.h)) names.push([name, r.x * k + tx + 10 * k + 2, r.y * k + ty, r.w * k - 12 * k - 4]);
        if (names.length <= 600) {
          ctx.fillStyle = "#c9cdd6";
          ctx.font = `${Math.round(Math.min(12, Math.max(8, 60 * k)))}px system-ui, sans-serif`;
          ctx.textBaseline = "top";
          for (const [name, x, y, wmax] of names) ctx.fillText(name, x, y + 3, Math.max(8, wmax));
          ctx.textBaseline = "alphabetic";
        }
      }
      ctx.fillStyle = "#d9dce3";
      ctx.font = `600 ${Math.round(Math.min(12, Math.max(9, 50 * k)))}px system-ui, sans-serif`;
      for (const l of p.lay.lanes) {
        const sy = l.y * k + ty;
        if (sy + l.h * k < 0 || sy > h || l.h * k < 14) continue;
        const room = SIZE.laneHead * k - 6;
        if (room < 24) continue;
        ctx.fillText(l.name, Math.max(4, l.x * k + tx + 4), Math.max(14, sy + 14), room);
      }
    };
    drawRef.current = draw;
    const ro = new ResizeObserver(() => {
      const r = c.getBoundingClientRect();
      size = { w: r.width, h: r.height, dpr: window.devicePixelRatio || 1 };
      draw();
    });
    ro.observe(c);
    const unsub = store.subscribe((s) => {
      const t = s.transform;
      if (!props.current.active) return;
      if (last && t[0] === last[0] && t[1] === last[1] && t[2] === last[2]) return;
      draw();
    });
    return () => {
      ro.disconnect();
      unsub();
    };
  }, [store]);

  useEffect(() => {
    drawRef.current();
  }, [model, lay, run, selected, active]);

  return <canvas ref={canvas} className={"mm-overview" + (active ? " mm-on" : "")} data-testid="graph-overview" />;
});
