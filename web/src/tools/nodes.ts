// Nodes tool (node sets for BCs and loads), three ways:
//  - click: hover highlights the mesh node under the pointer, a click adds it
//    to the pending list, "Create" stores them (as `ids`: a hand-picked list
//    can only be said so; the set then holds this mesh's numbers);
//  - block face: click an exterior block face -> a `block_face` rule;
//  - box: drag a rubber band, in any view; all nodes inside it (through the
//    depth), or only surface nodes. Stored as a `frustum` rule: the four
//    planes through the eye and the band's edges (parallel planes in an
//    orthographic view), so the set follows every rebuild (docs/model.md).
import * as THREE from "three";
import type { App } from "../app";
import type { NodeSetDef } from "../api";
import { faceName } from "../blockModel";
import { surfaceNodes } from "../meshTopology";
import type { SetsPanel } from "../panels/sets";
import { evaluateLocally } from "../panels/sets";
import { panel, pick, setHot, type Tool } from "./tool";

/** Screen positions (CSS px) of nodes; NaN for those behind the camera. */
export function projectNodes(app: App, nodes: Float32Array): Float32Array {
  const cam = app.viewer.camera;
  cam.updateMatrixWorld();
  const m = new THREE.Matrix4().multiplyMatrices(cam.projectionMatrix, cam.matrixWorldInverse).elements;
  const w = app.viewer.width, h = app.viewer.height, n = nodes.length / 3;
  const out = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    const x = nodes[3 * i], y = nodes[3 * i + 1], z = nodes[3 * i + 2];
    const cw = m[3] * x + m[7] * y + m[11] * z + m[15];
    if (cw <= 0) { out[3 * i] = NaN; out[3 * i + 1] = NaN; continue; }
    out[3 * i] = ((m[0] * x + m[4] * y + m[8] * z + m[12]) / cw + 1) / 2 * w;
    out[3 * i + 1] = (1 - (m[1] * x + m[5] * y + m[9] * z + m[13]) / cw) / 2 * h;
    out[3 * i + 2] = (m[2] * x + m[6] * y + m[10] * z + m[14]) / cw;
  }
  return out;
}

/**
 * The rubber band (canvas px) as half-spaces n.x <= d: for each band edge the
 * plane through its two corners' rays (near and far points), oriented so the
 * band's centre ray is inside. Works for perspective and orthographic cameras.
 */
export function bandFrustum(app: App, x0: number, y0: number, x1: number, y1: number): [number, number, number, number][] {
  const cam = app.viewer.camera;
  cam.updateMatrixWorld();
  const w = app.viewer.width, h = app.viewer.height;
  const at = (x: number, y: number, z: number) => new THREE.Vector3((x / w) * 2 - 1, 1 - (y / h) * 2, z).unproject(cam);
  const corners = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
  const near = corners.map(([x, y]) => at(x, y, -1)), far = corners.map(([x, y]) => at(x, y, 1));
  const centre = at((x0 + x1) / 2, (y0 + y1) / 2, 0);
  const size = app.model?.size ?? 1;
  const planes: [number, number, number, number][] = [];
  for (let i = 0; i < 4; i++) {
    const j = (i + 1) % 4;
    const n = new THREE.Vector3().crossVectors(far[i].clone().sub(near[i]), near[j].clone().sub(near[i])).normalize();
    let d = n.dot(near[i]);
    if (n.dot(centre) > d) { n.negate(); d = -d; }
    // A hair outwards (1e-5 of the model): nodes drawn on the band's edge stay in.
    planes.push([n.x, n.y, n.z, d + 1e-5 * size]);
  }
  return planes;
}

