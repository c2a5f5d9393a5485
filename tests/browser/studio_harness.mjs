// Shared by the browser tests: starts `morphomap studio` on a model, launches Debian's chromium
// through playwright-core (no browser download), and checks every WebSocket frame the page sends
// and receives against the protocol's JSON Schema (binary frames: the geometry layout).
//
// Environment (set by tests/browser/CMakeLists.txt; defaults for a run by hand from the repo):
//   MORPHOMAP_BIN          the morphomap executable (build/bin/morphomap)
//   MORPHOMAP_CHROMIUM     the browser (/usr/bin/chromium)
//   MORPHOMAP_STUDIO_DIR   host/studio (node_modules and protocol.schema.json)
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "../..");
export const studioDir = process.env.MORPHOMAP_STUDIO_DIR ?? path.join(repoRoot, "host/studio");
export const morphomapBin = process.env.MORPHOMAP_BIN ?? path.join(repoRoot, "build/bin/morphomap");
export const chromiumPath = process.env.MORPHOMAP_CHROMIUM ?? "/usr/bin/chromium";

const require = createRequire(path.join(studioDir, "package.json"));
const { chromium } = require("playwright-core");
const Ajv = require("ajv");

export function tempDir(prefix = "morphomap-browser-") {
  return fs.mkdtempSync(path.join(os.tmpdir(), prefix));
}

/** Copies an example folder to a fresh temporary folder (saves must not touch the repository). */
export function copyExample(name) {
  const dir = tempDir(`morphomap-${name}-`);
  fs.cpSync(path.join(repoRoot, "examples", name), dir, { recursive: true });
  return dir;
}

/**
 * Starts `morphomap studio MODEL --port 0 --no-open --out OUT` (`bin`: another morphomap, an
 * installed one) and waits for its first stdout
 * line, `studio: http://127.0.0.1:PORT/?token=TOKEN`. stop() kills it (also call it on failure).
 */
