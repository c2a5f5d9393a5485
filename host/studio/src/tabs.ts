// Tabs over one pane: a bar of buttons and a body per tab, one shown at a time.

import { el } from "./dom";

export interface Tabs<Name extends string> {
  /** Shows `name`'s body, marks its button. */
  show(name: Name): void;
  body(name: Name): HTMLElement;
}

/** `tabs`: name -> button label; the first is shown. Buttons have data-testid "tab-NAME", bodies "tab-body-NAME". */
export function makeTabs<Name extends string>(pane: HTMLElement, tabs: Record<Name, string>, bodyClass: string): Tabs<Name> {
  const bar = pane.appendChild(el("div", { class: "pane-bar tabs" }));
  const names = Object.keys(tabs) as Name[];
  const buttons = new Map<Name, HTMLElement>();
  const bodies = new Map<Name, HTMLElement>();
  for (const name of names) buttons.set(name, bar.appendChild(el("button", { class: "tab", "data-testid": `tab-${name}` }, tabs[name])));
  for (const name of names) bodies.set(name, pane.appendChild(el("div", { class: bodyClass, "data-testid": `tab-body-${name}` })));
  const result: Tabs<Name> = {
    show(name) {
      for (const n of names) {
        bodies.get(n)!.hidden = n !== name;
        buttons.get(n)!.classList.toggle("active", n === name);
      }
    },
    body: (name) => bodies.get(name)!,
  };
  for (const name of names) buttons.get(name)!.onclick = () => result.show(name);
  if (names[0] !== undefined) result.show(names[0]);
  return result;
}
