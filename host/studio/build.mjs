// Bundles the studio's front end: src/main.ts -> OUTDIR/assets/studio.js (+ studio.css), and the
// workers src/lod_worker.ts and src/socket_worker.ts -> OUTDIR/assets/*_worker.js (a worker loads
// a script of its own, beside the page's), with index.html copied beside.
// Usage: node build.mjs OUTDIR [--dev] (--dev: no minification).
import { build } from "esbuild";
import { copyFileSync, mkdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const dev = args.includes("--dev");
const outdir = resolve(args.find((a) => !a.startsWith("--")) ?? join(here, "dist"));

mkdirSync(join(outdir, "assets"), { recursive: true });
await build({
  entryPoints: {
    studio: join(here, "src/main.ts"),
    lod_worker: join(here, "src/lod_worker.ts"),
    socket_worker: join(here, "src/socket_worker.ts"),
  },
  outdir: join(outdir, "assets"),
  bundle: true,
  format: "esm",
  target: "es2022",
  platform: "browser",
  sourcemap: true,
  minify: !dev,
  legalComments: "eof",
  jsx: "automatic",
  define: { "process.env.NODE_ENV": dev ? '"development"' : '"production"' },
  loader: { ".css": "css" },
  logLevel: "warning",
});
copyFileSync(join(here, "index.html"), join(outdir, "index.html"));
console.log(`studio front end: ${outdir}`);
