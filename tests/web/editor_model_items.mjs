// End-to-end test of issue 21 (item 4, model items in the page): element
// sets, sections and steps made from the forms, and node sets, materials and
// BCs edited from the model tree (a rename carries over to the loads; a bad
// edit is refused and changes nothing), undone by Ctrl+Z, and the exported
// deck holding them. Item 3: an export of the current mesh without a rebuild,
// and with the server's progress when the mesh is not current. Real mouse and
// keys in Chromium.
import { readFileSync } from "node:fs";
import { camera, check, faceSet, parseMesh, pressKey, projectWith, rect, screenshot, sleep, waitIdle } from "../../web/e2e/lib.mjs";

/** Clicks ✎ on the tree row of `kind` whose text starts with `label`, replaces the JSON by keyboard, Saves. */
async function editInTree(page, kind, label, change) {
  const row = page.locator(`.model-tree .tree-row[data-kind='${kind}']`, { hasText: label }).first();
  await row.locator(".tree-edit").click();
  const area = page.locator(".item-json");
  await area.waitFor({ state: "visible" });
  const item = JSON.parse(await area.inputValue());
  change(item);
  await area.click();
  await page.keyboard.press("Control+a");
  await page.keyboard.type(JSON.stringify(item));
  await page.click(".item-save");
}

const model = async (api) => (await api.json("/api/model")).model;

