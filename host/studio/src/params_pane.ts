// Level 1: the selected component's parameters, generated from its spec: a slider and a field
// for a bounded number, a field otherwise, a checkbox for a bool, three fields for a vec3; the
// default shown, the docs as help. A change sends set_param (the server reruns from frame 0).

import type { ComponentSpec, ParamSpec } from "./protocol";
import { clear, el } from "./dom";

export type SetParam = (instance: string, param: string, value: unknown) => void;

export class ParamsPane {
  private instance: string | null = null;

  constructor(private readonly container: HTMLElement, private readonly setParam: SetParam) {
    container.classList.add("params");
    this.show(null, undefined, {});
  }

  get current(): string | null {
    return this.instance;
  }

  show(instance: string | null, spec: ComponentSpec | undefined, values: Record<string, unknown>): void {
    this.instance = instance;
    clear(this.container);
    if (!instance) {
      this.container.appendChild(el("div", { class: "hint" }, "Select a box in the graph (or put the cursor in a component in the editor) to set its parameters."));
      return;
    }
    const head = this.container.appendChild(el("div", { class: "params-head" }));
    head.appendChild(el("span", { class: "params-instance" }, instance));
    head.appendChild(el("span", { class: "params-type" }, spec ? spec.name : "unknown type"));
    if (!spec) return;
    if (spec.doc) this.container.appendChild(el("div", { class: "params-doc" }, spec.doc));
    if (spec.params.length === 0) {
      this.container.appendChild(el("div", { class: "hint" }, "This component has no parameters."));
      return;
    }
    const form = this.container.appendChild(el("div", { class: "params-form", "data-testid": "params" }));
    for (const p of spec.params) form.appendChild(this.row(instance, p, values[p.name]));
  }

  private row(instance: string, p: ParamSpec, value: unknown): HTMLElement {
    const set = (v: unknown) => this.setParam(instance, p.name, v);
    const current = value === undefined ? p.default : value;
    const row = el("div", { class: "param-row", title: p.doc });
    const label = row.appendChild(el("label", { class: "param-name" }, p.name));
    const control = row.appendChild(el("div", { class: "param-control" }));
    const isSet = value !== undefined;
    switch (p.type) {
      case "bool": {
        const box = control.appendChild(el("input", { type: "checkbox", "data-testid": `param-${p.name}` })) as HTMLInputElement;
        box.checked = Boolean(current);
        box.onchange = () => set(box.checked);
        break;
      }
      case "int":
      case "real": {
        const step = p.type === "int" ? "1" : "any";
        const num = el("input", { type: "number", step, "data-testid": `param-${p.name}` }) as HTMLInputElement;
        num.value = typeof current === "number" ? String(current) : "";
        const parse = (s: string): number | null => {
          const n = Number(s);
          if (s.trim() === "" || !Number.isFinite(n)) return null;
          return p.type === "int" ? Math.round(n) : n;
        };
        if (typeof p.min === "number" && typeof p.max === "number" && p.max > p.min && p.max - p.min <= 1e6) {
          const slider = el("input", {
            type: "range", min: String(p.min), max: String(p.max),
            step: p.type === "int" ? "1" : String((p.max - p.min) / 200), "data-testid": `param-${p.name}-slider`,
          }) as HTMLInputElement;
          slider.value = typeof current === "number" ? String(current) : String(p.min);
          slider.oninput = () => {
            num.value = slider.value;
          };
          slider.onchange = () => {
            const n = parse(slider.value);
            if (n !== null) set(n);
          };
          num.addEventListener("change", () => {
            slider.value = num.value;
          });
          control.appendChild(slider);
        }
        num.addEventListener("change", () => {
          const n = parse(num.value);
          if (n === null) return;
          if (typeof p.min === "number" && n < p.min) num.classList.add("out-of-range");
          else if (typeof p.max === "number" && n > p.max) num.classList.add("out-of-range");
          else num.classList.remove("out-of-range");
          set(n);
        });
        control.appendChild(num);
        break;
      }
      case "vec3": {
        const v = Array.isArray(current) ? current : [0, 0, 0];
        const fields = [0, 1, 2].map((i) => {
          const f = control.appendChild(el("input", { type: "number", step: "any", class: "vec3", "data-testid": `param-${p.name}-${i}` })) as HTMLInputElement;
          f.value = String(v[i] ?? 0);
          return f;
        });
        for (const f of fields) f.onchange = () => set(fields.map((x) => Number(x.value) || 0));
        break;
      }
      case "enum": {
        const select = control.appendChild(el("select", { "data-testid": `param-${p.name}` })) as HTMLSelectElement;
        for (const name of p.values ?? []) select.appendChild(el("option", { value: name }, name));
        select.value = String(current);
        select.onchange = () => set(select.value);
        break;
      }
      case "ints":
      case "reals":
      case "strings":
      case "pairs": {
        // a list, written as the model file writes it: [1, 2], ["a"], [[0, 1], [2, 3]]
        const t = control.appendChild(el("input", { type: "text", class: "param-list", "data-testid": `param-${p.name}` })) as HTMLInputElement;
        t.value = JSON.stringify(current ?? []);
        t.onchange = () => {
          try {
            const v: unknown = JSON.parse(t.value);
            t.classList.toggle("out-of-range", !Array.isArray(v));
            if (Array.isArray(v)) set(v);
          } catch {
            t.classList.add("out-of-range");
          }
        };
        break;
      }
      default: {
        const t = control.appendChild(el("input", { type: "text", "data-testid": `param-${p.name}` })) as HTMLInputElement;
        t.value = typeof current === "string" ? current : JSON.stringify(current ?? "");
        t.onchange = () => set(t.value);
      }
    }
    const range = p.type === "enum" ? ` · one of ${(p.values ?? []).join(", ")}` : p.min != null || p.max != null ? ` · ${p.min ?? "−∞"} … ${p.max ?? "∞"}` : "";
    row.appendChild(el("div", { class: "param-help" }, `${p.type} · default ${JSON.stringify(p.default)}${range}${isSet ? "" : " (default in use)"}${p.doc ? " — " + p.doc : ""}`));
    label.setAttribute("for", `param-${p.name}`);
    return row;
  }
}
