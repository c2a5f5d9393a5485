// A line entry drawn as a small graph (SVG): its components as boxes in step order, the wires
// between them, the outlets it reads from outside as pills on the left and the outlets the rest of
// its model read as pills below. Only what the entry's content says: no specs needed, so an entry
// whose pack is not loaded previews too.

import type { LibraryLineContent } from "./protocol";

const SVG = "http://www.w3.org/2000/svg";
const BOX_X = 112;
const BOX_W = 150;
const BOX_H = 34;
const GAP = 20;
const PILL_W = 96;
const PILL_H = 18;
const TOP = 8;

/** The keys of a control-flow block whose value is an array of steps (as the model format has them). */
const BODY_KEYS = ["then", "else", "test", "do"] as const;

/** The components a line's steps run, in order, blocks' bodies included. */
export function stepMembers(steps: unknown): string[] {
  const out: string[] = [];
  const walk = (s: unknown): void => {
    if (typeof s === "string") {
      if (!out.includes(s)) out.push(s);
    } else if (Array.isArray(s)) {
      for (const x of s) walk(x);
    } else if (s && typeof s === "object") {
      const block = s as Record<string, unknown>;
      for (const k of BODY_KEYS) if (k in block) walk(block[k]);
    }
  };
  walk(steps);
  return out;
}

function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number>, text?: string): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

function shorten(text: string, max: number): string {
  return text.length <= max ? text : `${text.slice(0, max - 1)}…`;
}

interface Wire {
  from: string;
  to: string;
  label: string;
}

/** The SVG of `content`'s graph; `data-testid`s: preview-box-NAME, preview-in-PORT, preview-out-PORT, preview-wire-FROM-TO. */
export function drawLinePreview(content: LibraryLineContent): SVGSVGElement {
  const members = stepMembers(content.steps).filter((n) => content.components[n] !== undefined);
  const row = new Map(members.map((n, i) => [n, i] as const));
  const yOf = (n: string) => TOP + (row.get(n) ?? 0) * (BOX_H + GAP);
  const wires: Wire[] = [];
  for (const n of members)
    for (const [inlet, source] of Object.entries(content.components[n]?.inputs ?? {})) {
      const from = source.split(".")[0] ?? "";
      if (row.has(from)) wires.push({ from, to: n, label: `${source} → ${n}.${inlet}` });
    }
  const inPorts = content.ports?.in ?? [];
  const outPorts = content.ports?.out ?? [];
  const boxX = inPorts.length ? BOX_X : 8; // the left column holds the pills read from outside
  const boxesBottom = TOP + members.length * (BOX_H + GAP);
  const height = boxesBottom + (outPorts.length ? outPorts.length * (PILL_H + 6) + 4 : 0);
  const width = boxX + BOX_W + 14 + Math.min(wires.length, 6) * 10;
  const root = svg("svg", { width, height, viewBox: `0 0 ${width} ${height}`, class: "library-preview", "data-testid": "library-preview" });
  const defs = root.appendChild(svg("defs", {}));
  const marker = defs.appendChild(svg("marker", { id: "preview-arrow", viewBox: "0 0 8 8", refX: 7, refY: 4, markerWidth: 6, markerHeight: 6, orient: "auto" }));
  marker.appendChild(svg("path", { d: "M0,0 L8,4 L0,8 z", class: "preview-arrowhead" }));

  // wires between boxes: out of the source's right side, into the target's, bulging right
  wires.forEach((w, i) => {
    const y1 = yOf(w.from) + BOX_H * 0.65;
    const y2 = yOf(w.to) + BOX_H * 0.35;
    const x = boxX + BOX_W;
    const bulge = x + 12 + (i % 6) * 10;
    const path = root.appendChild(svg("path", { d: `M${x},${y1} C${bulge},${y1} ${bulge},${y2} ${x + 1},${y2}`, class: "preview-wire", "marker-end": "url(#preview-arrow)", "data-testid": `preview-wire-${w.from}-${w.to}` }));
    path.appendChild(svg("title", {}, w.label));
  });

  members.forEach((n) => {
    const y = yOf(n);
    const g = root.appendChild(svg("g", { class: "preview-box", "data-testid": `preview-box-${n}` }));
    g.appendChild(svg("rect", { x: boxX, y, width: BOX_W, height: BOX_H, rx: 4 }));
    g.appendChild(svg("text", { x: boxX + 6, y: y + 14, class: "preview-name" }, shorten(n, 22)));
    g.appendChild(svg("text", { x: boxX + 6, y: y + 28, class: "preview-type" }, shorten(content.components[n]?.type ?? "?", 26)));
    g.appendChild(svg("title", {}, `${n}: ${content.components[n]?.type ?? "?"}`));
  });

  // the outlets it needs from outside: a pill at its first reader's height, an arrow into it
  let nextFree = TOP;
  for (const p of inPorts) {
    const readers = p.to.flatMap((t) => ("component" in t ? [t.component] : [])).filter((c) => row.has(c));
    const target = readers[0];
    const y = Math.max(nextFree, target !== undefined ? yOf(target) + (BOX_H - PILL_H) / 2 : nextFree);
    nextFree = y + PILL_H + 4;
    const g = root.appendChild(svg("g", { class: "preview-port preview-in", "data-testid": `preview-in-${p.name}` }));
    g.appendChild(svg("rect", { x: 2, y, width: PILL_W, height: PILL_H, rx: PILL_H / 2 }));
    g.appendChild(svg("text", { x: 10, y: y + 13 }, shorten(p.name, 14)));
    g.appendChild(svg("title", {}, `${p.name} (${p.type || "?"}) from the model`));
    for (const r of readers)
      root.appendChild(svg("path", { d: `M${PILL_W + 2},${y + PILL_H / 2} L${boxX - 1},${yOf(r) + BOX_H / 2}`, class: "preview-wire preview-wire-in", "marker-end": "url(#preview-arrow)" }));
  }

  outPorts.forEach((p, i) => {
    const y = boxesBottom + i * (PILL_H + 6);
    const g = root.appendChild(svg("g", { class: "preview-port preview-out", "data-testid": `preview-out-${p.name}` }));
    g.appendChild(svg("rect", { x: boxX, y, width: BOX_W, height: PILL_H, rx: PILL_H / 2 }));
    g.appendChild(svg("text", { x: boxX + 8, y: y + 13 }, `→ ${shorten(p.name, 20)}`));
    g.appendChild(svg("title", {}, `${p.name} (${p.type ?? "?"}), read by the rest of the model`));
  });
  return root;
}
