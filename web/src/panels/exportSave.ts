// Export downloads (.inp .feb .msh .vtu through GET /api/export) and saving a
// copy of the project (POST /api/save) or an export under the root (POST /api/export).
import { api } from "../api";
import type { App } from "../app";

export class ExportPanel {
  constructor(app: App, root: HTMLElement) {
    const fmts = [["inp", "CalculiX / Abaqus"], ["feb", "FEBio"], ["msh", "Gmsh"], ["vtu", "VTK (ParaView)"]];
    root.innerHTML = `<div class="row">${fmts.map(([f, t]) => `<a class="button" href="/api/export?format=${f}" download title="download the complete model: ${t}">.${f}</a>`).join(" ")}</div>
      <div class="row"><input class="x-path" title="path of the copy under the server's root" placeholder="bone_copy.femesh.json" size="18"> <button class="x-save" title="write a copy of the project there">Save copy</button></div>
      <div class="row"><input class="x-out" title="path of the export under the server's root; the extension chooses the format" placeholder="bone.inp" size="18"> <button class="x-export" title="write the complete model there">Export to file</button></div>
      <div class="hint">the project itself is saved after every edit; paths are relative to the server's root (folders must exist)</div>`;
    const q = <T extends HTMLElement>(s: string) => root.querySelector(s) as T;
    for (const a of root.querySelectorAll<HTMLAnchorElement>("a.button")) {
      a.addEventListener("click", () => app.status(`export ${a.textContent}: ${app.meshCurrent && !app.mesh?.draft ? "writing the deck of the current mesh" : "building the full model first"}; the download starts when it is ready`, "busy"));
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
      try { const r = await api.exportTo(path); app.status(`exported ${r.exported}`); } catch (e) { app.status(`export: ${(e as Error).message}`, "error"); }
    };
  }
}
