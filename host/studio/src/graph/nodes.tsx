// The custom nodes: a component box (ports, state badges, family band, run state), a lane
// (one per process line, behind its boxes) and a collapsed line (one box with its outer ports).
import { memo, useContext, useState, type KeyboardEvent, type MouseEvent } from "react";
import { Handle, Position, useStore, type NodeProps, type ReactFlowState } from "@xyflow/react";
import { ActionsContext, type BoxNode as BoxNodeT, type CollapsedNode as CollapsedNodeT, type LaneNode as LaneNodeT, type BoxRun } from "./types";
import { familyColour, familyLabel, portColour } from "./specs";
import { badgesHeight, boxHandles, portTop, SIZE } from "./layout";
import type { PortView } from "./model";

function fmtMs(ms: number): string {
  if (ms >= 100) return ms.toFixed(0);
  if (ms >= 10) return ms.toFixed(1);
  return ms.toFixed(2);
}

export function statsText(run: BoxRun): string {
  const s = run.stats;
  if (!s) return "";
  return `${s.runs_frame}× ${fmtMs(s.ms_frame)} ms · Σ ${s.runs_total}× ${fmtMs(s.ms_total)} ms`;
}

function boxClass(run: BoxRun, selected: boolean, synthetic: boolean): string {
  let c = "mm-box";
  if (synthetic) c += " mm-flow";
  if (selected) c += " mm-selected";
  if (run.next) c += " mm-next";
  if (run.last) c += " mm-last";
  if (run.error) c += " mm-error";
  if (run.bypassed) c += " mm-bypassed";
  return c;
}

function Title({ name, editable }: { name: string; editable: boolean }) {
  const actions = useContext(ActionsContext);
  const [editing, setEditing] = useState(false);
  const [problem, setProblem] = useState<string | null>(null);
  if (!editing)
    return (
      <span
        className="mm-title"
        title={editable ? `${name} (double-click to rename)` : name}
        onDoubleClick={editable ? (e) => (e.stopPropagation(), setEditing(true)) : undefined}
      >
        {name}
      </span>
    );
  const finish = (value: string | null) => {
    if (value === null || value === name) {
      setEditing(false);
      setProblem(null);
      return;
    }
    const why = actions.rename(name, value);
    if (why) setProblem(why);
    else {
      setEditing(false);
      setProblem(null);
    }
  };
  return (
    <input
      className={"mm-rename nodrag nopan" + (problem ? " mm-bad" : "")}
      data-testid={`rename-${name}`}
      defaultValue={name}
      autoFocus
      title={problem ?? "Enter to rename, Escape to cancel"}
      onKeyDown={(e: KeyboardEvent<HTMLInputElement>) => {
        e.stopPropagation();
        if (e.key === "Enter") finish(e.currentTarget.value.trim());
        else if (e.key === "Escape") finish(null);
      }}
      onBlur={(e) => finish(problem ? null : e.currentTarget.value.trim())}
      onFocus={(e) => e.currentTarget.select()}
    />
  );
}

function Ports({ instance, inlets, outlets, top }: { instance: string; inlets: PortView[]; outlets: PortView[]; top: (i: number) => number }) {
  const actions = useContext(ActionsContext);
  return (
    <>
      {inlets.map((p, i) => (
        <div key={"i" + p.name} className="mm-port mm-in" style={{ top: top(i) - SIZE.row / 2 }} title={`${p.name}: ${p.type}${p.optional ? " (optional)" : ""}${p.doc ? " — " + p.doc : ""}`}>
          <span className="mm-port-label">{p.name}</span>
        </div>
      ))}
      {outlets.map((p, i) => (
        <div
          key={"o" + p.name}
          className="mm-port mm-out nodrag"
          style={{ top: top(i) - SIZE.row / 2 }}
          title={`${p.name}: ${p.type}${p.doc ? " — " + p.doc : ""} (click: show its value)`}
          onClick={(e) => (e.stopPropagation(), actions.inspect(instance, p.name))}
        >
          <span className="mm-port-label">{p.name}</span>
        </div>
      ))}
      {inlets.map((p, i) => (
        <Handle
          key={"hi" + p.name}
          type="target"
          position={Position.Left}
          id={p.name}
          className={"mm-handle" + (p.optional ? " mm-optional" : "")}
          style={{ top: top(i), background: portColour(p.type) }}
          data-testid={`port-${instance}-in-${p.name}`}
        />
      ))}
      {outlets.map((p, i) => (
        <Handle
          key={"ho" + p.name}
          type="source"
          position={Position.Right}
          id={p.name}
          className="mm-handle"
          style={{ top: top(i), background: portColour(p.type) }}
          data-testid={`port-${instance}-out-${p.name}`}
          onClick={(e: MouseEvent) => (e.stopPropagation(), actions.inspect(instance, p.name))}
        />
      ))}
    </>
  );
}

