// Quality viewer: colour the elements by a metric (values per hex from
// GET /api/quality), legend, histogram, "show only worse than", a cutting
// plane dragged through the mesh, a shrink factor, the worst elements (click
// one to fly to it). Every mesh that is drawn (full or draft, colour-by on or
// off) fetches the metric's values, so the list, legend, histogram and the
// summary line are always of the mesh on screen. The colour range is by
// default the metric's acceptable range (Verdict's), else the values' range
// (auto) or one typed in (manual).
import { api, isStale, type QualitySummary } from "../api";
import type { App } from "../app";
import { colorsFor, defined, drawHistogram, drawLegend, valueRange } from "../colormap";
import type { Input } from "../input";
import { PlaneWidget } from "../planeWidget";

/** Metrics for which a larger value is better (else smaller is better). */
const HIGHER_IS_BETTER = new Set([
  "scaled_jacobian", "jacobian", "shape", "relative_size_squared", "shape_and_size", "shear", "shear_and_size",
  "stretch", "diagonal", "dimension", "distortion", "min_corner_det", "min_jacobian_bound", "volume",
  "modulus", "density", "hu",
]);

export class QualityPanel {
  metrics: string[] = [];
  metric = "scaled_jacobian";
  colouring = false;
  values: Float32Array | null = null;
  range: [number, number] = [0, 1];
  private widget: PlaneWidget;
  private q = <T extends HTMLElement>(s: string) => this.root.querySelector(s) as T;
  private loadTicket = 0;
  worst: number[] = [];

  constructor(private app: App, private root: HTMLElement, input: Input) {
    root.innerHTML = `
      <div class="row"><label title="colour the elements by the metric"><input type="checkbox" class="q-on"> colour by</label> <select class="q-metric" title="the quality metric (Verdict), or a CT material value"></select></div>
      <div class="row" title="colour range: the metric's acceptable range (Verdict), the values' own range, or your own">range
        <select class="q-range" title="colour range"><option value="acceptable">acceptable</option><option value="auto" title="the values' minimum to maximum">auto</option><option value="manual">manual</option></select>
        <input class="q-range-lo" type="number" step="any" style="width:4em" title="low end of the colour range" disabled>–<input class="q-range-hi" type="number" step="any" style="width:4em" title="high end of the colour range" disabled></div>
      <div class="legend"><canvas class="q-legend" width="260" height="12"></canvas>
        <div class="legend-labels"><span class="q-lo">–</span><span class="q-dir"></span><span class="q-hi">–</span></div></div>
      <canvas class="q-hist" width="276" height="110" title="histogram of the metric over the elements: x the value, y the number of elements (square-root scale)"></canvas>
      <div class="q-summary hint"></div>
      <div class="row"><label title="draw only the elements worse than the value (the red line on the histogram)"><input type="checkbox" class="q-th-on"> show only worse than</label> <input class="q-th" title="the threshold" type="number" step="0.05" value="0.5" style="width:5em"></div>
      <div class="row"><label title="hide the elements beyond a plane (drag the orange plane in the view)"><input type="checkbox" class="q-cut-on"> cutting plane</label>
        <select class="q-cut-axis" title="the plane's normal axis"><option value="0">x</option><option value="1">y</option><option value="2">z</option></select>
        <label title="keep the other side"><input type="checkbox" class="q-cut-flip"> flip</label></div>
      <input class="q-cut" title="the plane's position" type="range" min="0" max="1000" value="500" style="width:100%">
      <div class="row"><label title="shrink every element towards its centre, to see them one by one">shrink <input class="q-shrink" type="range" min="0" max="0.8" step="0.05" value="0"></label> <span class="q-shrink-value">0%</span></div>
      <div class="q-stats hint"></div>
      <h4 class="q-worst-title">Worst elements</h4><ol class="q-worst"></ol>`;
    this.widget = new PlaneWidget(app.viewer, 0xff7b39);
    this.widget.onChange = (o) => { this.setCutFromOffset(o); this.applyFilter(); };
    const on = this.q<HTMLInputElement>(".q-on");
    on.onchange = () => { this.colouring = on.checked; void this.load(); };
    this.q<HTMLSelectElement>(".q-metric").onchange = (ev) => {
      this.metric = (ev.target as HTMLSelectElement).value;
      this.colouring = true; on.checked = true;
      void this.load();
    };
    this.q<HTMLInputElement>(".q-th-on").onchange = () => { if (!this.values) void this.load(); else this.applyFilter(); };
    this.q<HTMLInputElement>(".q-th").oninput = () => this.applyFilter();
    this.q<HTMLInputElement>(".q-cut-on").onchange = () => { this.widget.visible = this.cutOn; this.syncWidget(); this.applyFilter(); };
    this.q<HTMLSelectElement>(".q-cut-axis").onchange = () => { this.syncWidget(); this.applyFilter(); };
    this.q<HTMLInputElement>(".q-cut-flip").onchange = () => this.applyFilter();
    this.q<HTMLInputElement>(".q-cut").oninput = () => { this.syncWidget(); this.applyFilter(); };
    this.q<HTMLInputElement>(".q-shrink").oninput = (ev) => {
      const v = Number((ev.target as HTMLInputElement).value);
      this.q(".q-shrink-value").textContent = `${Math.round(v * 100)}%`;
      app.meshView.setShrink(v); this.stats(); app.viewer.requestRender();
    };
    const rangeSel = this.q<HTMLSelectElement>(".q-range");
    rangeSel.onchange = () => {
      const manual = rangeSel.value === "manual";
      this.q<HTMLInputElement>(".q-range-lo").disabled = !manual;
      this.q<HTMLInputElement>(".q-range-hi").disabled = !manual;
      if (manual && !this.q<HTMLInputElement>(".q-range-lo").value) {
        this.q<HTMLInputElement>(".q-range-lo").value = fmt(this.range[0]);
        this.q<HTMLInputElement>(".q-range-hi").value = fmt(this.range[1]);
      }
      this.recolour();
    };
    for (const c of [".q-range-lo", ".q-range-hi"]) this.q<HTMLInputElement>(c).onchange = () => this.recolour();
    input.grabbers.push(this.widget);
    drawLegend(this.q<HTMLCanvasElement>(".q-legend"));
    app.signals.on("mesh", () => { void this.onMesh(); });
    app.inspectHex = (h) => {
      const b = app.mesh?.hexBlock[h];
      app.status(`element ${h + 1} (block ${b})${this.values ? `: ${this.metric} = ${fmt(this.values[h])}` : ""}`);
    };
  }

