// Dev only: opens the harness page in headless Chromium, waits for the graph, runs an optional
// script (a file exporting default async (page) => {}), takes a screenshot.
// Usage: node shot.mjs HTML OUT.png [SCRIPT.mjs] [WIDTHxHEIGHT]
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

const [html, png, script, size = "1400x800"] = process.argv.slice(2);
const [width, height] = size.split("x").map(Number);
const dir = fs.mkdtempSync(path.join(os.tmpdir(), "mm-chrome-"));
const ctx = await chromium.launchPersistentContext(dir, {
  executablePath: "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--headless", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
  viewport: { width, height },
});
const page = ctx.pages()[0] ?? (await ctx.newPage());
page.on("console", (m) => console.log("console:", m.type(), m.text()));
page.on("pageerror", (e) => console.log("pageerror:", e.message));
await page.goto(pathToFileURL(path.resolve(html)).href);
await page.waitForFunction(() => window.__studio && window.__studio.graphReady, null, { timeout: 15000 });
await page.waitForTimeout(300);
if (script && script !== "-") {
  const mod = await import(pathToFileURL(path.resolve(script)).href);
  await mod.default(page);
}
await page.screenshot({ path: png });
console.log("boxes:", await page.locator('[data-testid^="box-"]').count(), "calls:", JSON.stringify(await page.evaluate(() => window.__calls)).slice(0, 1500));
await ctx.close();
fs.rmSync(dir, { recursive: true, force: true });
