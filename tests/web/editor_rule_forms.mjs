// End-to-end test of issue 21 (what was left: forms for every rule the model
// can hold): node sets by sphere (its centre a node clicked in the view),
// nearest node, box, union and difference, and surfaces by a block face and
// by a box, made from the side panel's forms with real mouse clicks and keys
// in Chromium. Each is checked against the mesh buffer (the nodes within the
// radius, the nearest node, the boundary faces inside the box, ...), then the
// project file on disk and the exported .inp deck must hold them.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { camera, check, faceSet, pressKey, projectWith, rect, screenshot, sleep, waitIdle } from "../../web/e2e/lib.mjs";

/** Chooses an option of a select by keyboard: focus it, then arrow keys until it holds `value`. */
async function choose(page, selector, value) {
  const sel = page.locator(selector);
  await sel.focus();
  const options = await sel.evaluate((s) => [...s.options].map((o) => o.value));
  const want = options.indexOf(value);
  check(want >= 0, `${selector} offers ${value} (has ${options.join(", ")})`);
  for (let i = 0; i < options.length + 1; i++) {
    const at = options.indexOf(await sel.inputValue());
    if (at === want) return;
    await page.keyboard.press(at < want ? "ArrowDown" : "ArrowUp");
  }
  check(false, `${selector}: could not choose ${value} by keyboard (at ${await sel.inputValue()})`);
}

/** Clicks a field, selects what it holds and types `text`. */
async function typeInto(page, selector, text) {
  await page.locator(selector).click({ clickCount: 3 });
  await page.keyboard.press("Control+a");
  await page.keyboard.type(text);
}

/** The ids (1-based) of an .inp set: the lines after `head` up to the next keyword. */
function inpSet(inp, head) {
  const at = inp.indexOf(head + "\n") >= 0 ? inp.indexOf(head + "\n") : inp.indexOf(head + ", GENERATE\n");
  if (at < 0) return null;
  const first = inp.indexOf("\n", at) + 1;
  const end = inp.indexOf("*", first);
  const body = inp.slice(first, end < 0 ? undefined : end).trim();
  const nums = body.split(/[\s,]+/).filter(Boolean).map(Number);
  if (inp.startsWith(", GENERATE", at + head.length)) {
    const [a, b, s] = nums, out = [];
    for (let i = a; i <= b; i += s) out.push(i);
    return out;
  }
  return nums;
}

const sameIds = (a, b) => a.length === b.length && a.every((x, i) => x === b[i]);
const sorted = (a) => [...a].sort((x, y) => x - y);

