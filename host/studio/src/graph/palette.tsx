// The palette: component types grouped by family, searchable (name, family, doc, port types),
// docs shown for the one under the pointer. Click "add" (or Enter on the search) to add at the
// end of the selected line; drag an entry onto a lane to add it there.
import { memo, useMemo, useState } from "react";
import type { ComponentSpec } from "../protocol";
import { familyColour, familyLabel, portColour } from "./specs";

export const PALETTE_MIME = "application/x-morphomap-component";

interface Props {
  specs: readonly ComponentSpec[];
  targetLine: string;
  onAdd: (type: string) => void;
}

function matches(s: ComponentSpec, q: string): boolean {
  if (q === "") return true;
  const hay = `${s.name} ${s.family} ${s.doc} ${s.inlets.map((p) => p.type + " " + p.name).join(" ")} ${s.outlets.map((p) => p.type + " " + p.name).join(" ")}`.toLowerCase();
  return q
    .toLowerCase()
    .split(/\s+/)
    .filter((w) => w.length > 0)
    .every((w) => hay.includes(w));
}

export const Palette = memo(function Palette({ specs, targetLine, onAdd }: Props) {
  const [query, setQuery] = useState("");
  const [shown, setShown] = useState<string | null>(null);
  const groups = useMemo(() => {
    const g = new Map<string, ComponentSpec[]>();
    for (const s of specs) {
      if (s.family === "control_flow" || s.name.startsWith("flow.")) continue; // blocks are written in the lines
      if (!matches(s, query.trim())) continue;
      const list = g.get(s.family) ?? [];
      list.push(s);
      g.set(s.family, list);
    }
    return [...g.entries()].sort((a, b) => a[0].localeCompare(b[0]));
  }, [specs, query]);
  const first = groups[0]?.[1][0];
  const doc = specs.find((s) => s.name === shown);
  return (
    <div className="mm-palette" data-testid="palette">
      <input
        className="mm-palette-search"
        data-testid="palette-search"
        placeholder="Search components…"
        value={query}
        onChange={(e) => setQuery(e.target.value)}
        onKeyDown={(e) => {
          e.stopPropagation();
          if (e.key === "Enter" && first) onAdd(first.name);
        }}
      />
      <div className="mm-palette-target">
        adds to <b>{targetLine}</b>
      </div>
      <div className="mm-palette-list">
        {groups.map(([family, list]) => (
          <div key={family} className="mm-palette-group">
            <div className="mm-palette-family" style={{ borderLeftColor: familyColour(family) }}>
              {familyLabel(family)}
            </div>
            {list.map((s) => (
              <div
                key={s.name}
                className={"mm-palette-item" + (shown === s.name ? " mm-shown" : "")}
                data-testid={`palette-item-${s.name}`}
                draggable
                onDragStart={(e) => {
                  e.dataTransfer.setData(PALETTE_MIME, s.name);
                  e.dataTransfer.setData("text/plain", s.name);
                  e.dataTransfer.effectAllowed = "copy";
                }}
                onMouseEnter={() => setShown(s.name)}
                onDoubleClick={() => onAdd(s.name)}
                title={s.doc}
              >
                <span className="mm-palette-name">{s.name}</span>
                <button className="mm-palette-add" data-testid={`palette-add-${s.name}`} title={`add to ${targetLine}`} onClick={() => onAdd(s.name)}>
                  +
                </button>
              </div>
            ))}
          </div>
        ))}
        {groups.length === 0 && <div className="mm-palette-none">no component matches</div>}
      </div>
      {doc && (
        <div className="mm-palette-doc" data-testid="palette-doc">
          <div className="mm-palette-doc-name">{doc.name}</div>
          <div>{doc.doc}</div>
          {doc.inlets.length + doc.outlets.length > 0 && (
            <div className="mm-palette-ports">
              {doc.inlets.map((p) => (
                <div key={"i" + p.name}>
                  <span className="mm-dot" style={{ background: portColour(p.type) }} /> in <b>{p.name}</b>: {p.type}
                  {p.optional ? " (optional)" : ""}
                </div>
              ))}
              {doc.outlets.map((p) => (
                <div key={"o" + p.name}>
                  <span className="mm-dot" style={{ background: portColour(p.type) }} /> out <b>{p.name}</b>: {p.type}
                </div>
              ))}
            </div>
          )}
        </div>
      )}
    </div>
  );
});
