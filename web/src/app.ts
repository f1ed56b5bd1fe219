// The page's controller: holds what the server last said (structure, mesh),
// sends every edit to POST /api/edit and redraws from the reply's `blocks`.
import * as THREE from "three";
import { api, ApiError, session, type Blocks, type Change, type MeshBuffer, type BuildReply } from "./api";
import { BlockModel } from "./blockModel";
import { BlocksView } from "./blocksView";
import { MeshView } from "./meshView";
import { SurfaceView } from "./surfaceView";
import type { Viewer } from "./viewer";

type Listener = () => void;

/** Minimal event hub: named signals without payloads (listeners read the app). */
export class Signals {
  private map = new Map<string, Listener[]>();
  on(name: string, f: Listener): void { this.map.set(name, [...(this.map.get(name) ?? []), f]); }
  emit(name: string): void { for (const f of this.map.get(name) ?? []) f(); }
}

export class App {
  readonly signals = new Signals();
  readonly blocksView: BlocksView;
  readonly meshView: MeshView;
  readonly surfaceView: SurfaceView;
  blocks: Blocks | null = null;
  model: BlockModel | null = null;
  change: Change | null = null;
  revision = 0;
  /** Counts structure changes (edit, undo, redo, load); builds compare against it. */
  structureSeq = 0;
  mesh: MeshBuffer | null = null;
  meshSeq = -1;
  lastBuild: BuildReply | null = null;
  liveBuild = true;
  busyEdits = 0;
  /** Set while a drag gesture runs: builds are drafts until it ends. */
  dragging = false;
  lastMeshShown = { revision: -1, draft: false, hexes: 0, at: 0, frame: 0 };
  /** The last meshes drawn (test hook): draft or full, and whether a drag was running. */
  meshLog: { revision: number; draft: boolean; hexes: number; at: number; frame: number; dragging: boolean }[] = [];
  /** Shows one element's number and value (set by the quality panel). */
  inspectHex: (h: number) => void = () => {};

  constructor(readonly viewer: Viewer) {
    this.surfaceView = new SurfaceView(viewer.scene);
    this.meshView = new MeshView(viewer.scene);
    this.blocksView = new BlocksView(viewer.scene);
  }

  status(msg: string, kind: "info" | "error" | "busy" = "info"): void {
    const el = document.getElementById("status");
    if (el) { el.textContent = msg; el.dataset.kind = kind; }
    if (kind === "error") console.warn(msg);
  }

  /** The project's parts (the selector lists them; the others are drawn greyed). */
  parts: string[] = [];
  readonly others = new THREE.Group();
  private otherMaterial = new THREE.MeshLambertMaterial({ color: 0x8a8f98, transparent: true, opacity: 0.25, depthWrite: false, side: THREE.DoubleSide });

  async load(): Promise<void> {
    const p = await api.project();
    const b = await api.blocks();
    this.parts = b.parts;
    const d: Blocks = { ...b.blocks, valid: b.valid, diagnostics: b.diagnostics };
    this.applyBlocks(d, b.revision);
    this.mesh = null;
    const h = await api.history().catch(() => null);
    if (h) this.noteStep(h.revision, h.cursor);
    this.signals.emit("history");
    const surface = await api.surface().catch(() => null);
    if (surface) this.surfaceView.set(surface);
    const box = surface ? this.surfaceView.bounds() : new THREE.Box3();
    for (const v of d.vertices) box.expandByPoint(new THREE.Vector3(...v.position));
    this.viewer.bounds.copy(box);
    this.viewer.fit(box);
    document.title = `femesh — ${p.file}${session.part ? ` — ${session.part}` : ""}`;
    const f = document.getElementById("project-file");
    if (f) f.textContent = p.file;
    void this.drawOtherParts();
    this.signals.emit("project");
    // A quick draft first, then the full build (as after a drag).
    this.builder.fullAfterDraft = true;
    this.builder.request(true);
  }