  get cutOn(): boolean { return this.q<HTMLInputElement>(".q-cut-on").checked; }
  get higherIsBetter(): boolean { return HIGHER_IS_BETTER.has(this.metric); }

  /** Selects a metric and colours by it (materials panel: "modulus"). */
  async colourBy(metric: string): Promise<void> {
    await this.refreshMetrics();
    if (!this.metrics.includes(metric)) { this.app.status(`no metric ${metric} on this mesh`, "error"); return; }
    this.metric = metric;
    this.q<HTMLSelectElement>(".q-metric").value = metric;
    this.colouring = true;
    this.q<HTMLInputElement>(".q-on").checked = true;
    await this.load();
  }

  async refreshMetrics(): Promise<void> {
    if (!this.app.mesh) return;
    const s = await api.qualitySummary(this.app.mesh.draft, this.app.mesh.revision);
    if (s.metrics.join() === this.metrics.join()) return;
    this.metrics = s.metrics;
    const sel = this.q<HTMLSelectElement>(".q-metric");
    sel.innerHTML = s.metrics.map((m) => `<option>${m}</option>`).join("");
    if (!s.metrics.includes(this.metric)) this.metric = s.metrics.includes("scaled_jacobian") ? "scaled_jacobian" : s.metrics[0];
    sel.value = this.metric;
  }

  private async onMesh(): Promise<void> {
    try { await this.refreshMetrics(); } catch (e) {
      if (isStale(e)) return; // a newer mesh is drawn or on its way: its own load follows
      this.app.status(`quality: ${(e as Error).message}`, "error");
    }
    const b = this.app.meshView.bounds();
    this.bounds = b;
    this.syncWidget();
    await this.load();
  }
  private bounds: import("three").Box3 | null = null;

  get thresholdOn(): boolean { return this.q<HTMLInputElement>(".q-th-on").checked; }

