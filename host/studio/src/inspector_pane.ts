// The inspector: an outlet's value as a person reads it (type, size, first entries, min/max).

import type { ValueSummary } from "./protocol";
import { clear, el } from "./dom";

export class InspectorPane {
  constructor(private readonly container: HTMLElement) {
    container.classList.add("inspector");
    this.empty();
  }

  empty(): void {
    clear(this.container);
    this.container.appendChild(el("div", { class: "hint" }, "Click an outlet in the graph to see its current value."));
  }

  waiting(outlet: string): void {
    clear(this.container);
    this.container.appendChild(el("div", { class: "hint" }, `asking for ${outlet}…`));
  }

  show(v: ValueSummary): void {
    clear(this.container);
    const table = this.container.appendChild(el("table", { class: "kv", "data-testid": "outlet-value" }));
    const row = (k: string, val: string) => table.appendChild(el("tr", {}, el("th", {}, k), el("td", {}, val)));
    row("outlet", v.outlet);
    row("type", v.type);
    row("size", String(v.size));
    if (v.min !== undefined) row("min", String(v.min));
    if (v.max !== undefined) row("max", String(v.max));
    if (v.changed !== undefined) row("changed", v.changed ? "yes (since the previous frame)" : "no");
    const first = this.container.appendChild(el("div", { class: "first-entries" }));
    first.appendChild(el("div", { class: "sub" }, v.size > v.first.length ? `first ${v.first.length} of ${v.size}` : "entries"));
    first.appendChild(el("pre", {}, v.first.join("\n") || "(empty)"));
  }
}
