// Node sets, boundary conditions and loads: the model definition's rules
// (docs/model.md), listed, coloured in the view, edited through PUT /api/model.
// Counts and drawn nodes come from GET /api/sets (the rules evaluated on the
// current mesh by the server); without that endpoint, box / ids / nearest
// rules are evaluated here and other rules are listed without nodes.
import * as THREE from "three";
import { api, isStale, session, type MeshBuffer, type ModelDef, type NodeSetDef, type SetsReply, type Vec3 } from "../api";
import type { App } from "../app";
import { surfaceNodes } from "../meshTopology";
import { ModelGlyphs } from "../modelGlyphs";

const PALETTE = [0xff595e, 0x1982c4, 0x8ac926, 0xffca3a, 0x6a4c93, 0xff924c, 0x36d6c3, 0xf15bb5];

export function ruleOf(s: NodeSetDef): string {
  for (const k of ["block_face", "box", "sphere", "frustum", "nearest", "ids", "union", "difference"]) if (k in s) return k;
  return "?";
}

/** Nodes of a rule evaluated on the page's mesh (box, sphere, frustum, ids, nearest), or null. */
export function evaluateLocally(app: App, s: NodeSetDef): number[] | null {
  const m = app.mesh;
  if (!m) return null;
  const n = m.nodes;
  if (s.box) {
    const surf = s.box.surface_only ? surfaceNodes(m) : null;
    const out: number[] = [];
    const [a, b] = [s.box.min, s.box.max];
    for (let i = 0; i < m.numNodes; i++) {
      if (surf && !surf[i]) continue;
      const x = n[3 * i], y = n[3 * i + 1], z = n[3 * i + 2];
      if (x >= a[0] && x <= b[0] && y >= a[1] && y <= b[1] && z >= a[2] && z <= b[2]) out.push(i);
    }
    return out;
  }
  if (s.frustum) {
    const surf = s.frustum.surface_only ? surfaceNodes(m) : null;
    const out: number[] = [];
    const pl = s.frustum.planes;
    for (let i = 0; i < m.numNodes; i++) {
      if (surf && !surf[i]) continue;
      const x = n[3 * i], y = n[3 * i + 1], z = n[3 * i + 2];
      if (pl.every((p) => p[0] * x + p[1] * y + p[2] * z <= p[3])) out.push(i);
    }
    return out;
  }
  if (s.sphere) {
    const surf = s.sphere.surface_only ? surfaceNodes(m) : null;
    const out: number[] = [];
    const c = s.sphere.centre, r2 = s.sphere.radius * s.sphere.radius;
    for (let i = 0; i < m.numNodes; i++) {
      if (surf && !surf[i]) continue;
      if ((n[3 * i] - c[0]) ** 2 + (n[3 * i + 1] - c[1]) ** 2 + (n[3 * i + 2] - c[2]) ** 2 <= r2) out.push(i);
    }
    return out;
  }
  if (s.ids) return s.ids.map((i) => i - 1).filter((i) => i >= 0 && i < m.numNodes);
  if (s.nearest) {
    let best = -1, bd = Infinity;
    const p = s.nearest.point;
    for (let i = 0; i < m.numNodes; i++) {
      const d = (n[3 * i] - p[0]) ** 2 + (n[3 * i + 1] - p[1]) ** 2 + (n[3 * i + 2] - p[2]) ** 2;
      if (d < bd) { bd = d; best = i; }
    }
    return best >= 0 ? [best] : [];
  }
  return null;
}

/** Explicit ids after a mesh change: re-mapped to the nearest nodes of their old positions, or refused. */
export interface IdsRemap { revision: number; count: number; moved: number; maxDistance: number; refused: boolean }

/**
 * For each 1-based id of `from`, the 1-based id of the node of `to` nearest its
 * old position, and the distances. A uniform grid over `to`'s nodes keeps it
 * near O(k + n).
 */
