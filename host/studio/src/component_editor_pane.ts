// The component editor (docs/design/0020-component-editor.md): a component of the packs folder
// as its spec and its snippet side by side, with the names in scope for the spec, a build that
// runs `morphomap pack build`'s code on the server, and the build's problems at their lines.
// After a build the server loads the new pack version itself; this pane only shows the outcome.

import { EditorState, type Extension } from "@codemirror/state";
import { EditorView, keymap, lineNumbers, highlightActiveLine, highlightActiveLineGutter, drawSelection } from "@codemirror/view";
import { defaultKeymap, history, historyKeymap, indentWithTab } from "@codemirror/commands";
import { bracketMatching, indentOnInput, syntaxHighlighting, defaultHighlightStyle } from "@codemirror/language";
import { autocompletion, closeBrackets, closeBracketsKeymap, completionKeymap } from "@codemirror/autocomplete";
import { searchKeymap } from "@codemirror/search";
import { lintGutter, setDiagnostics, type Diagnostic } from "@codemirror/lint";
import { cpp } from "@codemirror/lang-cpp";
import { json } from "@codemirror/lang-json";
import type {
  BuildDiagnostic, BuildResultMessage, ClientMessage, ComponentScopeMessage, ComponentSourceMessage, ScopeName, Workshop,
} from "./protocol";
import { specLanguage } from "./spec_assist";
import { snippetCompletion } from "./snippet_assist";
import { clear, el } from "./dom";

const FAMILIES = ["sensor", "global_clusterer", "local_clusterer", "cell_selector", "topological_modifier", "animator", "io"];

export interface ComponentEditorHost {
  send(msg: ClientMessage): number;
  /** a line for the log pane */
  log(level: "info" | "warning" | "error", text: string): void;
}

interface Open {
  pack: string;
  name: string;
  specFile: string;
  snippetFile: string;
}

/** A placed problem: its line (1-based) in the file it names, or elsewhere (not one of the two files). */
export interface PlacedProblem {
  file: string;
  line: number;
  severity: string;
  message: string;
}

function codeEditor(parent: HTMLElement, language: Extension, extra: Extension[], changed: () => void): EditorView {
  const extensions: Extension[] = [
    lineNumbers(), highlightActiveLineGutter(), history(), drawSelection(), indentOnInput(),
    syntaxHighlighting(defaultHighlightStyle, { fallback: true }), bracketMatching(), closeBrackets(),
    highlightActiveLine(), lintGutter(), language, ...extra,
    keymap.of([...closeBracketsKeymap, ...defaultKeymap, ...searchKeymap, ...historyKeymap, ...completionKeymap, indentWithTab]),
    EditorView.updateListener.of((u) => {
      if (u.docChanged) changed();
    }),
    EditorView.theme({ "&": { height: "100%" }, ".cm-scroller": { overflow: "auto" } }),
  ];
  return new EditorView({ state: EditorState.create({ doc: "", extensions }), parent });
}

function setText(view: EditorView, text: string): void {
  view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
}

/** The problems of `file` as CodeMirror diagnostics on `view`'s lines. */
function diagnosticsFor(view: EditorView, problems: readonly BuildDiagnostic[]): Diagnostic[] {
  const doc = view.state.doc;
  return problems.map((p) => {
    const line = doc.line(Math.min(Math.max(1, p.line), doc.lines));
    const from = Math.min(line.from + Math.max(0, p.column - 1), line.to);
    return { from, to: line.to > from ? line.to : from, severity: p.severity === "note" ? "info" : p.severity, message: p.message, source: "build" };
  });
}

export class ComponentEditorPane {
  private readonly bar: HTMLElement;
  private readonly picker: HTMLSelectElement;
  private readonly buildButton: HTMLButtonElement;
  private readonly status: HTMLElement;
  private readonly form: HTMLElement;
  private readonly specLabel: HTMLElement;
  private readonly snippetLabel: HTMLElement;
  private readonly scopeList: HTMLElement;
  private readonly problemList: HTMLElement;
  private readonly specHolder: HTMLElement;
  private spec: EditorView;
  readonly snippet: EditorView;
  private open: Open | null = null;
  private scope: ScopeName[] = [];
  private workshop: Workshop | null = null;
  private portTypes: readonly string[] = [];
  private specFormat: "xml" | "json" = "xml";
  private checkTimer: number | undefined;
  private pendingBuild: string | null = null;
  private settingText = false;
  /** Every problem of the last build or spec check, placed (for the page and its tests). */
  problems: PlacedProblem[] = [];
  lastBuild: BuildResultMessage | null = null;