export const tests = {
  async model_items_edited({ page, api, artifacts }) {
    for (const [name, k] of [["fixed", 0], ["tip", 1]]) {
      await faceSet(page, api, name, k);
      await page.waitForSelector(`.set-row[data-set='${name}']`);
    }
    await page.click(".mat-set"); // bone, E 17000 MPa
    await page.waitForSelector(".model-tree .tree-row[data-kind='material']");

    // An element set of block 0 from the form: the server's evaluation holds exactly block 0's hexes.
    await page.fill(".es-name", "core");
    await page.fill(".es-blocks", "0");
    await page.click(".es-add");
    await page.waitForSelector(".model-tree .tree-row[data-kind='elset']");
    const mesh = parseMesh(await api.bytes("/api/mesh"));
    const inBlock0 = mesh.block.reduce((n, b) => n + (b === 0 ? 1 : 0), 0);
    const sets = await api.json("/api/sets");
    const core = sets.element_sets.find((s) => s.name === "core");
    check(core && core.count === inBlock0 && core.hexes.every((h) => mesh.block[h] === 0),
      `element set core = block 0's ${inBlock0} hexes: ${core?.count}`);
    check((await page.textContent(".model-tree")).includes(`core blocks · ${inBlock0}`), "the tree shows the element set with its count");

    // A section core -> bone and a step with nlgeom, from the forms.
    await page.selectOption(".sec-set", "core");
    await page.selectOption(".sec-mat", "bone");
    await page.click(".sec-add");
    await page.waitForSelector(".model-tree .tree-row[data-kind='section']");
    await page.fill(".st-name", "press");
    await page.locator(".st-nlgeom").check();
    await page.fill(".st-period", "2");
    await page.click(".st-add");
    await page.waitForSelector(".model-tree .tree-row[data-kind='step']");
    let m = await model(api);
    check(m.sections.length === 1 && m.sections[0].element_set === "core" && m.sections[0].material === "bone", `the section: ${JSON.stringify(m.sections)}`);
    const press = m.steps.find((s) => s.name === "press");
    check(press && press.nlgeom === true && press.time_period === 2, `the step with nlgeom and period 2: ${JSON.stringify(m.steps)}`);

    // A BC and a load (the load goes to the last step, press).
    await page.selectOption(".bc-set", "fixed");
    await page.click(".bc-add");
    await page.waitForSelector(".model-tree .tree-row[data-kind='bc']");
    await page.selectOption(".load-set", "tip");
    await page.fill(".load-fz", "-50");
    await page.click(".load-add");
    await page.waitForSelector(".model-tree .tree-row[data-kind='load']");

    // Rename the node set tip -> distal in the tree: the load follows it.
    await editInTree(page, "nset", "tip", (s) => { s.name = "distal"; });
    await page.waitForSelector(".model-tree .tree-row[data-kind='nset']:has-text('distal')");
    m = await model(api);
    check(m.node_sets.some((s) => s.name === "distal") && !m.node_sets.some((s) => s.name === "tip"), "the set is renamed");
    const force = m.steps.find((s) => s.name === "press").forces[0];
    check(force.node_set === "distal" && force.total[2] === -50, `the load follows the rename: ${JSON.stringify(force)}`);

    // The material's E from the tree.
    await editInTree(page, "material", "bone", (x) => { x.E = 12000; });
    await page.waitForSelector(".model-tree .tree-row[data-kind='material']:has-text('E 12000')");
    check((await model(api)).materials[0].E === 12000, "E edited in the model");

    // A bad BC edit (dof 4) is refused, naming the field, and changes nothing.
    const before = JSON.stringify(await model(api));
    await editInTree(page, "bc", "fixed", (b) => { b.dofs = [1, 4]; });
    await page.waitForFunction(() => document.querySelector("#status").dataset.kind === "error");
    const said = await page.textContent("#status");
    check(/degree of freedom/.test(said) && /fixed/.test(said), `the refusal names the dofs: ${said}`);
    check(JSON.stringify(await model(api)) === before, "a refused edit changes nothing");
    check(await page.isVisible(".item-json"), "the editor stays open with the refused item");
    await page.click(".item-cancel");
    await screenshot(page, artifacts, "model_items");

    // The deck has them: the section on core, bone with E 12000, the step with NLGEOM, the load on distal.
    const inp = new TextDecoder().decode(await api.bytes("/api/export?format=inp"));
    check(/\*SOLID SECTION, ELSET=\w*core, MATERIAL=bone/.test(inp), "the deck's section on core");
    const e = /\*MATERIAL, NAME=bone\s*\n\*ELASTIC\s*\n\s*([^,\n]+)/.exec(inp);
    check(e && Number(e[1]) === 12000, `the deck's E = 12000: ${e?.[1]}`);
    check(/\*STEP[^\n]*NLGEOM/.test(inp), "the deck's step with NLGEOM");
    check(/distal/.test(inp), "the deck's load set distal");

    // Ctrl+Z undoes the material edit (then the rename) in the server's model.
    await pressKey(page, "Control+z");
    await page.waitForFunction(() => document.querySelector(".model-tree .tree-row[data-kind='material']")?.textContent.includes("E 17000"));
    check((await model(api)).materials[0].E === 17000, "undo: E back to 17000");
    await pressKey(page, "Control+z");
    await page.waitForSelector(".model-tree .tree-row[data-kind='nset']:has-text('tip')");
    m = await model(api);
    check(m.steps.find((s) => s.name === "press").forces[0].node_set === "tip", "undo: the rename and its load's reference undone together");
  },

  /**
   * With the full mesh on screen an .inp download writes its deck without a
   * build; after an edit not yet built (live rebuild off) the download shows
   * the server's build phase and time, then holds the new mesh.
   */
  async export_without_rebuild({ page, api }) {
    const clickExport = async () => {
      const [download] = await Promise.all([page.waitForEvent("download", { timeout: 90000 }), page.click("#panel-export a[href$='format=inp']")]);
      return { text: readFileSync(await download.path(), "utf8"), name: download.suggestedFilename(), last: await page.evaluate(() => window.femesh.lastExport()) };
    };
    const nodesIn = (inp) => { const a = inp.indexOf("*NODE"); const b = inp.indexOf("*", a + 1); return inp.slice(a, b).trim().split("\n").length - 1; };
    const full = await api.json("/api/build", "POST", {});
    check(full.cached && !full.draft, "the page's live build made the full mesh");
    const e1 = await clickExport();
    check(e1.name.endsWith(".inp") && e1.last.build === "current", `export of the current mesh: ${JSON.stringify(e1.last)}`);
    check(/no rebuild/.test(await page.textContent("#status")), `the status line says no rebuild: ${await page.textContent("#status")}`);
    check(nodesIn(e1.text) === full.mesh.nodes, `the deck has the mesh's ${full.mesh.nodes} nodes: ${nodesIn(e1.text)}`);

    // Live rebuild off, the divisions of a chain changed with the Density tool: the mesh is not current.
    await page.locator("#panel-build .b-live").uncheck();
    const d = await api.blocks();
    const cam = await camera(page), r = await page.evaluate(() => window.femesh.canvasRect());
    const pos = new Map(d.vertices.map((v) => [v.id, v.position]));
    const edges = await page.evaluate(() => window.femesh.edges());
    const mid = (e) => [0, 1, 2].map((k) => (pos.get(e[0])[k] + pos.get(e[1])[k]) / 2);
    const e = edges.map((e) => ({ e, s: projectWith(cam, r, mid(e)) })).sort((a, b) => a.s.z - b.s.z)[0];
    await page.mouse.move(5, 400);
    await page.locator("#view canvas").focus();
    await page.keyboard.press("g");
    await page.mouse.move(e.s.x, e.s.y);
    await sleep(150);
    await page.mouse.click(e.s.x, e.s.y);
    const count = page.locator(".density-count");
    await count.fill(String(Number(await count.inputValue()) + 3));
    const rev0 = (await page.evaluate(() => window.femesh.stats())).revision;
    await page.click(".density-count-go");
    await page.waitForFunction((rev) => window.femesh.stats().revision > rev && window.femesh.idle(), rev0);
    check((await page.evaluate(() => window.femesh.stats().mesh.hexes)) === full.mesh.hexes, "live rebuild off: the old mesh is still drawn");
    // The status line follows the server's build while the export waits for it.
    // The page polls the server's status every 250 ms, so a build shorter than
    // a few polls may end unseen: the line is required only of a build of 1 s or more.
    let seen = false;
    const watch = page.waitForFunction(() => /building the full model: .* s on the server/.test(document.querySelector("#status").textContent), null, { timeout: 60000, polling: 50 })
      .then(() => { seen = true; }, () => {});
    const got = await clickExport();
    check(got.last.build === "built" && got.last.buildSeconds > 0, `the export built the model now: ${JSON.stringify(got.last)}`);
    if (got.last.buildSeconds >= 1) {
      await Promise.race([watch, sleep(2000)]);
      check(seen, `a ${got.last.buildSeconds} s build: the status line showed the server's build phase and time`);
    }
    const built = await api.json("/api/build", "POST", {});
    check(built.cached && built.mesh.nodes !== full.mesh.nodes && nodesIn(got.text) === built.mesh.nodes,
      `the deck has the new mesh's ${built.mesh.nodes} nodes (was ${full.mesh.nodes}): ${nodesIn(got.text)}`);
    check(/built now \(\d+\.\d+ s on the server\)/.test(await page.textContent("#status")), `the status line gives the server's build time: ${await page.textContent("#status")}`);
  },
};