export function nearestIds(from: MeshBuffer, to: MeshBuffer, ids: number[]): { ids: number[]; dist: number[] } {
  const n = to.nodes, N = to.numNodes;
  let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < N; i++) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], n[3 * i + k]); hi[k] = Math.max(hi[k], n[3 * i + k]); }
  const cells = Math.max(1, Math.round(Math.cbrt(N / 4)));
  const cs = Math.max(1e-9, ...[0, 1, 2].map((k) => (hi[k] - lo[k]) / cells));
  const dims = [0, 1, 2].map((k) => Math.max(1, Math.ceil((hi[k] - lo[k]) / cs) + 1));
  const cellOf = (x: number, k: number) => Math.min(dims[k] - 1, Math.max(0, Math.floor((x - lo[k]) / cs)));
  const grid = new Map<number, number[]>();
  const key = (a: number, b: number, c: number) => (a * dims[1] + b) * dims[2] + c;
  for (let i = 0; i < N; i++) {
    const kk = key(cellOf(n[3 * i], 0), cellOf(n[3 * i + 1], 1), cellOf(n[3 * i + 2], 2));
    const l = grid.get(kk); if (l) l.push(i); else grid.set(kk, [i]);
  }
  const out: number[] = [], dist: number[] = [];
  for (const id of ids) {
    const v = id - 1;
    if (v < 0 || v >= from.numNodes) { out.push(-1); dist.push(Infinity); continue; }
    const p = [from.nodes[3 * v], from.nodes[3 * v + 1], from.nodes[3 * v + 2]];
    const c = p.map((x, k) => cellOf(x, k));
    let best = -1, bd = Infinity;
    // Grow the shell until a node is found and the shell is past the best distance.
    for (let r = 0; r <= Math.max(...dims); r++) {
      for (let a = c[0] - r; a <= c[0] + r; a++) for (let b = c[1] - r; b <= c[1] + r; b++) for (let e = c[2] - r; e <= c[2] + r; e++) {
        if (Math.max(Math.abs(a - c[0]), Math.abs(b - c[1]), Math.abs(e - c[2])) !== r) continue;
        if (a < 0 || b < 0 || e < 0 || a >= dims[0] || b >= dims[1] || e >= dims[2]) continue;
        for (const i of grid.get(key(a, b, e)) ?? []) {
          const d = (n[3 * i] - p[0]) ** 2 + (n[3 * i + 1] - p[1]) ** 2 + (n[3 * i + 2] - p[2]) ** 2;
          if (d < bd) { bd = d; best = i; }
        }
      }
      if (best >= 0 && Math.sqrt(bd) <= r * cs) break;
    }
    out.push(best + 1); dist.push(Math.sqrt(bd));
  }
  return { ids: out, dist };
}

export class SetsPanel {
  /** The full mesh that the explicit ids refer to (the last full mesh seen). */
  private idsMesh: MeshBuffer | null = null;
  remaps = new Map<string, IdsRemap>();
  model: ModelDef | null = null;
  evaluated: SetsReply | null = null;
  serverSets = true;
  hidden = new Set<string>();
  private points = new THREE.Group();
  nodesOf = new Map<string, number[]>();
  private refreshing = 0;
  glyphs: ModelGlyphs;
  /** Called after every render (the model editor's selects follow the model). */
  afterRender: () => void = () => {};
  /** The node (0-based) last clicked with the Nodes tool, for the rule forms' points; -1: none. */
  lastClickedNode = -1;
  /** The item the forms edit (its Add button saves it in place), or null: Add appends. */
  editing: { kind: "bc" | "load" | "pressure"; step: number; index: number } | null = null;
  private materials: THREE.PointsMaterial[] = [];
  private material(i: number): THREE.PointsMaterial {
    return (this.materials[i % PALETTE.length] ??= new THREE.PointsMaterial({ color: this.colorOf(i), size: 6, sizeAttenuation: false, depthTest: false, transparent: true }));
  }