export const tests = {
  async rule_forms({ page, api, artifacts, server }) {
    // Two block-face sets by clicks in the view (the union's and difference's operands).
    await faceSet(page, api, "fixed", 0);
    await page.waitForSelector(".set-row[data-set='fixed']");
    await faceSet(page, api, "tip", 1);
    await page.waitForSelector(".set-row[data-set='tip']");
    await waitIdle(page);
    const mesh = await api.mesh(false);
    const P = (v) => [0, 1, 2].map((k) => mesh.nodes[3 * v + k]);
    const dist = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    const surface = new Uint8Array(mesh.numNodes);
    for (const q of mesh.quads) surface[q] = 1;

    // Sphere: its centre is a surface node clicked with the Nodes tool (click mode), taken by "⌖ clicked node".
    await pressKey(page, "n");
    await choose(page, ".nodes-mode", "click");
    const cam = await camera(page), r = await rect(page);
    const target = { x: r.left + 0.5 * r.width, y: r.top + 0.5 * r.height };
    let under = null;
    for (let v = 0; v < mesh.numNodes; v++) {
      if (!surface[v]) continue;
      const s = projectWith(cam, r, P(v));
      if (Math.hypot(s.x - target.x, s.y - target.y) < 60 && (!under || s.z < under.s.z)) under = { v, s };
    }
    check(under, "a surface node near the middle of the view");
    await page.mouse.move(under.s.x, under.s.y);
    await page.waitForFunction(() => /^node \d+$/.test(document.querySelector("#hover-info").textContent));
    const picked = Number((await page.textContent("#hover-info")).split(" ")[1]) - 1;
    await page.mouse.click(under.s.x, under.s.y);
    await page.click(".ns-pick");
    const centre = (await page.inputValue(".ns-point")).split(" ").map(Number);
    check(dist(centre, P(picked)) < 1e-4 * (1 + Math.hypot(...P(picked))), `the centre is the clicked node ${picked + 1}: ${centre}`);
    await typeInto(page, ".ns-name", "ball");
    await typeInto(page, ".ns-radius", "3");
    await page.click(".ns-add");
    await page.waitForSelector(".set-row[data-set='ball']");

    // Nearest node to a typed point (the mesh's bounding-box centre).
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let v = 0; v < mesh.numNodes; v++) P(v).forEach((x, k) => { lo[k] = Math.min(lo[k], x); hi[k] = Math.max(hi[k], x); });
    const mid = lo.map((x, k) => Number(((x + hi[k]) / 2).toFixed(3)));
    await choose(page, ".ns-rule", "nearest");
    await typeInto(page, ".ns-name", "middle");
    await typeInto(page, ".ns-point", mid.join(" "));
    await page.click(".ns-add");
    await page.waitForSelector(".set-row[data-set='middle']");

    // Box, surface nodes only: the +x third of the bounding box.
    const x0 = lo[0] + (2 / 3) * (hi[0] - lo[0]);
    const boxText = [x0, lo[1] - 1, lo[2] - 1, hi[0] + 1, hi[1] + 1, hi[2] + 1].map((x) => x.toFixed(3)).join(" ");
    const box = boxText.split(" ").map(Number);
    const inBox = (p) => p.every((x, k) => x >= box[k] && x <= box[k + 3]);
    await choose(page, ".ns-rule", "box");
    await typeInto(page, ".ns-name", "distal");
    await typeInto(page, ".ns-box", boxText);
    await page.click(".ns-surface");
    await page.click(".ns-add");
    await page.waitForSelector(".set-row[data-set='distal']");

    // Union of fixed and tip (ticked), difference ball minus fixed.
    await choose(page, ".ns-rule", "union");
    check(await page.isVisible(".ns-union-row") && !(await page.isVisible(".ns-radius-row")) && !(await page.isVisible(".ns-box-row")),
      "only the union's fields are shown for a union");
    await typeInto(page, ".ns-name", "both");
    await page.click(".ns-union input[value='fixed']");
    await page.click(".ns-union input[value='tip']");
    await page.click(".ns-add");
    await page.waitForSelector(".set-row[data-set='both']");
    await choose(page, ".ns-rule", "difference");
    await typeInto(page, ".ns-name", "rest");
    await choose(page, ".ns-a", "ball");
    await choose(page, ".ns-b", "fixed");
    await page.click(".ns-add");
    await page.waitForSelector(".set-row[data-set='rest']");

    // A bad one is refused, naming the field, and changes nothing.
    const before = JSON.stringify((await api.json("/api/model")).model);
    await choose(page, ".ns-rule", "sphere");
    await typeInto(page, ".ns-name", "bad");
    await typeInto(page, ".ns-point", "1 2");
    await page.click(".ns-add");
    await page.waitForFunction(() => document.querySelector("#status").dataset.kind === "error");
    check(/centre needs three numbers/.test(await page.textContent("#status")), `a two-number centre is refused: ${await page.textContent("#status")}`);
    await typeInto(page, ".ns-point", hi.map((x) => (x + 50).toFixed(1)).join(" "));
    await typeInto(page, ".ns-radius", "1"); // a sphere far off the part holds no node: refused before it is stored
    await page.click(".ns-add");
    await page.waitForFunction(() => document.querySelector("#status").dataset.kind === "error" && /bad/.test(document.querySelector("#status").textContent));
    check(/empty selection/.test(await page.textContent("#status")), `an empty sphere is refused: ${await page.textContent("#status")}`);
    check(JSON.stringify((await api.json("/api/model")).model) === before, "a refused set changes nothing");

    // Surfaces: the block face of 'fixed' (chosen by its name in the select), and a box (the +x third).
    const model0 = (await api.json("/api/model")).model;
    const fixedFace = model0.node_sets.find((s) => s.name === "fixed").block_face;
    await typeInto(page, ".sf-name", "face");
    await choose(page, ".sf-face", `${fixedFace.block}:${fixedFace.side}`);
    await page.click(".sf-add");
    await page.waitForSelector(".model-tree .tree-row[data-kind='surface']:has-text('face')");
    await choose(page, ".sf-rule", "box");
    await typeInto(page, ".sf-name", "cap");
    await typeInto(page, ".sf-box", boxText);
    await page.click(".sf-add");
    await page.waitForSelector(".model-tree .tree-row[data-kind='surface']:has-text('cap')");
    // A pressure on cap, a BC on both, a material: a complete deck.
    await choose(page, ".pr-surface", "cap");
    await typeInto(page, ".pr-value", "2");
    await page.click(".pr-add");
    await page.waitForSelector(".pressure-row");
    await choose(page, ".bc-set", "fixed");
    await page.click(".bc-add");
    await page.waitForSelector(".bc-row");
    await page.click(".mat-set");
    await page.waitForSelector(".mat-row");
    // An element set by material: with no section, the first material's elements are all of them.
    await typeInto(page, ".es-name", "bony");
    await choose(page, ".es-rule", "material");
    await choose(page, ".es-mat", "bone");
    await page.click(".es-add");
    await page.waitForSelector(".model-tree .tree-row[data-kind='elset']:has-text('bony')");
    await screenshot(page, artifacts, "rule_forms");

    // The project file on disk holds the rules as made.
    const file = JSON.parse(readFileSync(join(server.dir, "sample_phalanx.femesh.json"), "utf8"));
    const m = file.model;
    const ns = (n) => m.node_sets.find((s) => s.name === n);
    check(ns("ball")?.sphere?.radius === 3 && dist(ns("ball").sphere.centre, centre) < 1e-9, `ball: ${JSON.stringify(ns("ball"))}`);
    check(ns("middle")?.nearest && dist(ns("middle").nearest.point, mid) < 1e-9, `middle: ${JSON.stringify(ns("middle"))}`);
    check(ns("distal")?.box?.surface_only === true && dist(ns("distal").box.min, box.slice(0, 3)) < 1e-9, `distal: ${JSON.stringify(ns("distal"))}`);
    check(sameIds(ns("both")?.union ?? [], ["fixed", "tip"]) && sameIds(ns("rest")?.difference ?? [], ["ball", "fixed"]), `both, rest: ${JSON.stringify([ns("both"), ns("rest")])}`);
    check(!ns("bad"), "the refused set is not in the file");
    const sf = (n) => m.surfaces.find((s) => s.name === n);
    check(sf("face")?.block_face?.block === fixedFace.block && sf("face").block_face.side === fixedFace.side, `surface face: ${JSON.stringify(sf("face"))}`);
    check(sf("cap")?.box && dist(sf("cap").box.max, box.slice(3)) < 1e-9, `surface cap: ${JSON.stringify(sf("cap"))}`);
    check(m.element_sets.find((s) => s.name === "bony")?.material === "bone", `element set bony: ${JSON.stringify(m.element_sets)}`);

    // Build (B), then the server's evaluation on the full mesh against the mesh buffer.
    await pressKey(page, "b");
    await waitIdle(page);
    const full = await api.mesh(false);
    check(full.numNodes === mesh.numNodes, "the same full mesh (the forms change no block)");
    const ev = await api.json("/api/sets");
    const nodes = (n) => ev.node_sets.find((s) => s.name === n)?.nodes ?? [];
    const want = { ball: [], distal: [] };
    let best = -1, bd = Infinity;
    for (let v = 0; v < mesh.numNodes; v++) {
      if (dist(P(v), centre) <= 3) want.ball.push(v);
      if (surface[v] && inBox(P(v))) want.distal.push(v);
      const d = dist(P(v), mid);
      if (d < bd) { bd = d; best = v; }
    }
    check(want.ball.length > 1 && sameIds(sorted(nodes("ball")), want.ball), `ball: the ${want.ball.length} nodes within 3 mm of the centre (server: ${nodes("ball").length})`);
    check(sameIds(nodes("middle"), [best]), `middle: the node nearest ${mid} is ${best} (server: ${nodes("middle")})`);
    check(want.distal.length > 10 && sameIds(sorted(nodes("distal")), want.distal), `distal: the ${want.distal.length} surface nodes in the box (server: ${nodes("distal").length})`);
    const union = sorted([...new Set([...nodes("fixed"), ...nodes("tip")])]);
    check(union.length > nodes("fixed").length && sameIds(sorted(nodes("both")), union), `both = fixed ∪ tip (${union.length} nodes; server ${nodes("both").length})`);
    const fixed = new Set(nodes("fixed"));
    const rest = want.ball.filter((v) => !fixed.has(v));
    check(sameIds(sorted(nodes("rest")), rest), `rest = ball − fixed (${rest.length} nodes; server ${nodes("rest").length})`);
    const bony = ev.element_sets.find((s) => s.name === "bony");
    check(bony?.count === mesh.numHexes, `bony (material bone, no section): all ${mesh.numHexes} hexes (server: ${bony?.count})`);
    const faces = (n) => ev.surfaces.find((s) => s.name === n);
    let capWant = 0;
    for (let q = 0; q < mesh.numQuads; q++) if ([0, 1, 2, 3].every((k) => inBox(P(mesh.quads[4 * q + k])))) capWant++;
    check(capWant > 10 && faces("cap")?.count === capWant, `cap: the ${capWant} boundary faces inside the box (server: ${faces("cap")?.count})`);
    const faceNodes = new Set(faces("face")?.quads ?? []);
    check(faces("face")?.count > 0 && [...faceNodes].every((v) => fixed.has(v)) && faceNodes.size === fixed.size,
      `surface face covers exactly the block face's ${fixed.size} nodes (${faceNodes.size})`);

    // The exported deck holds every set with those nodes, both surfaces and the pressure.
    const [download] = await Promise.all([page.waitForEvent("download", { timeout: 90000 }), page.click("#panel-export a[href$='format=inp']")]);
    const inp = readFileSync(await download.path(), "utf8");
    const part = (await api.json("/api/model")).parts[0];
    for (const n of ["ball", "middle", "distal", "both", "rest"]) {
      const ids = inpSet(inp, `*NSET, NSET=${part}_${n}`);
      check(ids && sameIds(sorted(ids), sorted(nodes(n)).map((v) => v + 1)), `the deck's node set ${part}_${n}: ${ids?.length} nodes, the server's ${nodes(n).length}`);
    }
    check(inp.includes(`*ELSET, ELSET=${part}_bony`), "the deck's element set bony");
    for (const n of ["face", "cap"]) check(inp.includes(`*SURFACE, NAME=${part}_${n}, TYPE=ELEMENT`), `the deck's surface ${part}_${n}`);
    check(new RegExp(`\\*DSLOAD\\s*\\n${part}_cap, P, 2`).test(inp), "the deck's pressure of 2 MPa on cap");
    await sleep(0);
  },
};

