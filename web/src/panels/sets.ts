// Node sets, boundary conditions and loads: the model definition's rules
// (docs/model.md), listed, coloured in the view, edited through PUT /api/model.
// Counts and drawn nodes come from GET /api/sets (the rules evaluated on the
// current mesh by the server); without that endpoint, box / ids / nearest
// rules are evaluated here and other rules are listed without nodes.
import * as THREE from "three";
import { api, type ModelDef, type NodeSetDef, type SetsReply, type Vec3 } from "../api";
import type { App } from "../app";
import { surfaceNodes } from "../meshTopology";

const PALETTE = [0xff595e, 0x1982c4, 0x8ac926, 0xffca3a, 0x6a4c93, 0xff924c, 0x36d6c3, 0xf15bb5];

export function ruleOf(s: NodeSetDef): string {
  for (const k of ["block_face", "box", "sphere", "nearest", "ids", "union", "difference"]) if (k in s) return k;
  return "?";
}

/** Nodes of a rule evaluated on the page's mesh (box, ids, nearest), or null. */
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

export class SetsPanel {
  model: ModelDef | null = null;
  evaluated: SetsReply | null = null;
  serverSets = true;
  hidden = new Set<string>();
  private points = new THREE.Group();
  nodesOf = new Map<string, number[]>();
  private refreshing = 0;
  private materials: THREE.PointsMaterial[] = [];
  private material(i: number): THREE.PointsMaterial {
    return (this.materials[i % PALETTE.length] ??= new THREE.PointsMaterial({ color: this.colorOf(i), size: 6, sizeAttenuation: false, depthTest: false, transparent: true }));
  }

  constructor(private app: App, private root: HTMLElement) {
    app.viewer.scene.add(this.points);
    this.points.renderOrder = 35;
    root.innerHTML = `
      <div class="sets-list"></div>
      <h4>Boundary conditions</h4>
      <div class="bc-list"></div>
      <div class="row"><select class="bc-set"></select> dofs <select class="bc-first"><option>1</option><option>2</option><option>3</option></select>–<select class="bc-last"><option>1</option><option>2</option><option selected>3</option></select>
        value <input class="bc-value" type="number" value="0" step="0.1" style="width:4em"> <button class="bc-add">Add</button></div>
      <h4>Loads (force, in the last step)</h4>
      <div class="load-list"></div>
      <div class="row"><select class="load-set"></select> F <input class="load-fx" type="number" value="0" style="width:3.5em"><input class="load-fy" type="number" value="0" style="width:3.5em"><input class="load-fz" type="number" value="-100" style="width:3.5em">
        <select class="load-dist"><option value="equal">equal</option><option value="area">by area</option></select> <button class="load-add">Add</button></div>
      <h4>Material (isotropic; the first one applies to every element without a section)</h4>
      <div class="mat-list"></div>
      <div class="row">name <input class="mat-name" value="bone" size="6"> E <input class="mat-e" type="number" value="17000" style="width:5em"> ν <input class="mat-nu" type="number" value="0.3" step="0.01" style="width:3.5em"> <button class="mat-set">Set</button></div>
      <div class="sets-errors error"></div>`;
    root.querySelector(".bc-add")!.addEventListener("click", () => void this.addBoundary());
    root.querySelector(".load-add")!.addEventListener("click", () => void this.addLoad());
    root.querySelector(".mat-set")!.addEventListener("click", () => void this.setMaterial());
    app.signals.on("mesh", () => void this.refresh(false));
    app.signals.on("project", () => void this.refresh(true));
  }

  colorOf(i: number): number { return PALETTE[i % PALETTE.length]; }

  async refresh(fetchModel: boolean): Promise<void> {
    const ticket = ++this.refreshing;
    try {
      if (fetchModel || !this.model) this.model = (await api.model()).model;
      if (this.serverSets && this.app.mesh && this.model.node_sets.length) {
        const r = await api.sets(this.app.mesh.draft);
        if (r === null) this.serverSets = false;
        this.evaluated = r;
      } else this.evaluated = null;
    } catch (e) {
      this.app.status(`sets: ${(e as Error).message}`, "error");
    }
    if (ticket !== this.refreshing) return;
    this.evaluate();
    this.render();
  }

