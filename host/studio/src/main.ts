// The studio's app shell: the panes, the toolbar and the connection, wired together. The host
// is the engine; this page shows what it sends and sends back edits and commands.

import { RunPacer, RUN_REFRESH_MS } from "./run_pacer";
import "./studio.css";
import { Connection } from "./connection";
import type { ComponentSpec, ComponentsMessage, Granularity, HelloMessage, ModelMessage, ServerMessage, StateMessage, Structure, ValueSummary } from "./protocol";
import type { GraphHost, GraphPane, ModelDoc, RunView } from "./graph_api";
import { createGraphPane } from "./graph/index";
import { EditorPane } from "./editor_pane";
import { ComponentEditorPane } from "./component_editor_pane";
import { View3dPane } from "./view3d_pane";
import { LogPane } from "./log_pane";
import { InspectorPane } from "./inspector_pane";
import { ParamsPane } from "./params_pane";
import { LibraryPane, type ModelLines } from "./library_pane";
import { Toolbar } from "./toolbar";
import { ConflictBanner } from "./conflict_banner";
import { SpecIndex } from "./model_assist";
import { makeSplitter } from "./layout";
import { makeTabs } from "./tabs";
import { el } from "./dom";
import type { GeometryFrame } from "./geometry_frame";

function byId(id: string): HTMLElement {
  const e = document.getElementById(id);
  if (!e) throw new Error(`studio: #${id} missing from index.html`);
  return e;
}

/** When the page got where (ms since navigation), for the perf test's breakdown. */
const timing: Record<string, number> = { script: performance.now() };
function mark(name: string): void {
  if (timing[name] === undefined) timing[name] = performance.now();
}

/** Every port type the loaded components use, sorted (the spec editor completes with them). */
function portTypesOf(specs: readonly ComponentSpec[]): string[] {
  const types = new Set<string>();
  for (const s of specs) for (const p of [...s.inlets, ...s.outlets]) types.add(p.type);
  return [...types].sort();
}

/** Each line of the model: the library entry it names ("ENTRY@VERSION"), or null (its own steps). */
function modelLines(doc: ModelDoc): ModelLines {
  const out: ModelLines = {};
  for (const [name, steps] of Object.entries((doc.lines ?? {}) as Record<string, unknown>)) out[name] = typeof steps === "string" ? steps : null;
  return out;
}

class Studio {
  private readonly specs = new SpecIndex();
  private readonly toolbar: Toolbar;
  private readonly banner: ConflictBanner;
  private readonly editor: EditorPane;
  private readonly components: ComponentEditorPane;
  private editorTab: (name: "model" | "components") => void;
  private view3dPane: View3dPane | null = null;
  /** The 3D view is built after the socket's first messages are handled (its WebGL context takes a while). */
  private get view3d(): View3dPane {
    if (!this.view3dPane) {
      this.view3dPane = new View3dPane(byId("view3d"));
      mark("view3d");
    }
    return this.view3dPane;
  }
  private readonly log: LogPane;
  private readonly inspector: InspectorPane;
  private readonly params: ParamsPane;
  private readonly library: LibraryPane;
  private readonly conn: Connection;
  private graph: GraphPane | null = null;
  private hello: HelloMessage | null = null;
  private revision = -1;
  private diskRevision: number | undefined;
  private valid = false;
  private structure: Structure | null = null;
  private lastDoc: ModelDoc | null = null;
  private state: StateMessage | null = null;
  private watches: ValueSummary[] = [];
  private errorInstance: string | null = null;
  private selected: string | null = null;
  private pendingSaves = new Map<number, string>();
  private pendingReloads = new Set<number>();
  private pendingInspect = new Map<number, string>();
  private firstModel = true;
  private openedFrame0 = false;
  private watchList: string[] = [];
  private watchSent = "";
  private graphReadyAt: number | null = null;
  private sideTab: (name: "params" | "inspector" | "library") => void;

