#!/usr/bin/env node
// Benchmark of the editor page (issue 7), never a test: in headless Chromium
// (software WebGL: SwiftShader) against a real `femesh serve` on the built-in
// sample phalanx.
//  1. edit -> rebuilt mesh on screen: a vertex moved by a new amount each run
//     (never a cached structure), POST /api/edit, then POST /api/build and
//     GET /api/mesh side by side as the page asks for them (the transfer is the
//     time from the build's reply to the buffer received and viewed), the
//     geometry, until the frame after the new mesh is drawn; at about
//     1.5 10^4, 10^5 and 10^6 hexes (set_divisions all --element_size), draft and full.
//  2. frames per second while orbiting 10^5 hexes.
// Medians of --runs runs. Prints a table and writes JSON (--json FILE).
//   node bench/web/editor_bench.mjs --femesh build/femesh --web build/web [--sizes 1e4,1e5,1e6] [--runs 5]
//        [--builds draft,full] [--full-runs-1e6 2] [--orbit-ms 4000] [--json out.json]
import { parseArgs } from "node:util";
import { writeFileSync } from "node:fs";
import { resolve } from "node:path";
import { launchBrowser, openEditor, startServer } from "../../web/e2e/lib.mjs";

const { values } = parseArgs({ options: {
  femesh: { type: "string", default: "build/femesh" }, web: { type: "string", default: "build/web" },
  sizes: { type: "string", default: "1.5e4,1e5,1e6" }, runs: { type: "string", default: "5" },
  "full-runs-1e6": { type: "string", default: "2" }, builds: { type: "string", default: "draft,full" }, json: { type: "string" }, "orbit-ms": { type: "string", default: "4000" },
} });
const runs = Number(values.runs);
const median = (a) => { const s = [...a].sort((x, y) => x - y); const n = s.length; return n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2; };

// The sample at element size 2 has 735 hexes; hexes ~ 735 (2/h)^3.
const sizeFor = (n) => 2 * Math.cbrt(735 / n);