export function nodesTool(app: App, sets: SetsPanel): Tool {
  const p = panel(`<label title="how to pick nodes: click them, a block face, or a rubber band">mode <select class="nodes-mode">
      <option value="click">click nodes</option><option value="face">block face</option>
      <option value="box">box: all nodes inside</option><option value="box-surface">box: surface nodes only</option></select></label>
    <label title="the set's name (auto: set1, set2, ...)">name <input class="nodes-name" placeholder="auto" size="10"></label>
    <label title="block face mode: make a surface (element faces, for a pressure) instead of a node set"><input type="checkbox" class="nodes-surface"> as a surface</label>
    <div class="nodes-pending"></div>
    <button class="nodes-create" title="store the clicked nodes as a set of explicit ids">Create set from clicked nodes</button> <button class="nodes-clear" title="forget the clicked nodes">Clear</button>
    <div class="hint">a rubber band (any view) and a block face are rules that follow rebuilds; clicked nodes are explicit ids, re-mapped to the nearest nodes after an edit</div>`);
  const mode = () => (p.querySelector(".nodes-mode") as HTMLSelectElement).value;
  const nameInput = p.querySelector(".nodes-name") as HTMLInputElement;
  const name = () => nameInput.value.trim() || sets.nextName();
  const pending = new Set<number>();
  const marker = new THREE.Mesh(new THREE.SphereGeometry(1, 12, 8), new THREE.MeshBasicMaterial({ color: 0x7dffb0, depthTest: false, transparent: true }));
  marker.renderOrder = 45;
  marker.visible = false;
  app.viewer.scene.add(marker);
  const pendingPts = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: 0x7dffb0, size: 7, sizeAttenuation: false, depthTest: false, transparent: true }));
  pendingPts.renderOrder = 44;
  pendingPts.frustumCulled = false;
  app.viewer.scene.add(pendingPts);
  const band = document.createElement("div");
  band.className = "rubber-band";
  band.hidden = true;
  app.viewer.canvas.parentElement!.appendChild(band);
  let hoverNode = -1;
  let box: { x0: number; y0: number; x1: number; y1: number } | null = null;

  const drawPending = () => {
    const m = app.mesh;
    const a: number[] = [];
    if (m) for (const v of pending) a.push(m.nodes[3 * v], m.nodes[3 * v + 1], m.nodes[3 * v + 2]);
    pendingPts.geometry.dispose();
    pendingPts.geometry = new THREE.BufferGeometry();
    pendingPts.geometry.setAttribute("position", new THREE.Float32BufferAttribute(a, 3));
    (p.querySelector(".nodes-pending") as HTMLElement).textContent = pending.size ? `${pending.size} nodes picked` : "";
    app.viewer.requestRender();
  };

  /** The shown node nearest the pointer within 10 px (front-most on ties). */
  const nodeAt = (ev: PointerEvent): number => {
    const m = app.mesh;
    if (!m || !app.meshView.visible) return -1;
    const q = app.viewer.local(ev);
    const fn = app.meshView.faceNodes;
    const s = projectNodes(app, m.nodes);
    let best = -1, bd = 100, bz = Infinity;
    for (let i = 0; i < fn.length; i++) {
      const v = fn[i], x = s[3 * v], y = s[3 * v + 1];
      if (!(Math.abs(x - q.x) < 10 && Math.abs(y - q.y) < 10)) continue;
      const d = (x - q.x) ** 2 + (y - q.y) ** 2, z = s[3 * v + 2];
      if (d < bd - 4 || (d < bd + 4 && z < bz)) { best = v; bd = Math.min(bd, d); bz = z; }
    }
    return best;
  };

  const create = async (def: NodeSetDef) => {
    if (await sets.addNodeSet(def)) nameInput.value = "";
  };

  const finishBox = async () => {
    const m = app.mesh;
    if (!m || !box) return;
    const [x0, x1] = [Math.min(box.x0, box.x1), Math.max(box.x0, box.x1)];
    const [y0, y1] = [Math.min(box.y0, box.y1), Math.max(box.y0, box.y1)];
    if (x1 - x0 < 3 || y1 - y0 < 3) return;
    const surfaceOnly = mode() === "box-surface";
    const surf = surfaceOnly ? surfaceNodes(m) : null;
    const s = projectNodes(app, m.nodes);
    const picked: number[] = [];
    for (let v = 0; v < m.numNodes; v++) {
      if (surf && !surf[v]) continue;
      const x = s[3 * v], y = s[3 * v + 1];
      if (!(x >= x0 && x <= x1 && y >= y0 && y <= y1)) continue;
      picked.push(v);
    }
    if (!picked.length) { app.status("box: no node inside", "error"); return; }
    const planes = bandFrustum(app, x0, y0, x1, y1);
    const def: NodeSetDef = { name: name(), frustum: { planes, surface_only: surfaceOnly } };
    const same = evaluateLocally(app, def) ?? [];
    app.status(`rubber band: ${picked.length} nodes, stored as a frustum rule (follows rebuilds)` +
      (same.length !== picked.length ? `; on this mesh the rule selects ${same.length}` : ""));
    await create(def);
  };

  p.querySelector(".nodes-create")!.addEventListener("click", async () => {
    if (!pending.size) { app.status("click nodes first", "error"); return; }
    await create({ name: name(), ids: [...pending].sort((a, b) => a - b).map((v) => v + 1) });
    pending.clear(); drawPending();
  });
  p.querySelector(".nodes-clear")!.addEventListener("click", () => { pending.clear(); drawPending(); });
  app.signals.on("mesh", () => { pending.clear(); drawPending(); });

  return {
    id: "nodes", label: "Nodes", key: "n", panel: p,
    hint: "Nodes: click nodes, a block face, or drag a box to make a node set",
    deactivate() { marker.visible = false; pending.clear(); drawPending(); setHot(app, {}); },
    hover(ev) {
      const md = mode();
      if (md === "face") { setHot(app, { face: pick.face(app, ev) }); return; }
      if (md !== "click") return;
      const v = nodeAt(ev);
      if (v === hoverNode) return;
      hoverNode = v;
      const m = app.mesh;
      marker.visible = v >= 0 && !!m;
      if (v >= 0 && m) {
        marker.position.set(m.nodes[3 * v], m.nodes[3 * v + 1], m.nodes[3 * v + 2]);
        marker.scale.setScalar(app.blocksView.radius * 0.5);
      }
      const info = document.getElementById("hover-info");
      if (info) info.textContent = v >= 0 ? `node ${v + 1}` : "";
      app.viewer.requestRender();
    },
    down(ev) {
      if (!mode().startsWith("box")) return false;
      if (!app.mesh) { app.status("build the mesh first", "error"); return true; }
      const q = app.viewer.local(ev);
      box = { x0: q.x, y0: q.y, x1: q.x, y1: q.y };
      return true;
    },
    move(ev) {
      if (!box) return;
      const q = app.viewer.local(ev);
      box.x1 = q.x; box.y1 = q.y;
      band.hidden = false;
      Object.assign(band.style, {
        left: `${Math.min(box.x0, box.x1)}px`, top: `${Math.min(box.y0, box.y1)}px`,
        width: `${Math.abs(box.x1 - box.x0)}px`, height: `${Math.abs(box.y1 - box.y0)}px`,
      });
    },
    up() { band.hidden = true; void finishBox().finally(() => { box = null; }); },
    click(ev) {
      const md = mode();
      if (md === "face") {
        const f = pick.face(app, ev);
        if (f < 0) return;
        const face = app.blocksView.exteriorFaces[f];
        const asSurface = (p.querySelector(".nodes-surface") as HTMLInputElement).checked;
        const bf = { block: face.block, side: face.side };
        if (asSurface) void sets.addSurface({ name: name(), block_face: bf }).then((ok) => { if (ok) nameInput.value = ""; });
        else void create({ name: name(), block_face: bf });
        app.status(`${asSurface ? "surface" : "node set"}: ${faceName(app.model, face.block, face.side)}`);
        return;
      }
      if (md !== "click") return;
      const v = nodeAt(ev);
      if (v < 0) return;
      if (pending.has(v)) pending.delete(v); else { pending.add(v); sets.lastClickedNode = v; }
      drawPending();
    },
  };
}
