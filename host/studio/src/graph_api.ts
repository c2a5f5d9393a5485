// The contract between the app shell (main.ts) and the process-line graph pane (graph/).
// The graph never talks to the server: it reads the model and the run state it is given and
// reports edits as new model documents; the shell turns them into one undoable editor change.

import type { ComponentSpec, ComponentStats, Structure, ValueSummary, Breakpoint, Position, Condition } from "./protocol";

/** The model file as parsed JSON (the shell keeps the text; the graph edits a copy). */
export type ModelDoc = {
  components?: Record<string, { type: string; params?: Record<string, unknown>; inputs?: Record<string, string>; [k: string]: unknown }>;
  lines?: Record<string, unknown[]>;
  [k: string]: unknown;
};

export interface GraphHost {
  /** An edit made in the graph: the whole new document and a label for the undo history. */
  applyEdit(next: ModelDoc, label: string): void;
  /** A box was selected (or null): the shell shows its parameter panel and editor position. */
  select(instance: string | null): void;
  /** The user clicked an outlet: the shell asks the server for its value and shows it. */
  inspectOutlet(instance: string, outlet: string): void;
  /** Breakpoint and bypass toggles on a box; a condition: pause only when it holds. */
  setBreakpoint(instance: string, enabled: boolean, remove?: boolean, condition?: Condition | null): void;
  setBypass(instance: string, enabled: boolean): void;
  /** Ctrl+Z / Ctrl+Shift+Z pressed in the graph: the editor's one history (text and graph). */
  undo(): void;
  redo(): void;
  /** Outlets wired to something, so the shell can watch their values for the wires. */
  watchOutlets(outlets: string[]): void;
}

export interface RunView {
  position: Position | null;
  lastInstance: string | null;
  stats: ComponentStats;
  watches: ValueSummary[];
  breakpoints: Breakpoint[];
  bypassed: string[];
  errorInstance: string | null;
}

export interface GraphPane {
  /** A new valid model: the parsed document and the server's structure (lines in order, jumps). */
  setModel(doc: ModelDoc, structure: Structure | null): void;
  /** The run's state after a step, a frame or a command. */
  setRun(run: RunView): void;
  /** The component types changed (a pack built in the component editor was loaded). */
  setSpecs(specs: ComponentSpec[]): void;
  /** Select and bring into view (from the log or the editor). */
  reveal(instance: string): void;
  destroy(): void;
}

export type CreateGraphPane = (container: HTMLElement, specs: ComponentSpec[], host: GraphHost) => GraphPane;