/**
 * Latency (issue 21 item 7): a vertex dragged with the Move tool keeps the
 * mesh's connectivity, so the page redraws the new full mesh into the same
 * geometry (only the positions re-uploaded); what is drawn must then be the
 * new mesh's boundary faces at the new mesh's node positions, every one.
 */
tests.moved_mesh_same_geometry = async ({ page, api, artifacts }) => {
  const before = await page.evaluate(() => window.femesh.stats());
  const old = await api.mesh(false);
  const d = await api.blocks();
  const cam = await camera(page), r = await rect(page);
  const front = d.vertices.map((v) => ({ v, s: projectWith(cam, r, v.position) })).sort((a, b) => a.s.z - b.s.z)[0];
  await pressKey(page, "v");
  await page.mouse.move(front.s.x, front.s.y);
  await sleep(150);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) { await page.mouse.move(front.s.x + 3 * i, front.s.y - 2 * i); await sleep(20); }
  await page.mouse.up();
  await page.waitForFunction((rev) => { const s = window.femesh.stats(); return s.mesh && !s.mesh.draft && s.meshSeq === s.structureSeq && s.revision > rev && window.femesh.idle(); },
    before.revision, { timeout: 60000, polling: 50 });
  await waitIdle(page);
  const after = await page.evaluate(() => window.femesh.stats());
  const moved = (await api.blocks()).vertices.find((v) => v.id === front.v.id).position;
  check(Math.hypot(...moved.map((x, k) => x - front.v.position[k])) > 0.05, `vertex ${front.v.id} moved`);
  const mesh = await api.mesh(false);
  check(mesh.numHexes === old.numHexes && mesh.numQuads === after.shownFaces, `the same connectivity: ${old.numHexes} -> ${mesh.numHexes} hexes`);
  check(after.reusedGeometry > before.reusedGeometry, `the new mesh was drawn into the same geometry (${before.reusedGeometry} -> ${after.reusedGeometry})`);
  const drawn = await page.evaluate((n) => window.femesh.facePositions(0, n), mesh.numQuads);
  let worst = 0, changed = 0;
  for (let f = 0; f < mesh.numQuads; f++) {
    for (let k = 0; k < 4; k++) {
      const v = mesh.quads[4 * f + k];
      for (let c = 0; c < 3; c++) {
        const x = drawn[12 * f + 3 * k + c];
        worst = Math.max(worst, Math.abs(x - mesh.nodes[3 * v + c]));
        if (x !== old.nodes[3 * old.quads[4 * f + k] + c]) changed++;
      }
    }
  }
  check(worst === 0, `every drawn corner of the ${mesh.numQuads} faces is at the new mesh's node (largest difference ${worst})`);
  check(changed > 0, "the drawn corners are not the old mesh's");
  await screenshot(page, artifacts, "moved_mesh_same_geometry");
};
