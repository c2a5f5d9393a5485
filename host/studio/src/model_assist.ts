// Completion and hover docs for the model text, from the loaded packs' specs (the hello's
// components): component types, parameter names, inlet names, "instance.outlet" wires, line
// names and the instances in lines.

import type { Completion, CompletionContext, CompletionResult } from "@codemirror/autocomplete";
import { hoverTooltip, type Tooltip } from "@codemirror/view";
import type { EditorState, Extension } from "@codemirror/state";
import type { ComponentSpec, ParamSpec, PortSpec } from "./protocol";
import { keysAt, pathAt, stringAt, stringValue } from "./json_pointer_locate";

export const STANDARD_LINES = [
  "initial_geometry", "initial_clustering", "frame_updaters", "modification", "modification_update", "animation", "export",
];
const INSTANCE_KEYS = ["type", "params", "inputs", "doc"];

export class SpecIndex {
  private byName = new Map<string, ComponentSpec>();
  constructor(public specs: ComponentSpec[] = []) {
    this.set(specs);
  }
  set(specs: ComponentSpec[]): void {
    this.specs = specs;
    this.byName = new Map(specs.map((s) => [s.name, s]));
  }
  get(type: string | null | undefined): ComponentSpec | undefined {
    return type ? this.byName.get(type) : undefined;
  }
}

function instanceType(state: EditorState, instance: string): string | null {
  return stringAt(state, ["components", instance, "type"]);
}

function paramDetail(p: ParamSpec): string {
  const range = p.min != null || p.max != null ? ` [${p.min ?? ""}..${p.max ?? ""}]` : "";
  return `${p.type}${range} = ${JSON.stringify(p.default)}`;
}

function portInfo(p: PortSpec): string {
  return `${p.type}${p.optional ? " (optional)" : ""}`;
}

function quoted(label: string, inString: boolean): string {
  return inString ? label : JSON.stringify(label);
}

export function modelCompletion(index: SpecIndex) {
  return (ctx: CompletionContext): CompletionResult | null => {
    const { state, pos } = ctx;
    const where = pathAt(state, pos);
    const p = where.path;
    const word = ctx.matchBefore(/"?[\w.#:-]*/);
    if (!word) return null;
    if (word.from === word.to && !ctx.explicit) return null;
    const inString = where.inKey || where.inString;
    // the range replaced: the word without its opening quote when inside a string
    const from = inString && state.sliceDoc(word.from, word.from + 1) === '"' ? word.from + 1 : word.from;
    const options: Completion[] = [];
    const add = (label: string, detail: string, info: string, type: string, boost = 0) =>
      options.push({ label, apply: quoted(label, inString), detail, info, type, boost });

    const keyPosition = where.inKey || (!where.inString && p.length >= 0);
    // "type": "pack.Component" of an instance
    if (where.inString && p.length === 3 && p[0] === "components" && p[2] === "type") {
      for (const s of index.specs) add(s.name, s.family, s.doc, "class");
    } else if (p[0] === "components" && p.length >= 3 && p[2] === "params" && keyPosition && !where.inString && (where.inKey ? p.length === 4 : p.length === 3)) {
      const spec = index.get(instanceType(state, String(p[1])));
      for (const prm of spec?.params ?? []) add(prm.name, paramDetail(prm), prm.doc, "property");
    } else if (p[0] === "components" && p.length >= 3 && p[2] === "inputs" && !where.inString && (where.inKey ? p.length === 4 : p.length === 3)) {
      const spec = index.get(instanceType(state, String(p[1])));
      for (const port of spec?.inlets ?? []) add(port.name, portInfo(port), port.doc, "property");
    } else if (where.inString && p.length === 4 && p[0] === "components" && p[2] === "inputs") {
      const spec = index.get(instanceType(state, String(p[1])));
      const inletType = spec?.inlets.find((i) => i.name === p[3])?.type;
      for (const inst of keysAt(state, ["components"])) {
        if (inst === p[1]) continue;
        const other = index.get(instanceType(state, inst));
        for (const o of other?.outlets ?? []) add(`${inst}.${o.name}`, o.type, o.doc, "variable", o.type === inletType ? 10 : 0);
      }
    } else if (p[0] === "components" && p.length === (where.inKey ? 3 : 2) && !where.inString) {
      for (const k of INSTANCE_KEYS) add(k, "", "", "keyword");
    } else if (p[0] === "lines" && p.length === (where.inKey ? 2 : 1) && !where.inString) {
      for (const l of STANDARD_LINES) add(l, "line", "", "namespace");
    } else if (p[0] === "lines" && p.length >= 3 && where.inString && typeof p[p.length - 1] === "number") {
      for (const inst of keysAt(state, ["components"])) {
        const t = instanceType(state, inst);
        add(inst, t ?? "", index.get(t)?.doc ?? "", "variable");
      }
    } else {
      return null;
    }
    return { from, options, validFor: /^[\w.#:-]*$/ };
  };
}

function docNode(title: string, sub: string, body: string): Tooltip["create"] {
  return () => {
    const dom = document.createElement("div");
    dom.className = "cm-hover-doc";
    const h = dom.appendChild(document.createElement("div"));
    h.className = "cm-hover-title";
    h.textContent = title;
    if (sub) {
      const s = dom.appendChild(document.createElement("div"));
      s.className = "cm-hover-sub";
      s.textContent = sub;
    }
    if (body) {
      const b = dom.appendChild(document.createElement("div"));
      b.textContent = body;
    }
    return { dom };
  };
}

export function modelHover(index: SpecIndex): Extension {
  return hoverTooltip((view, pos): Tooltip | null => {
    const state = view.state;
    const where = pathAt(state, pos);
    if (!where.node) return null;
    const p = where.path;
    const text = stringValue(state, where.node);
    const tip = (title: string, sub: string, body: string): Tooltip => ({
      pos: where.node!.from, end: where.node!.to, above: true, create: docNode(title, sub, body),
    });
    if (p[0] !== "components" || p.length < 3) {
      if (p[0] === "lines" && where.inString) {
        const t = instanceType(state, text);
        const spec = index.get(t);
        if (t) return tip(text, t, spec?.doc ?? "");
      }
      return null;
    }
    const instance = String(p[1]);
    const spec = index.get(instanceType(state, instance));
    if (where.inString && p.length === 3 && p[2] === "type") {
      const s = index.get(text);
      return s ? tip(s.name, `${s.family} · reads ${s.state.reads || "-"} · writes ${s.state.writes || "-"}`, s.doc) : null;
    }
    if (where.inKey && p.length === 4 && p[2] === "params") {
      const prm = spec?.params.find((x) => x.name === p[3]);
      return prm ? tip(prm.name, paramDetail(prm), prm.doc) : null;
    }
    if (where.inKey && p.length === 4 && p[2] === "inputs") {
      const port = spec?.inlets.find((x) => x.name === p[3]);
      return port ? tip(`inlet ${port.name}`, portInfo(port), port.doc) : null;
    }
    if (where.inString && p.length === 4 && p[2] === "inputs") {
      const dot = text.indexOf(".");
      if (dot < 0) return null;
      const other = index.get(instanceType(state, text.slice(0, dot)));
      const port = other?.outlets.find((x) => x.name === text.slice(dot + 1));
      return port ? tip(`outlet ${text}`, portInfo(port), port.doc) : null;
    }
    return null;
  });
}