  /** Edits another part: its structure, surface and mesh; the others greyed. */
  async switchPart(name: string): Promise<void> {
    session.part = name === this.parts[0] ? "" : name;
    await this.load();
    this.status(`editing part ${name}`);
  }

  /** The surfaces of the parts not edited, grey and translucent. */
  private async drawOtherParts(): Promise<void> {
    if (!this.others.parent) this.viewer.scene.add(this.others);
    for (const o of [...this.others.children]) { this.others.remove(o); (o as THREE.Mesh).geometry.dispose(); }
    const current = session.part || this.parts[0];
    for (const name of this.parts) {
      if (name === current) continue;
      const s = await api.surface(name).catch(() => null);
      if (!s) continue;
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(s.points, 3));
      g.setIndex(new THREE.BufferAttribute(s.triangles, 1));
      g.computeVertexNormals();
      const m = new THREE.Mesh(g, this.otherMaterial);
      m.name = `part ${name}`;
      m.renderOrder = 1;
      this.others.add(m);
    }
    this.viewer.requestRender();
  }

  applyBlocks(b: Blocks, revision: number): void {
    this.blocks = b;
    this.model = new BlockModel(b);
    this.revision = revision;
    this.blocksView.update(this.model);
    this.structureSeq++;
    this.signals.emit("blocks");
    this.viewer.requestRender();
  }

  /** [server revision, history step] pairs seen, so that what the page shows is numbered as the History list is. */
  private stepAt: [number, number][] = [];
  noteStep(revision: number, cursor: number): void {
    this.stepAt.push([revision, cursor]);
    if (this.stepAt.length > 1000) this.stepAt.shift();
  }
  /** The history step of a server revision (a model change keeps the step), as words: "history step 3". */
  stepName(revision: number): string {
    let best: [number, number] | null = null;
    for (const e of this.stepAt) if (e[0] <= revision && (!best || e[0] >= best[0])) best = e;
    return best ? `history step ${best[1]}` : `revision ${revision}`;
  }

  applyChange(c: Change): void {
    this.change = c;
    this.noteStep(c.revision, c.cursor);
    this.applyBlocks(c.blocks, c.revision);
    const bad = c.diagnostics.filter((d) => d.severity === "error");
    const diag = document.getElementById("diagnostics");
    if (diag) diag.textContent = c.diagnostics.map((d) => `${d.severity}: ${d.item}: ${d.message}`).join("\n");
    if (bad.length) this.status(`structure not valid: ${bad[0].item}: ${bad[0].message}`, "error");
    this.signals.emit("history");
  }

  /** Sends one edit; the reply's blocks are drawn; a build follows when live rebuild is on. */
  async edit(edit: Record<string, unknown>, gesture?: string): Promise<Change | null> {
    this.busyEdits++;
    try {
      const c = await api.edit(edit, gesture);
      this.applyChange(c);
      this.recordBlocks(c);
      if (!this.dragging) this.status(`${String(edit.type).replace(/_/g, " ")}: done (history step ${c.cursor})`);
      if (this.liveBuild && c.valid) this.builder.request(this.dragging);
      return c;
    } catch (e) {
      this.status(`${edit.type}: ${(e as Error).message}`, "error");
      return null;
    } finally { this.busyEdits--; }
  }

  /**
   * The page's undo timeline: block steps (the server's history) and model
   * changes (sets, BCs, loads, materials: PUT /api/model, which the server
   * does not keep a history of) in the order they were made in this tab.
   * Ctrl+Z undoes the latest of either; a model step is undone by sending
   * the model as it was before it. Entries before this tab was opened are
   * the server's block steps only.
   */
  timeline: ({ kind: "blocks" } | { kind: "model"; label: string; before: unknown; after: unknown })[] = [];
  tcursor = 0;

  recordBlocks(c: Change): void {
    if (c.merged) return;
    this.timeline.splice(this.tcursor);
    this.timeline.push({ kind: "blocks" });
    this.tcursor = this.timeline.length;
  }

  recordModel(label: string, before: unknown, after: unknown): void {
    this.timeline.splice(this.tcursor);
    this.timeline.push({ kind: "model", label, before, after });
    this.tcursor = this.timeline.length;
    this.signals.emit("timeline");
  }

  /** Model steps of the timeline, with whether each is applied (for the history list). */
  get modelSteps(): { label: string; applied: boolean }[] {
    return this.timeline.flatMap((e, i) => (e.kind === "model" ? [{ label: e.label, applied: i < this.tcursor }] : []));
  }

  private async modelStep(model: unknown, name: string, label: string): Promise<void> {
    this.busyEdits++;
    try {
      const c = await api.putModel(model);
      this.revision = c.revision;
      this.status(`${name}: ${label}`);
      this.signals.emit("project");
      this.signals.emit("timeline");
    } catch (e) {
      this.status(`${name} ${label}: ${(e as Error).message}`, "error");
      throw e;
    } finally { this.busyEdits--; }
  }

  async undo(): Promise<void> {
    const e = this.tcursor > 0 ? this.timeline[this.tcursor - 1] : null;
    if (e?.kind === "model") {
      try { await this.modelStep(e.before, "undo", e.label); this.tcursor--; this.signals.emit("timeline"); } catch { /* said */ }
      return;
    }
    if (await this.step(() => api.undo(), "undo") && this.tcursor > 0) this.tcursor--;
  }
  async redo(): Promise<void> {
    const e = this.tcursor < this.timeline.length ? this.timeline[this.tcursor] : null;
    if (e?.kind === "model") {
      try { await this.modelStep(e.after, "redo", e.label); this.tcursor++; this.signals.emit("timeline"); } catch { /* said */ }
      return;
    }
    if (await this.step(() => api.redo(), "redo") && this.tcursor < this.timeline.length) this.tcursor++;
  }
  private async step(f: () => Promise<Change>, name: string): Promise<boolean> {
    if (this.change && ((name === "undo" && !this.change.can_undo) || (name === "redo" && !this.change.can_redo))) {
      this.status(`nothing to ${name}`); return false;
    }
    this.busyEdits++;
    try {
      const c = await f();
      this.applyChange(c);
      this.status(`${name}: now at history step ${c.cursor}`);
      if (this.liveBuild && c.valid) this.builder.request(false);
      return true;
    } catch (e) {
      this.status(`${name}: ${(e as Error).message}`, (e instanceof ApiError && e.status === 400) ? "info" : "error");
      return false;
    } finally { this.busyEdits--; }
  }

  showMesh(mesh: MeshBuffer, seq: number, build: BuildReply | null): void {
    this.mesh = mesh;
    this.meshSeq = seq;
    if (build) this.lastBuild = build;
    this.meshView.setMesh(mesh);
    this.signals.emit("mesh");
    this.viewer.requestRender();
    const shown = { revision: mesh.revision, draft: mesh.draft, hexes: mesh.numHexes, at: performance.now(), frame: this.viewer.frames };
    this.lastMeshShown = shown;
    this.meshLog.push({ ...shown, dragging: this.dragging });
    if (this.meshLog.length > 50) this.meshLog.shift();
  }

  /** True when the drawn mesh is of the current structure. */
  get meshCurrent(): boolean { return this.mesh !== null && this.meshSeq === this.structureSeq; }

  readonly builder = new BuildController(this);

  /**
   * Another tab (or the CLI through a reload) changed the project: every 2 s
   * the server's revision is compared with ours (GET /api/history, cheap); a
   * different one, while nothing of ours is in flight, reloads the structure,
   * the model and the mesh, and says so.
   */
  watchOtherTabs(periodMs = 2000): void {
    const tick = async () => {
      if (this.busyEdits > 0 || this.dragging || document.hidden) return;
      let h;
      try { h = await api.history(); } catch { return; }
      if (h.revision === this.revision || this.busyEdits > 0 || this.dragging) return;
      const p = await api.blocks();
      if (this.busyEdits > 0 || this.dragging) return;
      this.applyBlocks(p.blocks, p.revision);
      this.noteStep(p.revision, h.cursor);
      this.signals.emit("history");
      this.signals.emit("project");
      if (this.liveBuild && p.blocks.valid) this.builder.request(false);
      const el = document.getElementById("stale");
      if (el) {
        el.textContent = `updated: the project was changed elsewhere (another tab?); now at history step ${h.cursor}`;
        el.hidden = false;
        window.clearTimeout(this.staleTimer);
        this.staleTimer = window.setTimeout(() => { el.hidden = true; }, 6000);
      }
      this.status(`the project was changed elsewhere: reloaded (history step ${h.cursor})`);
    };
    window.setInterval(() => void tick(), periodMs);
  }
  private staleTimer = 0;
}

