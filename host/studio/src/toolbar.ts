// The toolbar: run/pause, the three steps, restart, save; the run's status, frame and what runs
// next. Keyboard shortcuts avoid the ones the browser keeps for itself.

import type { Granularity, StateMessage } from "./protocol";
import { el } from "./dom";

export interface ToolbarActions {
  runPause(): void;
  step(g: Granularity): void;
  restart(): void;
  save(): void;
}

interface Shortcut {
  label: string;
  test(e: KeyboardEvent): boolean;
  run(a: ToolbarActions): void;
}

export const SHORTCUTS: Shortcut[] = [
  { label: "F5 or Ctrl+Enter", test: (e) => (e.key === "F5" && !e.ctrlKey) || (e.key === "Enter" && (e.ctrlKey || e.metaKey) && !e.shiftKey), run: (a) => a.runPause() },
  { label: "F6", test: (e) => e.key === "F6", run: (a) => a.step("frame") },
  { label: "F11", test: (e) => e.key === "F11", run: (a) => a.step("line") },
  { label: "F10", test: (e) => e.key === "F10", run: (a) => a.step("component") },
  { label: "Ctrl+Shift+R", test: (e) => (e.ctrlKey || e.metaKey) && e.shiftKey && e.key.toLowerCase() === "r", run: (a) => a.restart() },
  { label: "Ctrl+S", test: (e) => (e.ctrlKey || e.metaKey) && !e.shiftKey && e.key.toLowerCase() === "s", run: (a) => a.save() },
];

export class Toolbar {
  readonly root: HTMLElement;
  private readonly runButton: HTMLButtonElement;
  private readonly saveButton: HTMLButtonElement;
  private readonly stepButtons: HTMLButtonElement[] = [];
  private readonly restartButton: HTMLButtonElement;
  private readonly statusEl: HTMLElement;
  private readonly frameEl: HTMLElement;
  private readonly nextEl: HTMLElement;
  private readonly connEl: HTMLElement;
  private readonly fileEl: HTMLElement;
  private running = false;
  private runBlockedReason = "";

  constructor(parent: HTMLElement, private readonly actions: ToolbarActions) {
    this.root = parent.appendChild(el("div", { class: "toolbar", role: "toolbar" }));
    this.root.appendChild(el("span", { class: "brand" }, "MorphoMap Studio"));
    const button = (text: string, title: string, testid: string, onClick: () => void) => {
      const b = this.root.appendChild(el("button", { title, "data-testid": testid }, text)) as HTMLButtonElement;
      b.onclick = onClick;
      return b;
    };
    this.runButton = button("▶ Run", "run until the end, a breakpoint or an error (F5 or Ctrl+Enter)", "run", () => actions.runPause());
    this.stepButtons.push(button("⇥ Frame", "step one frame (F6)", "step-frame", () => actions.step("frame")));
    this.stepButtons.push(button("↧ Line", "step to the end of the current line (F11)", "step-line", () => actions.step("line")));
    this.stepButtons.push(button("↓ Component", "step one component (F10)", "step-component", () => actions.step("component")));
    this.restartButton = button("⟲ Restart", "back to before frame 0 (Ctrl+Shift+R)", "restart", () => actions.restart());
    this.saveButton = button("Save", "write the model file; the previous version is kept as FILE.bak (Ctrl+S)", "save", () => actions.save());
    this.fileEl = this.root.appendChild(el("span", { class: "file", "data-testid": "file" }));
    this.root.appendChild(el("span", { class: "spacer" }));
    this.statusEl = this.root.appendChild(el("span", { class: "status", "data-testid": "status" }, "connecting"));
    this.frameEl = this.root.appendChild(el("span", { class: "frame", "data-testid": "frame" }, ""));
    this.nextEl = this.root.appendChild(el("span", { class: "next", "data-testid": "next" }, ""));
    this.connEl = this.root.appendChild(el("span", { class: "conn", title: "connection to the server" }, "●"));

    window.addEventListener("keydown", (e) => {
      for (const s of SHORTCUTS) {
        if (s.test(e)) {
          e.preventDefault();
          e.stopPropagation();
          s.run(this.actions);
          return;
        }
      }
    }, { capture: true });
  }

  setFile(name: string, dirty: boolean): void {
    this.fileEl.textContent = `${name || "(new model)"}${dirty ? " ●" : ""}`;
    this.fileEl.title = dirty ? "unsaved changes" : "saved";
    this.saveButton.classList.toggle("dirty", dirty);
  }

  setConnection(open: boolean, detail: string): void {
    this.connEl.classList.toggle("open", open);
    this.connEl.title = open ? "connected" : `not connected ${detail}`;
    if (!open) this.statusEl.textContent = "disconnected";
  }

  /** Run needs a valid model: otherwise the button is disabled and says why. */
  setRunBlocked(reason: string): void {
    this.runBlockedReason = reason;
    this.refreshButtons();
  }

  setState(s: StateMessage): void {
    this.running = s.status === "running";
    this.statusEl.textContent = s.reason ? `${s.status} (${s.reason})` : s.status;
    this.statusEl.dataset["status"] = s.status;
    const pos = s.position;
    this.frameEl.textContent = pos.initialised ? `frame ${pos.frame} · ${s.frames_done} done` : `before frame 0 · ${s.frames_done} done`;
    this.nextEl.textContent = pos.done ? "end" : pos.instance ? `next: ${pos.instance} (${pos.line}[${pos.index}])` : "next: frame start";
    this.refreshButtons();
  }

  private refreshButtons(): void {
    const blocked = this.runBlockedReason !== "";
    this.runButton.textContent = this.running ? "⏸ Pause" : "▶ Run";
    this.runButton.disabled = blocked && !this.running;
    this.runButton.title = blocked && !this.running
      ? `cannot run: ${this.runBlockedReason}`
      : this.running ? "pause (F5 or Ctrl+Enter)" : "run until the end, a breakpoint or an error (F5 or Ctrl+Enter)";
    for (const b of this.stepButtons) {
      b.disabled = blocked;
      b.dataset["blocked"] = blocked ? this.runBlockedReason : "";
    }
    this.restartButton.disabled = blocked;
  }

  get isRunning(): boolean {
    return this.running;
  }
  get blockedReason(): string {
    return this.runBlockedReason;
  }
}