  /** Fetches the metric's values for the drawn mesh, then colours, legend, histogram, filter. */
  async load(): Promise<void> {
    const m = this.app.mesh;
    if (!m) return;
    const ticket = ++this.loadTicket;
    this.values = null;
    this.valuesOf = null;
    this.worstList(); // never a list of another mesh, even for the time of a request
    try {
      // Of the mesh drawn (its revision), never of a structure edited since.
      const [q, s] = await Promise.all([api.quality(this.metric, m.draft, m.revision), api.qualitySummary(m.draft, m.revision)]);
      if (ticket !== this.loadTicket || this.app.mesh !== m) return;
      if (q.values.length !== m.numHexes) throw new Error(`${q.values.length} values for ${m.numHexes} hexes`);
      this.values = q.values;
      this.valuesOf = m;
      this.summary = s.quality;
    } catch (e) {
      if (!isStale(e)) this.app.status(`quality ${this.metric}: ${(e as Error).message}`, "error");
      return;
    }
    this.recolour();
    this.worstList();
    this.summaryLine(m.draft, m.revision);
    this.app.signals.emit("quality");
  }
  /** The mesh the values are of (the list and legend are of it). */
  valuesOf: import("../api").MeshBuffer | null = null;
  summary: QualitySummary | null = null;

  /** The metric's acceptable range (Verdict), when it has a finite one. */
  get acceptable(): [number, number] | null {
    const a = this.summary?.metrics[this.metric]?.acceptable;
    if (!a || !a.every((x) => Number.isFinite(x) && Math.abs(x) < 1e29)) return null;
    return [a[0], a[1]];
  }

  /** The colour range of the chosen mode; colours, legend, histogram, filter. */
  recolour(): void {
    if (!this.values) return;
    const mode = this.q<HTMLSelectElement>(".q-range").value;
    const auto = valueRange(this.values);
    let r: [number, number] = auto;
    if (mode === "acceptable") r = this.acceptable ?? auto;
    else if (mode === "manual") {
      const lo = Number(this.q<HTMLInputElement>(".q-range-lo").value), hi = Number(this.q<HTMLInputElement>(".q-range-hi").value);
      if (Number.isFinite(lo) && Number.isFinite(hi) && hi > lo) r = [lo, hi];
      else this.app.status("quality: the manual range needs low < high", "error");
    }
    this.range = r;
    const [lo, hi] = r;
    this.q(".q-lo").textContent = fmt(lo);
    this.q(".q-hi").textContent = fmt(hi);
    this.q(".q-dir").textContent = (this.higherIsBetter ? "← worse" : "worse →") +
      (mode === "acceptable" && this.acceptable ? " (acceptable range)" : mode === "acceptable" ? " (no acceptable range: min–max)" : "");
    this.app.meshView.setColors(this.colouring ? colorsFor(this.values, lo, hi) : null);
    this.applyFilter();
  }

  /** One line: which mesh (full or draft), its size, the metric's min / max, how many outside the acceptable range. */
  private summaryLine(draft: boolean, revision: number): void {
    const el = this.q(".q-summary");
    const s = this.summary, ms = s?.metrics[this.metric];
    const acc = this.acceptable;
    el.classList.toggle("draft", draft);
    el.textContent = !s ? "" : `${draft ? "DRAFT mesh (not optimized; the full build follows)" : "full mesh"} of ${this.app.stepName(revision)}: ` +
      `${s.num_hexes} elements` + (ms ? `; ${this.metric} ${fmt(ms.min)} – ${fmt(ms.max)}` : "") +
      (ms && acc ? `; ${ms.num_outside_acceptable} outside the acceptable ${fmt(acc[0])} – ${fmt(acc[1])}` : "") +
      (s.num_invalid ? `; ${s.num_invalid} invalid` : "");
  }

  private worse(v: number, th: number): boolean {
    if (!defined(v)) return true; // undefined values are shown as bad
    return this.higherIsBetter ? v < th : v > th;
  }

  private syncWidget(): void {
    if (!this.bounds || this.bounds.isEmpty()) return;
    const axis = Number(this.q<HTMLSelectElement>(".q-cut-axis").value);
    const lo = this.bounds.min.getComponent(axis), hi = this.bounds.max.getComponent(axis);
    const t = Number(this.q<HTMLInputElement>(".q-cut").value) / 1000;
    this.widget.set(axis, lo + t * (hi - lo), this.bounds);
  }

