// Wires (a connection, coloured by its type, with the watched value of its outlet) and jumps
// (a control-flow step's jump within its line, an arc above the lane).
import { memo } from "react";
import { BaseEdge, getBezierPath, type EdgeProps } from "@xyflow/react";
import type { JumpEdge as JumpEdgeT, WireEdge as WireEdgeT } from "./types";
import { portColour } from "./specs";

export const WireEdge = memo(function WireEdge(p: EdgeProps<WireEdgeT>) {
  const [path, lx, ly] = getBezierPath({
    sourceX: p.sourceX,
    sourceY: p.sourceY,
    sourcePosition: p.sourcePosition,
    targetX: p.targetX,
    targetY: p.targetY,
    targetPosition: p.targetPosition,
  });
  const d = p.data!;
  const colour = d.wire.mismatch ? "#d03030" : portColour(d.wire.type);
  const cls = "mm-wire" + (d.changed ? " mm-changed" : "") + (d.wire.mismatch ? " mm-mismatch" : "") + (p.selected ? " mm-wire-selected" : "");
  return (
    <>
      <BaseEdge id={p.id} path={path} className={cls} style={{ stroke: colour }} interactionWidth={12} />
      {d.label !== null && (
        <g className={"mm-watch" + (d.changed ? " mm-changed" : "")} transform={`translate(${lx},${ly - 12})`} data-testid={`watch-${d.wire.source}.${d.wire.outlet}`}>
          <title>{`${d.wire.source}.${d.wire.outlet}: ${d.label}${d.changed ? " (changed)" : ""}`}</title>
          <rect x={-d.label.length * 3.1 - 4} y={-8} width={d.label.length * 6.2 + 8} height={15} rx={4} />
          <text textAnchor="middle" dy={3.5}>
            {d.label}
          </text>
        </g>
      )}
    </>
  );
});

export const JumpEdge = memo(function JumpEdge(p: EdgeProps<JumpEdgeT>) {
  const back = p.data!.jump.backward;
  const lift = 26 + Math.min(40, Math.abs(p.targetX - p.sourceX) * 0.04);
  const path = `M ${p.sourceX},${p.sourceY} C ${p.sourceX},${p.sourceY - lift} ${p.targetX},${p.targetY - lift} ${p.targetX},${p.targetY}`;
  return <BaseEdge id={p.id} path={path} className={"mm-jump" + (back ? " mm-back" : "")} markerEnd={p.markerEnd} />;
});

export const edgeTypes = { wire: WireEdge, jump: JumpEdge };
