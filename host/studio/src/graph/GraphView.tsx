// The pane's React tree: React Flow with the lanes, boxes, wires and jumps, the palette, the
// legend, the connection hint and the context menu. Edits go to GraphHost.applyEdit only.
import { useCallback, useEffect, useMemo, useRef, useState, useSyncExternalStore, type DragEvent, type KeyboardEvent, type MouseEvent as ReactMouseEvent, type ClipboardEvent as ReactClipboardEvent } from "react";
import {
  ReactFlow,
  Controls,
  applyEdgeChanges,
  applyNodeChanges,
  useReactFlow,
  type Connection,
  type Edge,
  type EdgeChange,
  type IsValidConnection,
  type NodeChange,
  type OnSelectionChangeParams,
  type Viewport,
} from "@xyflow/react";
import type { ComponentSpec } from "../protocol";
import type { GraphHost, ModelDoc } from "../graph_api";
import type { PaneStore } from "./store";
import { baseName, findPort, indexSpecs } from "./specs";
import { buildModel, wiredOutlets, UNPLACED_LINE, type GraphModel } from "./model";
import { dropTarget, layout } from "./layout";
import { EMPTY_RUN, GraphCache, indexRun } from "./overlay";
import { LOW_ZOOM, nodeTypes } from "./nodes";
import { edgeTypes } from "./edges";
import { Palette, PALETTE_MIME } from "./palette";
import { Legend } from "./legend";
import { CANVAS_ZOOM, Overview } from "./overview";
import { Menu, type MenuItem } from "./menu";
import { ActionsContext, type AnyEdge, type AnyNode, type GraphActions } from "./types";
import * as edits from "./edits";
import * as commands from "./commands";

const EMPTY_DOC: ModelDoc = {};
/** Boxes beyond which only those in view are in the page (fewer are all there, always). */
const CULL_ABOVE = 150;

type Studio = { graphReady?: boolean; graphNodeCount?: number; graphStepCount?: number; graphFlow?: unknown };
function studio(): Studio {
  const w = window as unknown as { __studio?: Studio };
  w.__studio = w.__studio || {};
  return w.__studio;
}

function sameSet(a: ReadonlySet<string>, b: ReadonlySet<string>): boolean {
  if (a.size !== b.size) return false;
  for (const x of a) if (!b.has(x)) return false;
  return true;
}

