// Lock tool: click a vertex to lock it (drawn as a red cube, immovable) or unlock it.
import type { App } from "../app";
import { pick, setHot, type Tool } from "./tool";

export function lockTool(app: App): Tool {
  return {
    id: "lock", label: "Lock", key: "l",
    hint: "Lock: click a vertex to lock or unlock it (locked: red cube, not moved by edits)",
    hover(ev) { setHot(app, { vertex: pick.vertex(app, ev) }); },
    click(ev) {
      const v = pick.vertex(app, ev);
      if (v < 0 || !app.model) return;
      void app.edit({ type: app.model.locked.has(v) ? "unlock_vertex" : "lock_vertex", vertex: v });
    },
  };
}
