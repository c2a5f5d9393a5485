// The legend: the port types in the model with their colours, and the families.
import { memo, useState } from "react";
import type { GraphModel } from "./model";
import { familyColour, familyLabel, portColour } from "./specs";

export const Legend = memo(function Legend({ model }: { model: GraphModel }) {
  const types = new Set<string>();
  const families = new Set<string>();
  for (const b of model.boxes.values()) {
    families.add(b.family);
    for (const p of b.inlets) types.add(p.type);
    for (const p of b.outlets) types.add(p.type);
  }
  const [folded, setFolded] = useState(false);
  return (
    <div className={"mm-legend" + (folded ? " mm-folded" : "")} data-testid="graph-legend">
      <div className="mm-legend-title" onClick={() => setFolded((f) => !f)} title="click to fold or unfold the legend">
        {folded ? "legend ▸" : "ports ▾"}
      </div>
      {[...types].sort().map((t) => (
        <div key={t} className="mm-legend-row">
          <span className="mm-dot" style={{ background: portColour(t) }} />
          {t}
        </div>
      ))}
      <div className="mm-legend-title">families</div>
      {[...families].sort().map((f) => (
        <div key={f} className="mm-legend-row">
          <span className="mm-bar" style={{ background: familyColour(f) }} />
          {familyLabel(f)}
        </div>
      ))}
      <div className="mm-legend-title">state</div>
      <div className="mm-legend-row">
        <span className="mm-badge mm-r">reads</span> <span className="mm-badge mm-w">writes</span>
      </div>
      <div className="mm-legend-title">keys</div>
      <div className="mm-legend-keys">
        drag a port: connect · Del: delete · Ctrl+C / Ctrl+V: copy, paste · Alt+↑ / Alt+↓: move in the line · double-click a title: rename · right-click: more · click an outlet: its value · ● breakpoint (shift-click: remove) · ⊘ bypass
      </div>
    </div>
  );
});
