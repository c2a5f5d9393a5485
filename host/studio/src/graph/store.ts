// What the shell gives the pane (model, structure, run state, reveal requests), as a small
// external store the React tree subscribes to.
import type { Structure } from "../protocol";
import type { ModelDoc, RunView } from "../graph_api";

export interface PaneState {
  doc: ModelDoc | null;
  structure: Structure | null;
  run: RunView | null;
  reveal: { instance: string; seq: number } | null;
}

export class PaneStore {
  private state: PaneState = { doc: null, structure: null, run: null, reveal: null };
  private listeners = new Set<() => void>();
  private seq = 0;
  readonly subscribe = (fn: () => void): (() => void) => {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  };
  readonly get = (): PaneState => this.state;
  update(patch: Partial<PaneState>): void {
    this.state = { ...this.state, ...patch };
    for (const fn of this.listeners) fn();
  }
  reveal(instance: string): void {
    this.update({ reveal: { instance, seq: ++this.seq } });
  }
}