/** Runs builds one at a time: the newest structure wins; drafts while dragging, full otherwise. */
export class BuildController {
  inFlight = false;
  private want: { seq: number; draft: boolean } | null = null;
  private t0 = 0;
  phase = "";
  private timer = 0;
  private statusEndpoint = true;

  constructor(private app: App) {}

  request(draft: boolean): void {
    const w = this.want;
    // A full request is never downgraded to a draft.
    this.want = { seq: this.app.structureSeq, draft: draft && (!w || w.draft) };
    if (!this.inFlight) void this.run();
  }

  get idle(): boolean { return !this.inFlight && this.want === null; }

  private async run(): Promise<void> {
    this.inFlight = true;
    this.t0 = performance.now();
    this.progress(true);
    try {
      while (this.want) {
        const w = this.want;
        this.want = null;
        if (!this.app.blocks?.valid) { this.app.status("not built: the block structure is not valid", "error"); break; }
        this.phase = w.draft ? "draft build" : "build";
        this.app.signals.emit("build");
        const { build: b, mesh } = await api.built(w.draft);
        this.app.showMesh(mesh, w.seq, b);
        this.app.status(`${w.draft ? "draft" : "full"} mesh: ${mesh.numHexes} hexes, ${mesh.numNodes} nodes` +
          `${b.cached ? " (cached)" : ""}, build ${b.seconds.toFixed(2)} s, ${(mesh.bytes / 1e6).toFixed(1)} MB`);
        // A drag that ended while a draft was building: the full build follows.
        if (!this.want && w.draft && !this.app.dragging && this.app.structureSeq === w.seq && this.fullAfterDraft) {
          this.fullAfterDraft = false;
          this.want = { seq: w.seq, draft: false };
        }
      }
    } catch (e) {
      this.app.status(`build: ${(e as Error).message}`, "error");
    } finally {
      this.inFlight = false;
      this.progress(false);
      this.app.signals.emit("build");
    }
  }
  fullAfterDraft = false;

  private progress(on: boolean): void {
    const el = document.getElementById("progress");
    if (!el) return;
    el.hidden = !on;
    window.clearInterval(this.timer);
    if (!on) return;
    // The time shown is the server's own (GET /api/build/status: the running
    // build's phase and elapsed seconds), not the page's wait, which includes
    // queued requests and transfers.
    const tick = async () => {
      let text = this.phase;
      if (this.statusEndpoint && performance.now() - this.t0 > 300) {
        try {
          const st = await api.buildStatus();
          if (st === null) this.statusEndpoint = false;
          else if (st.running && st.phase) text = `${st.draft ? "draft" : "full"} build: ${st.phase}${st.elapsed !== undefined ? ` ${st.elapsed.toFixed(1)} s on the server` : ""}`;
          else text = `${this.phase}: transferring the mesh`;
        } catch { this.statusEndpoint = false; }
      }
      el.querySelector(".label")!.textContent = text;
    };
    void tick();
    this.timer = window.setInterval(tick, 300);
  }
}