  constructor() {
    // the socket first: the server's hello is on its way while the panes are built (its
    // messages are handled once the constructor is done, JavaScript being one thread)
    this.conn = Connection.forPage({
      message: (m) => this.onMessage(m),
      frame: (f) => this.onFrame(f),
      status: (s, detail) => {
        if (s === "open") mark("socket");
        if (!this.toolbar) return; // "connecting", from open() below, before the panes exist
        this.toolbar.setConnection(s === "open", detail);
        if (s === "closed") this.log.add({ level: "warning", text: `connection ${detail}; reconnecting` });
      },
    });
    this.conn.open();
    this.toolbar = new Toolbar(byId("toolbar"), {
      runPause: () => this.runPause(),
      step: (g) => this.step(g),
      restart: () => this.send({ type: "restart" }),
      save: () => this.save(false),
    });
    this.banner = new ConflictBanner(byId("banner"));
    mark("toolbar");
    const editorTabs = makeTabs(byId("editor"), { model: "Model", components: "Components" }, "editor-body");
    this.editorTab = (name) => editorTabs.show(name);
    this.components = new ComponentEditorPane(editorTabs.body("components"), {
      send: (msg) => this.send(msg),
      log: (level, text) => this.log.add({ level, text }),
    });
    this.editor = new EditorPane(editorTabs.body("model"), this.specs, {
      edited: (text) => this.send({ type: "edit", text }),
      dirtyChanged: (dirty) => this.toolbar.setFile(this.fileName(), dirty),
      cursorInstance: (inst) => {
        if (inst && this.lastDoc?.components?.[inst]) this.select(inst, false);
      },
    });
    mark("editor");
    window.setTimeout(() => this.view3d, 1000); // else built once frame 0 is asked for (onState)
    this.log = new LogPane(byId("log"), {
      revealBox: (i) => this.graph?.reveal(i),
      revealPointer: (p) => this.editor.revealPointer(p),
    });
    const sideTabs = makeTabs(byId("side-top"), { params: "Parameters", inspector: "Inspector", library: "Library" }, "tab-body");
    this.sideTab = (name) => sideTabs.show(name);
    this.params = new ParamsPane(sideTabs.body("params"), (instance, param, value) => {
      this.editor.flush();
      this.send({ type: "set_param", instance, param, value });
    });
    this.inspector = new InspectorPane(sideTabs.body("inspector"));
    this.library = new LibraryPane(sideTabs.body("library"), { send: (msg) => this.send(msg), flush: () => this.editor.flush() });

    makeSplitter("top", byId("split-top"), byId("editor"), byId("top"), "row", 38);
    makeSplitter("rows", byId("split-rows"), byId("top"), byId("main"), "column", 55);
    makeSplitter("bottom", byId("split-bottom"), byId("view3d"), byId("bottom"), "row", 62);
    makeSplitter("side", byId("split-side"), byId("side-top"), byId("side"), "column", 55);

    this.toolbar.setRunBlocked("waiting for the server");
    this.exposeForTests();
    mark("panes");
  }

  private send(msg: Parameters<Connection["send"]>[0]): number {
    return this.conn.send(msg);
  }

  private fileName(): string {
    const f = this.hello?.model_file ?? "";
    return f.split("/").pop() ?? f;
  }

  // ---- commands ----
  private runPause(): void {
    if (this.toolbar.isRunning) {
      this.send({ type: "pause" });
      return;
    }
    if (this.toolbar.blockedReason) {
      this.log.add({ level: "warning", text: `cannot run: ${this.toolbar.blockedReason}` });
      return;
    }
    this.editor.flush();
    if (this.state?.status === "done") this.send({ type: "restart", run: true });
    else this.send({ type: "run" });
  }

  private step(g: Granularity, count?: number): void {
    if (this.toolbar.blockedReason) {
      this.log.add({ level: "warning", text: `cannot step: ${this.toolbar.blockedReason}` });
      return;
    }
    this.editor.flush();
    this.send(count ? { type: "step", granularity: g, count } : { type: "step", granularity: g });
  }

  private save(force: boolean): void {
    this.editor.flush();
    const text = this.editor.text;
    const msg = { type: "save" as const, text, ...(this.diskRevision !== undefined ? { base_revision: this.diskRevision } : {}), ...(force ? { force: true } : {}) };
    const id = this.send(msg);
    this.pendingSaves.set(id, text);
  }

  private select(instance: string | null, fromGraph: boolean): void {
    this.selected = instance;
    const type = instance ? this.lastDoc?.components?.[instance]?.type : undefined;
    const values = (instance && this.lastDoc?.components?.[instance]?.params) || {};
    this.params.show(instance, this.specs.get(type), values as Record<string, unknown>);
    this.sideTab("params");
    if (fromGraph && instance && this.lastDoc?.components?.[instance]) this.editor.revealPointer(`/components/${instance}`);
  }