  constructor(parent: HTMLElement, private readonly host: ComponentEditorHost) {
    parent.classList.add("component-editor");
    this.bar = parent.appendChild(el("div", { class: "pane-bar" }));
    this.picker = this.bar.appendChild(el("select", { "data-testid": "component-open", title: "a component of the packs folder" }));
    this.picker.onchange = () => this.requestOpen(this.picker.value);
    const newButton = this.bar.appendChild(el("button", { "data-testid": "component-new", title: "a new component: a spec and a snippet that build as they are" }, "New…"));
    this.buildButton = this.bar.appendChild(el("button", { "data-testid": "component-build", title: "save both files and build the pack (Ctrl+B)" }, "Build"));
    this.buildButton.onclick = () => this.build();
    this.status = this.bar.appendChild(el("span", { class: "component-status", "data-testid": "component-status" }));
    this.form = parent.appendChild(this.newForm());
    this.form.hidden = true;
    newButton.onclick = () => {
      this.form.hidden = !this.form.hidden;
    };

    const body = parent.appendChild(el("div", { class: "component-body" }));
    const specCol = body.appendChild(el("div", { class: "component-col spec-col" }));
    this.specLabel = specCol.appendChild(el("div", { class: "component-file" }, "spec"));
    this.specHolder = specCol.appendChild(el("div", { class: "editor component-code", "data-testid": "spec-editor" }));
    const snippetCol = body.appendChild(el("div", { class: "component-col snippet-col" }));
    this.snippetLabel = snippetCol.appendChild(el("div", { class: "component-file" }, "snippet"));
    const snippetHolder = snippetCol.appendChild(el("div", { class: "editor component-code", "data-testid": "snippet-editor" }));
    const foot = parent.appendChild(el("div", { class: "component-foot" }));
    this.scopeList = foot.appendChild(el("div", { class: "component-scope", "data-testid": "scope-list" }));
    this.problemList = foot.appendChild(el("div", { class: "component-problems", "data-testid": "build-problems" }));

    this.spec = this.makeSpecEditor();
    this.snippet = codeEditor(snippetHolder, cpp(), [autocompletion({ override: [snippetCompletion(() => this.scope)], activateOnTyping: true })], () => this.edited(false));
    parent.addEventListener("keydown", (e) => {
      if ((e.ctrlKey || e.metaKey) && e.key === "b") {
        e.preventDefault();
        this.build();
      }
    });
    this.refreshBar();
  }

  private makeSpecEditor(): EditorView {
    const language = this.specFormat === "json" ? json() : specLanguage(this.portTypes);
    return codeEditor(this.specHolder, language, [autocompletion({ activateOnTyping: true })], () => this.edited(true));
  }

  private newForm(): HTMLElement {
    const form = el("div", { class: "pane-bar component-form" });
    const pack = form.appendChild(el("input", { "data-testid": "component-pack", placeholder: "pack (lower_case)", value: "my", size: "10" }));
    const name = form.appendChild(el("input", { "data-testid": "component-name", placeholder: "Component (UpperCamelCase)", size: "18" }));
    const family = form.appendChild(el("select", { "data-testid": "component-family" }));
    for (const f of FAMILIES) family.appendChild(el("option", { value: f }, f));
    const create = form.appendChild(el("button", { "data-testid": "component-create" }, "Create"));
    create.onclick = () => {
      this.host.send({ type: "component_new", pack: pack.value.trim(), name: name.value.trim(), family: family.value });
      this.form.hidden = true;
    };
    return form;
  }

  // ---- from the server ----
  setWorkshop(w: Workshop): void {
    const wasBuilding = Boolean(this.workshop?.building || this.pendingBuild);
    this.workshop = w;
    if (!w.building) this.pendingBuild = null;
    if (wasBuilding && !w.building && this.status.textContent === "building…") this.status.textContent = "";
    this.refreshBar();
  }

  /** The port types the loaded packs use: the spec editor completes `type` with them. */
  setPortTypes(types: readonly string[]): void {
    const changed = types.join() !== this.portTypes.join();
    this.portTypes = types;
    if (changed && this.open) this.rebuildSpecEditor();
  }

  showSource(m: ComponentSourceMessage): void {
    this.open = { pack: m.pack, name: m.name, specFile: m.spec_file, snippetFile: m.snippet_file };
    this.specFormat = m.spec_format;
    this.rebuildSpecEditor();
    this.settingText = true;
    setText(this.spec, m.spec);
    setText(this.snippet, m.snippet);
    this.settingText = false;
    this.specLabel.textContent = m.spec_file;
    this.snippetLabel.textContent = m.snippet_file;
    this.setScope(m.scope);
    this.place(m.problems, "spec");
    this.refreshBar();
  }

  showScope(m: ComponentScopeMessage): void {
    if (!this.isOpen(m.pack, m.name)) return;
    this.setScope(m.scope);
    this.place(m.problems, "spec");
  }

  buildResult(m: BuildResultMessage): void {
    this.lastBuild = m;
    this.pendingBuild = null;
    if (this.workshop) this.workshop = { ...this.workshop, building: false };
    if (this.open?.pack === m.pack) this.place(m.diagnostics, "build", m.ok ? "" : m.failure ?? "the build failed", m.output);
    const errors = m.diagnostics.filter((d) => d.severity === "error").length;
    this.status.textContent = m.ok ? `built and loaded in ${m.seconds.toFixed(1)} s` : `build failed (${errors} error${errors === 1 ? "" : "s"})`;
    this.status.className = `component-status ${m.ok ? "ok" : "failed"}`;
    this.refreshBar();
  }

