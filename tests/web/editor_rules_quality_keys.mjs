// End-to-end tests of issue 21 (items 1-3): rubber-band sets are rules that
// follow rebuilds in any view, explicit ids are re-mapped after an edit, the
// quality panel is always of the mesh on screen, shortcuts work after side
// panel controls. Real mouse and keyboard events in Debian's Chromium; the
// results are checked through the API (web/e2e/run.mjs runs them).
import { camera, check, drag, near, pressKey, projectWith, rect, screenshot, sleep, stats, waitIdle } from "../../web/e2e/lib.mjs";

const sub = (a, b) => a.map((x, i) => x - b[i]);
const dot = (a, b) => a.reduce((s, x, i) => s + x * b[i], 0);
const norm = (a) => Math.hypot(...a);
/** Node positions of a set as the server evaluates it on the full mesh. */
async function setPositions(api, name) {
  const mesh = await api.mesh(false);
  const e = (await api.json("/api/sets")).node_sets.find((s) => s.name === name);
  check(e, `set ${name} evaluated by the server`);
  return { ids: e.nodes, pos: e.nodes.map((v) => [0, 1, 2].map((k) => mesh.nodes[3 * v + k])), mesh };
}

/** The exterior face most facing the camera, its centre on screen and its outward normal. */
async function frontFace(page, api) {
  const d = await api.blocks();
  const pos = new Map(d.vertices.map((v) => [v.id, v.position]));
  const cam = await camera(page), r = await rect(page);
  const faces = await page.evaluate(() => window.femesh.exteriorFaces());
  let best = null;
  for (const f of faces) {
    const q = f.vertices.map((id) => pos.get(id));
    const c = [0, 1, 2].map((i) => q.reduce((s, p) => s + p[i], 0) / 4);
    const a = sub(q[1], q[0]), b = sub(q[3], q[0]);
    const n = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    const facing = -dot(n, cam.forward) / norm(n);
    if (!best || facing > best.facing) best = { f, c, facing, s: projectWith(cam, r, c) };
  }
  return best;
}

/** Extrude tool: click the face most facing the camera; returns the number of blocks after. */
async function extrudeFront(page, api, distance = "3") {
  const best = await frontFace(page, api);
  await pressKey(page, "e");
  const input = page.locator(".extrude-distance");
  await input.click({ clickCount: 3 });
  await page.keyboard.type(distance);
  await page.mouse.move(best.s.x + 3, best.s.y + 3);
  await sleep(150);
  await page.mouse.click(best.s.x + 3, best.s.y + 3);
  await waitIdle(page);
  return (await api.blocks()).blocks.length;
}

/** Every point of `a` has one of `b` within tol. */
function covered(a, b, tol) {
  let worst = 0;
  for (const p of a) {
    let d = Infinity;
    for (const q of b) d = Math.min(d, norm(sub(p, q)));
    worst = Math.max(worst, d);
  }
  return worst <= tol ? null : worst;
}

