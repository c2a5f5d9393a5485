// Debian's chromium headless with no test driver attached to the page: for measuring the geometry
// stream. Playwright enables the DevTools Network domain on every page it drives (and on their
// workers), and Chromium then copies every WebSocket frame, base64, to the test process: here that
// caps any page at about 55 MB/s (4.5 frames a second of 1000 x 1000 positions) against about
// 400 MB/s without it (docs/design/0019-stream-measurement.md). So the stream test opens its page
// through the DevTools HTTP endpoint and talks to it with Runtime.evaluate only (CDP over `ws`).
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import fs from "node:fs";
import http from "node:http";
import path from "node:path";
import { chromiumPath, studioDir, tempDir } from "./studio_harness.mjs";

const require = createRequire(path.join(studioDir, "package.json"));
const WebSocket = require("ws");

function request(port, method, urlPath) {
  return new Promise((resolve, reject) => {
    const req = http.request({ host: "127.0.0.1", port, method, path: urlPath }, (res) => {
      let body = "";
      res.on("data", (d) => { body += d; });
      res.on("end", () => (res.statusCode === 200 ? resolve(JSON.parse(body)) : reject(new Error(`${method} ${urlPath}: ${res.statusCode} ${body}`))));
    });
    req.on("error", reject);
    req.end();
  });
}

async function devtoolsPort(profile, proc, timeoutMs) {
  const file = path.join(profile, "DevToolsActivePort");
  const until = Date.now() + timeoutMs;
  while (Date.now() < until) {
    if (proc.exitCode !== null) throw new Error(`chromium exited (${proc.exitCode}) before its DevTools port`);
    if (fs.existsSync(file)) {
      const port = Number(fs.readFileSync(file, "utf8").split("\n")[0]);
      if (port > 0) return port;
    }
    await new Promise((r) => setTimeout(r, 50));
  }
  throw new Error(`no ${file} within ${timeoutMs} ms`);
}

/** One page, driven by Runtime.evaluate over its DevTools WebSocket. */
class PlainPage {
  constructor(socket) {
    this.socket = socket;
    this.nextId = 1;
    this.waiting = new Map();
    socket.on("message", (data) => {
      const msg = JSON.parse(String(data));
      const w = this.waiting.get(msg.id);
      if (!w) return;
      this.waiting.delete(msg.id);
      if (msg.error) w.reject(new Error(`${msg.error.message} (${msg.error.code})`));
      else w.resolve(msg.result);
    });
    socket.on("close", () => {
      for (const w of this.waiting.values()) w.reject(new Error("the page's DevTools socket closed"));
      this.waiting.clear();
    });
  }

  send(method, params = {}) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject });
      this.socket.send(JSON.stringify({ id, method, params }));
    });
  }

  /** fn(arg) in the page, awaited; its value comes back as JSON. */
  async evaluate(fn, arg) {
    const expression = `(${fn.toString()})(${JSON.stringify(arg ?? null)})`;
    const r = await this.send("Runtime.evaluate", { expression, awaitPromise: true, returnByValue: true });
    if (r.exceptionDetails) throw new Error(`in the page: ${r.exceptionDetails.exception?.description ?? r.exceptionDetails.text}`);
    return r.result.value;
  }

  /** Polls fn in the page every 50 ms until it returns a truthy value. */
  async waitFor(fn, arg, { timeoutMs = 30000, what = "a condition" } = {}) {
    const until = Date.now() + timeoutMs;
    for (;;) {
      const v = await this.evaluate(fn, arg).catch(() => undefined);
      if (v) return v;
      if (Date.now() > until) throw new Error(`timed out waiting for ${what}`);
      await new Promise((r) => setTimeout(r, 50));
    }
  }
}

/**
 * Runs body(page) with a chromium opened on url (viewport width x height), killed afterwards
 * also on failure. The page has no Network, Page or Runtime domain enabled.
 */
export async function withPlainChromium(url, body, { width = 1600, height = 1000, timeoutMs = 30000 } = {}) {
  const profile = tempDir("morphomap-chromium-");
  const proc = spawn(chromiumPath, [
    "--headless", "--no-sandbox", `--user-data-dir=${profile}`, "--remote-debugging-port=0",
    `--window-size=${width},${height}`,
    // WebGL2 through ANGLE on SwiftShader as in the harness, but the page composited in software,
    // as Chromium does on a machine without a GPU (design 0019): compositing on SwiftShader
    // repaints the whole page at every frame and halved the frames drawn
    "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
    "--disable-gpu-compositing",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--no-first-run", "--disable-default-apps", "--disable-extensions", "about:blank",
  ], { stdio: ["ignore", "ignore", "pipe"] });
  let stderr = "";
  proc.stderr.on("data", (d) => { stderr = (stderr + d).slice(-4000); });
  const kill = () => { try { proc.kill("SIGKILL"); } catch { /* gone */ } };
  process.once("exit", kill);
  let socket;
  try {
    const port = await devtoolsPort(profile, proc, timeoutMs);
    const target = await request(port, "PUT", `/json/new?${encodeURIComponent(url)}`);
    socket = new WebSocket(target.webSocketDebuggerUrl, { perMessageDeflate: false, maxPayload: 256 << 20 });
    await new Promise((resolve, reject) => { socket.once("open", resolve); socket.once("error", reject); });
    return await body(new PlainPage(socket));
  } catch (e) {
    if (stderr) e.message += `\n--- chromium stderr ---\n${stderr}`;
    throw e;
  } finally {
    socket?.close();
    kill();
    await new Promise((r) => (proc.exitCode !== null || proc.signalCode !== null ? r() : proc.once("exit", r)));
    // chromium's helper processes may still write into the profile for a moment after the
    // browser exits (ENOTEMPTY under load): retry, and never fail a test over a temporary folder
    try {
      fs.rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 });
    } catch (e) {
      console.warn(`plain chromium: profile ${profile} not removed: ${e.message}`);
    }
  }
}