  // ---- commands ----
  private requestOpen(key: string): void {
    const [pack, name] = key.split(".");
    if (pack && name) this.host.send({ type: "component_open", pack, name });
  }

  build(): void {
    if (!this.open || this.workshop?.building || this.pendingBuild) return;
    window.clearTimeout(this.checkTimer);
    this.pendingBuild = this.open.pack;
    this.host.send({ type: "component_build", pack: this.open.pack, name: this.open.name, spec: this.spec.state.doc.toString(), snippet: this.snippet.state.doc.toString() });
    this.status.textContent = "building…";
    this.status.className = "component-status";
    this.refreshBar();
  }

  get specText(): string {
    return this.spec.state.doc.toString();
  }
  get snippetText(): string {
    return this.snippet.state.doc.toString();
  }
  get scopeNames(): string[] {
    return this.scope.map((s) => s.name);
  }
  get openComponent(): string | null {
    return this.open ? `${this.open.pack}.${this.open.name}` : null;
  }
  setSnippet(text: string): void {
    setText(this.snippet, text);
  }
  setSpec(text: string): void {
    setText(this.spec, text);
  }

  // ---- inside ----
  private isOpen(pack: string, name: string): boolean {
    return this.open?.pack === pack && this.open.name === name;
  }

  private rebuildSpecEditor(): void {
    const text = this.spec.state.doc.toString();
    this.spec.destroy();
    this.spec = this.makeSpecEditor();
    this.settingText = true;
    setText(this.spec, text);
    this.settingText = false;
  }

  private edited(spec: boolean): void {
    if (this.settingText || !this.open) return;
    if (!spec) return;
    window.clearTimeout(this.checkTimer);
    const open = this.open;
    this.checkTimer = window.setTimeout(() => {
      this.host.send({ type: "component_check", pack: open.pack, name: open.name, spec: this.spec.state.doc.toString() });
    }, 300);
  }

  private setScope(scope: ScopeName[]): void {
    this.scope = scope;
    clear(this.scopeList);
    this.scopeList.appendChild(el("div", { class: "pane-title" }, "In scope in execute()"));
    for (const s of scope)
      this.scopeList.appendChild(el("div", { class: `scope-name scope-${s.kind}`, title: s.doc }, el("code", {}, s.name), " ", el("span", { class: "scope-type" }, s.cpp_type), s.doc ? ` — ${s.doc}` : ""));
  }

  /**
   * Puts problems at their lines: the spec's and the snippet's in their editors, the others
   * (generated code, CMake, the loader) in the list below. `kind` "spec": a spec check, which
   * replaces the spec's marks only.
   */
  private place(problems: readonly BuildDiagnostic[], kind: "spec" | "build", failure = "", output?: string): void {
    const open = this.open;
    if (!open) return;
    const inFile = (file: string, p: BuildDiagnostic) => file === p.file || file.endsWith(`/${p.file}`);
    const specProblems = problems.filter((p) => inFile(open.specFile, p));
    const placed = (file: string, list: readonly BuildDiagnostic[]) => list.map((p) => ({ file, line: p.line, severity: p.severity, message: p.message }));
    this.spec.dispatch(setDiagnostics(this.spec.state, diagnosticsFor(this.spec, specProblems)));
    if (kind === "spec") {
      this.problems = [...this.problems.filter((p) => p.file !== "spec"), ...placed("spec", specProblems)];
      return;
    }
    const snippetProblems = problems.filter((p) => inFile(open.snippetFile, p));
    const elsewhere = problems.filter((p) => !inFile(open.specFile, p) && !inFile(open.snippetFile, p));
    this.snippet.dispatch(setDiagnostics(this.snippet.state, diagnosticsFor(this.snippet, snippetProblems)));
    this.problems = [...placed("spec", specProblems), ...placed("snippet", snippetProblems), ...placed("other", elsewhere)];
    clear(this.problemList);
    for (const p of elsewhere) this.problemList.appendChild(el("div", { class: `problem ${p.severity}` }, `${p.file}:${p.line}${p.column ? `:${p.column}` : ""}: ${p.severity}: ${p.message}`));
    if (failure && problems.length === 0) {
      this.problemList.appendChild(el("div", { class: "problem error" }, failure));
      if (output) this.problemList.appendChild(el("pre", { class: "build-output" }, output));
    }
  }

  private refreshBar(): void {
    const w = this.workshop;
    clear(this.picker);
    this.picker.appendChild(el("option", { value: "" }, w && w.components.length ? "Open a component…" : "no components yet: New…"));
    for (const c of w?.components ?? []) {
      const key = `${c.pack}.${c.name}`;
      const option = this.picker.appendChild(el("option", { value: key }, `${key}${c.loaded ? "" : " (not built)"}`));
      if (key === this.openComponent) option.selected = true;
    }
    const building = Boolean(w?.building || this.pendingBuild);
    this.buildButton.disabled = !this.open || building;
    if (building) this.status.textContent = "building…";
    this.bar.title = w ? `packs folder: ${w.packs_dir}` : "";
  }
}