  // ---- from the server ----
  private onMessage(m: ServerMessage): void {
    switch (m.type) {
      case "hello":
        return this.onHello(m);
      case "model":
        return this.onModel(m);
      case "state":
        return this.onState(m);
      case "frame_done":
        this.watches = m.watches ?? this.watches;
        if (this.state) this.state = { ...this.state, stats: m.stats };
        this.runPacer.request(this.state?.status !== "running");
        this.log.add({
          level: "frame", frame: m.frame,
          text: `${m.darts} darts · cells ${m.cells.join("/")} · sews ${m.events.sews}, unsews ${m.events.unsews}, removed ${m.events.removed_darts} · ${Object.values(m.ms).reduce((a, b) => a + b, 0).toFixed(1)} ms`,
        });
        return;
      case "log":
        this.log.add({ level: m.level, text: m.message, frame: m.frame, line: m.line, instance: m.instance, pointer: m.pointer });
        return;
      case "run_error":
        this.errorInstance = m.instance;
        this.pushRun();
        this.log.add({ level: "error", text: m.message, frame: m.frame, line: m.line, instance: m.instance, pointer: m.pointer });
        return;
      case "outlet_value": {
        if (m.id !== undefined) this.pendingInspect.delete(m.id);
        this.inspector.show(m.value);
        this.sideTab("inspector");
        return;
      }
      case "error": {
        const save = m.id !== undefined ? this.pendingSaves.get(m.id) : undefined;
        if (save !== undefined) {
          this.pendingSaves.delete(m.id!);
          this.banner.message(`Not saved: ${m.message}`, { label: "save anyway (overwrite)", run: () => this.save(true) });
        }
        if (m.id !== undefined && this.pendingInspect.has(m.id)) {
          this.inspector.empty();
          this.pendingInspect.delete(m.id);
        }
        this.log.add({ level: "error", text: `server: ${m.message}`, pointer: m.pointer });
        return;
      }
      case "saved": {
        const text = m.id !== undefined ? this.pendingSaves.get(m.id) : undefined;
        if (m.id !== undefined) this.pendingSaves.delete(m.id);
        this.diskRevision = m.disk_revision;
        this.editor.markSaved(text ?? this.editor.text);
        this.log.add({ level: "info", text: `saved ${m.file}${m.backup ? ` (previous version: ${m.backup})` : ""}` });
        return;
      }
      case "file_changed":
        return this.onFileChanged(m.text, m.disk_revision);
      case "component_source":
        this.components.showSource(m);
        this.editorTab("components");
        return;
      case "component_scope":
        return this.components.showScope(m);
      case "build_result":
        return this.components.buildResult(m);
      case "components":
        return this.onComponents(m);
      case "library_entries":
        return this.library.entries(m);
      case "library_entry":
        this.library.shown(m.entry);
        this.sideTab("library");
        return;
      case "library_saved":
        return this.library.saved(m);
      case "reply":
        return;
    }
  }

  private onHello(m: HelloMessage): void {
    mark("hello");
    const reconnect = this.hello !== null;
    this.hello = m;
    this.watchSent = ""; // a new connection watches nothing yet
    this.specs.set(m.components);
    this.toolbar.setFile(this.fileName(), this.editor.dirty);
    document.title = `${this.fileName() || "new model"} — MorphoMap Studio`;
    for (const p of m.pack_problems ?? []) this.log.add({ level: "warning", text: `pack: ${p}` });
    if (!this.graph) this.createGraph(m.components);
    else this.graph.setSpecs(m.components);
    if (m.workshop) this.components.setWorkshop(m.workshop);
    this.components.setPortTypes(portTypesOf(m.components));
    this.library.setLibrary(m.library, m.draft_prefix ?? "");
    this.firstModel = !reconnect;
    if (reconnect) this.log.add({ level: "info", text: "reconnected" });
  }

  /** A pack built in the component editor was loaded (or the packs folder changed). */
  private onComponents(m: ComponentsMessage): void {
    if (this.hello) this.hello = { ...this.hello, components: m.components, workshop: m.workshop };
    this.specs.set(m.components);
    this.graph?.setSpecs(m.components);
    this.components.setWorkshop(m.workshop);
    this.components.setPortTypes(portTypesOf(m.components));
    if (this.selected) this.select(this.selected, false);
  }

