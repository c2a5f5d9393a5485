// The studio protocol's messages as TypeScript types: the typed mirror of
// ../protocol.schema.json (the one description; the browser test validates every frame against
// it). Geometry frames are binary, decoded by geometry_frame.ts.

export type Granularity = "frame" | "line" | "component";

export interface Problem {
  pointer: string;
  message: string;
}

export interface Condition {
  outlet: string; // instance.outlet
  measure: "size" | "value" | "min" | "max";
  op: ">" | ">=" | "<" | "<=" | "==" | "!=";
  value: number;
}

export interface Position {
  initialised: boolean;
  done: boolean;
  frame: number;
  line: string;
  index: number;
  instance: string;
}

export interface StepStats {
  runs_frame: number;
  ms_frame: number;
  runs_total: number;
  ms_total: number;
}
export type ComponentStats = Record<string, StepStats>;

export interface ValueSummary {
  outlet: string;
  type: string;
  size: number;
  first: string[];
  min?: number;
  max?: number;
  changed?: boolean;
}

export interface ParamSpec {
  name: string;
  type: "bool" | "int" | "real" | "string" | "vec3" | "enum" | "ints" | "reals" | "strings" | "pairs";
  default: unknown;
  values?: string[]; // enum: the names it may take
  min?: number | null;
  max?: number | null;
  doc: string;
}

export interface PortSpec {
  name: string;
  type: string;
  doc: string;
  optional?: boolean;
}

export interface ComponentSpec {
  name: string; // pack.Component
  family: string;
  doc: string;
  params: ParamSpec[];
  inlets: PortSpec[];
  outlets: PortSpec[];
  state: { reads: string; writes: string };
}

export interface StructureInstance {
  name: string;
  type: string;
  family: string;
  synthetic: boolean;
  inputs: Record<string, string>; // inlet -> instance.outlet
}

export interface Structure {
  instances: StructureInstance[];
  lines: Record<string, string[]>;
  line_order: string[];
  jumps: { line: string; from: number; to: number }[];
}

export interface Breakpoint {
  instance: string;
  enabled: boolean;
  condition?: Condition | null;
}

// ---- client -> server ----
export type ClientMessage =
  | { type: "edit"; id?: number; text: string }
  | { type: "run"; id?: number }
  | { type: "pause"; id?: number }
  | { type: "step"; id?: number; granularity: Granularity; count?: number }
  | { type: "restart"; id?: number; run?: boolean }
  | { type: "set_param"; id?: number; instance: string; param: string; value: unknown }
  | { type: "save"; id?: number; text: string; path?: string; base_revision?: number; force?: boolean }
  | { type: "reload"; id?: number }
  | { type: "breakpoint"; id?: number; instance: string; enabled: boolean; remove?: boolean; condition?: Condition | null }
  | { type: "bypass"; id?: number; instance: string; enabled: boolean }
  | { type: "inspect"; id?: number; instance: string; outlet: string }
  | { type: "watch"; id?: number; outlets: string[] }
  | { type: "ping"; id?: number }
  | { type: "component_new"; id?: number; pack: string; name: string; family: string }
  | { type: "component_open"; id?: number; pack: string; name: string }
  | { type: "component_check"; id?: number; pack: string; name: string; spec: string }
  | { type: "component_build"; id?: number; pack: string; name?: string; spec?: string; snippet?: string }
  | { type: "library_list"; id?: number; text?: string; drafts?: boolean }
  | { type: "library_show"; id?: number; name: string; version?: number }
  | { type: "library_insert"; id?: number; name: string; version?: number; line: string; prefix?: string }
  | { type: "library_publish"; id?: number; line: string; name: string; doc?: string }
  | { type: "library_write_out"; id?: number; line: string };

// ---- the library ----
/** What every entry row carries (as `morphomap library list --json` prints it). */
export interface LibraryEntryFields {
  name: string;
  version: number;
  kind: "line" | "model";
  doc: string;
  author: string;
  created: string;
  packs: Record<string, string>;
  hash: string;
  source: { model: string; line: string };
  draft?: boolean;
}
export interface LibraryEntryRow extends LibraryEntryFields {
  types: string;
  draft: boolean;
  ports: { in: string[]; out: string[] };
}
/** A line entry's port read from outside ("grid.cells") and who reads it. */
export interface LibraryInPort {
  name: string;
  type: string;
  to: ({ component: string; inlet: string } | { step: string })[];
}
export interface LibraryLineContent {
  steps: unknown[];
  components: Record<string, { type?: string; params?: Record<string, unknown>; inputs?: Record<string, string> }>;
  ports: { in: LibraryInPort[]; out: { name: string; type?: string }[] };
}
export interface LibraryEntry extends LibraryEntryFields {
  content: Record<string, unknown>;
}
export interface LibraryEntriesMessage {
  type: "library_entries";
  id?: number;
  library: string;
  entries: LibraryEntryRow[];
}
export interface LibraryEntryMessage {
  type: "library_entry";
  id?: number;
  entry: LibraryEntry;
}
export interface LibrarySavedMessage {
  type: "library_saved";
  entries: { name: string; version: number; hash: string; draft: boolean }[];
}

