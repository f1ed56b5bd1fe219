// Shared helpers of the end-to-end tests and the benchmark: a real
// `femesh serve` on the built-in sample in a temporary folder, Debian's
// Chromium driven headless by playwright-core, the API read back from Node.
import { spawn, execFileSync } from "node:child_process";
import { mkdtempSync, rmSync, mkdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { createInterface } from "node:readline";
import { chromium } from "playwright-core";

export const CHROMIUM = process.env.FEMESH_CHROMIUM ?? "/usr/bin/chromium";
export const CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
  "--disable-sync", "--no-first-run", "--disable-quic"];

export class TestFailure extends Error { constructor(m) { super(m); this.name = "TestFailure"; } }
export function check(cond, msg) { if (!cond) throw new TestFailure(msg); }
export function near(a, b, tol, msg) { check(Math.abs(a - b) <= tol, `${msg}: ${a} vs ${b} (tolerance ${tol})`); }

/** Writes the sample surface (femesh demo) and serves a new project of it. */
export async function startServer(femesh, web, { elementSize = 2, extra = [] } = {}) {
  const dir = mkdtempSync(join(tmpdir(), "femesh-web-"));
  execFileSync(femesh, ["demo", "-o", dir, "-q"], { stdio: ["ignore", "ignore", "inherit"] });
  const proc = spawn(femesh, ["serve", join(dir, "sample_phalanx.stl"), "--element-size", String(elementSize),
    "--port", "0", "--json", "--web", web, ...extra], { stdio: ["ignore", "pipe", "pipe"] });
  let stderr = "";
  proc.stderr.on("data", (d) => { stderr += d; });
  const line = await new Promise((resolve, reject) => {
    const rl = createInterface({ input: proc.stdout });
    rl.once("line", resolve);
    proc.once("exit", (c) => reject(new Error(`femesh serve exited (${c}): ${stderr}`)));
  });
  const info = JSON.parse(line);
  const url = info.url.replace(/\/$/, "");
  const api = {
    url,
    async json(path, method = "GET", body) {
      const r = await fetch(url + path, body === undefined ? { method } : { method, headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
      const j = await r.json();
      if (!r.ok) throw new Error(`${method} ${path}: ${r.status} ${j.error}`);
      return j;
    },
    async status(path) { return (await fetch(url + path)).status; },
    async bytes(path) {
      const r = await fetch(url + path);
      if (!r.ok) throw new Error(`GET ${path}: ${r.status}`);
      return await r.arrayBuffer();
    },
    async mesh(draft = false) { return parseMesh(await this.bytes(`/api/mesh${draft ? "?draft=1" : ""}`)); },
    async quality(metric, draft = false) {
      const b = await this.bytes(`/api/quality?metric=${metric}${draft ? "&draft=1" : ""}`);
      const h = new Uint32Array(b, 0, 8);
      return new Float32Array(b, h[5], h[2]);
    },
    async blocks() { return (await this.json("/api/project")).description; },
  };
  return {
    dir, url, api, proc, femesh,
    async stop() {
      proc.kill("SIGTERM");
      await new Promise((r) => (proc.exitCode !== null ? r() : proc.once("exit", r)));
      rmSync(dir, { recursive: true, force: true });
    },
  };
}

/** The mesh buffer (docs/server.md), parsed independently of the page's code. */
export function parseMesh(buf) {
  const h = new Uint32Array(buf, 0, 8);
  let at = h[5];
  const nodes = new Float32Array(buf, at, 3 * h[2]); at += 12 * h[2];
  const hexes = new Uint32Array(buf, at, 8 * h[3]); at += 32 * h[3];
  const block = new Int32Array(buf, at, h[3]); at += 4 * h[3];
  const quads = new Uint32Array(buf, at, 4 * h[4]); at += 16 * h[4];
  const quadHex = new Uint32Array(buf, at, h[4]);
  return { numNodes: h[2], numHexes: h[3], numQuads: h[4], nodes, hexes, block, quads, quadHex };
}

export async function launchBrowser({ width = 1200, height = 800 } = {}) {
  const userDataDir = mkdtempSync(join(tmpdir(), "femesh-chromium-"));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS, viewport: { width, height }, acceptDownloads: true,
    // femesh serve (cpp-httplib 0.11) brotli-compresses the 850 KB bundle on every load when "br" is
    // offered: about 2 s (docs/server.md). The tests ask for gzip only, which costs 60 ms.
    extraHTTPHeaders: { "Accept-Encoding": "gzip, deflate" },
  });
  return {
    context,
    async close() { await context.close(); rmSync(userDataDir, { recursive: true, force: true }); },
  };
}

