// The library pane (docs/studio.md, "The library"): search the library's entries, preview one as
// a small graph, insert it into a line of the model, publish a line of the model, and write out a
// line that names an entry. The server does the work (the same code as `morphomap library`); the
// page asks and shows. Drafts are saved by the server on every edit that changes a line.

import type { ClientMessage, LibraryEntriesMessage, LibraryEntry, LibraryEntryRow, LibraryLineContent, LibrarySavedMessage } from "./protocol";
import { clear, el } from "./dom";
import { drawLinePreview } from "./library_preview";

export interface LibraryPaneHost {
  send(msg: ClientMessage): number;
  /** Before a request that changes the text: the editor's pending edit goes first. */
  flush(): void;
}

/** The model's lines as the pane needs them: name -> the entry it names, or null (steps). */
export type ModelLines = Record<string, string | null>;

const SEARCH_DELAY_MS = 200;

export class LibraryPane {
  private readonly search: HTMLInputElement;
  private readonly drafts: HTMLInputElement;
  private readonly where: HTMLElement;
  private readonly list: HTMLElement;
  private readonly detail: HTMLElement;
  private readonly publishBox: HTMLElement;
  private readonly references: HTMLElement;
  private readonly status: HTMLElement;
  private rows: LibraryEntryRow[] = [];
  private selected: { name: string; version: number } | null = null;
  private lines: ModelLines = {};
  private searchTimer: number | undefined;
  private enabled = false;
  /** For the tests: the last entries listed, the entry previewed and the last save seen. */
  lastEntries: LibraryEntryRow[] = [];
  lastShown: LibraryEntry | null = null;
  lastSaved: LibrarySavedMessage | null = null;

  constructor(container: HTMLElement, private readonly host: LibraryPaneHost) {
    container.classList.add("library");
    const bar = container.appendChild(el("div", { class: "library-bar" }));
    this.search = bar.appendChild(el("input", { type: "search", placeholder: "search names, docs, component types", "data-testid": "library-search" }));
    const draftsLabel = bar.appendChild(el("label", { class: "library-drafts", title: "the draft versions the studio saves as you edit a line" }));
    this.drafts = draftsLabel.appendChild(el("input", { type: "checkbox", "data-testid": "library-drafts" }));
    draftsLabel.append(" drafts");
    this.where = container.appendChild(el("div", { class: "sub library-where" }));
    this.list = container.appendChild(el("div", { class: "library-list", "data-testid": "library-list" }));
    this.detail = container.appendChild(el("div", { class: "library-detail", "data-testid": "library-detail" }));
    this.references = container.appendChild(el("div", { class: "library-references" }));
    this.publishBox = container.appendChild(el("div", { class: "library-publish" }));
    this.status = container.appendChild(el("div", { class: "sub library-status", "data-testid": "library-status" }));
    this.search.oninput = () => this.searchSoon();
    this.drafts.onchange = () => this.refresh();
    this.setLibrary(undefined, "");
  }

  /** From hello: the library file (undefined: the studio has none) and this model's draft names. */
  setLibrary(file: string | undefined, draftPrefix: string): void {
    this.enabled = file !== undefined;
    this.where.textContent = file ? `library: ${file}` : "no library (the studio was started with --no-library)";
    this.where.title = draftPrefix ? `this model's drafts are named ${draftPrefix}/LINE` : "";
    this.search.disabled = this.drafts.disabled = !this.enabled;
    this.renderPublish();
    if (this.enabled) this.refresh();
  }

  /** The model's lines changed (a model message). */
  setModelLines(lines: ModelLines): void {
    if (JSON.stringify(lines) === JSON.stringify(this.lines)) return;
    this.lines = lines;
    this.renderReferences();
    this.renderPublish();
    this.renderDetailActions();
  }

  refresh(): void {
    if (!this.enabled) return;
    const text = this.search.value.trim();
    this.host.send({ type: "library_list", ...(text ? { text } : {}), ...(this.drafts.checked ? { drafts: true } : {}) });
  }