export function GraphView({ store, specs, host }: { store: PaneStore; specs: readonly ComponentSpec[]; host: GraphHost }) {
  const { doc: givenDoc, structure, run, reveal } = useSyncExternalStore(store.subscribe, store.get);
  const doc = givenDoc ?? EMPTY_DOC;
  const rf = useReactFlow<AnyNode, AnyEdge>();
  const specIndex = useMemo(() => indexSpecs(specs), [specs]);
  const model = useMemo(() => buildModel(doc, structure, specIndex), [doc, structure, specIndex]);
  const [collapsed, setCollapsed] = useState<ReadonlySet<string>>(new Set());
  const lay = useMemo(() => layout(model, collapsed), [model, collapsed]);
  const runIdx = useMemo(() => (run ? indexRun(run) : EMPTY_RUN), [run]);
  const [selected, setSelected] = useState<ReadonlySet<string>>(new Set());
  const [selectedEdges, setSelectedEdges] = useState<ReadonlySet<string>>(new Set());
  const [selectedLine, setSelectedLine] = useState<string | null>(null);
  const [hint, setHint] = useState<string | null>(null);
  const [menu, setMenu] = useState<{ x: number; y: number; items: MenuItem[] } | null>(null);
  const [showPalette, setShowPalette] = useState(true);
  const [canvasMode, setCanvasMode] = useState(false);
  const cache = useRef(new GraphCache());
  const [nodes, setNodes] = useState<AnyNode[]>([]);
  const [edges, setEdges] = useState<AnyEdge[]>([]);
  const container = useRef<HTMLDivElement>(null);

  // the latest values, for callbacks that stay the same objects
  const live = useRef({ doc, model, lay, selected, selectedEdges, selectedLine, runIdx, host, canvasMode });
  live.current = { doc, model, lay, selected, selectedEdges, selectedLine, runIdx, host, canvasMode };

  // React Flow's nodes own the selection (a click, a rubber band); selRef mirrors it, and a
  // selection made here (a paste, a rename, reveal) is written into the nodes, never fed back
  // through state, so the two cannot chase each other.
  const selRef = useRef<ReadonlySet<string>>(new Set());
  const selEdgesRef = useRef<ReadonlySet<string>>(new Set());
  const pendingSelect = useRef<string[] | null>(null);
  const reported = useRef<string | null>(null);

  const rebuild = useCallback(() => {
    const l = live.current;
    setNodes(cache.current.buildNodes(l.model, l.lay, l.runIdx, selRef.current, l.selectedLine, l.canvasMode));
  }, []);

  useEffect(() => {
    const p = pendingSelect.current;
    if (p && p.every((n) => model.boxes.has(n))) {
      pendingSelect.current = null;
      selRef.current = new Set(p);
      // a box added, pasted or moved out of sight: bring it into view
      const r = p.length > 0 ? lay.boxes.get(p[p.length - 1]!) : undefined;
      const el = container.current?.querySelector(".react-flow");
      if (r && el) {
        const { x, y, zoom } = rf.getViewport();
        const sx = r.x * zoom + x;
        const sy = r.y * zoom + y;
        if (sx < 0 || sy < 0 || sx + r.w * zoom > el.clientWidth || sy + r.h * zoom > el.clientHeight)
          void rf.setCenter(r.x + r.w / 2, r.y + r.h / 2, { zoom, duration: 200 });
      }
    }
    setNodes(cache.current.buildNodes(model, lay, runIdx, selRef.current, selectedLine, canvasMode));
  }, [model, lay, runIdx, selectedLine, canvasMode, rf]);
  useEffect(() => {
    setEdges(cache.current.buildEdges(model, lay, runIdx, selEdgesRef.current));
  }, [model, lay, runIdx]);

  const selectBoxes = useCallback((names: readonly string[]) => {
    selRef.current = new Set(names);
    rebuild();
  }, [rebuild]);

  // watch every wired outlet
  const watched = useRef<string>("\u0000");
  useEffect(() => {
    if (!givenDoc) return;
    const outs = wiredOutlets(model);
    const key = outs.join("\n");
    if (key !== watched.current) {
      watched.current = key;
      host.watchOutlets(outs);
    }
  }, [model, givenDoc, host]);

  // first view, then ready
  const fitted = useRef(false);
  useEffect(() => {
    if (!givenDoc || nodes.length === 0) return;
    studio().graphNodeCount = model.componentCount;
    studio().graphFlow = rf; // for tests and debugging: React Flow's instance
    studio().graphStepCount = model.boxes.size;
    if (fitted.current) return;
    fitted.current = true;
    requestAnimationFrame(() => {
      if (model.boxes.size <= 80) void rf.fitView({ padding: 0.06, maxZoom: 1.1 });
      else void rf.setViewport({ x: 10, y: 10, zoom: 0.8 });
      requestAnimationFrame(() => {
        studio().graphReady = true;
      });
    });
  }, [nodes, givenDoc, model, rf]);

  // reveal: expand its line if collapsed, select it and centre on it (once per request)
  const revealed = useRef(0);
  useEffect(() => {
    if (!reveal || reveal.seq === revealed.current) return;
    const box = model.boxes.get(reveal.instance);
    if (!box) return;
    if (collapsed.has(box.line)) {
      setCollapsed((c) => {
        const n = new Set(c);
        n.delete(box.line);
        return n;
      });
      return; // runs again with the new layout
    }
    revealed.current = reveal.seq;
    const r = lay.boxes.get(reveal.instance);
    reported.current = reveal.instance;
    selectBoxes([reveal.instance]);
    if (r) void rf.setCenter(r.x + r.w / 2, r.y + r.h / 2, { zoom: Math.max(rf.getZoom(), 0.9), duration: 250 });
  }, [reveal, lay, model, collapsed, rf, selectBoxes]);

  const edit = useCallback((next: ModelDoc, label: string, select?: string[]) => {
    if (select) pendingSelect.current = select;
    live.current.host.applyEdit(next, label);
  }, []);

  const targetLine = useCallback((): string => {
    const l = live.current;
    if (l.selectedLine && l.selectedLine !== UNPLACED_LINE) return l.selectedLine;
    for (const s of l.selected) {
      const b = l.model.boxes.get(s);
      if (b && b.line !== UNPLACED_LINE) return b.line;
    }
    return l.model.lines.some((x) => x.name === "modification") ? "modification" : (l.model.lines[0]?.name ?? "modification");
  }, []);

  const addType = useCallback(
    (type: string, line?: string, before?: string | null) => {
      const l = live.current;
      const name = edits.uniqueName(l.doc, baseName(type));
      const where = line ?? targetLine();
      let next = edits.addComponent(l.doc, type, where, name);
      if (before) next = edits.moveStep(next, name, where, before);
      edit(next, `add ${name} (${type})`, [name]);
    },
    [edit, targetLine],
  );

  const actions = useMemo<GraphActions>(
    () => ({
      toggleBreakpoint(instance, remove) {
        const l = live.current;
        const has = l.runIdx.bp.has(instance);
        if (remove) {
          if (has) l.host.setBreakpoint(instance, false, true);
          return;
        }
        l.host.setBreakpoint(instance, has ? !l.runIdx.bp.get(instance) : true);
      },
      toggleBypass(instance) {
        const l = live.current;
        l.host.setBypass(instance, !l.runIdx.bypassed.has(instance));
      },
      rename(from, to) {
        const l = live.current;
        const why = edits.nameProblem(l.doc, to, from);
        if (why) return why;
        edit(edits.renameInstance(l.doc, from, to), `rename ${from} to ${to}`, [to]);
        return null;
      },
      inspect(instance, outlet) {
        live.current.host.inspectOutlet(instance, outlet);
      },
      toggleCollapse(line) {
        setCollapsed((c) => {
          const n = new Set(c);
          if (n.has(line)) n.delete(line);
          else n.add(line);
          return n;
        });
      },
      selectLine(line) {
        setSelectedLine((s) => (s === line ? null : line));
      },
    }),
    [edit],
  );

  const onNodesChange = useCallback((changes: NodeChange<AnyNode>[]) => {
    setNodes((ns) => {
      const next = applyNodeChanges(changes, ns);
      cache.current.adoptNodes(next);
      return next;
    });
  }, []);
  const onEdgesChange = useCallback((changes: EdgeChange<AnyEdge>[]) => {
    setEdges((es) => {
      const next = applyEdgeChanges(changes, es);
      cache.current.adoptEdges(next);
      return next;
    });
  }, []);

  const onSelectionChange = useCallback(({ nodes: ns, edges: es }: OnSelectionChangeParams) => {
    const boxes = new Set(ns.filter((n) => n.type === "box").map((n) => n.id));
    selRef.current = boxes;
    setSelected((s) => (sameSet(s, boxes) ? s : boxes));
    const wires = new Set(es.filter((e) => e.type === "wire").map((e) => e.id));
    selEdgesRef.current = wires;
    setSelectedEdges((s) => (sameSet(s, wires) ? s : wires));
    // the shell shows the first selected component; a control-flow step has no parameters
    const first = [...boxes].find((b) => !live.current.model.boxes.get(b)?.synthetic) ?? null;
    const one = first;
    if (one !== reported.current) {
      reported.current = one;
      // the shell may move the editor to the component and focus it: the keys (Delete, Ctrl+C,
      // Alt+Up...) are the graph's while the user works in it, so the focus comes back
      const el = container.current;
      const had = el !== null && el.contains(document.activeElement) ? (document.activeElement as HTMLElement) : null;
      live.current.host.select(one);
      if (had && el && !el.contains(document.activeElement)) (had.isConnected ? had : el).focus({ preventScroll: true });
    }
  }, []);

  // ---- connecting, with the type check live ----
  const whyNot = useCallback((c: Connection | Edge): string | null => {
    const m: GraphModel = live.current.model;
    const src = m.boxes.get(c.source);
    const tgt = m.boxes.get(c.target);
    if (!src || !tgt) return "connect the boxes of an expanded line";
    if (src.synthetic || tgt.synthetic) return "control-flow steps are edited in the model text";
    if (c.source === c.target) return "a component cannot feed itself";
    const out = findPort(src.outlets, c.sourceHandle ?? "");
    const inl = findPort(tgt.inlets, c.targetHandle ?? "");
    if (!out || !inl) return "connect an outlet to an inlet";
    if (out.type !== inl.type) return `${out.type} cannot feed ${inl.type} (${c.source}.${out.name} → ${c.target}.${inl.name})`;
    return null;
  }, []);
  const lastHint = useRef<string | null>(null);
  const isValidConnection = useCallback<IsValidConnection<AnyEdge>>(
    (c) => {
      const why = whyNot(c);
      if (why !== lastHint.current) {
        lastHint.current = why;
        setHint(why);
      }
      return why === null;
    },
    [whyNot],
  );
  const hintTimer = useRef<number | undefined>(undefined);
  const onConnectStart = useCallback(() => {
    window.clearTimeout(hintTimer.current);
    lastHint.current = null;
    setHint(null);
  }, []);
  const onConnectEnd = useCallback(() => {
    window.clearTimeout(hintTimer.current);
    hintTimer.current = window.setTimeout(() => {
      lastHint.current = null;
      setHint(null);
    }, 2500);
  }, []);
  const onConnect = useCallback(
    (c: Connection) => {
      if (whyNot(c) !== null || !c.sourceHandle || !c.targetHandle) return;
      const l = live.current;
      const ref = `${c.source}.${c.sourceHandle}`;
      const old = l.doc.components?.[c.target]?.inputs?.[c.targetHandle];
      if (old === ref) return;
      edit(edits.connect(l.doc, c.target, c.targetHandle, ref), `connect ${ref} to ${c.target}.${c.targetHandle}`);
    },
    [edit, whyNot],
  );

  // ---- moving a box by dragging it in or across the lanes ----
  const onNodeDragStop = useCallback(
    (_e: unknown, node: AnyNode) => {
      const l = live.current;
      if (node.type !== "box" || node.data.box.synthetic) return rebuild();
      const r = l.lay.boxes.get(node.id);
      const w = r?.w ?? 0;
      const h = r?.h ?? 0;
      const t = dropTarget(l.model, l.lay, node.position.x + w / 2, node.position.y + h / 2, node.id);
      if (t && t.line !== UNPLACED_LINE) {
        const next = edits.moveStep(l.doc, node.id, t.line, t.before);
        if (JSON.stringify(next.lines) !== JSON.stringify(l.doc.lines)) {
          edit(next, `move ${node.id} to ${t.line}`, [node.id]);
        }
      }
      rebuild();
    },
    [edit, rebuild],
  );

  // ---- keys and the context menu (commands.ts) ----
  const commandContext = useCallback(
    (): commands.CommandContext => ({ doc: live.current.doc, model: live.current.model, run: live.current.runIdx, host: live.current.host, edit }),
    [edit],
  );
  const onKeyDown = useCallback(
    (e: KeyboardEvent<HTMLDivElement>) => {
      const t = e.target as HTMLElement;
      if (t.tagName === "INPUT" || t.tagName === "TEXTAREA" || t.isContentEditable) return;
      const l = live.current;
      if (e.key === "Escape") {
        selectBoxes([]);
        setMenu(null);
        return;
      }
      if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "a") {
        selectBoxes([...l.model.boxes.values()].filter((b) => !b.synthetic).map((b) => b.name));
        e.preventDefault();
        return;
      }
      // the store's selection, not the state's: a key pressed right after a click sees it
      const boxes = rf
        .getNodes()
        .filter((n) => n.selected && n.type === "box" && !l.model.boxes.get(n.id)?.synthetic && l.doc.components?.[n.id])
        .map((n) => n.id);
      const wires = rf
        .getEdges()
        .filter((x) => x.selected && x.type === "wire")
        .map((x) => x.id);
      if (commands.onKey(commandContext(), e, boxes, wires, l.selectedLine)) e.preventDefault();
    },
    [commandContext, selectBoxes, rf],
  );

  // the system clipboard's text when the graph's own clipboard is empty (copied in another tab)
  const onPaste = useCallback(
    (e: ReactClipboardEvent<HTMLDivElement>) => {
      const t = e.target as HTMLElement;
      if (t.tagName === "INPUT" || t.tagName === "TEXTAREA" || t.isContentEditable) return;
      const clip = commands.clipFromText(e.clipboardData.getData("text/plain"));
      if (!clip) return;
      e.preventDefault();
      commands.paste(commandContext(), targetLine(), clip);
    },
    [commandContext, targetLine],
  );

  const onNodeContextMenu = useCallback(
    (e: ReactMouseEvent, node: AnyNode) => {
      if (node.type !== "box") return;
      e.preventDefault();
      const name = node.id;
      const rename = () => {
        const to = window.prompt(`Rename ${name} to`, name);
        if (to !== null && to.trim() !== name) {
          const why = actions.rename(name, to.trim());
          if (why) setHint(why);
        }
      };
      const items = commands.boxMenu(commandContext(), name, rename);
      const rect = container.current!.getBoundingClientRect();
      if (items.length > 0) setMenu({ x: e.clientX - rect.left, y: e.clientY - rect.top, items });
    },
    [actions, commandContext],
  );

  // ---- palette drops ----
  const onDragOver = useCallback((e: DragEvent) => {
    if (e.dataTransfer.types.includes(PALETTE_MIME)) {
      e.preventDefault();
      e.dataTransfer.dropEffect = "copy";
    }
  }, []);
  const onDrop = useCallback(
    (e: DragEvent) => {
      const type = e.dataTransfer.getData(PALETTE_MIME);
      if (!type) return;
      e.preventDefault();
      const l = live.current;
      const p = rf.screenToFlowPosition({ x: e.clientX, y: e.clientY });
      const t = dropTarget(l.model, l.lay, p.x, p.y, null);
      addType(type, t && t.line !== UNPLACED_LINE ? t.line : undefined, t?.before ?? null);
    },
    [rf, addType],
  );

  const low = useRef<boolean | null>(null);
  const far = useRef(false);
  const onMove = useCallback((_e: unknown, vp: Viewport) => {
    const isLow = vp.zoom < LOW_ZOOM;
    if (isLow !== low.current) {
      low.current = isLow;
      container.current?.classList.toggle("mm-low", isLow);
    }
    const isFar = vp.zoom < CANVAS_ZOOM;
    if (isFar !== far.current) {
      far.current = isFar;
      setCanvasMode(isFar);
    }
  }, []);
  // on the overview canvas, a click on a box brings it close and selects it
  const onPaneClick = useCallback(
    (e: ReactMouseEvent) => {
      if (!far.current) return;
      const p = rf.screenToFlowPosition({ x: e.clientX, y: e.clientY });
      for (const [name, r] of live.current.lay.boxes)
        if (p.x >= r.x && p.x <= r.x + r.w && p.y >= r.y && p.y <= r.y + r.h) {
          selectBoxes([name]);
          void rf.setCenter(r.x + r.w / 2, r.y + r.h / 2, { zoom: 0.9, duration: 250 });
          return;
        }
    },
    [rf, selectBoxes],
  );

  const line = targetLine();
  return (
    <ActionsContext.Provider value={actions}>
      <div className={"mm-graph" + (showPalette ? "" : " mm-nopalette")} ref={container} tabIndex={0} onKeyDown={onKeyDown} onPaste={onPaste} data-testid="graph">
        {showPalette && <Palette specs={specs} targetLine={line} onAdd={addType} />}
        <div className="mm-flow" onDragOver={onDragOver} onDrop={onDrop}>
          <ReactFlow<AnyNode, AnyEdge>
            nodes={nodes}
            edges={edges}
            nodeTypes={nodeTypes}
            edgeTypes={edgeTypes}
            onNodesChange={onNodesChange}
            onEdgesChange={onEdgesChange}
            onSelectionChange={onSelectionChange}
            onConnect={onConnect}
            onConnectStart={onConnectStart}
            onConnectEnd={onConnectEnd}
            isValidConnection={isValidConnection}
            onNodeDragStop={onNodeDragStop}
            onNodeContextMenu={onNodeContextMenu}
            onMove={onMove}
            onPaneClick={onPaneClick}
            onInit={(inst) => onMove(null, inst.getViewport())}
            onlyRenderVisibleElements={model.boxes.size > CULL_ABOVE}
            minZoom={0.05}
            maxZoom={2.5}
            deleteKeyCode={null}
            disableKeyboardA11y
            connectOnClick={false}
            zoomOnDoubleClick={false}
            elevateNodesOnSelect={false}
            nodeDragThreshold={4}
            selectionKeyCode="Shift"
            multiSelectionKeyCode={["Meta", "Control"]}
            proOptions={{ hideAttribution: true }}
            colorMode="dark"
          >
            <Controls showInteractive={false} position="bottom-right" />
          </ReactFlow>
          <Overview model={model} lay={lay} run={runIdx} selected={selected} active={canvasMode} />
          {hint && (
            <div className="mm-toast" data-testid="graph-hint">
              {hint}
            </div>
          )}
          <button className="mm-palette-toggle" onClick={() => setShowPalette((s) => !s)} title="show or hide the palette">
            {showPalette ? "◂ palette" : "▸ palette"}
          </button>
          <Legend model={model} />
        </div>
        {menu && <Menu x={menu.x} y={menu.y} items={menu.items} onClose={() => setMenu(null)} />}
      </div>
    </ActionsContext.Provider>
  );
}
