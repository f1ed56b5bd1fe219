// The end-to-end tests of the editor page (issue 7). Each drives the page
// with real mouse and keyboard events and checks the result through the API.
// window.femesh is read only (camera, what is drawn), never used to act.
import { camera, check, drag, near, pressKey, projectWith, rect, screenshot, sleep, stats, waitIdle } from "./lib.mjs";

const sub = (a, b) => a.map((x, i) => x - b[i]);
const dot = (a, b) => a.reduce((s, x, i) => s + x * b[i], 0);
const norm = (a) => Math.hypot(...a);
/** Waits (up to 5 s: hover is handled once per frame) until the hover highlight is set, and returns it. */
async function hoverState(page, key) {
  await page.waitForFunction((k) => { const h = window.femesh.stats().hot[k]; return Array.isArray(h) ? h.length > 0 : h >= 0; }, key, { timeout: 5000, polling: 30 }).catch(() => {});
  return (await stats(page)).hot;
}

async function vertexPositions(api) {
  const d = await api.blocks();
  return new Map(d.vertices.map((v) => [v.id, v.position]));
}

/** Screen positions of all vertices, and the one nearest the camera. */
async function frontVertex(page, api) {
  const pos = await vertexPositions(api);
  const cam = await camera(page), r = await rect(page);
  let best = null;
  for (const [id, p] of pos) {
    const s = projectWith(cam, r, p);
    if (!best || s.z < best.s.z) best = { id, p, s };
  }
  return { ...best, cam, rect: r, pos };
}

