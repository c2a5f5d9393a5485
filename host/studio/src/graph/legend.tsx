// The legend: the port types in the model with their colours, always; the families, the state
// badges and the keys when unfolded.
import { memo, useState } from "react";
import type { GraphModel } from "./model";
import { familyColour, familyLabel, portColour } from "./specs";

export const Legend = memo(function Legend({ model }: { model: GraphModel }) {
  const [open, setOpen] = useState(false);
  const types = new Set<string>();
  const families = new Set<string>();
  for (const b of model.boxes.values()) {
    families.add(b.family);
    for (const p of b.inlets) types.add(p.type);
    for (const p of b.outlets) types.add(p.type);
  }
  return (
    <div className={"mm-legend" + (open ? " mm-open" : "")} data-testid="graph-legend">
      <div className="mm-legend-ports">
        {[...types].sort().map((t) => (
          <span key={t} className="mm-legend-row">
            <span className="mm-dot" style={{ background: portColour(t) }} />
            {t}
          </span>
        ))}
        <button className="mm-legend-more" onClick={() => setOpen((o) => !o)} title={open ? "less" : "families, state badges and keys"}>
          {open ? "▴" : "▾"}
        </button>
      </div>
      {open && (
        <>
          <div className="mm-legend-title">families</div>
          {[...families].sort().map((f) => (
            <span key={f} className="mm-legend-row">
              <span className="mm-bar" style={{ background: familyColour(f) }} />
              {familyLabel(f)}
            </span>
          ))}
          <div className="mm-legend-title">state</div>
          <span className="mm-legend-row">
            <span className="mm-badge mm-r">reads</span> <span className="mm-badge mm-w">writes</span>
          </span>
          <div className="mm-legend-title">keys</div>
          <div className="mm-legend-keys">
            drag a port: connect · Del: delete · Ctrl+C / Ctrl+X / Ctrl+V: copy, cut, paste · Ctrl+A: all · Alt+↑ / Alt+↓: move in the line · double-click a title: rename · right-click: more · click an outlet: its value · ● breakpoint (shift-click: remove) · ⊘ bypass
          </div>
        </>
      )}
    </div>
  );
});
