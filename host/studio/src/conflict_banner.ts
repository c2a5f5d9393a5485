// The model file changed on disk while the editor has unsaved edits: keep mine, take theirs, or
// show both. Edits are never dropped silently.

import { clear, el } from "./dom";

export interface ConflictChoices {
  keepMine(): void;
  takeTheirs(text: string): void;
}

export class ConflictBanner {
  constructor(private readonly root: HTMLElement) {
    root.classList.add("banner");
    root.hidden = true;
  }

  hide(): void {
    this.root.hidden = true;
    clear(this.root);
  }

  /** A plain message with an optional action (e.g. "save anyway"). */
  message(text: string, action?: { label: string; run(): void }): void {
    clear(this.root);
    this.root.hidden = false;
    this.root.appendChild(el("span", {}, text));
    if (action) {
      const b = this.root.appendChild(el("button", {}, action.label));
      b.onclick = () => {
        this.hide();
        action.run();
      };
    }
    const close = this.root.appendChild(el("button", { title: "dismiss" }, "×"));
    close.onclick = () => this.hide();
  }

  conflict(file: string, mine: string, theirs: string, choices: ConflictChoices): void {
    clear(this.root);
    this.root.hidden = false;
    this.root.dataset["testid"] = "conflict";
    this.root.appendChild(el("span", {}, `${file || "The model file"} changed on disk, and the editor has unsaved edits.`));
    const keep = this.root.appendChild(el("button", { title: "keep the editor's text; saving will overwrite the file" }, "keep mine"));
    const take = this.root.appendChild(el("button", { title: "replace the editor's text by the file's (Ctrl+Z brings yours back)" }, "take theirs"));
    const both = this.root.appendChild(el("button", { title: "show both texts side by side" }, "show both"));
    keep.onclick = () => {
      this.hide();
      choices.keepMine();
    };
    take.onclick = () => {
      this.hide();
      choices.takeTheirs(theirs);
    };
    both.onclick = () => this.showBoth(mine, theirs, choices);
  }

  private showBoth(mine: string, theirs: string, choices: ConflictChoices): void {
    const overlay = document.body.appendChild(el("div", { class: "overlay" }));
    const box = overlay.appendChild(el("div", { class: "compare" }));
    const cols = box.appendChild(el("div", { class: "compare-cols" }));
    const a = cols.appendChild(el("div", {}, el("div", { class: "sub" }, "mine (the editor)")));
    a.appendChild(el("pre", {}, mine));
    const b = cols.appendChild(el("div", {}, el("div", { class: "sub" }, "theirs (on disk)")));
    b.appendChild(el("pre", {}, theirs));
    const bar = box.appendChild(el("div", { class: "compare-bar" }));
    const keep = bar.appendChild(el("button", {}, "keep mine"));
    const take = bar.appendChild(el("button", {}, "take theirs"));
    const close = bar.appendChild(el("button", {}, "close (decide later)"));
    keep.onclick = () => {
      overlay.remove();
      this.hide();
      choices.keepMine();
    };
    take.onclick = () => {
      overlay.remove();
      this.hide();
      choices.takeTheirs(theirs);
    };
    close.onclick = () => overlay.remove();
  }
}
