// Component specs by type, port and family colours, and the state variables a spec names.
import type { ComponentSpec, PortSpec } from "../protocol";

export type SpecIndex = ReadonlyMap<string, ComponentSpec>;

export function indexSpecs(specs: readonly ComponentSpec[]): SpecIndex {
  const m = new Map<string, ComponentSpec>();
  for (const s of specs) m.set(s.name, s);
  return m;
}

/** "motion clusters frame" (or "motion, clusters") -> ["motion", "clusters", "frame"]. */
export function stateList(s: string | readonly string[] | undefined): string[] {
  if (!s) return [];
  if (Array.isArray(s)) return s.slice();
  return (s as string).split(/[\s,|]+/).filter((x) => x.length > 0);
}

const PORT_COLOURS: Record<string, string> = {
  point_pairs: "#e07a2f",
  cells: "#2f8de0",
  darts: "#8a5cd6",
  real: "#3aa860",
  reals: "#2e8a4e",
  int: "#c9a227",
  ints: "#a8871c",
  bool: "#d6456b",
  string: "#7d8791",
  vec3: "#1fb5b0",
};

function hashHue(s: string): number {
  let h = 0;
  for (let i = 0; i < s.length; i++) h = (h * 31 + s.charCodeAt(i)) >>> 0;
  return h % 360;
}

const portColourCache = new Map<string, string>();
export function portColour(type: string): string {
  let c = PORT_COLOURS[type] ?? portColourCache.get(type);
  if (c === undefined) {
    c = `hsl(${hashHue(type)}, 55%, 50%)`;
    portColourCache.set(type, c);
  }
  return c;
}

const FAMILY_COLOURS: Record<string, string> = {
  io: "#6c7a89",
  sensor: "#e0a21f",
  cell_selector: "#2f8de0",
  topological_modifier: "#d64545",
  local_clusterer: "#3aa860",
  global_clusterer: "#2e7d4f",
  animator: "#8a5cd6",
  control_flow: "#555555",
};

export function familyColour(family: string): string {
  return FAMILY_COLOURS[family] ?? `hsl(${hashHue(family)}, 45%, 48%)`;
}

export function familyLabel(family: string): string {
  return family.replace(/_/g, " ");
}

/** The short name a new instance of a type is named after: "core.PairDistance" -> "pairdistance". */
export function baseName(type: string): string {
  const short = type.includes(".") ? type.slice(type.lastIndexOf(".") + 1) : type;
  const b = short.toLowerCase().replace(/[^a-z0-9_]/g, "");
  return b.length > 0 ? b : "component";
}

export function findPort(ports: readonly PortSpec[], name: string): PortSpec | undefined {
  for (const p of ports) if (p.name === name) return p;
  return undefined;
}
