// Delete tool: click a block (any of its exterior faces) to delete it.
import type { App } from "../app";
import { pick, setHot, type Tool } from "./tool";

export function deleteTool(app: App): Tool {
  return {
    id: "delete", label: "Delete", key: "d",
    hint: "Delete: click a block to delete it",
    hover(ev) {
      const f = pick.face(app, ev);
      const bv = app.blocksView;
      const block = f >= 0 ? bv.exteriorFaces[f].block : -1;
      const next = new Set(block >= 0 ? [block] : []);
      if ([...next].join() !== [...bv.selectedBlocks].join()) { bv.selectedBlocks = next; bv.recolor(); app.viewer.requestRender(); }
    },
    deactivate() { app.blocksView.selectedBlocks = new Set(); app.blocksView.recolor(); setHot(app, {}); },
    click(ev) {
      const f = pick.face(app, ev);
      if (f < 0) return;
      void app.edit({ type: "delete_block", block: app.blocksView.exteriorFaces[f].block });
    },
  };
}
