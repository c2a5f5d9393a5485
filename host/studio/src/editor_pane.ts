// The script editor: CodeMirror 6 on the model JSON. The server's problems are shown at their
// JSON pointers; the whole text goes to the server as `edit`, debounced, as the user types.
// Every change from elsewhere (graph, set_param, reload, take theirs) is ONE transaction, so the
// editor's history undoes text and graph edits alike.

import { EditorState, Annotation, Transaction, type Extension } from "@codemirror/state";
import {
  EditorView, keymap, lineNumbers, highlightActiveLine, highlightActiveLineGutter, drawSelection,
  dropCursor, rectangularSelection, crosshairCursor, highlightSpecialChars,
} from "@codemirror/view";
import { defaultKeymap, history, historyKeymap, indentWithTab, undo, redo } from "@codemirror/commands";
import { json } from "@codemirror/lang-json";
import {
  bracketMatching, foldGutter, foldKeymap, indentOnInput, syntaxHighlighting, defaultHighlightStyle,
} from "@codemirror/language";
import { autocompletion, closeBrackets, closeBracketsKeymap, completionKeymap } from "@codemirror/autocomplete";
import { highlightSelectionMatches, searchKeymap } from "@codemirror/search";
import { lintGutter, setDiagnostics, lintKeymap, type Diagnostic } from "@codemirror/lint";
import type { Problem } from "./protocol";
import { locatePointer, pathAt } from "./json_pointer_locate";
import { modelCompletion, modelHover, type SpecIndex } from "./model_assist";

/** Marks a transaction that came from elsewhere (server or graph): no edit echo is needed for server text. */
const origin = Annotation.define<"server" | "graph" | "theirs">();

export interface EditorCallbacks {
  /** the user changed the text (debounced); also after a graph edit (immediately) */
  edited(text: string): void;
  /** the dirty mark changed */
  dirtyChanged(dirty: boolean): void;
  /** the cursor moved into /components/NAME */
  cursorInstance(instance: string | null): void;
}

export class EditorPane {
  readonly view: EditorView;
  private savedText = "";
  private timer: number | undefined;
  private lastDirty = false;
  private lastCursorInstance: string | null = null;
  diagnostics: Diagnostic[] = [];

  constructor(parent: HTMLElement, index: SpecIndex, private readonly cb: EditorCallbacks, private readonly debounceMs = 300) {
    parent.classList.add("editor");
    const extensions: Extension[] = [
      lineNumbers(), highlightActiveLineGutter(), highlightSpecialChars(), history(), foldGutter(),
      drawSelection(), dropCursor(), EditorState.allowMultipleSelections.of(true), indentOnInput(),
      syntaxHighlighting(defaultHighlightStyle, { fallback: true }), bracketMatching(), closeBrackets(),
      autocompletion({ override: [modelCompletion(index)], activateOnTyping: true }),
      rectangularSelection(), crosshairCursor(), highlightActiveLine(), highlightSelectionMatches(),
      keymap.of([
        ...closeBracketsKeymap, ...defaultKeymap, ...searchKeymap, ...historyKeymap, ...foldKeymap,
        ...completionKeymap, ...lintKeymap, indentWithTab,
      ]),
      json(), lintGutter(), modelHover(index),
      EditorView.updateListener.of((u) => {
        if (u.docChanged) this.onDocChanged(u.transactions);
        if (u.selectionSet || u.docChanged) this.onCursor();
      }),
      EditorView.theme({ "&": { height: "100%" }, ".cm-scroller": { overflow: "auto" } }),
    ];
    this.view = new EditorView({ state: EditorState.create({ doc: "", extensions }), parent });
  }

  get text(): string {
    return this.view.state.doc.toString();
  }

  get dirty(): boolean {
    return this.text !== this.savedText;
  }

  /** Replaces the text as one transaction (a minimal change: the common prefix and suffix kept). */
  setText(text: string, from: "server" | "graph" | "theirs", userEvent = "input.replace"): void {
    const old = this.text;
    if (old === text) return;
    let start = 0;
    const max = Math.min(old.length, text.length);
    while (start < max && old.charCodeAt(start) === text.charCodeAt(start)) ++start;
    let endOld = old.length;
    let endNew = text.length;
    while (endOld > start && endNew > start && old.charCodeAt(endOld - 1) === text.charCodeAt(endNew - 1)) {
      --endOld;
      --endNew;
    }
    this.view.dispatch({
      changes: { from: start, to: endOld, insert: text.slice(start, endNew) },
      annotations: [origin.of(from), Transaction.userEvent.of(userEvent), Transaction.addToHistory.of(true)],
      scrollIntoView: false,
    });
  }

  /** The text as it is on disk now (a load, a save, a reload): the dirty mark goes. */
  /** One step back or forward in the history that holds text and graph edits alike. */
  undo(): void {
    undo(this.view);
  }
  redo(): void {
    redo(this.view);
  }

  markSaved(text: string): void {
    this.savedText = text;
    this.emitDirty();
  }

  /** The server's problems, placed at their pointers. */
  setProblems(problems: Problem[]): void {
    const state = this.view.state;
    const diags: Diagnostic[] = [];
    for (const p of problems) {
      const loc = locatePointer(state, p.pointer);
      const from = loc ? loc.from : 0;
      const to = loc ? Math.max(loc.to, from) : Math.min(1, state.doc.length);
      diags.push({
        from, to, severity: "error", source: p.pointer || "/",
        message: loc && !loc.exact ? `${p.message} (at ${p.pointer})` : p.message,
      });
    }
    this.diagnostics = diags;
    this.view.dispatch(setDiagnostics(state, diags));
  }

  /** Selects and scrolls to what a pointer names (from the log, a box). */
  revealPointer(pointer: string): void {
    const loc = locatePointer(this.view.state, pointer);
    if (!loc) return;
    this.view.dispatch({
      selection: { anchor: loc.from, head: loc.to },
      effects: EditorView.scrollIntoView(loc.from, { y: "start", yMargin: 48 }),
    });
    this.view.focus();
  }

  /** Sends the pending edit now (before a save or a parameter change). */
  flush(): void {
    if (this.timer !== undefined) {
      window.clearTimeout(this.timer);
      this.timer = undefined;
      this.cb.edited(this.text);
    }
  }

  private onDocChanged(trs: readonly Transaction[]): void {
    const kinds = trs.map((t) => t.annotation(origin)).filter((k) => k !== undefined);
    const fromServer = kinds.length === trs.filter((t) => t.docChanged).length && kinds.every((k) => k === "server");
    if (!fromServer) {
      const immediate = kinds.includes("graph") || kinds.includes("theirs") || trs.some((t) => t.isUserEvent("undo") || t.isUserEvent("redo"));
      if (this.timer !== undefined) window.clearTimeout(this.timer);
      if (immediate) {
        this.timer = undefined;
        this.cb.edited(this.text);
      } else {
        this.timer = window.setTimeout(() => {
          this.timer = undefined;
          this.cb.edited(this.text);
        }, this.debounceMs);
      }
    }
    this.emitDirty();
  }

  private emitDirty(): void {
    const d = this.dirty;
    if (d !== this.lastDirty) {
      this.lastDirty = d;
      this.cb.dirtyChanged(d);
    }
  }

  private onCursor(): void {
    const p = pathAt(this.view.state, this.view.state.selection.main.head).path;
    const inst = p[0] === "components" && p.length >= 2 ? String(p[1]) : null;
    if (inst !== this.lastCursorInstance) {
      this.lastCursorInstance = inst;
      this.cb.cursorInstance(inst);
    }
  }
}