// ---- the component editor ----
/** A problem of a pack build or a spec; file relative to the pack's folder. */
export interface BuildDiagnostic {
  file: string;
  line: number;
  column: number;
  severity: "error" | "warning" | "note";
  message: string;
}
/** A name the snippet's execute can use. */
export interface ScopeName {
  name: string;
  cpp_type: string;
  kind: "param" | "inlet" | "outlet" | "state" | "sdk";
  doc: string;
}
export interface WorkshopComponent {
  pack: string;
  name: string;
  spec_file: string;
  snippet_file: string;
  loaded: boolean;
}
export interface Workshop {
  packs_dir: string;
  building: boolean;
  components: WorkshopComponent[];
}
export interface ComponentSourceMessage {
  type: "component_source";
  id?: number;
  pack: string;
  name: string;
  spec_file: string;
  snippet_file: string;
  spec_format: "xml" | "json";
  spec: string;
  snippet: string;
  scope: ScopeName[];
  problems: BuildDiagnostic[];
}
export interface ComponentScopeMessage {
  type: "component_scope";
  id?: number;
  pack: string;
  name: string;
  scope: ScopeName[];
  problems: BuildDiagnostic[];
}
export interface BuildResultMessage {
  type: "build_result";
  pack: string;
  ok: boolean;
  seconds: number;
  diagnostics: BuildDiagnostic[];
  failure?: string;
  output?: string;
}
export interface ComponentsMessage {
  type: "components";
  components: ComponentSpec[];
  workshop: Workshop;
}

// ---- server -> client ----
export interface HelloMessage {
  type: "hello";
  protocol: 1;
  version: string;
  model_file: string;
  output_dir: string;
  components: ComponentSpec[];
  pack_problems?: string[];
  workshop?: Workshop;
  library?: string;
  draft_prefix?: string;
}
export interface ModelMessage {
  type: "model";
  id?: number;
  revision: number;
  disk_revision?: number;
  text?: string;
  valid: boolean;
  problems: Problem[];
  structure?: Structure;
  frames?: { first: number; last: number };
}
export type RunStatus = "idle" | "running" | "paused" | "done" | "failed" | "invalid";
export interface StateMessage {
  type: "state";
  status: RunStatus;
  reason?: string;
  position: Position;
  frames_done: number;
  last_instance?: string;
  stats?: ComponentStats;
  breakpoints?: Breakpoint[];
  bypassed?: string[];
}
export interface FrameDoneMessage {
  type: "frame_done";
  frame: number;
  darts: number;
  cells: number[];
  events: { sews: number; unsews: number; removed_darts: number };
  ms: Record<string, number>;
  stats: ComponentStats;
  watches?: ValueSummary[];
}
export interface LogMessage {
  type: "log";
  level: "info" | "warning" | "error";
  message: string;
  frame?: number;
  line?: string;
  instance?: string;
  pointer?: string;
}
export interface RunErrorMessage {
  type: "run_error";
  frame: number;
  line: string;
  instance: string;
  message: string;
  pointer: string;
}
export type ServerMessage =
  | HelloMessage
  | ModelMessage
  | { type: "reply"; id: number }
  | { type: "error"; id?: number; message: string; pointer?: string }
  | StateMessage
  | FrameDoneMessage
  | LogMessage
  | RunErrorMessage
  | { type: "outlet_value"; id?: number; value: ValueSummary }
  | { type: "file_changed"; text: string; disk_revision: number }
  | { type: "saved"; id?: number; file: string; backup?: string; disk_revision: number }
  | ComponentSourceMessage
  | ComponentScopeMessage
  | BuildResultMessage
  | ComponentsMessage
  | LibraryEntriesMessage
  | LibraryEntryMessage
  | LibrarySavedMessage;
