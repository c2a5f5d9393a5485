// Dev only: ComponentSpec[] (as `morphomap components --json` prints it) read from
// component_specs/*/ XML and JSON sources, plus the built-in flow pack, for the harness page
// when no built host is at hand. Usage: node specs_from_sources.mjs REPO_ROOT > specs.json
import fs from "node:fs";
import path from "node:path";

const root = process.argv[2] ?? ".";
const dir = path.join(root, "component_specs");
const attr = (s, name) => {
  const m = new RegExp(`\\b${name}="([^"]*)"`).exec(s);
  return m ? m[1] : undefined;
};
const num = (v) => (v === undefined ? undefined : Number(v));
const defaultOf = (type, v) => {
  if (v === undefined) return null;
  if (type === "bool") return v === "true";
  if (type === "int" || type === "real") return Number(v);
  return v;
};
const specs = [];
for (const pack of fs.readdirSync(dir)) {
  const pdir = path.join(dir, pack);
  if (!fs.statSync(pdir).isDirectory()) continue;
  for (const f of fs.readdirSync(pdir)) {
    const file = path.join(pdir, f);
    if (f.endsWith(".xml")) {
      const x = fs.readFileSync(file, "utf8");
      const head = /<component[^>]*>/.exec(x)[0];
      const doc = (/<doc>([\s\S]*?)<\/doc>/.exec(x) || [, ""])[1];
      const tags = (t) => [...x.matchAll(new RegExp(`<${t}\\b[^>]*/?>`, "g"))].map((m) => m[0]);
      const state = tags("state")[0] ?? "";
      specs.push({
        name: `${pack}.${attr(head, "name")}`,
        family: attr(head, "family"),
        doc,
        params: tags("param").map((p) => ({
          name: attr(p, "name"), type: attr(p, "type"), default: defaultOf(attr(p, "type"), attr(p, "default")),
          min: num(attr(p, "min")) ?? null, max: num(attr(p, "max")) ?? null, doc: attr(p, "doc") ?? "",
        })),
        inlets: tags("inlet").map((p) => ({ name: attr(p, "name"), type: attr(p, "type"), doc: attr(p, "doc") ?? "", optional: attr(p, "optional") === "true" })),
        outlets: tags("outlet").map((p) => ({ name: attr(p, "name"), type: attr(p, "type"), doc: attr(p, "doc") ?? "" })),
        state: { reads: attr(state, "reads") ?? "", writes: attr(state, "writes") ?? "" },
      });
    } else if (f.endsWith(".json") && !f.startsWith("spec.")) {
      const j = JSON.parse(fs.readFileSync(file, "utf8"));
      specs.push({
        name: `${pack}.${j.component}`, family: j.family, doc: j.doc ?? "",
        params: (j.params ?? []).map((p) => ({ min: null, max: null, doc: "", ...p })),
        inlets: j.inlets ?? [], outlets: j.outlets ?? [],
        state: { reads: (j.state?.reads ?? []).join(" "), writes: (j.state?.writes ?? []).join(" ") },
      });
    }
  }
}
const flowJump = (name, doc, cond = true) => ({
  name: `flow.${name}`, family: "control_flow", doc,
  params: [{ name: "offset", type: "int", default: 1, min: null, max: null, doc: "relative jump; not 0" }],
  inlets: cond ? [{ name: "condition", type: "bool", doc: "the condition", optional: false }] : [],
  outlets: [], state: { reads: "", writes: "" },
});
specs.push(
  flowJump("Jumper", "Jumps `offset` steps in its line when its condition holds."),
  flowJump("If", "Runs the next `offset` - 1 steps only when the condition holds."),
  flowJump("DoWhile", "Ends a do-while loop."),
  flowJump("WhileDo", "Heads a while loop."),
  flowJump("ForEach", "Heads a loop over a list after a Popper."),
  flowJump("Goto", "Jumps `offset` steps, always.", false),
  { name: "flow.Popper", family: "control_flow", doc: "Pops the first element of a list each time it runs.", params: [],
    inlets: [{ name: "list", type: "ints", doc: "the list", optional: false }],
    outlets: [{ name: "element", type: "int", doc: "" }, { name: "has_element", type: "bool", doc: "" }, { name: "index", type: "int", doc: "" }],
    state: { reads: "", writes: "" } },
);
specs.sort((a, b) => a.name.localeCompare(b.name));
process.stdout.write(JSON.stringify(specs, null, 1));