  private createGraph(specs: ComponentSpec[]): void {
    const host: GraphHost = {
      applyEdit: (next, label) => {
        this.editor.setText(JSON.stringify(next, null, 2) + "\n", "graph", `input.graph.${label.replace(/\s+/g, "_")}`);
      },
      select: (instance) => this.select(instance, true),
      inspectOutlet: (instance, outlet) => {
        this.inspector.waiting(`${instance}.${outlet}`);
        this.sideTab("inspector");
        const id = this.send({ type: "inspect", instance, outlet });
        this.pendingInspect.set(id, `${instance}.${outlet}`);
      },
      setBreakpoint: (instance, enabled, remove, condition) => {
        if (remove) this.send({ type: "breakpoint", instance, enabled, remove });
        else if (condition !== undefined) this.send({ type: "breakpoint", instance, enabled, condition });
        else this.send({ type: "breakpoint", instance, enabled });
      },
      undo: () => this.editor.undo(),
      redo: () => this.editor.redo(),
      setBypass: (instance, enabled) => {
        this.send({ type: "bypass", instance, enabled });
      },
      watchOutlets: (outlets) => {
        this.watchList = outlets.slice(0, 10000);
        this.sendWatch();
      },
    };
    try {
      mark("graph_create");
      this.graph = createGraphPane(byId("graph"), specs, host);
      mark("graph_created");
    } catch (e) {
      byId("graph").appendChild(el("div", { class: "view3d-error" }, `the graph could not start: ${String(e)}`));
      console.error(e);
    }
  }

  private onModel(m: ModelMessage): void {
    mark("model");
    const isReload = m.id !== undefined && this.pendingReloads.delete(m.id);
    if (m.text !== undefined) {
      if (this.firstModel && !this.editor.dirty && this.editor.text !== "" && this.editor.text !== m.text) {
        // reconnected to a server holding another text while ours is unsaved: ours wins
      }
      if (this.firstModel && this.editor.dirty && this.editor.text !== m.text && this.hello && this.revision >= 0) {
        // a reconnect: keep the editor's edits and make them the server's model again
        this.send({ type: "edit", text: this.editor.text });
      } else {
        this.editor.setText(m.text, "server");
        if (this.firstModel || isReload) this.editor.markSaved(m.text);
      }
    }
    this.firstModel = false;
    this.revision = m.revision;
    if (m.disk_revision !== undefined) this.diskRevision = m.disk_revision;
    this.valid = m.valid;
    if (!m.valid) this.watchSent = "";
    this.editor.setProblems(m.problems);
    const n = m.problems.length;
    this.toolbar.setRunBlocked(m.valid ? "" : n ? `the model has ${n} problem${n > 1 ? "s" : ""}: ${m.problems[0]!.message}` : "the model is not valid");
    if (m.structure) this.structure = m.structure;
    let doc: ModelDoc | null = null;
    try {
      const parsed: unknown = JSON.parse(this.editor.text);
      if (parsed && typeof parsed === "object" && !Array.isArray(parsed)) doc = parsed as ModelDoc;
    } catch {
      doc = null;
    }
    if (doc) {
      this.lastDoc = doc;
      this.library.setModelLines(modelLines(doc));
      this.graph?.setModel(doc, m.valid ? (m.structure ?? this.structure) : null);
      this.watchGraphReady();
      this.sendWatch();
      if (this.selected) this.select(this.selected, false);
    }
  }

  private onState(s: StateMessage): void {
    mark("state");
    const prev = this.state;
    if (!this.openedFrame0 && this.valid && s.status === "idle" && s.frames_done === 0 && !s.position.initialised) {
      // opening the studio shows frame 0: the initial lines and the first frame, then paused
      this.openedFrame0 = true;
      this.send({ type: "step", granularity: "frame" });
      mark("step_sent");
      window.setTimeout(() => this.view3d.warmUp(), 0);
    }
    this.state = s;
    if (s.status !== "failed") this.errorInstance = null;
    if (!s.position.initialised && s.frames_done === 0 && prev && (prev.frames_done > 0 || prev.position.initialised)) this.view3d.reset();
    const running = s.status === "running";
    this.log.pace(running ? RUN_REFRESH_MS : 0);
    this.runPacer.request(!running || prev?.status !== "running");
    if (s.reason === "step" || s.reason === "breakpoint") {
      const p = s.position;
      this.log.add({
        level: "step", frame: p.initialised ? p.frame : undefined, line: p.line || undefined,
        text: `${s.reason === "breakpoint" ? "breakpoint" : "paused"}${s.last_instance ? ` · last ran: ${s.last_instance}` : ""} · next: ${p.done ? "end" : p.instance || "frame start"}`,
        instance: p.instance || undefined,
      });
    }
  }

