// Extrude tool: the exterior face under the pointer is highlighted; a click
// extrudes a new block from it by the distance given (along its outward normal).
import type { App } from "../app";
import { faceName } from "../blockModel";
import { num, panel, pick, setHot, type Tool } from "./tool";

export function extrudeTool(app: App): Tool {
  const p = panel(`<label title="how far the new block reaches, along the face's outward normal (mm)">distance <input class="extrude-distance" type="number" value="5" min="0" step="0.5"></label>`);
  return {
    id: "extrude", label: "Extrude", key: "e", panel: p,
    hint: "Extrude: click an exterior face (highlighted) to add a block on it, the distance given",
    hover(ev) {
      const f = pick.face(app, ev);
      setHot(app, { face: f });
      const info = document.getElementById("hover-info");
      if (info) info.textContent = f >= 0 ? faceName(app.model, app.blocksView.exteriorFaces[f].block, app.blocksView.exteriorFaces[f].side) : "";
    },
    click(ev) {
      const f = pick.face(app, ev);
      if (f < 0) return;
      const face = app.blocksView.exteriorFaces[f];
      const distance = num(p, ".extrude-distance");
      if (!(distance > 0)) { app.status("extrude: the distance must be > 0", "error"); return; }
      void app.edit({ type: "extrude_face", block: face.block, side: face.side, distance });
    },
  };
}