  entries(m: LibraryEntriesMessage): void {
    this.lastEntries = m.entries;
    this.rows = m.entries;
    this.renderList();
  }

  shown(entry: LibraryEntry): void {
    this.lastShown = entry;
    this.selected = { name: entry.name, version: entry.version };
    this.renderList();
    this.renderDetail(entry);
  }

  saved(m: LibrarySavedMessage): void {
    this.lastSaved = m;
    const published = m.entries.filter((e) => !e.draft);
    const drafts = m.entries.filter((e) => e.draft);
    if (published.length) this.say(`published ${published.map((e) => `${e.name}@${e.version}`).join(", ")}`);
    else if (drafts.length) this.say(`draft saved: ${drafts.map((e) => `${e.name}@${e.version}`).join(", ")}`);
    this.refresh();
  }

  private say(text: string): void {
    this.status.textContent = text;
  }

  private searchSoon(): void {
    window.clearTimeout(this.searchTimer);
    this.searchTimer = window.setTimeout(() => this.refresh(), SEARCH_DELAY_MS);
  }

  /** One row per name (its newest version listed), the versions in the preview. */
  private renderList(): void {
    clear(this.list);
    const newest = new Map<string, LibraryEntryRow>();
    for (const r of this.rows) {
      const had = newest.get(r.name);
      if (!had || r.version > had.version) newest.set(r.name, r);
    }
    if (newest.size === 0) {
      this.list.appendChild(el("div", { class: "hint" }, this.search.value.trim() ? "No entry matches." : "The library is empty: publish a line below, or `morphomap library import BUNDLE`."));
      return;
    }
    for (const r of newest.values()) {
      const row = this.list.appendChild(el("div", { class: "library-row", "data-testid": `library-entry-${r.name}`, tabindex: "0" }));
      if (this.selected?.name === r.name) row.classList.add("selected");
      const head = row.appendChild(el("div", { class: "library-row-head" }));
      head.appendChild(el("span", { class: "library-name" }, `${r.name}@${r.version}`));
      head.appendChild(el("span", { class: `library-kind${r.draft ? " draft" : ""}` }, r.draft ? `${r.kind} · draft` : r.kind));
      if (r.doc) row.appendChild(el("div", { class: "library-doc" }, r.doc.split("\n")[0] ?? ""));
      row.appendChild(el("div", { class: "sub" }, r.types));
      const open = () => this.host.send({ type: "library_show", name: r.name, version: r.version });
      row.onclick = open;
      row.onkeydown = (e) => {
        if (e.key === "Enter") open();
      };
    }
  }

  private versionsOf(name: string): number[] {
    return this.rows.filter((r) => r.name === name).map((r) => r.version).sort((a, b) => a - b);
  }

  private renderDetail(e: LibraryEntry): void {
    clear(this.detail);
    const head = this.detail.appendChild(el("div", { class: "library-detail-head" }));
    head.appendChild(el("span", { class: "library-name" }, e.name));
    const versions = this.versionsOf(e.name);
    const pick = head.appendChild(el("select", { "data-testid": "library-version", title: "the versions of this entry" }));
    for (const v of versions.length ? versions : [e.version]) {
      const o = pick.appendChild(el("option", { value: String(v) }, `@${v}`));
      if (v === e.version) o.selected = true;
    }
    pick.onchange = () => this.host.send({ type: "library_show", name: e.name, version: Number(pick.value) });
    head.appendChild(el("span", { class: "sub" }, ` ${e.kind}${e.draft ? " · draft" : ""} · ${e.author} · ${e.created}`));
    if (e.doc) this.detail.appendChild(el("div", { class: "library-doc" }, e.doc));
    const packs = Object.entries(e.packs).map(([p, v]) => `${p} ${v}`).join(", ");
    this.detail.appendChild(el("div", { class: "sub" }, `needs ${packs || "no pack"} · hash ${e.hash}${e.source.line ? ` · from line ${e.source.line} of ${e.source.model}` : ""}`));
    if (e.kind === "line") {
      const content = e.content as unknown as LibraryLineContent;
      this.detail.appendChild(el("div", { class: "library-graph" })).appendChild(drawLinePreview(content));
      const ins = content.ports?.in ?? [];
      if (ins.length) this.detail.appendChild(el("div", { class: "sub" }, `reads from the model: ${ins.map((p) => p.name).join(", ")}`));
    } else {
      this.detail.appendChild(el("div", { class: "hint" }, "A whole model: open it with `morphomap library show --json`."));
    }
    this.detail.appendChild(el("div", { class: "library-actions" }));
    this.renderDetailActions();
  }

