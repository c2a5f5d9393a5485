// JSON pointers <-> places in the model text, through @codemirror/lang-json's syntax tree (so
// they work on text that does not parse as a whole). A pointer to a missing key falls back to its
// nearest existing parent.

import { ensureSyntaxTree, syntaxTree } from "@codemirror/language";
import type { EditorState } from "@codemirror/state";
import type { SyntaxNode } from "@lezer/common";

export interface Located {
  from: number;
  to: number;
  /** the whole pointer was found (false: a parent stands in for a missing key) */
  exact: boolean;
  /** the value node found (or the parent standing in) */
  node: SyntaxNode;
}

export function parsePointer(pointer: string): string[] {
  if (pointer === "" || pointer === "/") return [];
  const body = pointer.startsWith("/") ? pointer.slice(1) : pointer;
  return body.split("/").map((t) => t.replace(/~1/g, "/").replace(/~0/g, "~"));
}

export function makePointer(path: readonly (string | number)[]): string {
  return path.map((t) => "/" + String(t).replace(/~/g, "~0").replace(/\//g, "~1")).join("");
}

/** The text of a JSON string literal node, decoded (or its raw text if it does not decode). */
export function stringValue(state: EditorState, node: SyntaxNode): string {
  const raw = state.sliceDoc(node.from, node.to);
  try {
    const v: unknown = JSON.parse(raw);
    return typeof v === "string" ? v : raw;
  } catch {
    return raw.replace(/^"/, "").replace(/"$/, "");
  }
}

function fullTree(state: EditorState) {
  return ensureSyntaxTree(state, state.doc.length, 200) ?? syntaxTree(state);
}

function topValue(state: EditorState): SyntaxNode | null {
  const top = fullTree(state).topNode;
  for (let c = top.firstChild; c; c = c.nextSibling) if (!c.type.isError) return c;
  return null;
}

function isValueNode(n: SyntaxNode): boolean {
  return ["Object", "Array", "String", "Number", "True", "False", "Null"].includes(n.name);
}

/** The value of a Property node (after its name and colon). */
export function propertyValue(prop: SyntaxNode): SyntaxNode | null {
  for (let c = prop.firstChild?.nextSibling ?? null; c; c = c.nextSibling) if (isValueNode(c)) return c;
  return null;
}

export function propertyOf(state: EditorState, object: SyntaxNode, key: string): SyntaxNode | null {
  let found: SyntaxNode | null = null;
  for (let c = object.firstChild; c; c = c.nextSibling) {
    if (c.name !== "Property") continue;
    const name = c.getChild("PropertyName");
    if (name && stringValue(state, name) === key) found = c; // the last one wins, as in JSON.parse
  }
  return found;
}

export function arrayItems(array: SyntaxNode): SyntaxNode[] {
  const out: SyntaxNode[] = [];
  for (let c = array.firstChild; c; c = c.nextSibling) if (isValueNode(c)) out.push(c);
  return out;
}

/** The node a JSON pointer names, or its nearest existing parent. */
export function locatePointer(state: EditorState, pointer: string): Located | null {
  let node = topValue(state);
  if (!node) return null;
  let nameNode: SyntaxNode | null = null;
  for (const token of parsePointer(pointer)) {
    let next: SyntaxNode | null = null;
    let nextName: SyntaxNode | null = null;
    if (node.name === "Object") {
      const prop = propertyOf(state, node, token);
      if (prop) {
        next = propertyValue(prop);
        nextName = prop.getChild("PropertyName");
        if (!next && nextName) return { from: nextName.from, to: nextName.to, exact: false, node: prop };
      }
    } else if (node.name === "Array" && /^\d+$/.test(token)) {
      next = arrayItems(node)[Number(token)] ?? null;
    }
    if (!next) return markOf(state, node, nameNode, false);
    node = next;
    nameNode = nextName;
  }
  return markOf(state, node, nameNode, true);
}

/** What to underline: a scalar itself; for an object or array its key (or its first line). */
function markOf(state: EditorState, node: SyntaxNode, nameNode: SyntaxNode | null, exact: boolean): Located {
  if (node.name === "Object" || node.name === "Array") {
    if (nameNode) return { from: nameNode.from, to: nameNode.to, exact, node };
    const line = state.doc.lineAt(node.from);
    return { from: node.from, to: Math.min(node.to, Math.max(node.from + 1, line.to)), exact, node };
  }
  return { from: node.from, to: node.to, exact, node };
}

export interface PathAt {
  /** keys and indexes from the top value to the innermost value containing pos */
  path: (string | number)[];
  /** pos is inside a property name (path ends with that property's key) */
  inKey: boolean;
  /** pos is inside a string value */
  inString: boolean;
  /** the string or property-name node at pos, if any */
  node: SyntaxNode | null;
}

/** Where pos is in the document, as a JSON path. */
export function pathAt(state: EditorState, pos: number): PathAt {
  const tree = fullTree(state);
  let node: SyntaxNode | null = tree.resolveInner(pos, -1);
  let leaf: SyntaxNode | null = null;
  let inKey = false;
  let inString = false;
  if (node.name === "PropertyName") {
    inKey = true;
    leaf = node;
  } else if (node.name === "String") {
    inString = true;
    leaf = node;
  }
  // A position right after a closing quote is not inside the string.
  if (leaf && pos >= leaf.to && state.sliceDoc(leaf.to - 1, leaf.to) === '"' && leaf.to - leaf.from > 1) {
    inKey = false;
    inString = false;
    leaf = null;
  }
  const path: (string | number)[] = [];
  for (let n: SyntaxNode | null = node; n; n = n.parent) {
    const parent: SyntaxNode | null = n.parent;
    if (!parent) break;
    if (parent.name === "Property") {
      const name = parent.getChild("PropertyName");
      if (name) path.unshift(stringValue(state, name));
    } else if (parent.name === "Array" && isValueNode(n)) {
      path.unshift(arrayItems(parent).findIndex((c) => c.from === n!.from));
    }
  }
  // Inside an object but not in a property yet (typing a new key): path is the object's.
  return { path, inKey, inString, node: leaf };
}

/** A string at a path (e.g. ["components", "sense", "type"]), read from the tree. */
export function stringAt(state: EditorState, path: readonly (string | number)[]): string | null {
  const loc = locatePointer(state, makePointer(path));
  if (!loc || !loc.exact || loc.node.name !== "String") return null;
  return stringValue(state, loc.node);
}

/** The keys of the object at a path (e.g. the component instance names). */
export function keysAt(state: EditorState, path: readonly (string | number)[]): string[] {
  const loc = locatePointer(state, makePointer(path));
  if (!loc || !loc.exact || loc.node.name !== "Object") return [];
  const keys: string[] = [];
  for (let c = loc.node.firstChild; c; c = c.nextSibling) {
    const name = c.name === "Property" ? c.getChild("PropertyName") : null;
    if (name) keys.push(stringValue(state, name));
  }
  return keys;
}