export const tests = {
  /**
   * In the default perspective view a rubber band (surface nodes) is stored as
   * a frustum rule, and after an extrude and an undo the set has the same
   * nodes: the server's evaluation equals what the band covered on screen.
   */
  async band_rule_survives_edits({ page, api, artifacts }) {
    check(!(await camera(page)).ortho, "the default view is perspective");
    await pressKey(page, "n");
    await page.selectOption(".nodes-mode", "box-surface");
    await page.fill(".nodes-name", "distal");
    const mesh = await api.mesh(false);
    const cam = await camera(page), r = await rect(page);
    const surface = new Uint8Array(mesh.numNodes);
    for (const q of mesh.quads) surface[q] = 1;
    const scr = [];
    let minx = Infinity, maxx = -Infinity, miny = Infinity, maxy = -Infinity;
    for (let v = 0; v < mesh.numNodes; v++) {
      const s = projectWith(cam, r, [0, 1, 2].map((k) => mesh.nodes[3 * v + k]));
      scr.push(s);
      minx = Math.min(minx, s.x); maxx = Math.max(maxx, s.x); miny = Math.min(miny, s.y); maxy = Math.max(maxy, s.y);
    }
    // The band over the left quarter of the bone on screen.
    const from = { x: minx - 8, y: miny - 8 }, to = { x: minx + 0.25 * (maxx - minx), y: maxy + 8 };
    const inBand = (s) => s.x >= from.x && s.x <= to.x && s.y >= from.y && s.y <= to.y;
    const expected = [];
    scr.forEach((s, v) => { if (surface[v] && inBand(s)) expected.push(v); });
    check(expected.length > 10, `the band covers ${expected.length} surface nodes`);
    await drag(page, from, to, 10);
    await page.waitForSelector(".set-row[data-set='distal']", { timeout: 20000 });
    const def = (await api.json("/api/model")).model.node_sets.find((s) => s.name === "distal");
    check(def.frustum && def.frustum.planes.length === 4 && def.frustum.surface_only === true, `stored as a surface-only frustum rule: ${JSON.stringify(def).slice(0, 120)}`);
    const s0 = await setPositions(api, "distal");
    check(s0.ids.length === expected.length && s0.ids.every((v, i) => v === expected[i]),
      `the server's set is the ${expected.length} nodes the band covered (got ${s0.ids.length})`);
    await page.waitForFunction((n) => document.querySelector(".set-row[data-set='distal'] .count")?.textContent === String(n), expected.length);
    check((await page.textContent(".set-row[data-set='distal'] .rule")).includes("frustum"), "the list names the rule");
    await screenshot(page, artifacts, "band_rule");
    // An extrude (the mesh changes: more blocks, other node numbers), then undo.
    const h0 = mesh.numHexes;
    check(await extrudeFront(page, api) === 2, "the front face was extruded");
    const s1 = await setPositions(api, "distal");
    check(s1.mesh.numHexes > h0, `the mesh changed (${h0} -> ${s1.mesh.numHexes} hexes)`);
    // The rule is re-evaluated on the new mesh: exactly its surface nodes inside the four planes.
    const planes = def.frustum.planes;
    const bsurf = new Uint8Array(s1.mesh.numNodes);
    for (const q of s1.mesh.quads) bsurf[q] = 1;
    let inside = 0;
    for (let v = 0; v < s1.mesh.numNodes; v++) {
      const p = [0, 1, 2].map((k) => s1.mesh.nodes[3 * v + k]);
      if (bsurf[v] && planes.every((pl) => pl[0] * p[0] + pl[1] * p[1] + pl[2] * p[2] <= pl[3])) inside++;
    }
    check(s1.ids.length === inside, `after the extrude the set is the rule on the new mesh: ${s1.ids.length} vs ${inside}`);
    check(s1.ids.length > 0.5 * s0.ids.length, `the set is still there (${s0.ids.length} -> ${s1.ids.length} nodes)`);
    await pressKey(page, "Control+z");
    await waitIdle(page);
    check((await api.blocks()).blocks.length === 1, "undo removed the extruded block");
    const s2 = await setPositions(api, "distal");
    check(s2.ids.join() === s0.ids.join(), `after the undo the set has the same ${s0.ids.length} nodes (${s2.ids.length})`);
    const worst = covered(s0.pos, s2.pos, 1e-6);
    check(worst === null, `at the same places (worst ${worst})`);
    await screenshot(page, artifacts, "band_rule_after_undo");
  },

  /**
   * Clicked nodes are explicit ids, marked as such; after an extrude they are
   * re-mapped to the nodes nearest their old positions (the panel says how
   * many moved), and an undo maps them back to the very same nodes.
   */
  async explicit_ids_remapped({ page, api, artifacts }) {
    await pressKey(page, "n");
    await page.selectOption(".nodes-mode", "click");
    const mesh = await api.mesh(false);
    const cam = await camera(page), r = await rect(page);
    const surface = new Uint8Array(mesh.numNodes);
    for (const q of mesh.quads) surface[q] = 1;
    const scr = [];
    for (let v = 0; v < mesh.numNodes; v++) if (surface[v]) scr.push({ v, ...projectWith(cam, r, [0, 1, 2].map((k) => mesh.nodes[3 * v + k])) });
    const picked = [];
    for (const fx of [0.35, 0.45]) {
      const target = { x: r.left + fx * r.width, y: r.top + 0.5 * r.height };
      const near = scr.filter((s) => Math.hypot(s.x - target.x, s.y - target.y) < 40).sort((a, b) => a.z - b.z)[0];
      check(near, `a surface node near (${target.x}, ${target.y})`);
      await page.mouse.move(near.x, near.y);
      await page.waitForFunction(() => /^node \d+$/.test(document.querySelector("#hover-info").textContent));
      picked.push(Number((await page.textContent("#hover-info")).split(" ")[1]));
      await page.mouse.click(near.x, near.y);
    }
    await page.fill(".nodes-name", "picked");
    await page.click(".nodes-create");
    await page.waitForSelector(".set-row[data-set='picked']");
    check((await page.textContent(".set-row[data-set='picked']")).includes("explicit ids"), "the list marks the set as explicit ids");
    const old = picked.map((k) => [0, 1, 2].map((i) => mesh.nodes[3 * (k - 1) + i]));
    const h0 = mesh.numHexes;
    check(await extrudeFront(page, api) === 2, "the front face was extruded");
    await page.waitForSelector(".set-row[data-set='picked'] .badge.remapped, .set-row[data-set='picked'] .badge.refused", { timeout: 20000 });
    const badge = await page.textContent(".set-row[data-set='picked'] .badge.remapped");
    check(/re-mapped: \d+ of 2 moved/.test(badge), `the panel says how many moved: "${badge}"`);
    const after = await api.mesh(false);
    check(after.numHexes !== h0, "the mesh changed");
    const ids = (await api.json("/api/model")).model.node_sets.find((s) => s.name === "picked").ids;
    // Each new id is the node of the new mesh nearest an old position.
    for (const p of old) {
      let best = -1, bd = Infinity;
      for (let v = 0; v < after.numNodes; v++) {
        const d = norm(sub([0, 1, 2].map((k) => after.nodes[3 * v + k]), p));
        if (d < bd) { bd = d; best = v; }
      }
      check(ids.includes(best + 1), `the node nearest (${p.map((x) => x.toFixed(2))}) is ${best + 1}, in the re-mapped ids ${ids}`);
    }
    const note = await page.textContent(".ids-note");
    check(/explicit ids after the edit \(history step \d+\): picked: \d ids re-mapped, \d of 2 nodes moved/.test(note), `the panel says so: ${note}`);
    await screenshot(page, artifacts, "explicit_ids_remapped");
    await pressKey(page, "Control+z");
    await waitIdle(page);
    await page.waitForFunction(() => !document.querySelector("#status").textContent.startsWith("undo"), null, { timeout: 20000 }).catch(() => {});
    await waitIdle(page);
    const back = (await api.json("/api/model")).model.node_sets.find((s) => s.name === "picked").ids;
    check(back.join() === [...picked].sort((a, b) => a - b).join(), `after the undo the ids are the picked ones again (${back} vs ${picked})`);
  },

  /**
   * Colour-by off: after an edit and its rebuild the worst list, the legend
   * (the acceptable range), the histogram and the summary are of the new
   * mesh, as the server gives it; auto and manual ranges; flying to the worst
   * element with the cutting plane on moves the plane so that it is drawn.
   */
  async quality_always_current({ page, api, artifacts }) {
    check(!(await stats(page)).quality.colouring, "colour-by is off");
    // An edit by mouse: drag the front vertex 60 px (the full build follows).
    const d = await api.blocks();
    const cam = await camera(page), r = await rect(page);
    const front = d.vertices.map((v) => ({ v, s: projectWith(cam, r, v.position) })).sort((a, b) => a.s.z - b.s.z)[0];
    await pressKey(page, "v");
    await drag(page, front.s, { x: front.s.x + 60, y: front.s.y - 40 }, 10);
    await waitIdle(page);
    await page.waitForFunction(() => { const s = window.femesh.stats(); return s.mesh && !s.mesh.draft && s.quality.worst.length === 10; }, null, { timeout: 30000 });
    const values = await api.quality("scaled_jacobian", false);
    let worst = 0;
    for (let h = 1; h < values.length; h++) if (values[h] < values[worst]) worst = h;
    const first = await page.textContent(".q-worst li:first-child");
    check(first.includes(`element ${worst + 1} `) && first.includes(values[worst].toPrecision(4)),
      `the worst element listed is the server's: "${first}" vs element ${worst + 1} = ${values[worst].toPrecision(4)}`);
    // Legend: Verdict's acceptable range for the scaled Jacobian.
    const summary = (await api.json("/api/quality/summary")).quality.metrics.scaled_jacobian;
    check(summary.acceptable, "the server gives an acceptable range");
    near(Number(await page.textContent(".q-lo")), summary.acceptable[0], 1e-6, "legend low end = acceptable low");
    near(Number(await page.textContent(".q-hi")), summary.acceptable[1], 1e-6, "legend high end = acceptable high");
    check((await page.textContent(".q-dir")).includes("acceptable"), "the legend says it is the acceptable range");
    // Histogram: every element counted once.
    const bins = JSON.parse(await page.getAttribute(".q-hist", "data-bins"));
    const defined = values.filter((v) => Number.isFinite(v) && Math.abs(v) < 1e29).length;
    check(bins.bins.reduce((a, b) => a + b, 0) === defined, `histogram counts ${bins.bins.reduce((a, b) => a + b, 0)} = ${defined} elements`);
    near(bins.x0, Math.min(summary.min, summary.acceptable[0]), 1e-5, "the histogram's x axis starts at the smaller of the minimum and the range");
    const line = await page.textContent(".q-summary");
    check(line.startsWith("full mesh") && line.includes(`${values.length} elements`) && line.includes(`${summary.num_outside_acceptable} outside`), `summary line: ${line}`);
    // Auto and manual ranges.
    await page.selectOption(".q-range", "auto");
    near(Number(await page.textContent(".q-lo")), summary.min, 1e-3 * Math.abs(summary.min) + 1e-4, "auto: legend low = minimum");
    await page.selectOption(".q-range", "manual");
    await page.fill(".q-range-lo", "0.2");
    await page.fill(".q-range-hi", "0.9");
    await page.locator(".q-range-hi").press("Tab");
    await page.waitForFunction(() => document.querySelector(".q-lo").textContent === "0.2000");
    check((await page.textContent(".q-hi")) === "0.9000", "manual range shown");
    await page.selectOption(".q-range", "acceptable");
    // Cutting plane on x, flipped so the worst element is cut away; click it in the list.
    await page.locator("#panel-quality .q-cut-on").check();
    const c = await page.evaluate((h) => window.femesh.hexCentroid(h), worst);
    const camPos = (await camera(page)).position;
    // Put the plane so that the element is on the removed side.
    await page.locator("#panel-quality .q-cut-flip").setChecked(c[0] > camPos[0] ? false : true);
    await page.locator("#panel-quality .q-cut").fill(c[0] > camPos[0] ? "0" : "1000");
    await page.waitForFunction((h) => !window.femesh.hexDrawn(h), worst);
    await page.click(".q-worst li:first-child a");
    await sleep(700);
    await waitIdle(page);
    check(await page.evaluate((h) => window.femesh.hexDrawn(h), worst), `element ${worst + 1} is drawn after flying to it (the plane moved)`);
    const s = await stats(page);
    check(s.shownHexes < values.length, `the cut still hides some elements (${s.shownHexes} of ${values.length})`);
    await screenshot(page, artifacts, "quality_always_current");
  },

  /** F, the tool letters and Ctrl+Z work after a slider, a checkbox and a select were touched; Escape gives the view the focus. */
  async keys_after_controls({ page, api, artifacts }) {
    const cam0 = await camera(page);
    // Orbit away (drag on empty space), then touch the shrink slider.
    await page.mouse.move(60, 700);
    await drag(page, { x: 100, y: 650 }, { x: 300, y: 600 }, 8);
    const cam1 = await camera(page);
    check(norm(sub(cam1.position, cam0.position)) > 1, "the drag orbited the view");
    await page.locator("#panel-quality .q-shrink").click();
    check((await page.evaluate(() => window.femesh.focused())).startsWith("input.q-shrink"), "the slider has the focus");
    await page.keyboard.press("f");
    await page.waitForFunction(([x, y, z]) => { const p = window.femesh.camera().position; return Math.hypot(p[0] - x, p[1] - y, p[2] - z) > 0; }, cam1.position);
    const cam2 = await camera(page);
    const dist = (c) => norm(sub(c.position, c.target));
    near(dist(cam2), dist(cam0), 1e-3 * dist(cam0), "F fitted the view after touching the slider");
    // A checkbox, then a tool letter.
    await page.locator("#panel-view .v-seeds").click();
    await page.locator("#panel-view .v-seeds").click();
    await page.keyboard.press("s");
    check((await stats(page)).tool === "split", "S chose the split tool after a checkbox");
    // A select: the letter is a shortcut, not a jump to an option.
    await page.selectOption(".q-metric", "scaled_jacobian");
    await page.keyboard.press("e");
    check((await stats(page)).tool === "extrude", "E chose the extrude tool with the metric select focused");
    check((await page.inputValue(".q-metric")) === "scaled_jacobian", "the select kept its value");
    // Ctrl+Z after a checkbox: lock a vertex by mouse first.
    const d = await api.blocks();
    const cam = await camera(page), r = await rect(page);
    const front = d.vertices.map((v) => ({ v, s: projectWith(cam, r, v.position) })).sort((a, b) => a.s.z - b.s.z)[0];
    await pressKey(page, "l");
    await page.mouse.click(front.s.x, front.s.y);
    await waitIdle(page);
    check((await api.blocks()).vertices.find((v) => v.id === front.v.id).locked, "vertex locked");
    await page.locator("#panel-build .b-mesh").click();
    await page.locator("#panel-build .b-mesh").click();
    await page.keyboard.press("Control+z");
    await waitIdle(page);
    check(!(await api.blocks()).vertices.find((v) => v.id === front.v.id).locked, "Ctrl+Z undid the lock after a checkbox was touched");
    // In a text field letters type; Escape returns the focus to the view.
    await page.locator(".q-th").click();
    await page.keyboard.press("Escape");
    check((await page.evaluate(() => window.femesh.focused())) === "view", "Escape gave the focus to the view");
    await page.keyboard.press("n");
    check((await stats(page)).tool === "nodes", "and the keys work at once");
    await screenshot(page, artifacts, "keys_after_controls");
  },
};