const server = await startServer(resolve(values.femesh), resolve(values.web));
const browser = await launchBrowser({ width: 1280, height: 800 });
const os = await import("node:os");
const results = { machine: { cores: os.cpus().length, load: os.loadavg() }, edit: [], orbit: null };
try {
  const { page } = await openEditor(browser.context, server.url);
  await page.evaluate(() => { document.querySelector("#panel-build .b-live").click(); }); // no builds but ours
  const bench = (edit, draft) => page.evaluate(([e, d]) => window.femesh.benchEdit(e, d), [edit, draft]);
  let step = 0;
  for (const n of values.sizes.split(",").map(Number)) {
    let set = await bench({ type: "set_divisions", all: true, element_size: sizeFor(n) }, true);
    // One correction of the element size towards n hexes (the count is not exactly cubic in 1/h).
    set = await bench({ type: "set_divisions", all: true, element_size: sizeFor(n) * Math.cbrt(set.hexes / n) }, true);
    for (const draft of values.builds.split(",").map((b) => b === "draft")) {
      const k = !draft && n >= 1e6 ? Number(values["full-runs-1e6"]) : runs;
      const samples = [];
      for (let i = 0; i < k; i++) {
        step++;
        // Vertex 6 (a corner) moved to a new place each time: a structure not in the cache.
        // By +0.02, -0.04, +0.06, ... mm: it visits +0.02, -0.02, +0.04, -0.04, ... (never twice,
        // 0.02 mm apart, which the build cache tells apart; steps of 0.001 mm it does not).
        const r = await bench({ type: "move_vertex", vertex: 6, by: [0.02 * step * (step % 2 ? 1 : -1), 0, 0] }, draft);
        if (r.cached) throw new Error("a cached build: the benchmark must build each time");
        samples.push(r);
        process.stderr.write(`${set.hexes} hexes ${draft ? "draft" : "full"} run ${i + 1}/${k}: ${r.t.total.toFixed(0)} ms\n`);
      }
      const med = (f) => median(samples.map(f));
      const row = {
        hexes: samples[0].hexes, quads: samples[0].quads, mb: samples[0].bytes / 1e6, draft, runs: k,
        total: med((r) => r.t.total), edit: med((r) => r.t.edit), build: med((r) => r.t.build), server_build: med((r) => 1000 * r.serverSeconds),
        transfer: med((r) => r.t.transfer), geometry: med((r) => r.t.geometry), reused: samples.filter((r) => r.reusedGeometry).length,
        render: med((r) => r.t.render), finish: med((r) => r.t.finish), frame_wait: med((r) => r.t.frameWait),
      };
      results.edit.push(row);
    }
    if (Math.abs(Math.log10(n) - 5) < 0.01) {
      // Orbit: frames rendered per second while the camera turns every frame.
      const ms = Number(values["orbit-ms"]);
      const orbit = async () => {
        await page.evaluate(() => window.femesh.nextFrame());
        const c = await page.evaluate(() => window.femesh.canvasRect());
        const r = [];
        for (let i = 0; i < 3; i++) r.push(await page.evaluate((t) => window.femesh.orbit(t), ms));
        return { fps: median(r.map((x) => x.fps)), renderCallMs: median(r.map((x) => x.renderCallMs)), canvas: `${c.width}x${c.height}` };
      };
      const st = await page.evaluate(() => window.femesh.stats());
      const full = await orbit();
      // Without the mesh (blocks and surface only): what the mesh itself costs.
      await page.locator("#panel-build .b-mesh").uncheck();
      const noMesh = await orbit();
      await page.locator("#panel-build .b-mesh").check();
      // A smaller canvas (about a sixth of the pixels): how much of the frame is rasterisation (fill).
      await page.setViewportSize({ width: 640, height: 400 });
      await page.evaluate(() => window.femesh.nextFrame());
      const small = await orbit();
      await page.setViewportSize({ width: 1280, height: 800 });
      results.orbit = { hexes: st.mesh.hexes, faces: st.shownFaces, canvas: full.canvas, full, noMesh, small };
    }
  }
} finally {
  await browser.close();
  await server.stop();
}

const f = (x, d = 0) => x.toFixed(d);
console.log("edit -> mesh on screen (medians, ms)");
console.log("hexes    | build | runs | total | edit | build (server) | transfer | geometry (runs reusing it) | render call | gl.finish | to next frame | MB");
for (const r of results.edit) {
  console.log(`${String(r.hexes).padEnd(8)} | ${r.draft ? "draft" : "full "} | ${r.runs}    | ${f(r.total)} | ${f(r.edit)} | ${f(r.build)} (${f(r.server_build)}) | ${f(r.transfer)} | ${f(r.geometry)} (${r.reused}) | ${f(r.render)} | ${f(r.finish)} | ${f(r.frame_wait)} | ${f(r.mb, 1)}`);
}
const o = results.orbit;
if (o) {
  console.log(`orbit, ${o.hexes} hexes (${o.faces} faces drawn), canvas ${o.canvas}: ${f(o.full.fps, 1)} fps (render call ${f(o.full.renderCallMs, 1)} ms/frame)`);
  console.log(`  without the mesh: ${f(o.noMesh.fps, 1)} fps (render call ${f(o.noMesh.renderCallMs, 1)} ms); canvas ${o.small.canvas}: ${f(o.small.fps, 1)} fps (render call ${f(o.small.renderCallMs, 1)} ms)`);
}
results.machine.loadAfter = os.loadavg();
console.log(`load average (1 min) at the start ${results.machine.load[0].toFixed(1)}, at the end ${results.machine.loadAfter[0].toFixed(1)}; ${results.machine.cores} cores`);
if (values.json) writeFileSync(values.json, JSON.stringify(results, null, 1));
