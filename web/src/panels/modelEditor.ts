// The model tree's editing (docs/model.md): new element sets, sections and
// steps from forms, and every item of the tree (node set, surface, element
// set, material, section, step, BC, load, pressure) edited in place from its
// ✎ as the JSON the project file stores. A rename carries over to what refers
// to the item (a set's BCs and loads, a material's sections, ...). Every change
// goes through the sets panel's PUT /api/model (checked by the server, which
// refuses a bad item naming its field; nothing changes then) and is a model
// undo step of the page.
import { session, type ModelDef } from "../api";
import type { App } from "../app";
import type { SetsPanel } from "./sets";

/** Where an item of the tree lives in the model definition. */
export interface ItemRef { kind: string; step: number; index: number }

type AnyModel = ModelDef & Record<string, any[]>;

/** The array holding the item, or null when the reference is stale. */
function listOf(model: AnyModel, ref: ItemRef): any[] | null {
  const step = ref.step >= 0 ? model.steps[ref.step] : undefined;
  switch (ref.kind) {
    case "nset": return model.node_sets;
    case "surface": return model.surfaces ?? null;
    case "elset": return model.element_sets ?? null;
    case "material": return model.materials;
    case "section": return model.sections ?? null;
    case "step": return model.steps;
    case "bc": return ref.step < 0 ? model.boundaries : (step?.boundaries ?? null);
    case "load": return step?.forces ?? null;
    case "pressure": return (step?.pressures as any[] | undefined) ?? null;
    default: return null;
  }
}

/** What refers to a renamed item by name follows it (the same part's references for sets). */
export function renameReferences(model: AnyModel, kind: string, from: string, to: string, part?: string): void {
  const samePart = (x: { part?: string }) => (x.part ?? "") === (part ?? "");
  const steps = model.steps ?? [];
  if (kind === "nset") {
    for (const b of [...(model.boundaries ?? []), ...steps.flatMap((s) => s.boundaries ?? [])]) if (b.node_set === from && samePart(b)) b.node_set = to;
    for (const f of steps.flatMap((s) => s.forces ?? [])) if (f.node_set === from && samePart(f)) f.node_set = to;
    for (const s of model.node_sets) {
      if (!samePart(s)) continue;
      if (s.union) s.union = s.union.map((n) => (n === from ? to : n));
      if (s.difference) s.difference = s.difference.map((n) => (n === from ? to : n));
    }
  } else if (kind === "surface") {
    for (const p of steps.flatMap((s) => (s.pressures ?? []) as { surface: string; part?: string }[])) if (p.surface === from && samePart(p)) p.surface = to;
  } else if (kind === "elset") {
    for (const s of (model.sections ?? []) as { element_set: string; part?: string }[]) if (s.element_set === from && samePart(s)) s.element_set = to;
  } else if (kind === "material") {
    for (const s of (model.sections ?? []) as { material: string }[]) if (s.material === from) s.material = to;
    for (const e of (model.element_sets ?? []) as { material?: string }[]) if (e.material === from) e.material = to;
  }
}

export class ModelEditor {
  private el: HTMLElement;
  /** The item the JSON editor holds, or null. */
  editing: ItemRef | null = null;

