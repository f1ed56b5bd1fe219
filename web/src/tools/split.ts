// Split tool: the edge under the pointer is highlighted; a click splits the
// block across it (the server propagates the split through the chain), at the
// clicked point or at the fraction given.
import type { App } from "../app";
import { num, panel, pick, setHot, type Tool } from "./tool";

export function splitTool(app: App): Tool {
  const p = panel(`<label title="where the split goes along the edge">at <select class="split-where"><option value="t">fraction t</option><option value="click">the clicked point</option></select></label>
    <label title="fraction along the edge from its smaller vertex id">t <input class="split-t" type="number" value="0.5" min="0.05" max="0.95" step="0.05"></label>
    <label title="split on a division of the edge, so both parts keep whole divisions"><input type="checkbox" class="split-snap" checked> snap to seed points</label>`);
  return {
    id: "split", label: "Split", key: "s", panel: p,
    hint: "Split: click an edge (highlighted) to split the blocks across it",
    hover(ev) { setHot(app, { edge: pick.edge(app, ev) }); },
    click(ev) {
      const m = app.model;
      const e = pick.edge(app, ev);
      if (!m || e < 0) return;
      const edge = m.edges[e];
      let t = num(p, ".split-t");
      if ((p.querySelector(".split-where") as HTMLSelectElement).value === "click") {
        const a = app.viewer.project(m.pos.get(edge.a)!), b = app.viewer.project(m.pos.get(edge.b)!), q = app.viewer.local(ev);
        const dx = b.x - a.x, dy = b.y - a.y;
        t = Math.min(0.95, Math.max(0.05, ((q.x - a.x) * dx + (q.y - a.y) * dy) / (dx * dx + dy * dy || 1)));
      }
      const n = m.seedOf(e).divisions;
      if ((p.querySelector(".split-snap") as HTMLInputElement).checked && n >= 2) t = Math.min(n - 1, Math.max(1, Math.round(t * n))) / n;
      void app.edit({ type: "split_block", block: edge.blocks[0], edge: [edge.a, edge.b], t });
    },
  };
}
