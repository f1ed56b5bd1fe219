// A small read-only hook for the end-to-end tests and the benchmark
// (window.femesh): scene statistics, camera state, projections. The tests
// drive the page with real mouse and keyboard events only.
import * as THREE from "three";
import { api, type BuildReply } from "./api";
import type { App } from "./app";
import { lastExport } from "./panels/exportSave";
import type { QualityPanel } from "./panels/quality";
import type { SetsPanel } from "./panels/sets";

export function installTestHook(app: App, quality: QualityPanel, sets: SetsPanel): void {
  const v = app.viewer;
  (window as any).femesh = {
    stats: () => ({
      revision: app.revision, structureSeq: app.structureSeq, meshSeq: app.meshSeq,
      vertices: app.blocks?.vertices.length ?? 0, blocks: app.blocks?.blocks.length ?? 0, valid: app.blocks?.valid ?? false,
      mesh: app.mesh ? { revision: app.mesh.revision, draft: app.mesh.draft, hexes: app.mesh.numHexes, nodes: app.mesh.numNodes, quads: app.mesh.numQuads } : null,
      shownHexes: app.meshView.shownHexes, shownFaces: app.meshView.faceHex.length,
      frames: v.frames, lastFrameMs: v.lastFrameMs, lastMeshShown: app.lastMeshShown, meshLog: [...app.meshLog], timings: { ...app.meshView.timings }, reusedGeometry: app.meshView.reusedGeometry,
      hot: { ...app.blocksView.hot }, selectedBlocks: [...app.blocksView.selectedBlocks],
      quality: { metric: quality.metric, colouring: quality.colouring, range: quality.range, worst: quality.worst },
      tool: (document.querySelector(".tool.active") as HTMLElement | null)?.dataset.tool ?? null,
    }),
    /** True when no edit or build is running. */
    idle: () => app.busyEdits === 0 && app.builder.idle && !app.dragging,
    camera: () => v.cameraState(),
    project: (p: [number, number, number]) => { const r = v.canvas.getBoundingClientRect(); const s = v.project(p); return { x: s.x + r.left, y: s.y + r.top, z: s.z }; },
    canvasRect: () => { const r = v.canvas.getBoundingClientRect(); return { left: r.left, top: r.top, width: r.width, height: r.height }; },
    vertex: (id: number) => app.model?.pos.get(id) ?? null,
    edges: () => app.model?.edges.map((e) => [e.a, e.b]) ?? [],
    exteriorFaces: () => app.blocksView.exteriorFaces.map((f) => ({ block: f.block, side: f.side, vertices: f.vertices })),
    /** Displayed face i: its hex and its colour (RGB bytes). */
    face: (i: number) => ({ hex: app.meshView.faceHex[i], color: app.meshView.faceColor(i) }),
    facePositions: (i: number, n = 1) => app.meshView.facePositions(i, n),
    /** A hex whose centroid projects inside the canvas, facing the camera (for pixel checks). */
    hexCentroid: (h: number) => app.meshView.hexCentroid(h).toArray(),
    /** True when one of hex h's faces is drawn (not cut away, not filtered out). */
    hexDrawn: (h: number) => app.meshView.faceHex.includes(h),
    /** What has the keyboard focus: "view" (the canvas) or the element's tag.class. */
    focused: () => { const a = document.activeElement as HTMLElement | null; return a ? (a === v.canvas ? "view" : a.tagName.toLowerCase() + (a.className ? "." + a.className : "")) : null; },
    nextFrame: () => v.nextFrame(),
    /** The last export download: its name, bytes, and "current" (no rebuild) / "built" / "none". */
    lastExport: () => ({ ...lastExport }),
    /** The parts drawn greyed (not edited). */
    otherParts: () => app.others.children.map((o) => o.name),
    /** The boundary-condition and load glyphs drawn: cones, arrows, hatched faces; and the arrows' lengths. */
    glyphs: () => ({ ...sets.glyphs.counts, arrowLengths: sets.glyphs.arrowLengths() }),
    /** Benchmark: orbits the camera for `ms`, returns frames and the frame time split. */
    orbit: (ms: number) => new Promise((resolve) => {
      const t0 = performance.now(), f0 = v.frames;
      let cpu = 0;
      const target = v.controls.target.clone(), off = v.camera.position.clone().sub(target);
      const gl = v.renderer.getContext();
      v.setContinuous(true);
      const stop = v.onAfterFrame(() => {
        const t = performance.now() - t0;
        cpu += v.lastFrameMs;
        const a = (t / 1000) * Math.PI * 0.5;
        v.camera.position.copy(target).add(off.clone().applyAxisAngle(new THREE.Vector3(0, 0, 1), a));
        v.camera.lookAt(target);
        if (t >= ms) {
          stop(); v.setContinuous(false);
          const t1 = performance.now(); gl.finish(); const finish = performance.now() - t1;
          const frames = v.frames - f0;
          resolve({ frames, ms: t, fps: (frames * 1000) / t, renderCallMs: cpu / Math.max(1, frames), finishMs: finish });
        }
      });
    }),
    THREE,
    /**
     * Benchmark only (bench/web): one edit as the page makes it, timed phase by
     * phase: POST /api/edit, POST /api/build, GET /api/mesh (transfer), parse,
     * the geometry, the render call (JS + upload) and gl.finish (rasterisation),
     * until the frame after the new mesh is drawn.
     */
    benchEdit: async (edit: Record<string, unknown>, draft: boolean) => {
      app.liveBuild = false;
      v.measureFinish = true;
      const t: Record<string, number> = {};
      const t0 = performance.now();
      let s = t0;
      const lap = (k: string) => { const n = performance.now(); t[k] = n - s; s = n; };
      const c = await api.edit(edit); lap("edit");
      app.applyChange(c); lap("blocks");
      // As the page's builder does: the build and its buffer asked for side by side.
      const got = await api.built(draft);
      const b: BuildReply = got.build, mesh = got.mesh;
      t.build = got.buildMs; t.transfer = Math.max(0, got.meshMs - got.buildMs); t.parse = 0; s = performance.now();
      const reused = app.meshView.reusedGeometry;
      app.showMesh(mesh, app.structureSeq, b); lap("geometry");
      const frame = v.frames;
      await v.nextFrame();
      t.total = performance.now() - t0;
      t.render = v.lastFrameMs; t.finish = v.lastFinishMs; t.frameWait = performance.now() - s;
      v.measureFinish = false;
      return { t, hexes: mesh.numHexes, quads: mesh.numQuads, bytes: mesh.bytes, serverSeconds: b.seconds, cached: b.cached, drawnIn: v.frames - frame, reusedGeometry: app.meshView.reusedGeometry > reused };
    },
  };
}
