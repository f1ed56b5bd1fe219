// The page's controller: holds what the server last said (structure, mesh),
// sends every edit to POST /api/edit and redraws from the reply's `blocks`.
import * as THREE from "three";
import { api, ApiError, type Blocks, type Change, type MeshBuffer, type BuildReply } from "./api";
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

  async load(): Promise<void> {
    const p = await api.project();
    const d = p.description;
    this.applyBlocks(d as Blocks, p.revision);
    this.signals.emit("history");
    const surface = await api.surface().catch(() => null);
    if (surface) this.surfaceView.set(surface);
    const box = surface ? this.surfaceView.bounds() : new THREE.Box3();
    for (const v of (d as Blocks).vertices) box.expandByPoint(new THREE.Vector3(...v.position));
    this.viewer.bounds.copy(box);
    this.viewer.fit(box);
    document.title = `femesh — ${p.file}`;
    const f = document.getElementById("project-file");
    if (f) f.textContent = p.file;
    this.signals.emit("project");
    // A quick draft first, then the full build (as after a drag).
    this.builder.fullAfterDraft = true;
    this.builder.request(true);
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

  applyChange(c: Change): void {
    this.change = c;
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
      if (!this.dragging) this.status(`${edit.type}: done (revision ${c.revision})`);
      if (this.liveBuild && c.valid) this.builder.request(this.dragging);
      return c;
    } catch (e) {
      this.status(`${edit.type}: ${(e as Error).message}`, "error");
      return null;
    } finally { this.busyEdits--; }
  }

  async undo(): Promise<void> { await this.step(() => api.undo(), "undo"); }
  async redo(): Promise<void> { await this.step(() => api.redo(), "redo"); }
  private async step(f: () => Promise<Change>, name: string): Promise<void> {
    if (this.change && ((name === "undo" && !this.change.can_undo) || (name === "redo" && !this.change.can_redo))) {
      this.status(`nothing to ${name}`); return;
    }
    this.busyEdits++;
    try {
      const c = await f();
      this.applyChange(c);
      this.status(`${name}: revision ${c.revision}`);
      if (this.liveBuild && c.valid) this.builder.request(false);
    } catch (e) {
      this.status(`${name}: ${(e as Error).message}`, (e instanceof ApiError && e.status === 400) ? "info" : "error");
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
        const b = await api.build(w.draft);
        const mesh = await api.mesh(w.draft);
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
    const tick = async () => {
      const s = ((performance.now() - this.t0) / 1000).toFixed(1);
      let phase = this.phase;
      if (this.statusEndpoint && performance.now() - this.t0 > 400) {
        try {
          const st = await api.buildStatus();
          if (st === null) this.statusEndpoint = false;
          else if (st.running && st.phase) phase = `${st.draft ? "draft" : "full"} build: ${st.phase}`;
        } catch { this.statusEndpoint = false; }
      }
      el.querySelector(".label")!.textContent = `${phase} ${s} s`;
    };
    void tick();
    this.timer = window.setInterval(tick, 300);
  }
}
