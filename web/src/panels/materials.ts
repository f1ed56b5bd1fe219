// CT materials of the part (docs/materials.md) through GET/PUT /api/materials,
// and "colour by modulus" once the mesh has them. Degrades to a note when the
// server has no such endpoint (404).
import { api } from "../api";
import type { App } from "../app";
import type { QualityPanel } from "./quality";

const LAWS = ["morgan2003_femoral_neck", "morgan2003_proximal_tibia", "morgan2003_vertebra", "morgan2003_greater_trochanter", "morgan2003_pooled"];

export class MaterialsPanel {
  private current: Record<string, any> | null = null;
  constructor(private app: App, private root: HTMLElement, private quality: QualityPanel) {
    root.innerHTML = `<div class="m-note hint">loading…</div>
      <div class="m-form" hidden>
        <div class="row"><label title="the CT image (NIfTI .nii/.nii.gz or a DICOM folder), a path under the server's root">CT image <input class="m-image" placeholder="ct.nii.gz" size="14"></label></div>
        <div class="row"><label title="calibration: density = α + β · HU (g/cm³)">α <input class="m-alpha" type="number" step="0.01" value="0" style="width:5em"></label>
          <label title="calibration: density = α + β · HU (g/cm³)">β <input class="m-beta" type="number" step="0.0001" value="0.0008" style="width:6em"></label></div>
        <div class="row"><label title="how each element samples the image (docs/materials.md)">method <select class="m-method"><option>gauss_hu</option><option>gauss_modulus</option><option>voxel_mean</option><option>voxel_median</option><option>voxel_max</option></select></label></div>
        <div class="row"><label title="modulus from density, E = a ρ^b (docs/materials.md)">power law <select class="m-law">${LAWS.map((l) => `<option>${l}</option>`).join("")}</select></label></div>
        <div class="row"><label title="how element moduli are grouped into materials">binning <select class="m-binning"><option>equal_width</option><option>equal_count</option></select></label>
          <label title="number of materials (bins)">bins <input class="m-bins" type="number" min="1" value="10" style="width:3.5em"></label>
          <label title="Poisson's ratio of every bin">ν <input class="m-nu" type="number" step="0.01" value="0.3" style="width:4em"></label></div>
        <div class="row"><button class="m-apply" title="sample the image for the part and assign the materials">Apply</button> <button class="m-clear" title="remove the CT materials from the part">No CT materials</button> <button class="m-colour" title="colour the elements by their modulus">Colour by modulus</button></div>
        <pre class="m-summary"></pre>
      </div>`;
    const q = <T extends HTMLElement>(s: string) => root.querySelector(s) as T;
    q<HTMLButtonElement>(".m-apply").onclick = () => void this.put(this.form());
    q<HTMLButtonElement>(".m-clear").onclick = () => void this.put(null);
    q<HTMLButtonElement>(".m-colour").onclick = () => void this.quality.colourBy("modulus");
    app.signals.on("project", () => void this.refresh());
  }

  private q<T extends HTMLElement>(s: string): T { return this.root.querySelector(s) as T; }

  async refresh(): Promise<void> {
    let r;
    try { r = await api.materials(); } catch (e) { this.q(".m-note").textContent = (e as Error).message; return; }
    if (r === null) { this.q(".m-note").textContent = "this server has no /api/materials yet: set CT materials with `femesh project materials`"; return; }
    this.q(".m-note").textContent = r.materials ? "CT materials set for this part" : "no CT materials: give the image and calibration";
    this.q(".m-form").hidden = false;
    this.current = r.materials;
    const m: Record<string, any> = r.materials ?? {};
    const set = (s: string, v: unknown) => { if (v !== undefined && v !== null) this.q<HTMLInputElement>(s).value = String(v); };
    set(".m-image", m.image); set(".m-alpha", m.calibration?.alpha); set(".m-beta", m.calibration?.beta);
    set(".m-method", m.method); set(".m-law", typeof m.power_law === "string" ? m.power_law : undefined);
    set(".m-binning", m.binning?.method); set(".m-bins", m.binning?.num_bins); set(".m-nu", m.poisson_ratio);
  }

  private form(): Record<string, unknown> {
    const v = (s: string) => this.q<HTMLInputElement>(s).value;
    return {
      ...(this.current ?? {}),
      image: v(".m-image"), method: v(".m-method"),
      calibration: { ...(this.current?.calibration ?? {}), alpha: Number(v(".m-alpha")), beta: Number(v(".m-beta")) },
      power_law: v(".m-law"),
      binning: { ...(this.current?.binning ?? {}), method: v(".m-binning"), num_bins: Number(v(".m-bins")) },
      poisson_ratio: Number(v(".m-nu")),
    };
  }

  private async put(m: Record<string, unknown> | null): Promise<void> {
    this.app.status("materials: sampling the CT image…", "busy");
    try {
      const r = await api.putMaterials(m);
      this.app.revision = r.revision;
      this.q(".m-summary").textContent = r.summary ? JSON.stringify(r.summary, null, 1).slice(0, 2000) : "";
      this.app.status(m ? "CT materials applied" : "CT materials removed");
      await this.refresh();
      await this.quality.refreshMetrics();
      if (m) await this.quality.colourBy("modulus");
    } catch (e) { this.app.status(`materials: ${(e as Error).message}`, "error"); }
  }
}
