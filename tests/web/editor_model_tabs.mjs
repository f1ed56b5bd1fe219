// End-to-end tests of issue 21 (items 4-5): glyphs of boundary conditions and
// loads, the model tree (edit, delete), the O-grid tool, the help panel and a
// second tab that follows the first. Real mouse and keys in Chromium.
import { camera, check, faceSet, near, pressKey, projectWith, rect, screenshot, sleep, stats, waitIdle } from "../../web/e2e/lib.mjs";

export const tests = {
  /**
   * A project of two parts: the selector chooses the second, the first is
   * drawn grey; a lock by mouse and B edit and build the second part only.
   */
  async second_part_edited({ page, api, artifacts, server }) {
    const { execFileSync } = await import("node:child_process");
    const { join } = await import("node:path");
    const stl = join(server.dir, "sample_phalanx.stl");
    const two = join(server.dir, "two.femesh.json");
    execFileSync(server.femesh, ["project", "new", stl, "--element-size", "2", "-o", two, "-q"]);
    execFileSync(server.femesh, ["project", "part", "add", two, "--name", "second", "--surface", stl, "--element-size", "3", "-q"]);
    await api.json("/api/load", "POST", { path: "two.femesh.json" });
    await page.reload();
    await page.waitForSelector("body[data-ready='1']", { timeout: 30000 });
    await waitIdle(page);
    check(await page.isVisible("#part-select"), "the part selector is shown for two parts");
    const names = await page.$$eval("#part-select option", (o) => o.map((x) => x.textContent));
    check(names.length === 2 && names[1] === "second", `parts listed: ${names}`);
    await page.selectOption("#part-select", "second");
    await page.waitForFunction(() => document.title.endsWith("second"));
    await waitIdle(page);
    check((await page.evaluate(() => window.femesh.otherParts())).join() === `part ${names[0]}`, "the first part is drawn grey");
    const first0 = await api.json(`/api/blocks?part=${names[0]}`);
    const d = (await api.json("/api/blocks?part=second")).blocks;
    const cam = await camera(page), r = await rect(page);
    const front = d.vertices.map((v) => ({ v, s: projectWith(cam, r, v.position) })).sort((a, b) => a.s.z - b.s.z)[0];
    await pressKey(page, "l");
    await page.mouse.click(front.s.x, front.s.y);
    await waitIdle(page);
    const second = (await api.json("/api/blocks?part=second")).blocks;
    check(second.vertices.find((v) => v.id === front.v.id).locked, "the second part's vertex is locked");
    const first1 = await api.json(`/api/blocks?part=${names[0]}`);
    check(JSON.stringify(first1.blocks) === JSON.stringify(first0.blocks), "the first part is unchanged");
    await pressKey(page, "b");
    await waitIdle(page);
    await page.waitForFunction(() => { const s = window.femesh.stats(); return s.mesh && !s.mesh.draft; }, null, { timeout: 60000 });
    const b = await api.json("/api/build", "POST", { part: "second" });
    const s = await stats(page);
    check(b.cached && s.mesh.hexes === b.mesh.hexes && s.mesh.nodes === b.mesh.nodes, `the page draws the second part's full mesh (${s.mesh.hexes} vs ${b.mesh.hexes} hexes)`);
    const b1 = await api.json("/api/build", "POST", { part: names[0] });
    check(b1.mesh.hexes !== b.mesh.hexes, `the parts' meshes differ (element size 2 vs 3: ${b1.mesh.hexes} vs ${b.mesh.hexes})`);
    await screenshot(page, artifacts, "second_part");
  },

  /** A BC gets a cone per fixed dof and node, a load arrows scaled by magnitude, a pressure hatching; deleting them removes the glyphs. */
  async glyphs_and_tree({ page, api, artifacts }) {
    await faceSet(page, api, "fixed", 0);
    await page.waitForSelector(".set-row[data-set='fixed']");
    await faceSet(page, api, "tip", 1);
    await page.waitForSelector(".set-row[data-set='tip']");
    check((await page.evaluate(() => window.femesh.glyphs())).cones === 0, "no cones before a BC");
    await page.selectOption(".bc-set", "fixed");
    await page.click(".bc-add");
    await page.waitForSelector(".bc-row");
    await page.waitForFunction(() => window.femesh.glyphs().cones > 0);
    const nFixed = Number(await page.textContent(".set-row[data-set='fixed'] .count"));
    const g1 = await page.evaluate(() => window.femesh.glyphs());
    check(g1.cones === 3 * Math.min(nFixed, 150), `a cone per fixed dof (3) and node (${nFixed}): ${g1.cones}`);
    check((await page.textContent(".bc-row")).includes("x–z = 0 mm"), `the BC with its unit: ${await page.textContent(".bc-row")}`);
    // Two loads: the arrows of the larger are 4 times as long.
    await page.selectOption(".load-set", "tip");
    await page.fill(".load-fz", "-100");
    await page.click(".load-add");
    await page.waitForSelector(".load-row");
    await page.selectOption(".load-set", "fixed");
    await page.fill(".load-fz", "-25");
    await page.click(".load-add");
    await page.waitForFunction(() => document.querySelectorAll(".load-row").length === 2);
    await page.waitForFunction(() => new Set(window.femesh.glyphs().arrowLengths.map((x) => x.toFixed(6))).size === 2);
    const lens = (await page.evaluate(() => window.femesh.glyphs())).arrowLengths;
    const lo = Math.min(...lens), hi = Math.max(...lens);
    near(hi / lo, 4, 1e-3, "arrow lengths in proportion to the forces (100 N vs 25 N)");
    check((await page.textContent(".load-row")).includes("-100) N"), `values in full with units: ${await page.textContent(".load-row")}`);
    // A pressure on a surface (block face, as a surface): hatching over its faces.
    await faceSet(page, api, "top", 2, true);
    await page.waitForFunction(() => document.querySelector(".pr-surface option")?.textContent === "top");
    await page.fill(".pr-value", "2.5");
    await page.click(".pr-add");
    await page.waitForSelector(".pressure-row");
    await page.waitForFunction(() => window.femesh.glyphs().hatched > 0, null, { timeout: 20000 });
    const sets = await api.json("/api/sets");
    const surf = sets.surfaces.find((s) => s.name === "top");
    check((await page.evaluate(() => window.femesh.glyphs())).hatched === surf.count, `every face of the surface hatched (${surf.count})`);
    await screenshot(page, artifacts, "glyphs");
    // Edit the BC from its row: dof z only, 0.1 mm.
    await page.click(".bc-row .edit");
    await page.selectOption(".bc-first", "3");
    await page.fill(".bc-value", "0.1");
    await page.click(".bc-add");
    await page.waitForFunction(() => document.querySelector(".bc-row")?.textContent.includes("z = 0.1 mm"));
    const m = (await api.json("/api/model")).model;
    check(m.boundaries.length === 1 && m.boundaries[0].dofs.join() === "3,3" && m.boundaries[0].value === 0.1, `BC edited in place: ${JSON.stringify(m.boundaries)}`);
    await page.waitForFunction((n) => window.femesh.glyphs().cones === Math.min(n, 150), nFixed);
    // Delete it: its cones go.
    await page.click(".bc-row .del");
    await page.waitForFunction(() => window.femesh.glyphs().cones === 0);
    check((await api.json("/api/model")).model.boundaries.length === 0, "the BC is deleted in the model");
    // Delete the 100 N load: only the 25 N arrows are left.
    await page.click(".load-row[data-set='tip'] .del");
    await page.waitForFunction(() => document.querySelectorAll(".load-row").length === 1);
    const m2 = (await api.json("/api/model")).model;
    check(m2.steps[0].forces.length === 1 && m2.steps[0].forces[0].node_set === "fixed", `one load left: ${JSON.stringify(m2.steps[0].forces)}`);
    // The tree: every kind listed; delete the surface from it (its pressure goes too).
    const tree = await page.textContent(".model-tree");
    for (const k of ["Node sets (2)", "Surfaces (1)", "Materials", "Steps (1)"]) check(tree.includes(k), `the tree lists ${k}: ${tree.slice(0, 200)}`);
    await page.click(".model-tree .tree-row[data-kind='surface'] .del");
    await page.waitForFunction(() => window.femesh.glyphs().hatched === 0);
    const m3 = (await api.json("/api/model")).model;
    check((m3.surfaces ?? []).length === 0 && (m3.steps[0].pressures ?? []).length === 0, "surface and its pressure deleted");
  },

  /** Model changes are undo steps with the block edits: lock (blocks), BC (model); Ctrl+Z undoes the BC, then the lock; Ctrl+Shift+Z redoes them. */
  async model_changes_undo({ page, api, artifacts }) {
    const d = await api.blocks();
    const cam = await camera(page), r = await rect(page);
    const front = d.vertices.map((v) => ({ v, s: projectWith(cam, r, v.position) })).sort((a, b) => a.s.z - b.s.z)[0];
    await pressKey(page, "l");
    await page.mouse.click(front.s.x, front.s.y);
    await waitIdle(page);
    await faceSet(page, api, "fixed", 0);
    await page.waitForSelector(".set-row[data-set='fixed']");
    await page.selectOption(".bc-set", "fixed");
    await page.click(".bc-add");
    await page.waitForSelector(".bc-row");
    const locked = async () => (await api.blocks()).vertices.find((v) => v.id === front.v.id).locked;
    const model = async () => (await api.json("/api/model")).model;
    check(await locked() && (await model()).boundaries.length === 1, "locked, and one BC");
    check((await page.textContent("#panel-history")).includes("boundary on fixed"), "the history lists the model change");
    await pressKey(page, "Control+z");
    await waitIdle(page);
    await page.waitForFunction(() => document.querySelectorAll(".bc-row").length === 0);
    check((await model()).boundaries.length === 0 && (await model()).node_sets.length === 1, "Ctrl+Z undid the BC (the set stays)");
    check(await locked(), "the lock is still there");
    await pressKey(page, "Control+z"); // the set
    await waitIdle(page);
    check((await model()).node_sets.length === 0, "Ctrl+Z undid the node set");
    await pressKey(page, "Control+z"); // the lock
    await waitIdle(page);
    check(!(await locked()), "Ctrl+Z then undid the lock");
    for (let i = 0; i < 3; i++) { await pressKey(page, "Control+Shift+z"); await waitIdle(page); }
    check(await locked() && (await model()).boundaries.length === 1, "Ctrl+Shift+Z redid all three");
    await page.waitForSelector(".bc-row");
    await screenshot(page, artifacts, "model_changes_undo");
  },

  /** The O-grid tool: all blocks, core 0.5: a core and 6 layer blocks, built into a valid full mesh. */
  async ogrid_tool({ page, api, artifacts }) {
    const h0 = (await stats(page)).mesh.hexes;
    await pressKey(page, "k");
    check((await stats(page)).tool === "ogrid", "K chooses the O-grid tool");
    await page.click(".ogrid-go");
    await waitIdle(page);
    const d = await api.blocks();
    check(d.blocks.length === 7 && d.valid, `a core and 6 layer blocks (${d.blocks.length}), valid ${d.valid}`);
    await page.waitForFunction(() => { const s = window.femesh.stats(); return s.mesh && !s.mesh.draft && s.meshSeq === s.structureSeq; }, null, { timeout: 60000 });
    const s = await stats(page);
    const b = await api.json("/api/build", "POST", {});
    check(b.cached && s.mesh.hexes === b.mesh.hexes, `the page draws the server's full mesh (${s.mesh.hexes} vs ${b.mesh.hexes} hexes; before ${h0})`);
    check(b.quality.num_invalid === 0 && b.quality.metrics.scaled_jacobian.min > 0, `valid elements, min scaled Jacobian ${b.quality.metrics.scaled_jacobian.min}`);
    check((await page.textContent("#panel-history li.current")).startsWith("O-grid of all blocks"), "the history names it");
    await screenshot(page, artifacts, "ogrid_tool");
  },

  /** A second tab sees the first one's edit within seconds and says so. */
  async second_tab_follows({ page, api, artifacts, server }) {
    const other = await page.context().newPage();
    await other.goto(server.url + "/");
    await other.waitForSelector("body[data-ready='1']", { timeout: 30000 });
    await waitIdle(other);
    // Lock the front vertex in the first tab, by mouse.
    const d = await api.blocks();
    const cam = await camera(page), r = await rect(page);
    const front = d.vertices.map((v) => ({ v, s: projectWith(cam, r, v.position) })).sort((a, b) => a.s.z - b.s.z)[0];
    await pressKey(page, "l");
    await page.mouse.click(front.s.x, front.s.y);
    await waitIdle(page);
    const rev = (await api.json("/api/history")).revision;
    await other.waitForFunction((x) => window.femesh.stats().revision === x, rev, { timeout: 10000 });
    check(await other.isVisible("#stale"), "the second tab says it was updated");
    await other.waitForFunction(() => document.querySelector("#panel-history li.current")?.textContent.startsWith("lock vertex"), null, { timeout: 10000 });
    await screenshot(other, artifacts, "second_tab");
    await other.close();
  },

  /** H opens the help (every tool with its key), Escape closes it; controls have tooltips. */
  async help_and_tooltips({ page, artifacts }) {
    await pressKey(page, "h");
    check(await page.isVisible("#help"), "H opens the help");
    const text = await page.textContent("#help");
    for (const t of ["Move", "Split", "Extrude", "O-grid", "Density", "Nodes", "A first project"]) check(text.includes(t), `the help names ${t}`);
    await screenshot(page, artifacts, "help");
    await page.keyboard.press("Escape");
    check(!(await page.isVisible("#help")), "Escape closes it");
    const untitled = await page.evaluate(() => [...document.querySelectorAll("#side input, #side select, #side button")]
      .filter((e) => !e.title && !e.closest("[title]") && !e.closest("label")?.title).map((e) => e.className || e.tagName));
    check(untitled.length === 0, `every side-panel control has a tooltip; without: ${untitled.join(", ")}`);
  },
};