  constructor(private app: App, private sets: SetsPanel, parent: HTMLElement) {
    this.el = document.createElement("div");
    this.el.className = "model-editor";
    this.el.innerHTML = `
      <div class="item-editor" hidden>
        <div class="item-what hint"></div>
        <textarea class="item-json" rows="7" spellcheck="false" title="the item as the project file stores it (docs/model.md); a new name carries over to what refers to it"></textarea>
        <div class="row"><button class="item-save" title="replace the item with this (the server checks it)">Save</button> <button class="item-cancel" title="leave the item as it is">Cancel</button></div>
      </div>
      <h4>New element set</h4>
      <div class="row">name <input class="es-name" size="8" placeholder="elset1" title="the element set's name (unique among the part's sets)">
        <select class="es-rule" title="the rule: the elements of building blocks, or those in a box">
          <option value="blocks">blocks</option><option value="box">box</option><option value="material">material</option></select>
        <input class="es-blocks" size="8" placeholder="0,2" title="block numbers, comma separated (empty: the blocks selected in the view)">
        <select class="es-mat" hidden title="the elements the sections assign to this material"></select>
        <span class="es-box-fields" hidden><input class="es-box" size="22" placeholder="x0 y0 z0 x1 y1 z1" title="the box's min and max corners, mm: elements whose centroid is inside"></span>
        <button class="es-add" title="add the element set">Add</button></div>
      <h4>New section</h4>
      <div class="row"><select class="sec-set" title="the element set it covers (elements = all of the part)"></select> →
        <select class="sec-mat" title="its material"></select> <button class="sec-add" title="add the section (each element in exactly one section)">Add</button></div>
      <h4>New step</h4>
      <div class="row">name <input class="st-name" size="7" placeholder="step1" title="the step's name">
        <label title="geometric nonlinearity (large displacements)"><input type="checkbox" class="st-nlgeom"> nlgeom</label>
        period <input class="st-period" type="number" value="1" step="0.1" style="width:4em" title="the step's time period">
        Δt <input class="st-inc" type="number" value="1" step="0.1" style="width:4em" title="the first increment">
        <button class="st-add" title="add a static step after the others (new loads go to the last step)">Add</button></div>`;
    parent.appendChild(this.el);
    const q = <T extends HTMLElement>(s: string) => this.el.querySelector(s) as T;
    q<HTMLSelectElement>(".es-rule").onchange = () => {
      const rule = q<HTMLSelectElement>(".es-rule").value;
      q(".es-blocks").hidden = rule !== "blocks";
      q(".es-box-fields").hidden = rule !== "box";
      q(".es-mat").hidden = rule !== "material";
    };
    q(".es-add").onclick = () => void this.addElementSet();
    q(".sec-add").onclick = () => void this.addSection();
    q(".st-add").onclick = () => void this.addStep();
    q(".item-save").onclick = () => void this.saveItem();
    q(".item-cancel").onclick = () => this.close();
    // The tree's ✎ buttons (rendered by the sets panel).
    parent.addEventListener("click", (ev) => {
      const b = (ev.target as HTMLElement).closest("button.tree-edit") as HTMLButtonElement | null;
      if (!b) return;
      this.open({ kind: b.dataset.kind!, step: Number(b.dataset.step), index: Number(b.dataset.index) });
    });
    sets.afterRender = () => this.renderChoices();
  }

  private get model(): AnyModel | null { return this.sets.model as AnyModel | null; }

  /** The selects of the section form: the part's element sets and the materials. */
  renderChoices(): void {
    const m = this.model;
    const fill = (sel: string, names: string[]) => {
      const el = this.el.querySelector(sel) as HTMLSelectElement;
      const v = el.value;
      el.innerHTML = names.map((n) => `<option>${n}</option>`).join("");
      if (names.includes(v)) el.value = v;
    };
    const mine = ((m?.element_sets ?? []) as { name: string; part?: string }[]).filter((s) => this.sets.ofPart(s)).map((s) => s.name);
    fill(".sec-set", ["elements", ...mine]);
    fill(".sec-mat", ((m?.materials ?? []) as { name: string }[]).map((x) => x.name));
    fill(".es-mat", ((m?.materials ?? []) as { name: string }[]).map((x) => x.name));
  }

  open(ref: ItemRef): void {
    const m = this.model;
    const item = m && listOf(m, ref)?.[ref.index];
    if (!item) { this.app.status(`edit: that ${ref.kind} is gone (the model changed)`, "error"); return; }
    this.editing = ref;
    const q = <T extends HTMLElement>(s: string) => this.el.querySelector(s) as T;
    const where = ref.step >= 0 && ref.kind !== "step" ? ` in step ${m.steps[ref.step]?.name}` : "";
    q(".item-what").textContent = `editing ${ref.kind} ${item.name ?? item.node_set ?? item.surface ?? item.element_set ?? ""}${where}: change it, then Save`;
    q<HTMLTextAreaElement>(".item-json").value = JSON.stringify(item, null, 1);
    q(".item-editor").hidden = false;
    q<HTMLTextAreaElement>(".item-json").focus();
  }

  close(): void {
    this.editing = null;
    (this.el.querySelector(".item-editor") as HTMLElement).hidden = true;
  }

