// Move tool: drag a vertex sphere in the view plane (a shared vertex moves
// every block using it), or drag an edge or a face; locked vertices stay put.
import * as THREE from "three";
import type { App } from "../app";
import { faceName } from "../blockModel";
import { DragSender } from "./dragSender";
import { pick, setHot, type Tool } from "./tool";

export function moveTool(app: App): Tool {
  let drag: { kind: "vertex" | "edge" | "face"; id: number; start: THREE.Vector3; grab: THREE.Vector3; last: THREE.Vector3; sender: DragSender } | null = null;

  // Faces cover most of the view (the blocks enclose the bone), so a face is
  // taken with Shift only; a plain press on a face orbits.
  const target = (ev: PointerEvent): { vertex?: number; edge?: number; face?: number } => {
    const v = pick.vertex(app, ev);
    if (v >= 0) return { vertex: v };
    const e = pick.edge(app, ev);
    if (e >= 0) return { edge: e };
    if (!ev.shiftKey) return {};
    const f = pick.face(app, ev);
    return f >= 0 ? { face: f } : {};
  };

  // A reply drawn while the pointer is already further: show the pointer's position again.
  let lastTo: THREE.Vector3 | null = null;
  app.signals.on("blocks", () => {
    if (drag && drag.kind === "vertex" && lastTo) app.blocksView.previewVertex(drag.id, lastTo);
  });

  return {
    id: "move", label: "Move", key: "v",
    hint: "Move: drag a vertex (in the view plane) or an edge; Shift+drag a face; locked vertices (red cubes) do not move",
    hover(ev) {
      const t = target(ev);
      setHot(app, t);
      const m = app.model;
      const info = document.getElementById("hover-info");
      if (!info || !m) return;
      if (t.vertex !== undefined) info.textContent = `vertex ${t.vertex}${m.locked.has(t.vertex) ? " (locked)" : ""}`;
      else if (t.edge !== undefined) info.textContent = `edge ${m.edges[t.edge].a}-${m.edges[t.edge].b}`;
      else if (t.face !== undefined) { const f = app.blocksView.exteriorFaces[t.face]; info.textContent = faceName(app.model, f.block, f.side); }
      else info.textContent = "";
    },
    down(ev) {
      const m = app.model;
      if (!m) return false;
      const t = target(ev);
      let kind: "vertex" | "edge" | "face", id: number, start: THREE.Vector3;
      if (t.vertex !== undefined) {
        if (m.locked.has(t.vertex)) { app.status(`vertex ${t.vertex} is locked (unlock it with the Lock tool)`, "error"); return true; }
        kind = "vertex"; id = t.vertex; start = new THREE.Vector3(...m.pos.get(id)!);
      } else if (t.edge !== undefined) {
        const e = m.edges[t.edge];
        kind = "edge"; id = t.edge;
        start = new THREE.Vector3(...m.pos.get(e.a)!).add(new THREE.Vector3(...m.pos.get(e.b)!)).multiplyScalar(0.5);
      } else if (t.face !== undefined) {
        const f = app.blocksView.exteriorFaces[t.face];
        kind = "face"; id = t.face;
        start = new THREE.Vector3();
        for (const v of f.vertices) start.add(new THREE.Vector3(...m.pos.get(v)!));
        start.multiplyScalar(0.25);
      } else return false;
      const grab = app.viewer.viewPlanePoint(ev, start);
      if (!grab) return false;
      drag = { kind, id, start, grab, last: grab.clone(), sender: new DragSender(app) };
      return true;
    },
    move(ev) {
      if (!drag || !app.model) return;
      const p = app.viewer.viewPlanePoint(ev, drag.start);
      if (!p) return;
      const m = app.model;
      if (drag.kind === "vertex") {
        const to = drag.start.clone().add(p.clone().sub(drag.grab));
        lastTo = to;
        app.blocksView.previewVertex(drag.id, to);
        app.viewer.requestRender();
        drag.sender.push({ type: "move_vertex", vertex: drag.id, to: to.toArray() });
      } else {
        const by = p.clone().sub(drag.last).toArray();
        drag.last.copy(p);
        if (drag.kind === "edge") {
          const e = m.edges[drag.id];
          drag.sender.push({ type: "move_edge", edge: [e.a, e.b], by });
        } else {
          const f = app.blocksView.exteriorFaces[drag.id];
          drag.sender.push({ type: "move_face", block: f.block, side: f.side, by });
        }
      }
    },
    click(ev) {
      // A click on the mesh (no vertex or edge there): which element, and its value.
      const h = app.meshView.pickHex(app.viewer.ray(ev));
      app.meshView.highlight(h >= 0 ? [h] : []);
      app.viewer.requestRender();
      if (h >= 0) app.inspectHex(h);
    },
    up() {
      const d = drag;
      drag = null;
      lastTo = null;
      if (d) void d.sender.finish();
    },
  };
}
