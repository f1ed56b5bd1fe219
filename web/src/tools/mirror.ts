// Mirror tool: click blocks to select them (none = all), choose a coordinate
// plane (shown in the view; drag it or type its offset), a merge tolerance,
// then Mirror.
import * as THREE from "three";
import type { App } from "../app";
import type { Input } from "../input";
import { PlaneWidget } from "../planeWidget";
import { num, panel, pick, setHot, type Tool } from "./tool";

export function mirrorTool(app: App, input: Input): Tool {
  const p = panel(`<label title="the mirror plane's normal axis">plane <select class="mirror-axis"><option value="0">x</option><option value="1">y</option><option value="2">z</option></select></label>
    <label title="the plane's position along its axis (mm); or drag the plane">offset <input class="mirror-offset" type="number" step="0.5" value="0"></label>
    <label title="merge radius for vertices on the plane; empty: the server's default (1e-3 x mean edge)">tolerance <input class="mirror-tol" type="number" step="0.01" placeholder="auto"></label>
    <div class="mirror-sel">selected: all blocks</div>
    <button class="mirror-go" title="mirror the selected blocks (all when none)">Mirror</button> <button class="mirror-clear" title="select no block">Clear selection</button>`);
  const widget = new PlaneWidget(app.viewer, 0x36d6c3);
  const axisSel = p.querySelector(".mirror-axis") as HTMLSelectElement;
  const offset = p.querySelector(".mirror-offset") as HTMLInputElement;
  const box = () => {
    const b = new THREE.Box3();
    for (const v of app.model?.pos.values() ?? []) b.expandByPoint(new THREE.Vector3(...v));
    return b;
  };
  const show = () => { widget.set(Number(axisSel.value), Number(offset.value), box()); };
  const label = () => {
    const s = [...app.blocksView.selectedBlocks];
    (p.querySelector(".mirror-sel") as HTMLElement).textContent = `selected: ${s.length ? "blocks " + s.join(", ") : "all blocks"}`;
  };
  widget.onChange = (o) => { offset.value = o.toFixed(3); };
  axisSel.onchange = () => {
    const b = box();
    offset.value = b.isEmpty() ? "0" : b.max.getComponent(Number(axisSel.value)).toFixed(3);
    show();
  };
  offset.oninput = show;
  p.querySelector(".mirror-clear")!.addEventListener("click", () => { app.blocksView.selectedBlocks = new Set(); app.blocksView.recolor(); label(); app.viewer.requestRender(); });
  p.querySelector(".mirror-go")!.addEventListener("click", async () => {
    const edit: Record<string, unknown> = {
      type: "mirror", blocks: [...app.blocksView.selectedBlocks], plane: "xyz"[Number(axisSel.value)], offset: Number(offset.value),
    };
    const tol = (p.querySelector(".mirror-tol") as HTMLInputElement).value;
    if (tol !== "") edit.tolerance = num(p, ".mirror-tol");
    const c = await app.edit(edit);
    if (c) { app.blocksView.selectedBlocks = new Set(); app.blocksView.recolor(); label(); show(); }
  });
  app.signals.on("blocks", () => { if (widget.visible) show(); });
  return {
    id: "mirror", label: "Mirror", key: "m", panel: p,
    hint: "Mirror: click blocks to select them, place the plane (drag it), then Mirror",
    activate() {
      if (offset.value === "0") { const b = box(); if (!b.isEmpty()) offset.value = b.max.x.toFixed(3); }
      show(); widget.visible = true; input.grabbers.push(widget); label(); app.blocksView.recolor();
    },
    deactivate() {
      widget.visible = false; input.grabbers = input.grabbers.filter((g) => g !== widget);
      app.blocksView.selectedBlocks = new Set(); app.blocksView.recolor(); setHot(app, {});
    },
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