  /** Insert into [line] with prefix [..]: only for a line entry. */
  private renderDetailActions(): void {
    const box = this.detail.querySelector<HTMLElement>(".library-actions");
    const e = this.lastShown;
    if (!box || !e) return;
    clear(box);
    if (e.kind !== "line") return;
    const lineNames = Object.keys(this.lines);
    const into = el("select", { "data-testid": "library-insert-line", title: "the line its steps are appended to" });
    for (const l of lineNames) into.appendChild(el("option", { value: l }, l));
    if (lineNames.includes(e.source.line)) into.value = e.source.line;
    const prefix = el("input", { type: "text", size: "6", placeholder: "prefix", title: "put before a name the model already has", "data-testid": "library-insert-prefix" });
    const go = el("button", { "data-testid": "library-insert" }, "Insert");
    go.onclick = () => {
      this.host.flush();
      const p = prefix.value.trim();
      this.host.send({ type: "library_insert", name: e.name, version: e.version, line: into.value, ...(p ? { prefix: p } : {}) });
      this.say(`inserting ${e.name}@${e.version} into ${into.value}…`);
    };
    box.append("Insert into ", into, " ", prefix, " ", go);
  }

  /** The lines that name an entry, each with Write out (so its components can be changed). */
  private renderReferences(): void {
    clear(this.references);
    const named = Object.entries(this.lines).filter(([, ref]) => ref !== null);
    if (!named.length) return;
    this.references.appendChild(el("div", { class: "sub" }, "Lines that name a library entry:"));
    for (const [line, ref] of named) {
      const row = this.references.appendChild(el("div", { class: "library-reference" }));
      const out = el("button", { "data-testid": `library-write-out-${line}`, title: "replace the name by the entry's components and steps, to change them" }, "Write out");
      out.onclick = () => {
        this.host.flush();
        this.host.send({ type: "library_write_out", line });
      };
      row.append(el("span", { class: "library-name" }, line), ` = ${ref ?? ""} `, out);
    }
  }

  /** Publish [line] as [name] with [doc]. */
  private renderPublish(): void {
    clear(this.publishBox);
    if (!this.enabled) return;
    const lineNames = Object.entries(this.lines).filter(([, ref]) => ref === null).map(([l]) => l);
    const line = el("select", { "data-testid": "library-publish-line" });
    for (const l of lineNames) line.appendChild(el("option", { value: l }, l));
    const name = el("input", { type: "text", size: "12", placeholder: "entry name", "data-testid": "library-publish-name" });
    const doc = el("input", { type: "text", placeholder: "what it does", "data-testid": "library-publish-doc" });
    const go = el("button", { "data-testid": "library-publish" }, "Publish");
    go.onclick = () => {
      const n = name.value.trim() || line.value;
      if (!n || /[@\s]/.test(n)) {
        this.say("an entry's name has no '@' and no spaces");
        return;
      }
      this.host.flush();
      this.host.send({ type: "library_publish", line: line.value, name: n, ...(doc.value.trim() ? { doc: doc.value.trim() } : {}) });
    };
    this.publishBox.append(el("div", { class: "sub" }, "Publish a line of this model:"), line, " as ", name, " ", doc, " ", go);
  }
}