  private setCutFromOffset(o: number): void {
    if (!this.bounds) return;
    const axis = this.widget.axis;
    const lo = this.bounds.min.getComponent(axis), hi = this.bounds.max.getComponent(axis);
    this.q<HTMLInputElement>(".q-cut").value = String(Math.round(((o - lo) / (hi - lo || 1)) * 1000));
  }

  applyFilter(): void {
    const v = this.values;
    const th = Number(this.q<HTMLInputElement>(".q-th").value);
    const keep = this.thresholdOn && v ? (h: number) => this.worse(v[h], th) : null;
    const cut = this.cutOn ? { axis: this.widget.axis, offset: this.widget.offset, flip: this.q<HTMLInputElement>(".q-cut-flip").checked } : null;
    this.app.meshView.setFilter({ cut, keep });
    if (v) {
      const canvas = this.q<HTMLCanvasElement>(".q-hist");
      const h = drawHistogram(canvas, v, this.range[0], this.range[1], 24, this.thresholdOn ? th : null);
      canvas.dataset.bins = JSON.stringify(h);
    }
    this.stats();
    this.app.viewer.requestRender();
  }

  private stats(): void {
    const mv = this.app.meshView;
    this.q(".q-stats").textContent = mv.mesh ? `${mv.shownHexes} of ${mv.mesh.numHexes} elements shown, ${mv.faceHex.length} faces drawn` : "";
  }

  private worstList(): void {
    const v = this.values;
    const ol = this.q<HTMLOListElement>(".q-worst");
    ol.innerHTML = "";
    this.worst = [];
    if (!v) { this.q(".q-worst-title").textContent = "Worst elements (loading…)"; return; }
    const idx: number[] = [];
    // Keep the 10 worst (undefined first), partial selection.
    const score = (h: number) => (!defined(v[h]) ? -Infinity : this.higherIsBetter ? v[h] : -v[h]);
    for (let h = 0; h < v.length; h++) {
      const s = score(h);
      if (idx.length < 10 || s < score(idx[idx.length - 1])) {
        idx.push(h);
        idx.sort((a, b) => score(a) - score(b));
        if (idx.length > 10) idx.pop();
      }
    }
    this.worst = idx;
    // Material values have no "worse": list the lowest.
    this.q(".q-worst-title").textContent = ["modulus", "density", "hu"].includes(this.metric) ? `Lowest ${this.metric}` : "Worst elements";
    for (const h of idx) {
      const li = document.createElement("li");
      li.innerHTML = `<a href="#" data-hex="${h}" title="fly to it">element ${h + 1}</a> (block ${this.app.mesh?.hexBlock[h] ?? "?"}): ${fmt(v[h])}`;
      li.querySelector("a")!.addEventListener("click", (ev) => { ev.preventDefault(); void this.flyTo(h); });
      ol.appendChild(li);
    }
  }

  /**
   * Moves the cutting plane through a point (an element flown to), keeping
   * the side away from the camera, so that the element is on the cut face and
   * nothing in front of it is drawn.
   */
  cutThrough(c: import("three").Vector3): void {
    const axis = this.widget.axis;
    const cam = this.app.viewer.camera.position.getComponent(axis);
    const at = c.getComponent(axis);
    const flip = cam < at; // camera below: keep the upper side
    const eps = 1e-4 * (this.app.model?.size ?? 1);
    this.q<HTMLInputElement>(".q-cut-flip").checked = flip;
    this.widget.set(axis, flip ? at - eps : at + eps, this.bounds ?? undefined);
    this.setCutFromOffset(this.widget.offset);
    this.applyFilter();
  }

  async flyTo(h: number): Promise<void> {
    const mv = this.app.meshView;
    if (!mv.mesh) return;
    const c = mv.hexCentroid(h);
    mv.highlight([h]);
    if (this.cutOn) this.cutThrough(c);
    const size = this.app.model?.size ?? 10;
    await this.app.viewer.flyTo(c, size * 0.35);
    this.app.status(`element ${h + 1}: ${this.metric} = ${this.values ? fmt(this.values[h]) : "?"}`);
  }
}

export function fmt(v: number): string {
  if (!defined(v)) return "undefined";
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(3) : v.toPrecision(4);
}
