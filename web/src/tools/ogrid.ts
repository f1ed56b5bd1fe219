// O-grid tool: click blocks to select them (none = all), set the core's size,
// optionally an axis whose faces get no layer (a box becomes a 5-block
// butterfly) and the elements across the layer, then "Make O-grid": the
// selected blocks become the core, wrapped in a layer of blocks (the server's
// `ogrid` edit, src/femesh/blocks/ogrid.hpp), one undo step.
import type { App } from "../app";
import { num, panel, pick, setHot, type Tool } from "./tool";

export function ogridTool(app: App): Tool {
  const p = panel(`<label title="the core's size as a fraction of the selected blocks (0..1)">core <input class="ogrid-core" type="number" min="0.05" max="0.95" step="0.05" value="0.5" style="width:4.5em"></label>
    <label title="a block axis whose two faces get no layer (none: the layer goes all round)">open axis <select class="ogrid-axis"><option value="">none</option><option value="0">u</option><option value="1">v</option><option value="2">w</option></select></label>
    <label title="elements across the layer; empty: its thickness over the element size">layer elements <input class="ogrid-layer" type="number" min="1" step="1" placeholder="auto" style="width:4em"></label>
    <div class="ogrid-sel">selected: all blocks</div>
    <button class="ogrid-go" title="wrap the selected blocks (all when none is selected) in an O-grid layer">Make O-grid</button> <button class="ogrid-clear">Clear selection</button>`);
  const label = () => {
    const s = [...app.blocksView.selectedBlocks];
    (p.querySelector(".ogrid-sel") as HTMLElement).textContent = `selected: ${s.length ? "blocks " + s.join(", ") : "all blocks"}`;
  };
  const clear = () => { app.blocksView.selectedBlocks = new Set(); app.blocksView.recolor(); label(); app.viewer.requestRender(); };
  p.querySelector(".ogrid-clear")!.addEventListener("click", clear);
  p.querySelector(".ogrid-go")!.addEventListener("click", async () => {
    const edit: Record<string, unknown> = { type: "ogrid", blocks: [...app.blocksView.selectedBlocks], core: num(p, ".ogrid-core") };
    const axis = (p.querySelector(".ogrid-axis") as HTMLSelectElement).value;
    if (axis !== "") edit.axis = Number(axis);
    const layer = (p.querySelector(".ogrid-layer") as HTMLInputElement).value;
    if (layer !== "") edit.layer_divisions = Number(layer);
    const before = app.blocks?.blocks.length ?? 0;
    const c = await app.edit(edit);
    if (c) { clear(); app.status(`O-grid: ${before} → ${c.blocks.blocks.length} blocks (step ${c.cursor})`); }
  });
  return {
    id: "ogrid", label: "O-grid", key: "k", panel: p,
    hint: "O-grid: click blocks to select them (none = all), set the core size, then Make O-grid",
    activate() { label(); app.blocksView.recolor(); },
    deactivate() { clear(); setHot(app, {}); },
    hover(ev) { setHot(app, { face: pick.face(app, ev) }); },
    click(ev) {
      const f = pick.face(app, ev);
      if (f < 0) return;
      const b = app.blocksView.exteriorFaces[f].block, s = app.blocksView.selectedBlocks;
      if (s.has(b)) s.delete(b); else s.add(b);
      app.blocksView.recolor(); label(); app.viewer.requestRender();
    },
  };
}