/** Below this zoom boxes are drawn simplified: the title and the run state, no ports or labels. */
export const LOW_ZOOM = 0.4;
const isLow = (s: ReactFlowState) => s.transform[2] < LOW_ZOOM;

export const BoxNode = memo(function BoxNode(props: NodeProps<BoxNodeT>) {
  const low = useStore(isLow);
  return low ? <LowBox {...props} /> : <FullBox {...props} />;
});

function LowBox({ data, selected, width }: NodeProps<BoxNodeT>) {
  const { box, run } = data;
  return (
    <div className={boxClass(run, !!selected, box.synthetic) + " mm-lowbox"} data-testid={box.synthetic ? `step-${box.name}` : `box-${box.name}`} style={{ borderLeftColor: familyColour(box.family) }}>
      <div className="mm-low-title">{box.name}</div>
      {run.bp !== "none" && <span className={`mm-bp mm-bp-${run.bp} mm-low-bp`} />}
      <StaticHandles box={box} width={width ?? SIZE.boxW} />
    </div>
  );
}

/**
 * Where the handles are, as plain elements React Flow measures (class, data-handleid,
 * data-handlepos) when it observes a box mounted simplified: the wires stay where they are
 * without a full Handle per port.
 */
const StaticHandles = memo(function StaticHandles({ box, width }: { box: BoxNodeT["data"]["box"]; width: number }) {
  return (
    <>
      {boxHandles(box, width).map((h) => (
        <div
          key={h.type + h.id}
          className={`react-flow__handle mm-static-handle ${h.type}`}
          data-handleid={h.id ?? undefined}
          data-handlepos={h.position}
          data-testid={h.id && !h.id.startsWith("__") ? `port-${box.name}-${h.type === "target" ? "in" : "out"}-${h.id}` : undefined}
          style={{ left: h.x, top: h.y, width: h.width, height: h.height }}
        />
      ))}
    </>
  );
});

function FullBox({ data, selected }: NodeProps<BoxNodeT>) {
  const actions = useContext(ActionsContext);
  const { box, run } = data;
  const fam = familyColour(box.family);
  const short = box.type.includes(".") ? box.type.slice(box.type.indexOf(".") + 1) : box.type;
  const top = (i: number) => portTop(box, i);
  const bpTitle =
    run.bp === "none" ? "breakpoint: click to pause before this component" : run.bp === "on" ? "breakpoint on: click to disable, shift-click to remove" : "breakpoint disabled: click to enable, shift-click to remove";
  return (
    <div
      className={boxClass(run, !!selected, box.synthetic)}
      data-testid={box.synthetic ? `step-${box.name}` : `box-${box.name}`}
      style={{ borderLeftColor: fam }}
    >
      <div className="mm-head" style={{ background: `linear-gradient(90deg, ${fam}40, transparent)` }}>
        <span
          className={`mm-bp mm-bp-${run.bp} nodrag`}
          data-testid={`bp-${box.name}`}
          title={bpTitle}
          onClick={(e) => (e.stopPropagation(), actions.toggleBreakpoint(box.name, e.shiftKey))}
        />
        <Title name={box.name} editable={!box.synthetic} />
        {!box.synthetic && (
          <button
            className={"mm-bypass nodrag" + (run.bypassed ? " mm-on" : "")}
            data-testid={`bypass-${box.name}`}
            title={run.bypassed ? "bypassed: click to run it again" : "bypass: skip this component (its outlets left empty)"}
            onClick={(e) => (e.stopPropagation(), actions.toggleBypass(box.name))}
          >
            ⊘
          </button>
        )}
      </div>
      <div className="mm-sub" title={`${box.type} — ${familyLabel(box.family)}${box.spec ? "\n" + box.spec.doc : " (no spec: unknown type)"}`}>
        <span className="mm-fam" style={{ color: fam }}>
          {familyLabel(box.family)}
        </span>{" "}
        {short}
      </div>
      {box.reads.length + box.writes.length > 0 && (
        <div className="mm-badges" style={{ height: badgesHeight(box) }}>
          {box.reads.map((s) => (
            <span key={"r" + s} className={`mm-badge mm-r mm-s-${s}`} title={`reads ${s}`}>
              {s}
            </span>
          ))}
          {box.writes.map((s) => (
            <span key={"w" + s} className={`mm-badge mm-w mm-s-${s}`} title={`writes ${s}`}>
              {s}
            </span>
          ))}
        </div>
      )}
      <Ports instance={box.name} inlets={box.inlets} outlets={box.outlets} top={top} />
      <div className="mm-foot">{statsText(run)}</div>
      <Handle type="source" position={Position.Top} id="__jo" className="mm-jh mm-jo" isConnectable={false} />
      <Handle type="target" position={Position.Top} id="__ji" className="mm-jh mm-ji" isConnectable={false} />
    </div>
  );
}

