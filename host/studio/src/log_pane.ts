// The log: each step, frame, log line and run error; an error links to its box in the graph
// and to its place in the editor. DOM updates are batched per animation frame (while a run goes
// on, every RUN_REFRESH_MS: run_pacer.ts); the oldest lines go beyond a cap.

import { el } from "./dom";

export interface LogLinks {
  revealBox(instance: string): void;
  revealPointer(pointer: string): void;
}

export type LogLevel = "info" | "warning" | "error" | "step" | "frame";

export interface LogEntry {
  level: LogLevel;
  text: string;
  frame?: number | undefined;
  line?: string | undefined;
  instance?: string | undefined;
  pointer?: string | undefined;
}

const MAX_LINES = 3000;

export class LogPane {
  private readonly list: HTMLElement;
  private queue: LogEntry[] = [];
  private scheduled = false;
  private readonly showFrames: HTMLInputElement;
  private paceMs = 0;
  errors = 0;

  constructor(container: HTMLElement, private readonly links: LogLinks) {
    container.classList.add("log");
    const bar = container.appendChild(el("div", { class: "pane-bar" }, el("span", { class: "pane-title" }, "Log")));
    const l = bar.appendChild(el("label", { class: "check", title: "a line per frame computed" }));
    this.showFrames = l.appendChild(el("input", { type: "checkbox" })) as HTMLInputElement;
    this.showFrames.checked = true;
    l.append("frames");
    const clearButton = bar.appendChild(el("button", { title: "clear the log" }, "clear"));
    clearButton.onclick = () => {
      this.list.textContent = "";
    };
    this.list = container.appendChild(el("div", { class: "log-list", "data-testid": "log" }));
  }

  add(entry: LogEntry): void {
    if (entry.level === "error") this.errors++;
    if (entry.level === "frame" && !this.showFrames.checked) return;
    this.queue.push(entry);
    if (!this.scheduled) {
      this.scheduled = true;
      if (this.paceMs > 0) window.setTimeout(() => this.flush(), this.paceMs);
      else requestAnimationFrame(() => this.flush());
    }
  }

  /** While a run goes on, lines are added every `ms` rather than at every animation frame. */
  pace(ms: number): void {
    this.paceMs = ms;
  }

  private flush(): void {
    this.scheduled = false;
    const atBottom = this.list.scrollTop + this.list.clientHeight >= this.list.scrollHeight - 4;
    const entries = this.queue.splice(0).slice(-MAX_LINES);
    const frag = document.createDocumentFragment();
    for (const e of entries) frag.appendChild(this.render(e));
    this.list.appendChild(frag);
    while (this.list.childElementCount > MAX_LINES) this.list.firstElementChild!.remove();
    if (atBottom) this.list.scrollTop = this.list.scrollHeight;
  }

  private render(e: LogEntry): HTMLElement {
    const row = el("div", { class: `log-row log-${e.level}` });
    const where: string[] = [];
    if (e.frame !== undefined && !e.text.startsWith(`frame ${e.frame}`)) where.push(`frame ${e.frame}`);
    if (e.line) where.push(e.line);
    if (where.length) row.appendChild(el("span", { class: "log-where" }, where.join(" · ")));
    row.appendChild(el("span", { class: "log-text" }, e.text));
    if (e.instance) {
      const instance = e.instance;
      const a = row.appendChild(el("a", { href: "#", class: "log-link", title: "show the box in the graph", "data-testid": "log-box-link" }, `▣ ${instance}`));
      a.onclick = (ev) => {
        ev.preventDefault();
        this.links.revealBox(instance);
      };
    }
    if (e.pointer !== undefined) {
      const pointer = e.pointer;
      const a = row.appendChild(el("a", { href: "#", class: "log-link", title: "show it in the editor", "data-testid": "log-source-link" }, `✎ ${pointer || "/"}`));
      a.onclick = (ev) => {
        ev.preventDefault();
        this.links.revealPointer(pointer);
      };
    }
    return row;
  }
}
