// Forms for the model rules that no tool in the view makes (docs/model.md):
// node sets by sphere, box, nearest node, union and difference, and surfaces
// by a block face or a box. Points can be typed or taken from the node last
// clicked with the Nodes tool (click mode). Every item goes through the sets
// panel's PUT /api/model (the server checks it and refuses a bad one, naming
// the field; nothing changes then) and is a model undo step of the page.
import { session, type ModelDef, type NodeSetDef, type Vec3 } from "../api";
import type { App } from "../app";
import { faceName } from "../blockModel";
import { evaluateLocally, ruleOf, type SetsPanel } from "./sets";

type AnyModel = ModelDef & Record<string, any[]>;

/** Three or six numbers from a field ("x y z" or "x, y, z"), or null. */
export function numbers(text: string, n: number): number[] | null {
  const v = text.trim().split(/[\s,;]+/).filter((s) => s !== "").map(Number);
  return v.length === n && v.every((x) => Number.isFinite(x)) ? v : null;
}

const ruleName = (d: NodeSetDef) => ({ sphere: "sphere", box: "box", nearest: "point", union: "union", difference: "difference" } as Record<string, string>)[ruleOf(d)] ?? ruleOf(d);

export class RuleForms {
  private el: HTMLElement;

  constructor(private app: App, private sets: SetsPanel, parent: HTMLElement) {
    this.el = document.createElement("div");
    this.el.className = "rule-forms";
    this.el.innerHTML = `
      <h4>New node set by a rule</h4>
      <div class="row">name <input class="ns-name" size="8" placeholder="auto" title="the node set's name (unique among the part's sets and surfaces)">
        <select class="ns-rule" title="the rule: nodes within a sphere or a box, the node nearest a point, or the union or difference of node sets">
          <option value="sphere">sphere</option><option value="box">box</option><option value="nearest">nearest node</option>
          <option value="union">union</option><option value="difference">difference</option></select></div>
      <div class="row ns-point-row"><span class="ns-point-label">centre</span>
        <input class="ns-point" size="18" placeholder="x y z" title="a point, mm (x y z)">
        <button class="ns-pick" title="the position of the node last clicked with the Nodes tool (click mode)">from the clicked node</button></div>
      <div class="row ns-radius-row">radius <input class="ns-radius" type="number" value="2" min="0" step="0.5" style="width:5em" title="the sphere's radius, mm"> mm</div>
      <div class="row ns-box-row" hidden>box <input class="ns-box" size="26" placeholder="x0 y0 z0 x1 y1 z1" title="the box's min and max corners, mm (bounds included)"></div>
      <div class="row ns-surface-row"><label title="only the nodes on the part's boundary"><input type="checkbox" class="ns-surface"> surface nodes only</label></div>
      <div class="row ns-union-row" hidden><span class="ns-union" title="the node sets to unite (two or more)"></span></div>
      <div class="row ns-diff-row" hidden><select class="ns-a" title="the set to take nodes from"></select> minus <select class="ns-b" title="the set whose nodes are removed"></select></div>
      <div class="row"><button class="ns-add" title="add the node set (the server evaluates it on the current mesh)">Add node set</button></div>
      <h4>New surface</h4>
      <div class="row">name <input class="sf-name" size="8" placeholder="auto" title="the surface's name (unique among the part's sets and surfaces)">
        <select class="sf-rule" title="the element faces of an exterior block face, or the boundary faces in a box">
          <option value="block_face">block face</option><option value="box">box</option></select></div>
      <div class="row sf-face-row"><select class="sf-face" title="an exterior face of a building block (the Nodes tool's block-face mode, 'as a surface', picks one in the view)"></select></div>
      <div class="row sf-box-row" hidden>box <input class="sf-box" size="26" placeholder="x0 y0 z0 x1 y1 z1" title="the box's min and max corners, mm: the boundary faces whose nodes are all inside"></div>
      <div class="row"><button class="sf-add" title="add the surface (for a pressure)">Add surface</button></div>`;
    parent.appendChild(this.el);
    this.q<HTMLSelectElement>(".ns-rule").onchange = () => this.showFields();
    this.q<HTMLSelectElement>(".sf-rule").onchange = () => this.showFields();
    this.q(".ns-pick").onclick = () => this.pickPoint();
    this.q(".ns-add").onclick = () => void this.addNodeSet();
    this.q(".sf-add").onclick = () => void this.addSurface();
    const prev = sets.afterRender;
    sets.afterRender = () => { prev(); this.renderChoices(); };
    app.signals.on("blocks", () => this.renderFaces());
    this.showFields();
  }