export const LaneNode = memo(function LaneNode({ data }: NodeProps<LaneNodeT>) {
  const actions = useContext(ActionsContext);
  const { lane, selected } = data;
  return (
    <div className={"mm-lane" + (selected ? " mm-lane-selected" : "") + (lane.collapsed ? " mm-lane-collapsed" : "")} data-testid={`lane-${lane.name}`}>
      <div className="mm-lane-head" onClick={() => actions.selectLine(lane.name)} title="click: new components go at the end of this line">
        <div className="mm-lane-name">{lane.name}</div>
        <span className="mm-lane-count">
          {lane.count} step{lane.count === 1 ? "" : "s"}
        </span>
        <button
          className="mm-collapse nodrag"
          data-testid={`collapse-${lane.name}`}
          title={lane.collapsed ? "expand this line" : "collapse this line to one box"}
          onClick={(e) => (e.stopPropagation(), actions.toggleCollapse(lane.name))}
        >
          {lane.collapsed ? "▸ expand" : "▾ collapse"}
        </button>
      </div>
      {lane.jumpsToEnd && <div className="mm-lane-end" style={{ left: lane.end.x, top: lane.end.y }} title="the end of the line" />}
      <Handle type="target" position={Position.Top} id="__end" className="mm-jh mm-end" isConnectable={false} style={{ left: lane.end.x, top: lane.end.y + 2 }} />
    </div>
  );
});

export const CollapsedNode = memo(function CollapsedNode({ data }: NodeProps<CollapsedNodeT>) {
  const actions = useContext(ActionsContext);
  const { line, ports, count, run } = data;
  const top = (i: number) => SIZE.header + i * SIZE.row + SIZE.row / 2;
  return (
    <div className={boxClass(run, false, false) + " mm-collapsed"} data-testid={`collapsed-${line}`} onDoubleClick={() => actions.toggleCollapse(line)} title="double-click to expand">
      <div className="mm-head">
        <span className="mm-title">
          {line} ({count})
        </span>
      </div>
      {ports.inlets.map((p, i) => (
        <div key={"i" + p.id} className="mm-port mm-in" style={{ top: top(i) - SIZE.row / 2 }} title={`${p.id}: ${p.type}`}>
          <span className="mm-port-label">{p.id}</span>
        </div>
      ))}
      {ports.outlets.map((p, i) => (
        <div key={"o" + p.id} className="mm-port mm-out nodrag" style={{ top: top(i) - SIZE.row / 2 }} title={`${p.id}: ${p.type}`} onClick={(e) => (e.stopPropagation(), actions.inspect(p.instance, p.port))}>
          <span className="mm-port-label">{p.id}</span>
        </div>
      ))}
      {ports.inlets.map((p, i) => (
        <Handle key={"hi" + p.id} type="target" position={Position.Left} id={p.id} className="mm-handle" isConnectable={false} style={{ top: top(i), background: portColour(p.type) }} />
      ))}
      {ports.outlets.map((p, i) => (
        <Handle key={"ho" + p.id} type="source" position={Position.Right} id={p.id} className="mm-handle" isConnectable={false} style={{ top: top(i), background: portColour(p.type) }} />
      ))}
      <div className="mm-foot">{statsText(run)}</div>
    </div>
  );
});

export const nodeTypes = { box: BoxNode, lane: LaneNode, collapsed: CollapsedNode };