  constructor(private app: App, private root: HTMLElement) {
    app.viewer.scene.add(this.points);
    this.points.renderOrder = 35;
    root.innerHTML = `
      <div class="sets-list"></div>
      <div class="ids-note hint"></div>
      <div class="hint">units: those of the project, consistent: mm, N, MPa (docs/model.md)</div>
      <h4>Boundary conditions</h4>
      <div class="bc-list"></div>
      <div class="row"><select class="bc-set" title="the node set it acts on"></select>
        <span title="degrees of freedom, first to last: 1 = x, 2 = y, 3 = z">dofs</span> <select class="bc-first" title="first dof (1 = x)"><option>1</option><option>2</option><option>3</option></select>–<select class="bc-last" title="last dof (3 = z)"><option>1</option><option>2</option><option selected>3</option></select>
        <input class="bc-value" type="number" value="0" step="0.1" style="width:5.5em" title="prescribed displacement, mm (0 fixes)"> mm <button class="bc-add" title="add this boundary condition (or save the one being edited)">Add</button></div>
      <h4>Loads (force, in the last step)</h4>
      <div class="load-list"></div>
      <div class="row"><select class="load-set" title="the node set the force is spread over"></select>
        F <input class="load-fx" type="number" value="0" style="width:5.5em" title="total force x, N"><input class="load-fy" type="number" value="0" style="width:5.5em" title="total force y, N"><input class="load-fz" type="number" value="-100" style="width:5.5em" title="total force z, N"> N
        <select class="load-dist" title="spread over the nodes equally or in proportion to their area"><option value="equal">equal</option><option value="area">by area</option></select> <button class="load-add" title="add this load (or save the one being edited)">Add</button></div>
      <h4>Pressures (on a surface, in the last step)</h4>
      <div class="pressure-list"></div>
      <div class="row"><select class="pr-surface" title="the surface (make one with the Nodes tool, block face, 'as a surface')"></select>
        p <input class="pr-value" type="number" value="1" step="0.1" style="width:5.5em" title="pressure, MPa (positive pushes into the part)"> MPa <button class="pr-add" title="add this pressure (or save the one being edited)">Add</button></div>
      <h4>Material (isotropic; the first one applies to every element without a section)</h4>
      <div class="mat-list"></div>
      <div class="row">name <input class="mat-name" value="bone" size="6" title="material name"> E <input class="mat-e" type="number" value="17000" style="width:6em" title="Young's modulus, MPa"> MPa ν <input class="mat-nu" type="number" value="0.3" step="0.01" style="width:4em" title="Poisson's ratio"> <button class="mat-set" title="add or replace this material">Set</button></div>
      <h4>Model tree</h4>
      <div class="model-tree"></div>
      <div class="sets-errors error"></div>`;
    root.querySelector(".bc-add")!.addEventListener("click", () => void this.addBoundary());
    root.querySelector(".load-add")!.addEventListener("click", () => void this.addLoad());
    root.querySelector(".mat-set")!.addEventListener("click", () => void this.setMaterial());
    root.querySelector(".pr-add")!.addEventListener("click", () => void this.addPressure());
    this.glyphs = new ModelGlyphs(app.viewer.scene);
    root.addEventListener("click", (ev) => {
      const b = (ev.target as HTMLElement).closest("button[data-kind]") as HTMLButtonElement | null;
      if (!b || b.classList.contains("tree-edit")) return; // the tree's ✎: the model editor's (modelEditor.ts)
      const d = b.dataset;
      if (b.classList.contains("edit")) this.startEditing(d.kind as "bc" | "load" | "pressure", Number(d.step), Number(d.index));
      else void this.removeItem(d.kind!, d.name ?? "", Number(d.step), Number(d.index));
    });
    app.signals.on("mesh", () => void this.onMesh());
    app.signals.on("project", () => void this.refresh(true));
  }

  /** A new full mesh: explicit ids of the previous one are re-mapped (or refused) first. */
  private async onMesh(): Promise<void> {
    const m = this.app.mesh;
    if (m && !m.draft) {
      const old = this.idsMesh;
      this.idsMesh = m;
      if (old && old !== m && this.model?.node_sets.some((s) => s.ids)) await this.remapIds(old, m);
    }
    await this.refresh(false);
  }