export async function startStudio(model, { out = tempDir("morphomap-studio-out-"), extraArgs = [], timeoutMs = 60000, bin = morphomapBin } = {}) {
  const args = ["studio", ...(model ? [model] : []), "--port", "0", "--no-open", "--out", out, ...extraArgs];
  const proc = spawn(bin, args, { stdio: ["ignore", "pipe", "pipe"] });
  // killed with the test (a ctest timeout, Ctrl+C): the server goes too
  const killChild = () => { try { proc.kill("SIGKILL"); } catch { /* gone */ } };
  process.once("exit", killChild);
  for (const sig of ["SIGTERM", "SIGINT"]) process.once(sig, () => { killChild(); process.exit(128 + (sig === "SIGTERM" ? 15 : 2)); });
  let stderr = "";
  let stdout = "";
  proc.stderr.on("data", (d) => { stderr += d; });
  const firstLine = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no URL line from morphomap studio within ${timeoutMs} ms; stderr:\n${stderr}`)), timeoutMs);
    proc.stdout.on("data", (d) => {
      stdout += d;
      const nl = stdout.indexOf("\n");
      if (nl >= 0) { clearTimeout(timer); resolve(stdout.slice(0, nl)); }
    });
    proc.on("exit", (code, sig) => { clearTimeout(timer); reject(new Error(`morphomap studio exited (${code ?? sig}) before its URL line; stderr:\n${stderr}`)); });
  });
  const m = /^studio: (http:\/\/127\.0\.0\.1:(\d+)\/)\?token=([0-9A-Za-z_-]+)$/.exec(firstLine);
  if (!m) { proc.kill("SIGKILL"); throw new Error(`first stdout line is not the URL line: ${JSON.stringify(firstLine)}`); }
  const studio = {
    url: `${m[1]}?token=${m[3]}`, base: m[1], port: Number(m[2]), token: m[3], out, proc,
    get stderr() { return stderr; },
    async stop() {
      if (proc.exitCode !== null || proc.signalCode !== null) return;
      proc.kill("SIGTERM");
      const exited = await Promise.race([new Promise((r) => proc.once("exit", () => r(true))), new Promise((r) => setTimeout(() => r(false), 3000))]);
      if (!exited) proc.kill("SIGKILL");
    },
  };
  return studio;
}

export async function launchBrowser() {
  return chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: [
      "--no-sandbox", "--headless",
      // WebGL2 through ANGLE on SwiftShader (CPU): no GPU needed, and allowed explicitly
      "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
      // no network: nothing to fetch, nothing to retry
      "--disable-background-networking", "--disable-component-update", "--disable-sync",
      "--no-first-run", "--disable-quic", "--disable-default-apps", "--disable-extensions",
      "--metrics-recording-only", "--no-default-browser-check",
    ],
  });
}

const FRAME_MAGIC = 0x314d4d46;

/** The layout's byte length from a binary frame's header (docs/design/0016-studio.md). */
export function expectedFrameBytes(buf) {
  const flags = buf.readUInt32LE(4);
  const V = buf.readUInt32LE(16), F = buf.readUInt32LE(20), C = buf.readUInt32LE(24), P = buf.readUInt32LE(28), H = buf.readUInt32LE(32);
  let n = 40 + 12 * V;
  if (flags & 1) n += 4 * (F + 1) + 4 * C;
  if (flags & 16) n += 4 + 8 * C; // a corner patch: its base revision, then C pairs
  if (flags & 2) n += 8 * F; // with or without connectivity: F faces either way
  if (flags & 4) n += 12 * P;
  if (flags & 8) n += 4 * H;
  return n;
}

/**
 * Validates every WebSocket frame of the page: JSON ones against the protocol schema's
 * client_message (sent) or server_message (received); binary ones for the magic and the size
 * the header implies. `violations` lists what did not fit; `received` counts by type, `last`
 * keeps the last message received of each type.
 */
export function checkProtocol(page) {
  const schema = JSON.parse(fs.readFileSync(path.join(studioDir, "protocol.schema.json"), "utf8"));
  const ajv = new Ajv({ allErrors: true, strict: false });
  ajv.addSchema(schema, "protocol");
  const client = ajv.getSchema("protocol#/definitions/client_message");
  const server = ajv.getSchema("protocol#/definitions/server_message");
  const check = { violations: [], errors: [], sent: {}, received: {}, last: {}, binary: 0, binaryBytes: 0, sockets: 0 };
  const one = (payload, way) => {
    if (typeof payload === "string") {
      let msg;
      try { msg = JSON.parse(payload); } catch { check.violations.push(`${way}: not JSON: ${payload.slice(0, 200)}`); return; }
      const validate = way === "sent" ? client : server;
      if (!validate(msg)) check.violations.push(`${way} ${msg?.type}: ${ajv.errorsText(validate.errors)}: ${payload.slice(0, 300)}`);
      if (way === "received" && msg?.type === "error") check.errors.push(msg);
      const counts = way === "sent" ? check.sent : check.received;
      counts[msg?.type] = (counts[msg?.type] ?? 0) + 1;
      if (way === "received") check.last[msg?.type] = msg;
    } else {
      const buf = Buffer.from(payload);
      check.binary++;
      check.binaryBytes += buf.length;
      if (way === "sent") check.violations.push("the page sent a binary frame");
      if (buf.length < 40 || buf.readUInt32LE(0) !== FRAME_MAGIC) check.violations.push(`binary frame without the magic (${buf.length} bytes)`);
      else if (expectedFrameBytes(buf) !== buf.length) check.violations.push(`binary frame of ${buf.length} bytes, its header says ${expectedFrameBytes(buf)}`);
    }
  };
  page.on("websocket", (ws) => {
    check.sockets++;
    ws.on("framesent", (f) => one(f.payload, "sent"));
    ws.on("framereceived", (f) => one(f.payload, "received"));
  });
  return check;
}

/** Polls fn in the page until it returns a truthy value (returned), or throws after timeoutMs. */
export async function waitInPage(page, fn, arg, { timeoutMs = 30000, what = "a condition" } = {}) {
  const handle = await page.waitForFunction(fn, arg, { timeout: timeoutMs, polling: 50 }).catch((e) => {
    throw new Error(`timed out waiting for ${what}: ${e.message}`);
  });
  return handle.jsonValue();
}

/** Runs body(studio, browser, page, check) with the studio and browser always cleaned up. */
export async function withStudio(model, body, options = {}) {
  const studio = await startStudio(model, options);
  let browser;
  try {
    browser = await launchBrowser();
    const page = await browser.newPage({ viewport: options.viewport ?? { width: 1600, height: 1000 } });
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    page.on("console", (m) => { if (m.type() === "error") errors.push(`console: ${m.text()}`); });
    const check = checkProtocol(page);
    return await body({ studio, browser, page, check, pageErrors: errors });
  } catch (e) {
    if (studio.stderr) e.message += `\n--- morphomap studio stderr ---\n${studio.stderr.slice(-4000)}`;
    throw e;
  } finally {
    await browser?.close().catch(() => {});
    await studio.stop();
  }
}