  private q<T extends HTMLElement = HTMLInputElement>(s: string): T { return this.el.querySelector(s) as T; }

  private get model(): AnyModel | null { return this.sets.model as AnyModel | null; }

  /** Shows the fields of the chosen rules only. */
  private showFields(): void {
    const r = this.q<HTMLSelectElement>(".ns-rule").value;
    this.q(".ns-point-row").hidden = !(r === "sphere" || r === "nearest");
    this.q(".ns-point-label").textContent = r === "sphere" ? "centre" : "point";
    this.q(".ns-radius-row").hidden = r !== "sphere";
    this.q(".ns-box-row").hidden = r !== "box";
    this.q(".ns-surface-row").hidden = !(r === "sphere" || r === "box");
    this.q(".ns-union-row").hidden = r !== "union";
    this.q(".ns-diff-row").hidden = r !== "difference";
    const s = this.q<HTMLSelectElement>(".sf-rule").value;
    this.q(".sf-face-row").hidden = s !== "block_face";
    this.q(".sf-box-row").hidden = s !== "box";
  }

  /** The union's checkboxes and the difference's selects: the part's node sets. */
  renderChoices(): void {
    const names = (this.model?.node_sets ?? []).filter((s) => this.sets.ofPart(s)).map((s) => s.name);
    const u = this.q(".ns-union");
    const ticked = new Set([...u.querySelectorAll<HTMLInputElement>("input:checked")].map((c) => c.value));
    u.innerHTML = names.map((n) => `<label title="include ${n}"><input type="checkbox" value="${n}" ${ticked.has(n) ? "checked" : ""}> ${n}</label>`).join(" ")
      || `<span class="hint">no node sets yet</span>`;
    for (const sel of [".ns-a", ".ns-b"]) {
      const el = this.q<HTMLSelectElement>(sel);
      const v = el.value;
      el.innerHTML = names.map((n) => `<option>${n}</option>`).join("");
      if (names.includes(v)) el.value = v;
      else if (sel === ".ns-b" && names.length > 1) el.value = names[1];
    }
    this.renderFaces();
  }

  /** Every exterior block face by its user-facing name. */
  private renderFaces(): void {
    const el = this.q<HTMLSelectElement>(".sf-face");
    const v = el.value;
    const faces = this.app.model?.exteriorFaces() ?? [];
    el.innerHTML = faces.map((f) => `<option value="${f.block}:${f.side}">${faceName(this.app.model, f.block, f.side)}</option>`).join("");
    if (faces.some((f) => `${f.block}:${f.side}` === v)) el.value = v;
  }

  /** Fills the point with the node last clicked with the Nodes tool. */
  private pickPoint(): void {
    const m = this.app.mesh, v = this.sets.lastClickedNode;
    if (!m || v < 0 || v >= m.numNodes) { this.app.status("node set: click a node first (Nodes tool N, mode 'click nodes')", "error"); return; }
    const p = [0, 1, 2].map((k) => Number(m.nodes[3 * v + k].toPrecision(7)));
    this.q(".ns-point").value = p.join(" ");
    this.app.status(`point: node ${v + 1} at (${p.join(", ")})`);
  }

  private freeName(prefix: string, typed: string): string {
    if (typed) return typed;
    const m = this.model;
    const taken = new Set([...(m?.node_sets ?? []), ...((m?.element_sets ?? []) as { name: string }[]), ...((m?.surfaces ?? []) as { name: string }[])]
      .filter((s) => this.sets.ofPart(s as { part?: string })).map((s) => s.name));
    for (let i = 1; ; i++) if (!taken.has(`${prefix}${i}`)) return `${prefix}${i}`;
  }