  private async saveItem(): Promise<void> {
    const ref = this.editing, m = this.model;
    if (!ref || !m) return;
    let item: Record<string, unknown>;
    try {
      item = JSON.parse((this.el.querySelector(".item-json") as HTMLTextAreaElement).value);
      if (!item || typeof item !== "object" || Array.isArray(item)) throw new Error("expected an object {...}");
    } catch (e) {
      this.app.status(`edit ${ref.kind}: not JSON: ${(e as Error).message}`, "error");
      return;
    }
    const model = structuredClone(m) as AnyModel;
    const list = listOf(model, ref);
    if (!list || !list[ref.index]) { this.app.status(`edit: that ${ref.kind} is gone (the model changed)`, "error"); this.close(); return; }
    const old = list[ref.index] as { name?: string; part?: string };
    list[ref.index] = item;
    if (typeof old.name === "string" && typeof item.name === "string" && old.name !== item.name) {
      renameReferences(model, ref.kind, old.name, item.name, old.part);
    }
    const label = item.name ?? item.node_set ?? item.surface ?? item.element_set ?? "";
    if (await this.sets.put(model, `${ref.kind} ${String(label)}`.trim())) this.close();
  }

  private async addElementSet(): Promise<void> {
    const m = this.model;
    if (!m) return;
    const q = (s: string) => this.el.querySelector(s) as HTMLInputElement;
    const taken = new Set([...m.node_sets, ...((m.element_sets ?? []) as { name: string }[]), ...((m.surfaces ?? []) as { name: string }[])].map((s) => s.name));
    let name = q(".es-name").value.trim();
    if (!name) for (let i = 1; !name; i++) if (!taken.has(`elset${i}`)) name = `elset${i}`;
    const def: Record<string, unknown> = { name };
    if (session.part) def.part = session.part;
    if (q(".es-rule").value === "material") {
      const mat = q(".es-mat").value;
      if (!mat) { this.app.status("element set: add a material first", "error"); return; }
      def.material = mat;
    } else if (q(".es-rule").value === "box") {
      const v = q(".es-box").value.trim().split(/[\s,]+/).map(Number);
      if (v.length !== 6 || v.some((x) => !Number.isFinite(x))) { this.app.status("element set: the box needs six numbers: x0 y0 z0 x1 y1 z1", "error"); return; }
      def.box = { min: v.slice(0, 3), max: v.slice(3) };
    } else {
      const text = q(".es-blocks").value.trim();
      const blocks = text ? text.split(/[\s,]+/).map(Number) : [...this.app.blocksView.selectedBlocks];
      if (!blocks.length || blocks.some((b) => !Number.isInteger(b) || b < 0)) {
        this.app.status("element set: give block numbers (0,2) or select blocks in the view (O-grid or Mirror tool)", "error");
        return;
      }
      def.blocks = blocks;
    }
    const model = structuredClone(m) as AnyModel;
    model.element_sets = [...(model.element_sets ?? []), def];
    if (await this.sets.put(model, `element set ${name}`)) q(".es-name").value = "";
  }

  private async addSection(): Promise<void> {
    const m = this.model;
    if (!m) return;
    const q = (s: string) => this.el.querySelector(s) as HTMLSelectElement;
    const element_set = q(".sec-set").value, material = q(".sec-mat").value;
    if (!material) { this.app.status("section: add a material first", "error"); return; }
    const def: Record<string, unknown> = { element_set, material };
    if (session.part) def.part = session.part;
    const model = structuredClone(m) as AnyModel;
    model.sections = [...(model.sections ?? []), def];
    await this.sets.put(model, `section ${element_set} → ${material}`);
  }

  private async addStep(): Promise<void> {
    const m = this.model;
    if (!m) return;
    const q = (s: string) => this.el.querySelector(s) as HTMLInputElement;
    const taken = new Set(m.steps.map((s) => s.name));
    let name = q(".st-name").value.trim();
    if (!name) for (let i = 1; !name; i++) if (!taken.has(`step${i}`)) name = `step${i}`;
    const period = Number(q(".st-period").value), inc = Number(q(".st-inc").value);
    const model = structuredClone(m) as AnyModel;
    model.steps = [...model.steps, { name, nlgeom: q(".st-nlgeom").checked, time_period: period, initial_increment: inc, boundaries: [], forces: [], pressures: [] }];
    if (await this.sets.put(model, `step ${name}`)) q(".st-name").value = "";
  }
}
