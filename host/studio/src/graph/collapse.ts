// A collapsed line's outer ports: the inlets of its boxes fed from outside the line and the
// outlets of its boxes read outside it.
import type { GraphModel, PortView } from "./model";

export interface OuterPort extends PortView {
  /** "instance.inlet" or "instance.outlet": the handle id on the collapsed box. */
  id: string;
  instance: string;
  port: string;
}

export interface OuterPorts {
  inlets: OuterPort[];
  outlets: OuterPort[];
}

export function outerPorts(m: GraphModel, line: string): OuterPorts {
  const inside = new Set(m.lines.find((l) => l.name === line)?.steps ?? []);
  const inlets: OuterPort[] = [];
  const outlets = new Map<string, OuterPort>();
  for (const w of m.wires) {
    const srcIn = inside.has(w.source);
    const tgtIn = inside.has(w.target);
    if (tgtIn && !srcIn) {
      const p = m.boxes.get(w.target)!.inlets.find((x) => x.name === w.inlet);
      inlets.push({ name: `${w.target}.${w.inlet}`, type: p?.type ?? w.type, optional: false, doc: p?.doc ?? "", id: `${w.target}.${w.inlet}`, instance: w.target, port: w.inlet });
    }
    if (srcIn && !tgtIn) {
      const id = `${w.source}.${w.outlet}`;
      if (!outlets.has(id)) outlets.set(id, { name: id, type: w.type, optional: false, doc: "", id, instance: w.source, port: w.outlet });
    }
  }
  return { inlets, outlets: [...outlets.values()] };
}