/** Opens the page and waits for the project and its first mesh. */
export async function openEditor(context, url, search = "") {
  const page = context.pages()[0] ?? await context.newPage();
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  await page.goto(url + "/" + search);
  await page.waitForSelector("body[data-ready='1']", { timeout: 30000 });
  await waitIdle(page);
  return { page, errors };
}

/** Waits until no edit or build runs and a frame was drawn since. */
export async function waitIdle(page, timeout = 60000) {
  await page.waitForFunction(() => window.femesh && window.femesh.idle() && window.femesh.stats().mesh !== null, null, { timeout, polling: 50 });
  await page.evaluate(() => window.femesh.nextFrame());
}

export const stats = (page) => page.evaluate(() => window.femesh.stats());
export const camera = (page) => page.evaluate(() => window.femesh.camera());
/** Page (viewport) coordinates of a world point, from the camera's view-projection matrix. */
export function projectWith(cam, rect, p) {
  const m = cam.viewProjection;
  const [x, y, z] = p;
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  const nx = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w, ny = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
  const nz = (m[2] * x + m[6] * y + m[10] * z + m[14]) / w;
  return { x: rect.left + (nx + 1) / 2 * rect.width, y: rect.top + (1 - ny) / 2 * rect.height, z: nz, behind: w <= 0 };
}

export async function screenshot(page, artifacts, name) {
  mkdirSync(artifacts, { recursive: true });
  await page.screenshot({ path: join(artifacts, `${name}.png`) });
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** The canvas's rectangle on the page. */
export const rect = (page) => page.evaluate(() => window.femesh.canvasRect());

/** Presses a shortcut key with the view focused (the mouse moved off any input first). */
export async function pressKey(page, key) {
  await page.mouse.move(5, 400);
  await page.locator("#view canvas").focus();
  await page.keyboard.press(key);
}

/**
 * Nodes tool, block-face mode: clicks the exterior face k-th most facing the
 * camera into a set named `name` (a surface if `asSurface`); returns that face.
 */
export async function faceSet(page, api, name, k = 0, asSurface = false) {
  const d = await api.blocks();
  const pos = new Map(d.vertices.map((v) => [v.id, v.position]));
  const cam = await camera(page), r = await rect(page);
  await pressKey(page, "n");
  await page.selectOption(".nodes-mode", "face");
  await page.locator(".nodes-surface").setChecked(asSurface);
  const faces = await page.evaluate(() => window.femesh.exteriorFaces());
  const c = (f) => [0, 1, 2].map((i) => f.vertices.reduce((s, id) => s + pos.get(id)[i], 0) / 4);
  const f = faces.map((f) => ({ f, s: projectWith(cam, r, c(f)) })).sort((a, b) => a.s.z - b.s.z)[k];
  await page.fill(".nodes-name", name);
  await page.mouse.move(f.s.x, f.s.y);
  await sleep(150);
  await page.mouse.click(f.s.x, f.s.y);
  return f.f;
}

/** A mouse drag in small steps (real pointer events). */
export async function drag(page, from, to, steps = 12) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(from.x + ((to.x - from.x) * i) / steps, from.y + ((to.y - from.y) * i) / steps);
    await sleep(15);
  }
  await page.mouse.up();
}
