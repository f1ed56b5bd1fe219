// Density tool: hover an edge to see its whole chain; click to select the
// chain, then set its divisions, element size or grading. Seed points (white
// dots) show the divisions on every edge.
import type { App } from "../app";
import { num, panel, pick, setHot, type Tool } from "./tool";

export function densityTool(app: App): Tool {
  const p = panel(`<div class="density-sel">click an edge to select its chain</div>
    <label title="elements along the selected chain">divisions <input class="density-count" type="number" min="1" step="1" value="10"></label> <button class="density-count-go" title="set the chain's divisions">Set</button><br>
    <label title="divisions from an element size (mm)">element size <input class="density-size" type="number" min="0" step="0.1" value="2"></label> <button class="density-size-go" title="set the chain's divisions from the element size">Set</button>
    <button class="density-size-all" title="every chain of the structure">Set for all</button><br>
    <label title="ratio of the last element's length to the first's along the chain">grading <input class="density-grading" type="number" min="0.01" step="0.1" value="1"></label> <button class="density-grading-go" title="set the chain's grading">Set</button>
    <div class="hint">grading = first / last element length along the highlighted direction (from the smaller vertex id)</div>`);
  let selectedKey = ""; // the selected chain's clicked edge ("a-b"), stable across structures
  const cur = (): number => (selectedKey ? app.model?.edgeIndex.get(selectedKey) ?? -1 : -1);
  const sel = () => {
    const m = app.model;
    const el = p.querySelector(".density-sel") as HTMLElement;
    const selected = cur();
    if (!m || selected < 0) { el.textContent = "click an edge to select its chain"; return; }
    const e = m.edges[selected], s = m.seedOf(selected);
    el.textContent = `chain of edge ${e.a}-${e.b}: ${m.chainEdges(selected).length} edges, ${s.divisions} divisions, grading ${s.grading.toPrecision(3)}`;
    (p.querySelector(".density-count") as HTMLInputElement).value = String(s.divisions);
    (p.querySelector(".density-grading") as HTMLInputElement).value = s.grading.toPrecision(3);
  };
  const edgeOf = () => { const e = app.model!.edges[cur()]; return [e.a, e.b]; };
  const need = () => { if (cur() < 0 || !app.model) { app.status("density: select an edge first", "error"); return false; } return true; };
  p.querySelector(".density-count-go")!.addEventListener("click", () => { if (need()) void app.edit({ type: "set_divisions", edge: edgeOf(), count: num(p, ".density-count") }); });
  p.querySelector(".density-size-go")!.addEventListener("click", () => { if (need()) void app.edit({ type: "set_divisions", edge: edgeOf(), element_size: num(p, ".density-size") }); });
  p.querySelector(".density-size-all")!.addEventListener("click", () => { void app.edit({ type: "set_divisions", all: true, element_size: num(p, ".density-size") }); });
  p.querySelector(".density-grading-go")!.addEventListener("click", () => { if (need()) void app.edit({ type: "set_grading", edge: edgeOf(), ratio: num(p, ".density-grading") }); });
  const highlight = (hover: number) => {
    const m = app.model;
    if (!m) return;
    const selected = cur();
    const chain = selected >= 0 ? m.chainEdges(selected) : hover >= 0 ? m.chainEdges(hover) : [];
    setHot(app, { edge: hover, chain });
  };
  app.signals.on("blocks", () => {
    if (app.blocksView.hot.chain.length) highlight(-1);
    sel();
  });
  return {
    id: "density", label: "Density", key: "g", panel: p,
    hint: "Density: click an edge to select its chain (highlighted), then set divisions, element size or grading",
    activate() { app.blocksView.setSeedsVisible(true); sel(); },
    deactivate() { selectedKey = ""; setHot(app, {}); },
    hover(ev) { highlight(pick.edge(app, ev)); },
    click(ev) {
      const e = pick.edge(app, ev);
      selectedKey = e >= 0 ? app.model!.edges[e].key : "";
      sel();
      highlight(-1);
    },
  };
}
