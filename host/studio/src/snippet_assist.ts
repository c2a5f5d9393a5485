// Completion in the component editor's snippet (C++): the names in scope in execute() for the
// spec being edited, as the server's generator lists them (component_scope): `param.`, `in.` and
// `out.` complete their members, and the state accessors complete as words.

import type { Completion, CompletionContext, CompletionResult, CompletionSource } from "@codemirror/autocomplete";
import type { ScopeName } from "./protocol";

const PREFIX_OF_KIND: Record<string, string> = { param: "param.", inlet: "in.", outlet: "out." };

function completionOf(s: ScopeName, label: string): Completion {
  return { label, detail: s.cpp_type, info: s.doc, type: s.kind === "state" || s.kind === "sdk" ? "function" : "variable", boost: 1 };
}

/** A completion source reading the scope through `scope()` (it changes with the spec). */
export function snippetCompletion(scope: () => readonly ScopeName[]): CompletionSource {
  return (ctx: CompletionContext): CompletionResult | null => {
    const member = ctx.matchBefore(/\b(param|in|out)\.\w*$/);
    if (member) {
      const dot = member.text.indexOf(".");
      const prefix = member.text.slice(0, dot + 1);
      const options = scope()
        .filter((s) => PREFIX_OF_KIND[s.kind] === prefix)
        .map((s) => completionOf(s, s.name.slice(prefix.length)));
      return { from: member.from + dot + 1, options, validFor: /^\w*$/ };
    }
    const word = ctx.matchBefore(/\w+$/);
    if (!word && !ctx.explicit) return null;
    const options: Completion[] = [];
    for (const s of scope()) {
      if (PREFIX_OF_KIND[s.kind]) continue;
      options.push(completionOf(s, s.name));
    }
    for (const [kind, prefix] of Object.entries(PREFIX_OF_KIND))
      if (scope().some((s) => s.kind === kind)) options.push({ label: prefix.slice(0, -1), type: "variable", detail: `${kind}s`, boost: 2 });
    return { from: word ? word.from : ctx.pos, options, validFor: /^\w*$/ };
  };
}
