// Resizable panes: a splitter between two flex children sets the first one's size as a
// percentage of their container; sizes are kept in localStorage.

const KEY = "morphomap-studio-layout";

function loadSizes(): Record<string, number> {
  try {
    const v: unknown = JSON.parse(localStorage.getItem(KEY) ?? "{}");
    return v && typeof v === "object" ? (v as Record<string, number>) : {};
  } catch {
    return {};
  }
}

function saveSize(name: string, pct: number): void {
  const sizes = loadSizes();
  sizes[name] = pct;
  try {
    localStorage.setItem(KEY, JSON.stringify(sizes));
  } catch {
    /* storage full or denied: sizes are not kept */
  }
}

/**
 * Makes `splitter` resize `first` within `container`; "row": side by side, "column": stacked.
 * `name` keys the size kept in localStorage.
 */
export function makeSplitter(name: string, splitter: HTMLElement, first: HTMLElement, container: HTMLElement, direction: "row" | "column", defaultPct: number): void {
  const apply = (pct: number) => {
    const p = Math.min(90, Math.max(10, pct));
    first.style.flex = `0 0 ${p}%`;
    return p;
  };
  apply(loadSizes()[name] ?? defaultPct);
  splitter.classList.add("splitter", direction === "row" ? "splitter-v" : "splitter-h");
  splitter.setAttribute("role", "separator");
  splitter.title = "drag to resize; double-click to reset";
  splitter.addEventListener("pointerdown", (ev) => {
    ev.preventDefault();
    splitter.setPointerCapture(ev.pointerId);
    document.body.classList.add("resizing");
    const rect = container.getBoundingClientRect();
    const move = (e: PointerEvent) => {
      const pct = direction === "row" ? ((e.clientX - rect.left) / rect.width) * 100 : ((e.clientY - rect.top) / rect.height) * 100;
      const p = apply(pct);
      saveSize(name, p);
      window.dispatchEvent(new Event("resize"));
    };
    const up = () => {
      splitter.removeEventListener("pointermove", move);
      splitter.removeEventListener("pointerup", up);
      document.body.classList.remove("resizing");
    };
    splitter.addEventListener("pointermove", move);
    splitter.addEventListener("pointerup", up);
  });
  splitter.addEventListener("dblclick", () => saveSize(name, apply(defaultPct)));
}