  /**
   * Each `ids` set: the nodes nearest its nodes' old positions. When one is
   * farther than an element (the place is gone), the set is refused: left as
   * it is and marked, never silently reused.
   */
  private async remapIds(from: MeshBuffer, to: MeshBuffer): Promise<void> {
    if (!this.model) return;
    const model = structuredClone(this.model);
    let changed = false;
    // An element's size: the mesh's extent over the cube root of its element count.
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < to.numNodes; i++) { lo = Math.min(lo, to.nodes[3 * i]); hi = Math.max(hi, to.nodes[3 * i]); }
    const h = Math.max(1e-9, (hi - lo) / Math.max(1, Math.cbrt(to.numHexes)));
    const notes: string[] = [];
    for (const s of model.node_sets) {
      if (!s.ids) continue;
      const r = nearestIds(from, to, s.ids);
      const moved = r.dist.filter((d) => d > 1e-6 * h).length;
      const maxDistance = Math.max(0, ...r.dist);
      const refused = r.ids.some((i) => i < 1) || maxDistance > h;
      const same = r.ids.every((i, k) => i === s.ids![k]);
      if (same && moved === 0) continue;
      this.remaps.set(s.name, { revision: to.revision, count: s.ids.length, moved, maxDistance, refused });
      if (refused) { notes.push(`${s.name}: refused (a node's old place is ${maxDistance.toFixed(3)} from any node; redefine the set)`); continue; }
      s.ids = [...new Set(r.ids)].sort((a, b) => a - b);
      changed = true;
      notes.push(`${s.name}: ${s.ids.length} ids re-mapped, ${moved} of ${r.ids.length} nodes moved (up to ${maxDistance.toFixed(3)})`);
    }
    if (notes.length) {
      const text = `explicit ids after the edit (${this.app.stepName(to.revision)}): ${notes.join("; ")}`;
      (this.root.querySelector(".ids-note") as HTMLElement).textContent = text;
      this.app.status(text, notes.some((n) => n.includes("refused")) ? "error" : "info");
    }
    if (changed) {
      try { this.app.revision = (await api.putModel(model)).revision; this.model = model; } catch (e) { this.app.status(`re-mapping ids: ${(e as Error).message}`, "error"); }
    }
  }

  /** True for a set (or BC, load) of the part being edited. */
  ofPart(x: { part?: string }): boolean { return (x.part || this.app.parts[0]) === (session.part || this.app.parts[0]); }

  colorOf(i: number): number { return PALETTE[i % PALETTE.length]; }

  async refresh(fetchModel: boolean): Promise<void> {
    const ticket = ++this.refreshing;
    try {
      if (fetchModel || !this.model) this.model = (await api.model()).model;
      if (this.serverSets && this.app.mesh && (this.model.node_sets.length || (this.model.surfaces ?? []).length)) {
        const r = await api.sets(this.app.mesh.draft, this.app.mesh.revision);
        if (r === null) this.serverSets = false;
        this.evaluated = r;
      } else this.evaluated = null;
    } catch (e) {
      if (isStale(e)) return; // the mesh drawn was replaced: the new one's refresh follows
      this.app.status(`sets: ${(e as Error).message}`, "error");
    }
    if (ticket !== this.refreshing) return;
    this.evaluate();
    this.render();
  }

  private evaluate(): void {
    this.nodesOf.clear();
    for (const s of (this.model?.node_sets ?? []).filter((x) => this.ofPart(x))) {
      const e = this.evaluated?.node_sets.find((x) => x.name === s.name);
      const nodes = e ? e.nodes : evaluateLocally(this.app, s);
      if (nodes) this.nodesOf.set(s.name, nodes);
    }
  }

  /** Adds (or replaces) a node set and writes the model definition. */
  async addNodeSet(def: NodeSetDef): Promise<boolean> {
    if (!this.model) this.model = (await api.model()).model;
    const model = structuredClone(this.model);
    if (session.part) def.part = session.part;
    model.node_sets = model.node_sets.filter((s) => !(s.name === def.name && this.ofPart(s)));
    model.node_sets.push(def);
    return this.put(model, `node set ${def.name}`);
  }

  nextName(prefix = "set"): string {
    const taken = new Set((this.model?.node_sets ?? []).map((s) => s.name));
    for (let i = 1; ; i++) if (!taken.has(`${prefix}${i}`)) return `${prefix}${i}`;
  }

  /** Writes the model definition (an undo step of the page) and refreshes; false when the server refused it (said on the status line). */
  async put(model: ModelDef, what: string): Promise<boolean> {
    try {
      const before = structuredClone(this.model);
      this.app.revision = (await api.putModel(model)).revision;
      this.app.recordModel(what, before, structuredClone(model));
      this.model = model;
      this.app.status(`${what}: saved in the model definition`);
      await this.refresh(true);
      return true;
    } catch (e) {
      this.app.status(`${what}: ${(e as Error).message}`, "error");
      return false;
    }
  }

  private async removeSet(name: string): Promise<void> {
    if (!this.model) return;
    const model = structuredClone(this.model);
    model.node_sets = model.node_sets.filter((s) => s.name !== name);
    model.boundaries = model.boundaries.filter((b) => b.node_set !== name);
    for (const st of model.steps) {
      st.boundaries = (st.boundaries ?? []).filter((b) => b.node_set !== name);
      st.forces = (st.forces ?? []).filter((f) => f.node_set !== name);
    }
    await this.put(model, `remove ${name}`);
  }

  private async addBoundary(): Promise<void> {
    if (!this.model) return;
    const q = (s: string) => this.root.querySelector(s) as HTMLInputElement;
    const set = q(".bc-set").value;
    if (!set) { this.app.status("boundary: make a node set first", "error"); return; }
    const model = structuredClone(this.model);
    const bc = { ...(session.part ? { part: session.part } : {}), node_set: set, dofs: [Number(q(".bc-first").value), Number(q(".bc-last").value)] as [number, number], value: Number(q(".bc-value").value) };
    const e = this.editing;
    if (e?.kind === "bc") {
      const list = e.step < 0 ? model.boundaries : (model.steps[e.step].boundaries ??= []);
      list[e.index] = { ...list[e.index], ...bc };
    } else model.boundaries.push(bc);
    if (await this.put(model, `boundary on ${set}`)) this.stopEditing();
  }

  private async addLoad(): Promise<void> {
    if (!this.model) return;
    const q = (s: string) => this.root.querySelector(s) as HTMLInputElement;
    const set = q(".load-set").value;
    if (!set) { this.app.status("load: make a node set first", "error"); return; }
    const model = structuredClone(this.model);
    if (!model.steps.length) model.steps.push({ name: "step1", boundaries: [], forces: [], pressures: [] });
    const force = { ...(session.part ? { part: session.part } : {}), node_set: set, total: [q(".load-fx"), q(".load-fy"), q(".load-fz")].map((x) => Number(x.value)) as Vec3, distribution: q(".load-dist").value as "equal" | "area" };
    const e = this.editing;
    if (e?.kind === "load") {
      const list = model.steps[e.step].forces!;
      list[e.index] = { ...list[e.index], ...force };
    } else {
      const step = model.steps[model.steps.length - 1];
      step.forces = [...(step.forces ?? []), force];
    }
    if (await this.put(model, `load on ${set}`)) this.stopEditing();
  }

  private async addPressure(): Promise<void> {
    if (!this.model) return;
    const q = (s: string) => this.root.querySelector(s) as HTMLInputElement;
    const surface = q(".pr-surface").value;
    if (!surface) { this.app.status("pressure: make a surface first (Nodes tool, block face, as a surface)", "error"); return; }
    const model = structuredClone(this.model);
    if (!model.steps.length) model.steps.push({ name: "step1", boundaries: [], forces: [], pressures: [] });
    const p = { surface, value: Number(q(".pr-value").value) };
    const e = this.editing;
    if (e?.kind === "pressure") {
      const list = model.steps[e.step].pressures as Record<string, unknown>[];
      list[e.index] = { ...list[e.index], ...p };
    } else {
      const step = model.steps[model.steps.length - 1];
      step.pressures = [...(step.pressures ?? []), p];
    }
    if (await this.put(model, `pressure on ${surface}`)) this.stopEditing();
  }

  /** Adds a surface (a block face's boundary faces) to the model. */
  async addSurface(def: { name: string; part?: string; block_face: { block: number; side: number } }): Promise<boolean> {
    if (!this.model) this.model = (await api.model()).model;
    const model = structuredClone(this.model);
    if (session.part) def.part = session.part;
    model.surfaces = [...((model.surfaces ?? []) as { name: string; part?: string }[]).filter((s) => !(s.name === def.name && this.ofPart(s))), def];
    return this.put(model, `surface ${def.name}`);
  }

  private stopEditing(): void {
    this.editing = null;
    for (const b of this.root.querySelectorAll<HTMLButtonElement>(".bc-add, .load-add, .pr-add")) b.textContent = "Add";
  }

  /** Fills a form with an item and makes its Add button save that item. */
  private startEditing(kind: "bc" | "load" | "pressure", step: number, index: number): void {
    const m = this.model!;
    const q = (s: string) => this.root.querySelector(s) as HTMLInputElement;
    this.stopEditing();
    this.editing = { kind, step, index };
    if (kind === "bc") {
      const b = step < 0 ? m.boundaries[index] : m.steps[step].boundaries![index];
      q(".bc-set").value = b.node_set; q(".bc-first").value = String(b.dofs[0]); q(".bc-last").value = String(b.dofs[1]); q(".bc-value").value = String(b.value ?? 0);
      q(".bc-add").textContent = "Save"; q(".bc-value").focus();
    } else if (kind === "load") {
      const f = m.steps[step].forces![index];
      q(".load-set").value = f.node_set; q(".load-fx").value = String(f.total[0]); q(".load-fy").value = String(f.total[1]); q(".load-fz").value = String(f.total[2]);
      q(".load-dist").value = f.distribution ?? "equal"; q(".load-add").textContent = "Save"; q(".load-fz").focus();
    } else {
      const p = (m.steps[step].pressures as { surface: string; value: number }[])[index];
      q(".pr-surface").value = p.surface; q(".pr-value").value = String(p.value); q(".pr-add").textContent = "Save"; q(".pr-value").focus();
    }
    this.app.status(`editing: change the fields, then Save`);
  }

  /** Removes one item of the model definition (and what refers to it, for a set or surface). */
  private async removeItem(kind: string, name: string, step = -1, index = -1): Promise<void> {
    if (!this.model) return;
    if (kind === "nset") { await this.removeSet(name); return; }
    const model = structuredClone(this.model) as ModelDef & Record<string, any[]>;
    const byName = (l: { name: string }[] | undefined) => (l ?? []).filter((x) => x.name !== name);
    if (kind === "bc") (step < 0 ? model.boundaries : model.steps[step].boundaries!).splice(index, 1);
    else if (kind === "load") model.steps[step].forces!.splice(index, 1);
    else if (kind === "pressure") (model.steps[step].pressures as unknown[]).splice(index, 1);
    else if (kind === "surface") {
      model.surfaces = byName(model.surfaces);
      for (const st of model.steps) st.pressures = ((st.pressures ?? []) as { surface: string }[]).filter((p) => p.surface !== name);
    } else if (kind === "elset") {
      model.element_sets = byName(model.element_sets);
      model.sections = (model.sections ?? []).filter((s: { element_set: string }) => s.element_set !== name);
    } else if (kind === "material") {
      model.materials = byName(model.materials as { name: string }[]);
      model.sections = (model.sections ?? []).filter((s: { material: string }) => s.material !== name);
    } else if (kind === "section") model.sections.splice(index, 1);
    else if (kind === "step") model.steps.splice(step, 1);
    this.stopEditing();
    await this.put(model, `remove ${kind} ${name}`);
  }

  private async setMaterial(): Promise<void> {
    if (!this.model) return;
    const q = (s: string) => this.root.querySelector(s) as HTMLInputElement;
    const model = structuredClone(this.model);
    const m = { name: q(".mat-name").value.trim() || "bone", E: Number(q(".mat-e").value), nu: Number(q(".mat-nu").value) };
    model.materials = [m, ...model.materials.filter((x) => (x as { name: string }).name !== m.name)];
    await this.put(model, `material ${m.name}`);
  }

  render(): void {
    const model = this.model;
    const list = this.root.querySelector(".sets-list") as HTMLElement;
    list.innerHTML = "";
    const sets = (model?.node_sets ?? []).filter((s) => this.ofPart(s));
    if (!sets.length) list.innerHTML = `<div class="hint">no node sets yet: use the Nodes tool (N)</div>`;
    sets.forEach((s, i) => {
      const row = document.createElement("div");
      row.className = "set-row";
      row.dataset.set = s.name;
      const rule = ruleOf(s);
      const nodes = this.nodesOf.get(s.name);
      const count = this.evaluated?.node_sets.find((x) => x.name === s.name)?.count ?? nodes?.length;
      const sw = `#${this.colorOf(i).toString(16).padStart(6, "0")}`;
      row.innerHTML = `<input type="checkbox" ${this.hidden.has(s.name) ? "" : "checked"} title="show"> <span class="swatch" style="background:${sw}"></span>
        <b>${s.name}</b> <span class="rule">${rule}${rule === "box" && s.box?.surface_only ? " (surface)" : ""}</span>
        <span class="count">${count ?? "?"}</span> nodes
        ${rule === "ids" ? this.idsBadge(s.name) : ""}
        <button class="del" title="remove the set and its BCs/loads">×</button>`;
      (row.querySelector("input") as HTMLInputElement).onchange = (ev) => {
        if ((ev.target as HTMLInputElement).checked) this.hidden.delete(s.name); else this.hidden.add(s.name);
        this.draw();
      };
      row.querySelector(".del")!.addEventListener("click", () => void this.removeSet(s.name));
      list.appendChild(row);
    });
    const opts = sets.map((s) => `<option>${s.name}</option>`).join("");
    for (const sel of [".bc-set", ".load-set"]) {
      const el = this.root.querySelector(sel) as HTMLSelectElement;
      const v = el.value;
      el.innerHTML = opts;
      if (sets.some((s) => s.name === v)) el.value = v;
    }
    const surfaces = ((model?.surfaces ?? []) as { name: string }[]);
    {
      const el = this.root.querySelector(".pr-surface") as HTMLSelectElement;
      const v = el.value;
      el.innerHTML = surfaces.map((s) => `<option>${s.name}</option>`).join("");
      if (surfaces.some((s) => s.name === v)) el.value = v;
    }
    const dofName = (d: number) => "xyz"[d - 1] ?? String(d);
    const buttons = (kind: string, step: number, index: number, name = "", editable = true) =>
      `${editable ? `<button class="edit" data-kind="${kind}" data-step="${step}" data-index="${index}" title="edit: fill the form below with it, then Save">✎</button>` : ""}` +
      `<button class="del" data-kind="${kind}" data-step="${step}" data-index="${index}" data-name="${name}" title="delete it">×</button>`;
    const bcs = [...(model?.boundaries ?? []).map((b, i) => ({ b, step: -1, i })), ...(model?.steps ?? []).flatMap((st, s) => (st.boundaries ?? []).map((b, i) => ({ b, step: s, i })))];
    (this.root.querySelector(".bc-list") as HTMLElement).innerHTML = bcs.map(({ b, step, i }) =>
      `<div class="bc-row item-row" data-set="${b.node_set}"><span>${b.node_set}: ${b.dofs[0] === b.dofs[1] ? dofName(b.dofs[0]) : `${dofName(b.dofs[0])}–${dofName(b.dofs[1])}`} = ${b.value ?? 0} mm${step >= 0 ? ` (${model!.steps[step].name})` : ""}</span>${buttons("bc", step, i)}</div>`).join("") || `<div class="hint">none</div>`;
    const loads = (model?.steps ?? []).flatMap((st, s) => (st.forces ?? []).map((f, i) => ({ f, step: s, i })));
    (this.root.querySelector(".load-list") as HTMLElement).innerHTML = loads.map(({ f, step, i }) =>
      `<div class="load-row item-row" data-set="${f.node_set}"><span>${f.node_set}: F = (${f.total.join(", ")}) N, |F| = ${Number(Math.hypot(...f.total).toPrecision(4))} N, ${f.distribution ?? "equal"} (${model!.steps[step].name})</span>${buttons("load", step, i)}</div>`).join("") || `<div class="hint">none</div>`;
    const prs = (model?.steps ?? []).flatMap((st, s) => ((st.pressures ?? []) as { surface: string; value: number }[]).map((p, i) => ({ p, step: s, i })));
    (this.root.querySelector(".pressure-list") as HTMLElement).innerHTML = prs.map(({ p, step, i }) =>
      `<div class="pressure-row item-row" data-surface="${p.surface}"><span>${p.surface}: p = ${p.value} MPa (${model!.steps[step].name})</span>${buttons("pressure", step, i)}</div>`).join("") || `<div class="hint">none</div>`;
    (this.root.querySelector(".mat-list") as HTMLElement).innerHTML = (model?.materials ?? []).map((m) => {
      const x = m as { name: string; E: number; nu: number };
      return `<div class="mat-row item-row"><span>${x.name}: E = ${x.E} MPa, ν = ${x.nu}</span>${buttons("material", -1, -1, x.name, false)}</div>`;
    }).join("") || `<div class="hint">none (a solver deck needs one)</div>`;
    this.renderTree();
    this.afterRender();
    (this.root.querySelector(".sets-errors") as HTMLElement).textContent =
      (this.evaluated?.errors ?? []).map((e) => `${e.set}: ${e.message}`).join("\n") +
      (this.serverSets ? "" : sets.some((s) => !this.nodesOf.has(s.name)) ? "(this server has no /api/sets: some rules are shown without nodes)" : "");
    this.draw();
  }

  /** Every item of the model definition, by kind, each with a delete button (and the steps' contents). */
  private renderTree(): void {
    const m = this.model;
    const el = this.root.querySelector(".model-tree") as HTMLElement;
    if (!m) { el.innerHTML = ""; return; }
    const count = (kind: "node_sets" | "element_sets" | "surfaces", name: string) => {
      const e = this.evaluated?.[kind]?.find((x) => x.name === name) as { count?: number } | undefined;
      return e?.count !== undefined ? ` · ${e.count}` : "";
    };
    const del = (kind: string, name: string, step = -1, index = -1) =>
      `<button class="tree-edit" data-kind="${kind}" data-step="${step}" data-index="${index}" title="edit ${name || kind} (its JSON, docs/model.md)">✎</button>` +
      `<button class="del" data-kind="${kind}" data-name="${name}" data-step="${step}" data-index="${index}" title="delete ${name || kind}">×</button>`;
    const group = (title: string, items: string[]) => `<details open class="tree-group"><summary>${title} (${items.length})</summary>${items.join("") || `<div class="hint">none</div>`}</details>`;
    const row = (kind: string, label: string, buttons: string) => `<div class="tree-row item-row" data-kind="${kind}"><span>${label}</span>${buttons}</div>`;
    const ruleText = (s: Record<string, unknown>) => Object.keys(s).filter((k) => k !== "name" && k !== "part").join(", ");
    const dofs = (d: [number, number]) => (d[0] === d[1] ? "xyz"[d[0] - 1] : `${"xyz"[d[0] - 1]}–${"xyz"[d[1] - 1]}`);
    const inStep = (s: number) => (s >= 0 ? ` <span class="rule">(${m.steps[s].name})</span>` : "");
    const bcs = [...m.boundaries.map((b, i) => ({ b, s: -1, i })), ...m.steps.flatMap((st, s) => (st.boundaries ?? []).map((b, i) => ({ b, s, i })))];
    const loads = m.steps.flatMap((st, s) => [
      ...(st.forces ?? []).map((f, i) => row("load", `${f.node_set}: F (${f.total.join(", ")}) N${inStep(s)}`, del("load", f.node_set, s, i))),
      ...((st.pressures ?? []) as { surface: string; value: number }[]).map((p, i) => row("pressure", `${p.surface}: p ${p.value} MPa${inStep(s)}`, del("pressure", p.surface, s, i))),
    ]);
    const parts = [
      group("Node sets", m.node_sets.map((s, i) => row("nset", `${s.name} <span class="rule">${ruleText(s as unknown as Record<string, unknown>)}${count("node_sets", s.name)}</span>`, del("nset", s.name, -1, i)))),
      group("Surfaces", ((m.surfaces ?? []) as Record<string, unknown>[]).map((s, i) => row("surface", `${s.name} <span class="rule">${ruleText(s)}${count("surfaces", String(s.name))}</span>`, del("surface", String(s.name), -1, i)))),
      group("Element sets", ((m.element_sets ?? []) as Record<string, unknown>[]).map((s, i) => row("elset", `${s.name} <span class="rule">${ruleText(s)}${count("element_sets", String(s.name))}</span>`, del("elset", String(s.name), -1, i)))),
      group("Materials", (m.materials as { name: string; E: number; nu: number }[]).map((x, i) => row("material", `${x.name} <span class="rule">E ${x.E} MPa, ν ${x.nu}</span>`, del("material", x.name, -1, i)))),
      group("Sections", ((m.sections ?? []) as { element_set: string; material: string }[]).map((s, i) => row("section", `${s.element_set} → ${s.material}`, del("section", s.element_set, -1, i)))),
      group("Boundary conditions", bcs.map(({ b, s, i }) => row("bc", `${b.node_set}: ${dofs(b.dofs)} = ${b.value ?? 0} mm${inStep(s)}`, del("bc", b.node_set, s, i)))),
      group("Loads and pressures", loads),
      group("Steps", m.steps.map((st, i) => row("step", `${st.name} <span class="rule">${(st.boundaries ?? []).length} BCs, ${(st.forces ?? []).length} loads, ${(st.pressures ?? []).length} pressures${st.nlgeom ? ", nlgeom" : ""}</span>`, del("step", st.name, i, i)))),
    ];
    el.innerHTML = parts.join("");
  }

  private idsBadge(name: string): string {
    const r = this.remaps.get(name);
    const base = `<span class="badge" title="explicit node numbers: after an edit that changes the mesh they are re-mapped to the nodes nearest their old positions, or refused">explicit ids</span>`;
    if (!r) return base;
    if (r.refused) return `${base} <span class="badge refused" title="the mesh changed too much: redefine this set">refused at ${this.app.stepName(r.revision)}</span>`;
    return `${base} <span class="badge remapped" title="re-mapped to the nearest nodes of their old positions">re-mapped: ${r.moved} of ${r.count} moved</span>`;
  }

  /** One Points object per shown set. */
  draw(): void {
    for (const o of [...this.points.children]) { this.points.remove(o); (o as THREE.Points).geometry.dispose(); }
    const m = this.app.mesh;
    if (!m) return;
    (this.model?.node_sets ?? []).filter((x) => this.ofPart(x)).forEach((s, i) => {
      const nodes = this.nodesOf.get(s.name);
      if (!nodes || this.hidden.has(s.name)) return;
      const p = new Float32Array(3 * nodes.length);
      nodes.forEach((v, k) => { p[3 * k] = m.nodes[3 * v]; p[3 * k + 1] = m.nodes[3 * v + 1]; p[3 * k + 2] = m.nodes[3 * v + 2]; });
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(p, 3));
      const pts = new THREE.Points(g, this.material(i));
      pts.frustumCulled = false;
      pts.renderOrder = 35;
      this.points.add(pts);
    });
    const mine = this.model && {
      ...this.model,
      boundaries: this.model.boundaries.filter((b) => this.ofPart(b)),
      steps: this.model.steps.map((st) => ({ ...st, boundaries: (st.boundaries ?? []).filter((b) => this.ofPart(b)), forces: (st.forces ?? []).filter((f) => this.ofPart(f)),
        pressures: ((st.pressures ?? []) as { part?: string }[]).filter((p) => this.ofPart(p)) })),
    };
    this.glyphs.update(mine, this.evaluated, this.nodesOf, m, this.app.model?.size ?? 10, this.hidden);
    this.app.viewer.requestRender();
  }
}