  /** The node set the form describes, or an error message. */
  nodeSetOfForm(): NodeSetDef | string {
    const rule = this.q<HTMLSelectElement>(".ns-rule").value;
    const name = this.freeName("set", this.q(".ns-name").value.trim());
    const surfaceOnly = this.q(".ns-surface").checked;
    const def: NodeSetDef = { name };
    if (rule === "sphere" || rule === "nearest") {
      const p = numbers(this.q(".ns-point").value, 3);
      if (!p) return `node set ${name}: the ${rule === "sphere" ? "centre" : "point"} needs three numbers: x y z`;
      if (rule === "nearest") def.nearest = { point: p as Vec3 };
      else {
        const r = Number(this.q(".ns-radius").value);
        if (!(r > 0)) return `node set ${name}: the radius must be a positive number (mm)`;
        def.sphere = { centre: p as Vec3, radius: r, surface_only: surfaceOnly };
      }
    } else if (rule === "box") {
      const b = numbers(this.q(".ns-box").value, 6);
      if (!b) return `node set ${name}: the box needs six numbers: x0 y0 z0 x1 y1 z1`;
      def.box = { min: b.slice(0, 3) as Vec3, max: b.slice(3) as Vec3, surface_only: surfaceOnly };
    } else if (rule === "union") {
      const sets = [...this.q(".ns-union").querySelectorAll<HTMLInputElement>("input:checked")].map((c) => c.value);
      if (sets.length < 2) return `node set ${name}: tick two or more node sets to unite`;
      def.union = sets;
    } else {
      const a = this.q<HTMLSelectElement>(".ns-a").value, b = this.q<HTMLSelectElement>(".ns-b").value;
      if (!a || !b) return `node set ${name}: a difference needs two node sets`;
      def.difference = [a, b];
    }
    return def;
  }

  private async addNodeSet(): Promise<void> {
    const def = this.nodeSetOfForm();
    if (typeof def === "string") { this.app.status(def, "error"); return; }
    if (this.model?.node_sets.some((s) => s.name === def.name && this.sets.ofPart(s))) {
      this.app.status(`node set ${def.name}: the part already has a node set of that name (edit it in the tree)`, "error");
      return;
    }
    // An empty selection would only fail when a deck is written: said now, nothing stored.
    const nodes = this.nodesOnScreen(def);
    if (nodes && !nodes.length) {
      this.app.status(`node set ${def.name}: empty selection: the ${ruleName(def)} selects no node of the mesh on screen`, "error");
      return;
    }
    if (await this.sets.addNodeSet(def)) {
      this.q(".ns-name").value = "";
      for (const c of this.q(".ns-union").querySelectorAll<HTMLInputElement>("input:checked")) c.checked = false;
    }
  }

  /** The nodes (0-based) the set selects on the mesh on screen, or null when unknown. */
  private nodesOnScreen(def: NodeSetDef): number[] | null {
    const of = (n: string) => this.sets.nodesOf.get(n);
    if (def.union) {
      const all = def.union.map(of);
      return all.every((x) => x) ? [...new Set(all.flat() as number[])] : null;
    }
    if (def.difference) {
      const [a, b] = def.difference.map(of);
      if (!a || !b) return null;
      const minus = new Set(b);
      return a.filter((v) => !minus.has(v));
    }
    return evaluateLocally(this.app, def);
  }

  private async addSurface(): Promise<void> {
    const m = this.model;
    if (!m) return;
    const name = this.freeName("surface", this.q(".sf-name").value.trim());
    const def: Record<string, unknown> = { name };
    if (session.part) def.part = session.part;
    if (this.q<HTMLSelectElement>(".sf-rule").value === "box") {
      const b = numbers(this.q(".sf-box").value, 6);
      if (!b) { this.app.status(`surface ${name}: the box needs six numbers: x0 y0 z0 x1 y1 z1`, "error"); return; }
      def.box = { min: b.slice(0, 3), max: b.slice(3) };
    } else {
      const v = this.q<HTMLSelectElement>(".sf-face").value;
      if (!v) { this.app.status(`surface ${name}: no exterior block face`, "error"); return; }
      const [block, side] = v.split(":").map(Number);
      def.block_face = { block, side };
    }
    if (((m.surfaces ?? []) as { name: string; part?: string }[]).some((s) => s.name === name && this.sets.ofPart(s))) {
      this.app.status(`surface ${name}: the part already has a surface of that name (edit it in the tree)`, "error");
      return;
    }
    const model = structuredClone(m) as AnyModel;
    model.surfaces = [...(model.surfaces ?? []), def];
    if (await this.sets.put(model, `surface ${name}`)) this.q(".sf-name").value = "";
  }
}