  private onFileChanged(text: string, diskRevision: number): void {
    if (this.diskRevision !== undefined && diskRevision <= this.diskRevision) return;
    if (!this.editor.dirty) {
      this.diskRevision = diskRevision;
      this.editor.setText(text, "theirs", "input.reload");
      this.editor.markSaved(text);
      this.log.add({ level: "info", text: "the model file changed on disk: reloaded" });
      return;
    }
    const mine = this.editor.text;
    this.banner.conflict(this.hello?.model_file ?? "", mine, text, {
      keepMine: () => {
        this.diskRevision = diskRevision;
        this.log.add({ level: "info", text: "kept the editor's text; saving will overwrite the file" });
      },
      takeTheirs: (theirs) => {
        this.diskRevision = diskRevision;
        this.editor.setText(theirs, "theirs", "input.reload");
        this.editor.markSaved(theirs);
      },
    });
  }

  private onFrame(f: GeometryFrame): void {
    mark("frame");
    this.view3d.receive(f);
  }

  /** The toolbar and the graph's run view (times, counts, highlights): paced while running. */
  private refreshRun(): void {
    if (this.state) this.toolbar.setState(this.state);
    this.pushRun();
  }
  private readonly runPacer = new RunPacer(() => this.refreshRun());

  private pushRun(): void {
    if (!this.graph) return;
    const s = this.state;
    const run: RunView = {
      position: s?.position ?? null,
      lastInstance: s?.last_instance ?? null,
      stats: s?.stats ?? {},
      watches: this.watches,
      breakpoints: s?.breakpoints ?? [],
      bypassed: s?.bypassed ?? [],
      errorInstance: this.errorInstance,
    };
    this.graph.setRun(run);
  }

  private watchGraphReady(): void {
    if (this.graphReadyAt !== null) return;
    const started = performance.now();
    const check = () => {
      if (document.querySelector('#graph [data-testid^="box-"]')) {
        this.graphReadyAt = performance.now();
        this.markGraphReady();
        return;
      }
      if (performance.now() - started < 30000) requestAnimationFrame(check);
    };
    check();
  }

  /** The watch list goes to the server when it changed and the model is valid (else refused). */
  private sendWatch(): void {
    const key = JSON.stringify(this.watchList);
    if (!this.valid || key === this.watchSent) return;
    this.watchSent = key;
    this.send({ type: "watch", outlets: this.watchList });
  }

  reload(): number {
    const id = this.send({ type: "reload" });
    this.pendingReloads.add(id);
    return id;
  }

  private exposeForTests(): void {
    const self = this;
    const w = window as unknown as { __studio?: Record<string, unknown> };
    // the graph pane writes its own fields here too (graphReady, graphNodeCount, ...)
    const api: Record<string, unknown> = w.__studio ?? {};
    w.__studio = api;
    api["graphReady"] = api["graphReady"] ?? false;
    const getters: Record<string, () => unknown> = {
      framesReceived: () => self.view3d.stats.framesReceived,
      framesDrawn: () => self.view3d.stats.framesDrawn,
      lastFrame: () => self.view3d.stats.lastFrame,
      firstFrameMs: () => self.view3d.stats.firstFrameMs,
      graphReadyMs: () => self.graphReadyAt,
      stats: () => ({ ...self.view3d.stats, storedFrames: self.view3d.store.count, storedBytes: self.view3d.store.usedBytes }),
      status: () => self.state?.status ?? null,
      framesDone: () => self.state?.frames_done ?? 0,
      revision: () => self.revision,
      valid: () => self.valid,
      dirty: () => self.editor.dirty,
      diagnostics: () => self.editor.diagnostics.map((d) => ({ from: d.from, to: d.to, message: d.message, line: self.editor.view.state.doc.lineAt(d.from).number })),
      text: () => self.editor.text,
      logErrors: () => self.log.errors,
      timing: () => ({ ...timing, graph: self.graphReadyAt, drawn: self.view3d.stats.firstFrameMs }),
    };
    for (const [k, get] of Object.entries(getters)) Object.defineProperty(api, k, { get, enumerable: true, configurable: true });
    api["reload"] = () => self.reload();
    api["editor"] = this.editor;
    api["components"] = this.components;
    api["library"] = this.library;
    Object.defineProperty(api, "view3d", { get: () => self.view3d, enumerable: false, configurable: true });
    this.markGraphReady = () => {
      api["graphReady"] = true;
    };
  }
  private markGraphReady: () => void = () => {};
}

new Studio();