  private evaluate(): void {
    this.nodesOf.clear();
    for (const s of this.model?.node_sets ?? []) {
      const e = this.evaluated?.node_sets.find((x) => x.name === s.name);
      const nodes = e ? e.nodes : evaluateLocally(this.app, s);
      if (nodes) this.nodesOf.set(s.name, nodes);
    }
  }

  /** Adds (or replaces) a node set and writes the model definition. */
  async addNodeSet(def: NodeSetDef): Promise<boolean> {
    if (!this.model) this.model = (await api.model()).model;
    const model = structuredClone(this.model);
    model.node_sets = model.node_sets.filter((s) => s.name !== def.name);
    model.node_sets.push(def);
    return this.put(model, `node set ${def.name}`);
  }

  nextName(prefix = "set"): string {
    const taken = new Set((this.model?.node_sets ?? []).map((s) => s.name));
    for (let i = 1; ; i++) if (!taken.has(`${prefix}${i}`)) return `${prefix}${i}`;
  }

  private async put(model: ModelDef, what: string): Promise<boolean> {
    try {
      await api.putModel(model);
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
    model.boundaries.push({ node_set: set, dofs: [Number(q(".bc-first").value), Number(q(".bc-last").value)], value: Number(q(".bc-value").value) });
    await this.put(model, `boundary on ${set}`);
  }

  private async addLoad(): Promise<void> {
    if (!this.model) return;
    const q = (s: string) => this.root.querySelector(s) as HTMLInputElement;
    const set = q(".load-set").value;
    if (!set) { this.app.status("load: make a node set first", "error"); return; }
    const model = structuredClone(this.model);
    if (!model.steps.length) model.steps.push({ name: "step1", boundaries: [], forces: [], pressures: [] });
    const step = model.steps[model.steps.length - 1];
    step.forces = [...(step.forces ?? []), { node_set: set, total: [q(".load-fx"), q(".load-fy"), q(".load-fz")].map((x) => Number(x.value)) as Vec3, distribution: q(".load-dist").value as "equal" | "area" }];
    await this.put(model, `load on ${set}`);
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
    const sets = model?.node_sets ?? [];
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
        ${rule === "ids" ? `<span class="badge" title="ids are node numbers of this mesh: they do not follow a rebuild after edits">ids: this mesh only</span>` : ""}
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
    const bcs = [...(model?.boundaries ?? []).map((b) => ({ b, step: "" })), ...(model?.steps ?? []).flatMap((st) => (st.boundaries ?? []).map((b) => ({ b, step: st.name })))];
    (this.root.querySelector(".bc-list") as HTMLElement).innerHTML = bcs.map(({ b, step }) =>
      `<div class="bc-row">${b.node_set}: dofs ${b.dofs[0]}–${b.dofs[1]} = ${b.value ?? 0}${step ? ` (${step})` : ""}</div>`).join("") || `<div class="hint">none</div>`;
    const loads = (model?.steps ?? []).flatMap((st) => (st.forces ?? []).map((f) => ({ f, step: st.name })));
    (this.root.querySelector(".load-list") as HTMLElement).innerHTML = loads.map(({ f, step }) =>
      `<div class="load-row">${f.node_set}: F = (${f.total.join(", ")}) ${f.distribution ?? "equal"} (${step})</div>`).join("") || `<div class="hint">none</div>`;
    (this.root.querySelector(".mat-list") as HTMLElement).innerHTML = (model?.materials ?? []).map((m) => {
      const x = m as { name: string; E: number; nu: number };
      return `<div class="mat-row">${x.name}: E = ${x.E}, ν = ${x.nu}</div>`;
    }).join("") || `<div class="hint">none (a solver deck needs one)</div>`;
    (this.root.querySelector(".sets-errors") as HTMLElement).textContent =
      (this.evaluated?.errors ?? []).map((e) => `${e.set}: ${e.message}`).join("\n") +
      (this.serverSets ? "" : sets.some((s) => !this.nodesOf.has(s.name)) ? "(this server has no /api/sets: some rules are shown without nodes)" : "");
    this.draw();
  }

  /** One Points object per shown set. */
  draw(): void {
    for (const o of [...this.points.children]) { this.points.remove(o); (o as THREE.Points).geometry.dispose(); }
    const m = this.app.mesh;
    if (!m) return;
    (this.model?.node_sets ?? []).forEach((s, i) => {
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
    this.app.viewer.requestRender();
  }
}
