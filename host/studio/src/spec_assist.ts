// Completion in the component editor's spec (XML form): elements, attributes and their values,
// read from the spec's JSON Schema (component_specs/spec.schema.json, bundled at build time: the
// one description codegen checks against), mapped to the XML form's names
// (docs/components/spec-format.md).

import type { Completion } from "@codemirror/autocomplete";
import type { LanguageSupport } from "@codemirror/language";
import { xml } from "@codemirror/lang-xml";
import specSchema from "../../../component_specs/spec.schema.json";

interface SchemaNode {
  description?: string;
  enum?: string[];
  type?: string;
  properties?: Record<string, SchemaNode>;
  items?: SchemaNode;
  $ref?: string;
}

const schema = specSchema as unknown as SchemaNode & { $defs: Record<string, SchemaNode> };

function resolve(node: SchemaNode | undefined): SchemaNode {
  if (!node) return {};
  if (node.$ref?.startsWith("#/$defs/")) return schema.$defs[node.$ref.slice("#/$defs/".length)] ?? {};
  return node;
}

function values(list: readonly string[], info?: string): Completion[] {
  return list.map((v) => ({ label: v, type: "enum", ...(info ? { info } : {}) }));
}

/** One XML attribute per JSON property of `node`, with the enum's values (or `extra` ones). */
function attributesOf(node: SchemaNode, skip: string[], extra: Record<string, readonly string[]> = {}) {
  return Object.entries(node.properties ?? {})
    .filter(([name]) => !skip.includes(name) && !name.startsWith("$"))
    .map(([name, p]) => {
      const prop = resolve(p.items ? resolve(p.items) : p);
      const enumValues = prop.enum ?? extra[name];
      return {
        name,
        ...(enumValues ? { values: values(enumValues, prop.description ?? p.description) } : {}),
        completion: { info: p.description ?? prop.description ?? "", type: "property" },
      };
    });
}

/**
 * The XML language with the spec's elements; `portTypes`: the port types there are (the loaded
 * packs' ones: the schema names them only in prose).
 */
export function specLanguage(portTypes: readonly string[]): LanguageSupport {
  const top = schema.properties ?? {};
  const param = resolve(top["params"]?.items);
  const port = schema.$defs["port"] ?? {};
  const state = resolve(top["state"]);
  const portAttrs = (skip: string[]) => attributesOf(port, skip, { type: portTypes });
  return xml({
    elements: [
      {
        name: "component",
        top: true,
        children: ["doc", "param", "inlet", "outlet", "state"],
        attributes: [
          { name: "name", completion: { info: top["component"]?.description ?? "", type: "property" } },
          { name: "family", values: values(top["family"]?.enum ?? []) },
        ],
      },
      { name: "doc", children: [] },
      { name: "param", children: [], attributes: attributesOf(param, []) },
      { name: "inlet", children: [], attributes: portAttrs([]) },
      { name: "outlet", children: [], attributes: portAttrs(["optional"]) },
      { name: "state", children: [], attributes: attributesOf(state, []) },
    ],
  });
}

/** The spec's JSON Schema, for a JSON-form spec. */
export const specJsonSchema: unknown = specSchema;