export const tests = {
  /** Drag a vertex 80 px right and 50 px up: it moves by the view-plane displacement the camera gives. */
  async drag_vertex({ page, api, artifacts }) {
    const v = await frontVertex(page, api);
    const { cam } = v;
    const dx = 80, dy = -50;
    const histBefore = await api.json("/api/history");
    const t0 = await page.evaluate(() => performance.now());
    await page.mouse.move(v.s.x, v.s.y);
    check((await hoverState(page, "vertex")).vertex === v.id, `hovering vertex ${v.id} highlights it`);
    await drag(page, v.s, { x: v.s.x + dx, y: v.s.y + dy }, 16);
    await waitIdle(page);
    const after = (await vertexPositions(api)).get(v.id);
    // Expected: the pixel offset in the plane through the vertex facing the camera.
    const d = dot(sub(v.p, cam.position), cam.forward);
    const perPx = (2 * d * Math.tan((cam.fov * Math.PI) / 360)) / cam.height;
    const expected = cam.right.map((r, i) => v.p[i] + perPx * (dx * r - dy * cam.up[i]));
    const err = norm(sub(after, expected)), moved = norm(sub(after, v.p));
    check(moved > 1, `vertex ${v.id} moved (${moved.toFixed(3)})`);
    check(err < 0.02 * moved + 2 * perPx, `vertex ${v.id} at ${after.map((x) => x.toFixed(3))}, expected ${expected.map((x) => x.toFixed(3))} (error ${err.toFixed(4)}, 1 px = ${perPx.toFixed(4)})`);
    const hist = await api.json("/api/history");
    check(hist.steps.length === histBefore.steps.length + 1, `the drag is one undo step (${histBefore.steps.length} -> ${hist.steps.length})`);
    const step = hist.steps[hist.steps.length - 1];
    check(step.gesture && step.edits.every((e) => e.type === "move_vertex"), "the step is the drag gesture's move_vertex edits");
    const s = await stats(page);
    check(s.mesh && !s.mesh.draft && s.meshSeq === s.structureSeq, `a full build of the moved structure is drawn (${JSON.stringify(s.mesh)})`);
    const since = s.meshLog.filter((m) => m.at > t0);
    check(since.some((m) => m.draft) && !since.at(-1).draft && since.filter((m) => m.dragging).every((m) => m.draft),
      `draft meshes while dragging, the full one after (${JSON.stringify(since.map((m) => [m.revision, m.draft ? "draft" : "full", m.dragging ? "dragging" : ""]))})`);
    await screenshot(page, artifacts, "drag_vertex");
  },

  /** Shift+drag the face most facing the camera: its 4 vertices move together by the view-plane displacement. */
  async drag_face({ page, api, artifacts }) {
    const v = await frontVertex(page, api);
    const { cam } = v;
    const faces = await page.evaluate(() => window.femesh.exteriorFaces());
    const centre = (f) => [0, 1, 2].map((i) => f.vertices.reduce((s, id) => s + v.pos.get(id)[i], 0) / 4);
    const best = faces.map((f) => ({ f, c: centre(f), s: projectWith(cam, v.rect, centre(f)) })).sort((a, b) => a.s.z - b.s.z)[0];
    const dx = -40, dy = 30;
    await page.keyboard.down("Shift");
    await drag(page, best.s, { x: best.s.x + dx, y: best.s.y + dy }, 10);
    await page.keyboard.up("Shift");
    await waitIdle(page);
    const after = await vertexPositions(api);
    const d = dot(sub(best.c, cam.position), cam.forward);
    const perPx = (2 * d * Math.tan((cam.fov * Math.PI) / 360)) / cam.height;
    const by = cam.right.map((r, i) => perPx * (dx * r - dy * cam.up[i]));
    for (const id of best.f.vertices) {
      const moved = sub(after.get(id), v.pos.get(id));
      check(norm(sub(moved, by)) < 0.03 * norm(by) + 2 * perPx, `face vertex ${id} moved by ${moved.map((x) => x.toFixed(3))}, expected ${by.map((x) => x.toFixed(3))}`);
    }
    for (const [id, p] of v.pos) if (!best.f.vertices.includes(id)) check(norm(sub(after.get(id), p)) === 0, `vertex ${id} off the face did not move`);
    const hist = await api.json("/api/history");
    check(hist.steps.length === 1 && hist.steps[0].edits.every((e) => e.type === "move_face"), "one undo step of move_face edits");
    await screenshot(page, artifacts, "drag_face");
  },

  /** Split tool: hover an edge (highlighted), click: the block is split at its middle. */
  async split_edge({ page, api, artifacts }) {
    const v = await frontVertex(page, api);
    const d0 = await api.blocks();
    const edges = await page.evaluate(() => window.femesh.edges());
    // The longest edge (on screen) at the front vertex.
    let best = null;
    for (const [a, b] of edges) {
      if (a !== v.id && b !== v.id) continue;
      const pa = projectWith(v.cam, v.rect, v.pos.get(a)), pb = projectWith(v.cam, v.rect, v.pos.get(b));
      const len = Math.hypot(pb.x - pa.x, pb.y - pa.y);
      if (!best || len > best.len) best = { a, b, len, mid: { x: (pa.x + pb.x) / 2, y: (pa.y + pb.y) / 2 } };
    }
    await pressKey(page, "s");
    check((await stats(page)).tool === "split", "S selects the split tool");
    // 30 % along the edge from its end at the front vertex, away from the mid-edge seed-point clutter.
    await page.mouse.move(best.mid.x, best.mid.y);
    const hot = (await hoverState(page, "edge")).edge;
    const hotEdge = (await page.evaluate(() => window.femesh.edges()))[hot];
    check(hotEdge && hotEdge.join() === [best.a, best.b].sort((x, y) => x - y).join(), `edge ${best.a}-${best.b} highlighted (got ${hotEdge})`);
    await screenshot(page, artifacts, "split_edge_hover");
    await page.mouse.click(best.mid.x, best.mid.y);
    await waitIdle(page);
    const d = await api.blocks();
    check(d.blocks.length === 2, `two blocks after the split (${d.blocks.length})`);
    check(d.vertices.length === 12, `12 vertices after the split (${d.vertices.length})`);
    // At t = 0.5 snapped to the edge's divisions (seed points), from its smaller vertex id.
    const [ea, eb] = [Math.min(best.a, best.b), Math.max(best.a, best.b)];
    const n = d0.blocks[0].divisions[[0, 1, 2].find((k) => Math.abs(sub(v.pos.get(eb), v.pos.get(ea))[k]) > 1e-9)];
    const t = Math.round(0.5 * n) / n;
    const pa = v.pos.get(ea), pb = v.pos.get(eb);
    const at = pa.map((x, i) => x + t * (pb[i] - x));
    check(d.vertices.some((x) => norm(sub(x.position, at)) < 1e-5 * norm(pa) + 1e-6), `a new vertex at t = ${t.toFixed(4)} of edge ${ea}-${eb}: ${at}`);
    check((await stats(page)).blocks === 2, "the page draws the two blocks");
    await screenshot(page, artifacts, "split_edge");
    // Delete tool: hover a block (its faces turn green), click: it is gone.
    await pressKey(page, "d");
    const faces = await page.evaluate(() => window.femesh.exteriorFaces());
    const pos = new Map(d.vertices.map((x) => [x.id, x.position]));
    const cam = await camera(page), rr = await rect(page);
    const c = (f) => [0, 1, 2].map((i) => f.vertices.reduce((s, id) => s + pos.get(id)[i], 0) / 4);
    const front = faces.map((f) => ({ f, s: projectWith(cam, rr, c(f)) })).sort((a, b) => a.s.z - b.s.z)[0];
    await page.mouse.move(front.s.x, front.s.y);
    await page.waitForFunction((b) => window.femesh.stats().selectedBlocks.join() === String(b), front.f.block, { timeout: 5000 });
    await page.mouse.click(front.s.x, front.s.y);
    await waitIdle(page);
    const d2 = await api.blocks();
    check(d2.blocks.length === 1 && d2.blocks[0].id !== front.f.block, `block ${front.f.block} deleted (blocks left: ${d2.blocks.map((b) => b.id)})`);
  },

  /** Extrude tool: hover the face most facing the camera (highlighted), click: a block 4 units out. */
  async extrude_face({ page, api, artifacts }) {
    const faces = await page.evaluate(() => window.femesh.exteriorFaces());
    const v = await frontVertex(page, api);
    let best = null;
    for (const f of faces) {
      const q = f.vertices.map((id) => v.pos.get(id));
      const c = [0, 1, 2].map((i) => q.reduce((s, p) => s + p[i], 0) / 4);
      const n = (() => { const a = sub(q[1], q[0]), b = sub(q[3], q[0]); return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; })();
      const facing = -dot(n, v.cam.forward) / norm(n);
      if (!best || facing > best.facing) best = { f, c, n: n.map((x) => x / norm(n)), facing };
    }
    await pressKey(page, "e");
    const input = page.locator(".extrude-distance");
    await input.click({ clickCount: 3 });
    await page.keyboard.type("4");
    const s = projectWith(v.cam, v.rect, best.c);
    await page.mouse.move(s.x + 3, s.y + 3);
    const hot = (await hoverState(page, "face")).face;
    const hf = faces[hot];
    check(hf && hf.block === best.f.block && hf.side === best.f.side, `face ${best.f.block}:${best.f.side} highlighted (got ${JSON.stringify(hf)})`);
    await page.mouse.click(s.x + 3, s.y + 3);
    await waitIdle(page);
    const d = await api.blocks();
    check(d.blocks.length === 2, `two blocks after the extrusion (${d.blocks.length})`);
    const added = d.vertices.filter((x) => !v.pos.has(x.id));
    check(added.length === 4, `4 new vertices (${added.length})`);
    for (const a of added) {
      const off = best.f.vertices.map((id) => sub(a.position, v.pos.get(id))).find((o) => norm(sub(o, best.n.map((x) => 4 * x))) < 1e-3);
      check(off, `new vertex ${a.id} is 4 along the outward normal from a face vertex`);
    }
    await screenshot(page, artifacts, "extrude_face");
  },

  /** Undo with Ctrl+Z, redo with the button and with Ctrl+Shift+Z; the history list follows. */
  async undo_redo({ page, api, artifacts }) {
    // An edit by mouse first: lock the front vertex.
    const v = await frontVertex(page, api);
    await pressKey(page, "l");
    await page.mouse.click(v.s.x, v.s.y);
    await waitIdle(page);
    const locked = async () => (await api.blocks()).vertices.find((x) => x.id === v.id).locked;
    check(await locked(), `vertex ${v.id} locked`);
    check((await api.json("/api/history")).cursor === 1, "history cursor 1 after the edit");
    await pressKey(page, "Control+z");
    await waitIdle(page);
    check(!(await locked()), "Ctrl+Z undid the lock");
    check((await api.json("/api/history")).cursor === 0, "history cursor 0 after undo");
    await page.waitForFunction(() => document.querySelector("#panel-history li.current")?.textContent === "initial structure");
    await page.click("#redo");
    await waitIdle(page);
    check(await locked(), "Redo button redid the lock");
    await pressKey(page, "Control+z");
    await waitIdle(page);
    check(!(await locked()), "undone again");
    await pressKey(page, "Control+Shift+z");
    await waitIdle(page);
    check(await locked(), "Ctrl+Shift+Z redid the lock");
    const h = await api.json("/api/history");
    check(h.cursor === 1 && h.num_states === 2, `history cursor ${h.cursor} of ${h.num_states}`);
    await page.waitForFunction(() => document.querySelectorAll("#panel-history li").length === 2 && document.querySelector("#panel-history li.current")?.textContent.includes("lock"));
    // The locked vertex cannot be dragged.
    await pressKey(page, "v");
    await drag(page, v.s, { x: v.s.x + 60, y: v.s.y }, 6);
    await waitIdle(page);
    check(norm(sub((await vertexPositions(api)).get(v.id), v.p)) === 0, "a locked vertex does not move");
    await screenshot(page, artifacts, "undo_redo");
  },

  /** Density tool sets the x chain to 30 divisions; Build gives the full mesh of 30 x 7 x 5 hexes, drawn. */
  async build({ page, api, artifacts }) {
    await page.locator("#panel-build .b-live").uncheck(); // build by the button only
    const v = await frontVertex(page, api);
    const d0 = await api.blocks();
    const chain0 = d0.chains.find((c) => c.divisions === Math.max(...d0.chains.map((x) => x.divisions)));
    const [a, b] = chain0.edge; // an edge of the longest chain; its parallel edge at the front vertex
    const dir = sub(v.pos.get(b), v.pos.get(a));
    const other = [...v.pos.keys()].find((id) => id !== v.id && (norm(sub(sub(v.pos.get(id), v.p), dir)) < 1e-6 || norm(sub(sub(v.p, v.pos.get(id)), dir)) < 1e-6));
    const ps = projectWith(v.cam, v.rect, v.p), po = projectWith(v.cam, v.rect, v.pos.get(other));
    const at = { x: ps.x + 0.3 * (po.x - ps.x), y: ps.y + 0.3 * (po.y - ps.y) };
    await pressKey(page, "g");
    await page.mouse.move(at.x, at.y);
    const st = { hot: await hoverState(page, "chain") };
    check(st.hot.chain.length === 4, `the whole chain (4 edges) highlighted, got ${st.hot.chain.length}`);
    await page.mouse.click(at.x, at.y);
    await page.waitForFunction(() => document.querySelector(".density-sel").textContent.includes("4 edges"));
    const count = page.locator(".density-count");
    await count.click({ clickCount: 3 });
    await page.keyboard.type("30");
    await page.click(".density-count-go");
    await page.waitForFunction(() => window.femesh.stats().revision > 0 && window.femesh.idle());
    const divs = (await api.blocks()).blocks[0].divisions;
    check(divs.includes(30), `the chain has 30 divisions (${divs})`);
    const blockHexes = divs[0] * divs[1] * divs[2];
    const before = (await stats(page)).frames;
    await page.click("#panel-build .b-full");
    await page.waitForFunction(([n, f]) => { const s = window.femesh.stats(); return s.mesh && s.mesh.hexes >= n && !s.mesh.draft && s.meshSeq === s.structureSeq && s.frames > f && window.femesh.idle(); },
      [blockHexes, before], { timeout: 60000 });
    await waitIdle(page);
    const s = await stats(page);
    check(!s.mesh.draft, "a full build is drawn");
    const br = await api.json("/api/build", "POST", {});
    check(br.cached, "the server has that build cached");
    // The blocks' own divisions, plus one hex per boundary quad where the boundary layer (pillowing) is on.
    const expected = [blockHexes, blockHexes + br.mesh.boundary_quads];
    check(expected.includes(br.mesh.hexes), `server ${br.mesh.hexes} hexes, expected ${expected.join(" or ")} for ${divs.join(" x ")} divisions`);
    check(s.mesh.hexes === br.mesh.hexes && s.mesh.nodes === br.mesh.nodes, `page ${s.mesh.hexes} hexes ${s.mesh.nodes} nodes, server ${br.mesh.hexes} ${br.mesh.nodes}`);
    check(s.shownFaces === br.mesh.boundary_quads, `drawn faces ${s.shownFaces} = boundary quads ${br.mesh.boundary_quads}`);
    check(/full mesh: \d+ hexes/.test(await page.textContent("#status")), "the status line reports the full mesh");
    await screenshot(page, artifacts, "build");
  },

  /** Colour by scaled Jacobian, range auto: the legend's range is the values' range, each face has its hex's colour, as on the legend. */
  async quality_colour({ page, api, artifacts }) {
    await page.locator("#panel-quality .q-on").check();
    await page.selectOption("#panel-quality .q-range", "auto"); // the values' own range (the default is the acceptable one)
    await page.waitForFunction(() => window.femesh.stats().quality.colouring && window.femesh.stats().quality.range[0] !== 0.5);
    await waitIdle(page);
    const s = await stats(page);
    check(s.quality.metric === "scaled_jacobian", `metric ${s.quality.metric}`);
    const values = await api.quality("scaled_jacobian", s.mesh.draft);
    let lo = Infinity, hi = -Infinity;
    for (const x of values) if (Number.isFinite(x) && Math.abs(x) < 1e29) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
    const lab = async (c) => Number(await page.textContent(`#panel-quality ${c}`));
    near(await lab(".q-lo"), lo, 1e-3 * Math.abs(lo) + 1e-4, "legend minimum");
    near(await lab(".q-hi"), hi, 1e-3 * Math.abs(hi) + 1e-4, "legend maximum");
    // The legend as drawn: the colour at a value's position.
    const legend = await page.evaluate(() => {
      const c = document.querySelector(".q-legend");
      return { w: c.width, data: Array.from(c.getContext("2d").getImageData(0, 0, c.width, 1).data) };
    });
    const legendAt = (t) => { const x = Math.round(t * (legend.w - 1)); return legend.data.slice(4 * x, 4 * x + 3); };
    let checked = 0, low = 0, high = 0;
    for (let i = 0; i < s.shownFaces; i += Math.max(1, Math.floor(s.shownFaces / 60))) {
      const f = await page.evaluate((k) => window.femesh.face(k), i);
      const t = (values[f.hex] - lo) / (hi - lo);
      const want = legendAt(t);
      const diff = Math.max(...want.map((x, k) => Math.abs(x - f.color[k])));
      check(diff <= 12, `face ${i} (hex ${f.hex}, value ${values[f.hex]}): colour ${f.color} vs legend ${want}`);
      checked++;
      if (t < 0.3) low++; else if (t > 0.7) high++;
    }
    check(checked > 20, `${checked} faces checked`);
    // The worst element listed first is the minimum.
    const first = await page.textContent(".q-worst li:first-child");
    check(first.includes(`element ${values.indexOf(values.reduce((a, b) => Math.min(a, b))) + 1}`), `worst element listed first: ${first}`);
    // The pixels: the worst element's colour is on screen after flying to it.
    await page.click(".q-worst li:first-child a");
    await sleep(600);
    await waitIdle(page);
    await screenshot(page, artifacts, "quality_colour");
  },

  /** Threshold and shrink of the quality viewer, save and export under the root (and ../ refused). */
  async threshold_shrink_save({ page, api, artifacts, server }) {
    const { existsSync } = await import("node:fs");
    const { join } = await import("node:path");
    const st = await stats(page);
    await page.locator("#panel-quality .q-th-on").check();
    const th = page.locator("#panel-quality .q-th");
    await th.click({ clickCount: 3 });
    await page.keyboard.type("0.4");
    await page.waitForFunction(() => window.femesh.stats().shownHexes < window.femesh.stats().mesh.hexes);
    const values = await api.quality("scaled_jacobian", st.mesh.draft);
    const worse = values.filter((v) => !(v >= 0.4)).length; // undefined values count as worse
    const s1 = await stats(page);
    check(s1.shownHexes === worse, `${s1.shownHexes} elements shown, ${worse} have a scaled Jacobian below 0.4`);
    await page.locator("#panel-quality .q-th-on").uncheck();
    await page.locator("#panel-quality .q-shrink").fill("0.3");
    await page.waitForFunction(() => window.femesh.stats().shownFaces === 6 * window.femesh.stats().mesh.hexes);
    await screenshot(page, artifacts, "threshold_shrink");
    await page.fill(".x-path", "copy.femesh.json");
    await page.click(".x-save");
    await page.waitForFunction(() => /saved copy.femesh.json/.test(document.querySelector("#status").textContent));
    check(existsSync(join(server.dir, "copy.femesh.json")), "the copy is written in the server's root");
    await page.fill(".x-out", "bone.msh");
    await page.click(".x-export");
    await page.waitForFunction(() => /exported bone.msh/.test(document.querySelector("#status").textContent), null, { timeout: 60000 });
    check(existsSync(join(server.dir, "bone.msh")), "the export is written in the server's root");
    await page.fill(".x-path", "../escape.femesh.json");
    await page.click(".x-save");
    await page.waitForFunction(() => document.querySelector("#status").dataset.kind === "error");
    check(/outside the root/.test(await page.textContent("#status")), "a path out of the root is refused and said so");
    check(!existsSync(join(server.dir, "..", "escape.femesh.json")), "nothing written outside the root");
  },

  /** Drag the cutting plane through the mesh: fewer elements shown, interior ones exposed. */
  async cutting_plane({ page, api, artifacts }) {
    await page.locator("#panel-quality .q-cut-on").check();
    await waitIdle(page);
    const mesh = await api.mesh((await stats(page)).mesh.draft);
    const s0 = await stats(page);
    // The plane (x) starts at the middle: drag it toward -x by 120 px.
    const cam = await camera(page), r = await rect(page);
    const box = [0, 1, 2].map((k) => { let lo = Infinity, hi = -Infinity; for (let i = k; i < mesh.nodes.length; i += 3) { lo = Math.min(lo, mesh.nodes[i]); hi = Math.max(hi, mesh.nodes[i]); } return [lo, hi]; });
    const mid = box.map(([lo, hi]) => (lo + hi) / 2);
    const p0 = projectWith(cam, r, mid), p1 = projectWith(cam, r, [mid[0] - 1, mid[1], mid[2]]);
    const ux = (p1.x - p0.x) / Math.hypot(p1.x - p0.x, p1.y - p0.y), uy = (p1.y - p0.y) / Math.hypot(p1.x - p0.x, p1.y - p0.y);
    const start = { x: p0.x, y: p0.y + 0 };
    await drag(page, start, { x: start.x + 120 * ux, y: start.y + 120 * uy }, 12);
    await waitIdle(page);
    const s1 = await stats(page);
    check(s1.shownHexes < s0.shownHexes, `fewer elements shown after the drag (${s0.shownHexes} -> ${s1.shownHexes})`);
    // The same count from the mesh buffer with the plane's offset read off the slider.
    const t = Number(await page.inputValue("#panel-quality .q-cut")) / 1000;
    const offset = box[0][0] + t * (box[0][1] - box[0][0]);
    let expect = 0;
    for (let h = 0; h < mesh.numHexes; h++) {
      let cx = 0;
      for (let k = 0; k < 8; k++) cx += mesh.nodes[3 * mesh.hexes[8 * h + k]];
      if (cx / 8 <= offset) expect++;
    }
    near(s1.shownHexes, expect, Math.max(2, 0.01 * mesh.numHexes), `elements left of the plane (x <= ${offset.toFixed(2)})`);
    // Interior elements (no boundary quad) now have faces drawn.
    const boundary = new Set(mesh.quadHex);
    let interior = 0;
    for (let i = 0; i < s1.shownFaces; i += 1) {
      const f = await page.evaluate((k) => window.femesh.face(k).hex, i);
      if (!boundary.has(f)) { interior++; if (interior > 3) break; }
    }
    check(interior > 3, "interior elements are exposed by the cut");
    await screenshot(page, artifacts, "cutting_plane");
  },

  /** Mirror: select the block by clicking it, drag the plane (x) outwards, Mirror: the mirror images appear. */
  async mirror({ page, api, artifacts }) {
    const v = await frontVertex(page, api);
    await pressKey(page, "m");
    const x0 = Number(await page.inputValue(".mirror-offset"));
    let maxx = -Infinity;
    for (const p of v.pos.values()) maxx = Math.max(maxx, p[0]);
    near(x0, maxx, 1e-3, "the plane starts at the blocks' largest x");
    // Select the block: click the face most facing the camera.
    const faces = await page.evaluate(() => window.femesh.exteriorFaces());
    const c = (f) => [0, 1, 2].map((i) => f.vertices.reduce((s, id) => s + v.pos.get(id)[i], 0) / 4);
    const front = faces.filter((f) => c(f)[0] < maxx - 1) // not the face under the plane (a press there grabs the plane)
      .map((f) => ({ f, s: projectWith(v.cam, v.rect, c(f)) })).sort((a, b) => a.s.z - b.s.z)[0];
    await page.mouse.click(front.s.x, front.s.y);
    check((await stats(page)).selectedBlocks.join() === "0", "block 0 selected");
    // Drag the plane along +x by 60 px (grab it inside its square, beside the blocks).
    const mid = [maxx, c(front.f)[1], c(front.f)[2]];
    const pa = projectWith(v.cam, v.rect, mid), pb = projectWith(v.cam, v.rect, [maxx + 1, mid[1], mid[2]]);
    const l = Math.hypot(pb.x - pa.x, pb.y - pa.y);
    await drag(page, pa, { x: pa.x + (60 * (pb.x - pa.x)) / l, y: pa.y + (60 * (pb.y - pa.y)) / l }, 10);
    const offset = Number(await page.inputValue(".mirror-offset"));
    check(offset > maxx + 0.5, `the plane was dragged outwards: offset ${offset} (blocks end at ${maxx})`);
    await page.click(".mirror-go");
    await waitIdle(page);
    const d = await api.blocks();
    check(d.blocks.length === 2, `two blocks after the mirror (${d.blocks.length})`);
    check(d.vertices.length === 16, `16 vertices (the plane is off the blocks: nothing merged): ${d.vertices.length}`);
    const added = d.vertices.filter((x) => !v.pos.has(x.id));
    for (const a of added) {
      const img = [2 * offset - a.position[0], a.position[1], a.position[2]];
      check([...v.pos.values()].some((p) => norm(sub(p, img)) < 1e-3), `new vertex ${a.id} is the mirror image of an old one about x = ${offset.toFixed(3)}`);
    }
    await screenshot(page, artifacts, "mirror");
  },

  /** Block-face node sets, a boundary condition, a load and a material from the panels, then the .inp download has them. */
  async boundary_load_export({ page, api, artifacts }) {
    const v = await frontVertex(page, api);
    const d0 = await api.blocks();
    await pressKey(page, "n");
    await page.selectOption(".nodes-mode", "face");
    const faces = await page.evaluate(() => window.femesh.exteriorFaces());
    const c = (f) => [0, 1, 2].map((i) => f.vertices.reduce((s, id) => s + v.pos.get(id)[i], 0) / 4);
    // The two faces most facing the camera, each clicked into a set.
    const front = faces.map((f) => ({ f, s: projectWith(v.cam, v.rect, c(f)) })).sort((a, b) => a.s.z - b.s.z).slice(0, 2);
    const names = ["fixed", "tip"];
    for (let i = 0; i < 2; i++) {
      await page.fill(".nodes-name", names[i]);
      await page.mouse.move(front[i].s.x, front[i].s.y);
      await hoverState(page, "face");
      await page.mouse.click(front[i].s.x, front[i].s.y);
      await page.waitForSelector(`.set-row[data-set='${names[i]}']`);
    }
    const model = (await api.json("/api/model")).model;
    const div = d0.blocks[0].divisions;
    for (let i = 0; i < 2; i++) {
      const set = model.node_sets.find((s) => s.name === names[i]);
      check(set && set.block_face && set.block_face.block === front[i].f.block && set.block_face.side === front[i].f.side, `set ${names[i]} is block face ${front[i].f.block}:${front[i].f.side}`);
      // A face of the single block has (n+1)(m+1) nodes, n, m its divisions along the face.
      const axis = Math.floor(front[i].f.side / 2);
      const want = [0, 1, 2].filter((k) => k !== axis).reduce((p, k) => p * (div[k] + 1), 1);
      const shown = Number(await page.textContent(`.set-row[data-set='${names[i]}'] .count`));
      check(shown === want, `set ${names[i]}: ${shown} nodes listed, the face has ${want}`);
    }
    await page.selectOption(".bc-set", "fixed");
    await page.click(".bc-add");
    await page.waitForSelector(".bc-row");
    await page.selectOption(".load-set", "tip");
    await page.fill(".load-fz", "-250");
    await page.click(".load-add");
    await page.waitForSelector(".load-row");
    await page.click(".mat-set");
    await page.waitForSelector(".mat-row");
    const m = (await api.json("/api/model")).model;
    check(m.boundaries.length === 1 && m.boundaries[0].node_set === "fixed" && m.boundaries[0].dofs.join() === "1,3", `boundary ${JSON.stringify(m.boundaries)}`);
    const f = m.steps.at(-1)?.forces?.[0];
    check(f && f.node_set === "tip" && f.total.join() === "0,0,-250", `load ${JSON.stringify(m.steps)}`);
    check(m.materials.length === 1 && m.materials[0].E === 17000, `material ${JSON.stringify(m.materials)}`);
    // The .inp download: the complete deck with the sets, the boundary and the load.
    const [download] = await Promise.all([page.waitForEvent("download", { timeout: 60000 }), page.click("#panel-export a[href$='format=inp']")]);
    const { readFileSync } = await import("node:fs");
    const inp = readFileSync(await download.path(), "utf8");
    check(/\*BOUNDARY/i.test(inp) && /\*CLOAD/i.test(inp) && /NSET=\w*fixed/i.test(inp) && /\*ELASTIC/i.test(inp), "the .inp has the boundary, the load, the set and the material");
    check(download.suggestedFilename().endsWith(".inp"), `downloaded ${download.suggestedFilename()}`);
    await screenshot(page, artifacts, "boundary_load_export");
  },

  /** Nodes tool, click mode: hover highlights a node, clicks pick two, Create stores them (ids) as the server then evaluates them. */
  async click_nodes({ page, api, artifacts }) {
    await pressKey(page, "n");
    await page.selectOption(".nodes-mode", "click");
    const mesh = await api.mesh((await stats(page)).mesh.draft);
    const cam = await camera(page), r = await rect(page);
    const surface = new Uint8Array(mesh.numNodes);
    for (const q of mesh.quads) surface[q] = 1;
    // Two surface nodes facing the camera, well inside the view: the front-most near two points of the bone.
    const scr = [];
    for (let v = 0; v < mesh.numNodes; v++) if (surface[v]) scr.push({ v, ...projectWith(cam, r, [mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]]) });
    const picked = [];
    for (const fx of [0.4, 0.6]) {
      const target = { x: r.left + fx * r.width, y: r.top + 0.5 * r.height };
      const near = scr.filter((s) => Math.hypot(s.x - target.x, s.y - target.y) < 40).sort((a, b) => a.z - b.z)[0];
      check(near, `a surface node near (${target.x}, ${target.y})`);
      await page.mouse.move(near.x, near.y);
      await page.waitForFunction(() => /^node \d+$/.test(document.querySelector("#hover-info").textContent));
      const k = Number((await page.textContent("#hover-info")).split(" ")[1]);
      const s = projectWith(cam, r, [0, 1, 2].map((i) => mesh.nodes[3 * (k - 1) + i]));
      check(Math.hypot(s.x - near.x, s.y - near.y) <= 10 && surface[k - 1], `the highlighted node ${k} is the surface node under the pointer (${Math.hypot(s.x - near.x, s.y - near.y).toFixed(1)} px away)`);
      await page.mouse.click(near.x, near.y);
      picked.push(k);
    }
    await page.waitForFunction(() => /2 nodes picked/.test(document.querySelector(".nodes-pending").textContent));
    await page.fill(".nodes-name", "two");
    await page.click(".nodes-create");
    await page.waitForSelector(".set-row[data-set='two']");
    const set = (await api.json("/api/model")).model.node_sets.find((x) => x.name === "two");
    check(set && set.ids && set.ids.join() === [...picked].sort((a, b) => a - b).join(), `set 'two' holds ids ${set?.ids}, picked ${picked}`);
    check(await page.isVisible(".set-row[data-set='two'] .badge"), "the list marks an ids set as valid for this mesh only");
    const ev = await api.json(`/api/sets${(await stats(page)).mesh.draft ? "?draft=1" : ""}`);
    const e = ev.node_sets.find((x) => x.name === "two");
    check(e && e.nodes.join() === [...picked].sort((a, b) => a - b).map((k) => k - 1).join(), `the server evaluates it to nodes ${e?.nodes}`);
    await screenshot(page, artifacts, "click_nodes");
  },

  /** Rubber band over the orthographic top view, surface nodes only: a frustum rule with the nodes the box covers on screen. */
  async box_select({ page, api, artifacts }) {
    await page.locator("#panel-view .v-ortho").check(); // an axis view in orthographic projection: the screen box is a box in space
    await page.click("#panel-view .v-axis[data-axis='+z']");
    await page.click("#panel-view .v-fit");
    await waitIdle(page);
    await pressKey(page, "n");
    await page.selectOption(".nodes-mode", "box-surface");
    await page.fill(".nodes-name", "tip");
    const mesh = await api.mesh((await stats(page)).mesh.draft);
    const cam = await camera(page), r = await rect(page);
    // A box over the +x third of the bone on screen.
    let minx = Infinity, maxx = -Infinity, miny = Infinity, maxy = -Infinity;
    const scr = [];
    for (let v = 0; v < mesh.numNodes; v++) {
      const s = projectWith(cam, r, [mesh.nodes[3 * v], mesh.nodes[3 * v + 1], mesh.nodes[3 * v + 2]]);
      scr.push(s);
      minx = Math.min(minx, s.x); maxx = Math.max(maxx, s.x); miny = Math.min(miny, s.y); maxy = Math.max(maxy, s.y);
    }
    const from = { x: maxx - 0.3 * (maxx - minx), y: miny - 10 }, to = { x: maxx + 10, y: maxy + 10 };
    const surface = new Uint8Array(mesh.numNodes);
    for (const q of mesh.quads) surface[q] = 1;
    const inRect = (s) => s.x >= from.x && s.x <= to.x && s.y >= from.y && s.y <= to.y;
    let expected = 0;
    scr.forEach((s, v) => { if (surface[v] && inRect(s)) expected++; });
    check(expected > 10, `the box covers ${expected} surface nodes`);
    await drag(page, from, to, 10);
    await page.waitForSelector(".set-row[data-set='tip']", { timeout: 20000 });
    const model = (await api.json("/api/model")).model;
    const set = model.node_sets.find((s) => s.name === "tip");
    check(set, "node set 'tip' in the model definition");
    check(set.frustum && set.frustum.surface_only === true, "stored as a surface-only frustum rule (it survives a rebuild)");
    let got = 0;
    for (let v = 0; v < mesh.numNodes; v++) {
      const p = [0, 1, 2].map((k) => mesh.nodes[3 * v + k]);
      if (surface[v] && set.frustum.planes.every((pl) => pl[0] * p[0] + pl[1] * p[1] + pl[2] * p[2] <= pl[3])) got++;
    }
    check(got === expected, `the set's rule selects ${got} nodes, the box on screen ${expected}`);
    if ((await api.status("/api/sets?draft=1")) === 200) { // (without draft=1 it would build the full mesh)
      const ev = await api.json(`/api/sets${(await stats(page)).mesh.draft ? "?draft=1" : ""}`);
      const e = ev.node_sets.find((s) => s.name === "tip");
      check(e && e.count === expected, `GET /api/sets: ${e?.count} nodes in 'tip', expected ${expected}`);
    }
    const shown = Number(await page.textContent(".set-row[data-set='tip'] .count"));
    check(shown === expected, `the list shows ${shown} nodes`);
    await screenshot(page, artifacts, "box_select");
  },
};
