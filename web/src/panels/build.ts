// Build controls: full build, draft build, live rebuild after each edit, and
// the last build's figures.
import type { App } from "../app";

export class BuildPanel {
  constructor(private app: App, root: HTMLElement) {
    root.innerHTML = `<div class="row"><button class="b-full" title="build the full mesh (B)">Build</button> <button class="b-draft" title="a quick draft mesh: no optimization">Draft</button>
      <label title="rebuild the mesh after every edit (a draft while dragging)"><input type="checkbox" class="b-live" checked> live rebuild</label>
      <label title="show or hide the mesh"><input type="checkbox" class="b-mesh" checked> show mesh</label></div>
      <div class="b-info hint"></div>`;
    const q = <T extends HTMLElement>(s: string) => root.querySelector(s) as T;
    q<HTMLButtonElement>(".b-full").onclick = () => this.build(false);
    q<HTMLButtonElement>(".b-draft").onclick = () => this.build(true);
    q<HTMLInputElement>(".b-live").onchange = (ev) => { app.liveBuild = (ev.target as HTMLInputElement).checked; };
    q<HTMLInputElement>(".b-mesh").onchange = (ev) => { app.meshView.visible = (ev.target as HTMLInputElement).checked; app.viewer.requestRender(); };
    app.signals.on("mesh", () => {
      const b = app.lastBuild, m = app.mesh;
      if (!m) return;
      const phases = b ? Object.entries(b.phases).sort((x, y) => y[1] - x[1]).slice(0, 3).map(([k, v]) => `${k} ${v.toFixed(2)} s`).join(", ") : "";
      q(".b-info").textContent = `${m.draft ? "draft" : "full"} mesh of ${app.stepName(m.revision)}: ${m.numHexes} hexes, ${m.numNodes} nodes` +
        (b ? `; ${b.cached ? "cached" : `built in ${b.seconds.toFixed(2)} s (${phases})`}; min scaled Jacobian ${b.quality.metrics.scaled_jacobian?.min.toFixed(3)}` : "");
    });
  }

  build(draft: boolean): void {
    this.app.status(draft ? "draft build…" : "build…", "busy");
    this.app.builder.request(draft);
  }
}
