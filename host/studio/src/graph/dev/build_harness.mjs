// Dev only: bundles harness.tsx with esbuild into OUT_DIR with an index.html holding the model
// and the specs. Usage: node build_harness.mjs MODEL.json SPECS.json OUT_DIR
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import * as esbuild from "esbuild";

const [model, specs, out] = process.argv.slice(2);
const here = path.dirname(fileURLToPath(import.meta.url));
fs.mkdirSync(out, { recursive: true });
await esbuild.build({
  entryPoints: [path.join(here, "harness.tsx")],
  bundle: true,
  outfile: path.join(out, "harness.js"),
  format: "iife",
  jsx: "automatic",
  define: { "process.env.NODE_ENV": '"production"' },
  minify: true,
  sourcemap: false,
  logLevel: "warning",
});
const data = JSON.stringify({ model: JSON.parse(fs.readFileSync(model, "utf8")), specs: JSON.parse(fs.readFileSync(specs, "utf8")) });
fs.writeFileSync(
  path.join(out, "index.html"),
  `<!doctype html><html><head><meta charset="utf-8"><link rel="stylesheet" href="harness.css">
<style>html,body{margin:0;height:100%}#graph{position:absolute;inset:0}</style></head>
<body><div id="graph"></div><script>window.__harness=${data.replace(/</g, "\\u003c")}</script><script src="harness.js"></script></body></html>`,
);
console.log(path.join(out, "index.html"));
