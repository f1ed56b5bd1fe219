// Export downloads (.inp .feb .msh .vtu through GET /api/export) and saving a
// copy of the project (POST /api/save) or an export under the root (POST /api/export).
import { api } from "../api";
import type { App } from "../app";

/** The last download (the test hook reads it): file name, size, and whether the server rebuilt the mesh for it. */
export const lastExport: { name?: string; bytes?: number; build?: string | null; buildSeconds?: number; seconds?: number } = {};

/**
 * Fetches an export and hands it to the browser as a download, saying on the
 * status line what it does: while the server builds the full model (the mesh
 * is not current) its phase and its own elapsed time (GET /api/build/status),
 * then the bytes received, and at the end whether the deck came from the
 * current mesh (no rebuild) or from a build made now.
 */
async function download(app: App, a: HTMLAnchorElement): Promise<void> {
  const what = `export ${a.textContent}`;
  const t0 = performance.now();
  const current = app.meshCurrent && !app.mesh?.draft;
  app.status(`${what}: ${current ? "writing the deck of the current mesh" : "building the full model first"}…`, "busy");
  let waiting = true;
  const poll = window.setInterval(async () => {
    const st = await api.buildStatus().catch(() => null);
    if (waiting && st?.running) app.status(`${what}: building the full model: ${st.phase ?? "…"} ${(st.elapsed ?? 0).toFixed(1)} s on the server`, "busy");
  }, 250);
  try {
    const r = await fetch(a.href);
    waiting = false;
    window.clearInterval(poll);
    if (!r.ok) {
      let msg = `${r.status} ${r.statusText}`;
      try { msg = (await r.json()).error ?? msg; } catch { /* not JSON */ }
      throw new Error(msg);
    }
    const total = Number(r.headers.get("Content-Length") ?? 0);
    const chunks: Uint8Array[] = [];
    let got = 0;
    const reader = r.body!.getReader();
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      chunks.push(value);
      got += value.length;
      app.status(`${what}: receiving ${(got / 1e6).toFixed(1)}${total ? ` of ${(total / 1e6).toFixed(1)}` : ""} MB`, "busy");
    }
    const name = /filename="([^"]+)"/.exec(r.headers.get("Content-Disposition") ?? "")?.[1] ?? `model${a.textContent}`;
    const url = URL.createObjectURL(new Blob(chunks as BlobPart[], { type: r.headers.get("Content-Type") ?? "application/octet-stream" }));
    const link = document.createElement("a");
    link.href = url; link.download = name; link.hidden = true;
    document.body.appendChild(link); link.click(); link.remove();
    window.setTimeout(() => URL.revokeObjectURL(url), 60000);
    const how = r.headers.get("X-Femesh-Export-Build");
    const secs = Number(r.headers.get("X-Femesh-Build-Seconds") ?? 0);
    const from = how === "current" ? "from the current mesh (no rebuild)" : how === "built" ? `the full model built now (${secs.toFixed(2)} s on the server)` : "no mesh needed";
    app.status(`${what}: ${name}, ${(got / 1e6).toFixed(2)} MB, ${from}, ${((performance.now() - t0) / 1000).toFixed(2)} s`);
    Object.assign(lastExport, { name, bytes: got, build: how, buildSeconds: secs, seconds: (performance.now() - t0) / 1000 });
  } catch (e) {
    window.clearInterval(poll);
    app.status(`${what}: ${(e as Error).message}`, "error");
  }
}

export class ExportPanel {
  constructor(app: App, root: HTMLElement) {
    const fmts = [["inp", "CalculiX / Abaqus"], ["feb", "FEBio"], ["msh", "Gmsh"], ["vtu", "VTK (ParaView)"]];
    root.innerHTML = `<div class="row">${fmts.map(([f, t]) => `<a class="button" href="/api/export?format=${f}" download title="download the complete model: ${t}">.${f}</a>`).join(" ")}</div>
      <div class="row"><input class="x-path" title="path of the copy under the server's root" placeholder="bone_copy.femesh.json" size="18"> <button class="x-save" title="write a copy of the project there">Save copy</button></div>
      <div class="row"><input class="x-out" title="path of the export under the server's root; the extension chooses the format" placeholder="bone.inp" size="18"> <button class="x-export" title="write the complete model there">Export to file</button></div>
      <div class="hint">the project itself is saved after every edit; paths are relative to the server's root (folders must exist)</div>`;
    const q = <T extends HTMLElement>(s: string) => root.querySelector(s) as T;
    for (const a of root.querySelectorAll<HTMLAnchorElement>("a.button")) {
      a.addEventListener("click", (ev) => { ev.preventDefault(); void download(app, a); });
    }
    q<HTMLButtonElement>(".x-save").onclick = async () => {
      const path = q<HTMLInputElement>(".x-path").value.trim();
      if (!path) { app.status("save: give a path NAME.femesh.json under the root", "error"); return; }
      try { const r = await api.save(path); app.status(`saved ${r.saved}`); } catch (e) { app.status(`save: ${(e as Error).message}`, "error"); }
    };
    q<HTMLButtonElement>(".x-export").onclick = async () => {
      const path = q<HTMLInputElement>(".x-out").value.trim();
      if (!path) { app.status("export: give a path (.inp .feb .msh .vtu) under the root", "error"); return; }
      app.status(`exporting ${path}…`, "busy");
      try {
        const r = await api.exportTo(path);
        app.status(`exported ${r.exported}${r.build === "current" ? " from the current mesh (no rebuild)" : r.build === "built" ? `, the full model built now (${r.build_seconds.toFixed(2)} s on the server)` : ""}`);
      } catch (e) { app.status(`export: ${(e as Error).message}`, "error"); }
    };
  }
}
