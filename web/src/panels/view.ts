// View settings: fit, axis views, surface and block-face opacity, what is shown.
import type { App } from "../app";

export class ViewPanel {
  constructor(app: App, root: HTMLElement) {
    root.innerHTML = `<div class="row"><button class="v-fit" title="fit the surface and blocks in the view (F)">Fit</button>
      ${["+x", "-x", "+y", "-y", "+z", "-z"].map((a) => `<button class="v-axis" data-axis="${a}" title="look from ${a} towards the centre">${a}</button>`).join("")}</div>
      <div class="row"><label title="O: orthographic projection (axis views map a screen box to a box in space)"><input type="checkbox" class="v-ortho"> orthographic</label></div>
      <div class="row"><label title="opacity of the bone surface">surface <input class="v-surface" type="range" min="0" max="1" step="0.05" value="0.35"></label></div>
      <div class="row"><label title="opacity of the blocks' faces">block faces <input class="v-faces" type="range" min="0" max="0.8" step="0.02" value="0.12"></label></div>
      <div class="row"><label title="show or hide the block structure"><input type="checkbox" class="v-blocks" checked> blocks</label>
        <label title="show or hide the seed points (element divisions) on the edges"><input type="checkbox" class="v-seeds" checked> seed points</label></div>`;
    const q = <T extends HTMLElement>(s: string) => root.querySelector(s) as T;
    q<HTMLButtonElement>(".v-fit").onclick = () => app.viewer.fit();
    root.querySelectorAll<HTMLButtonElement>(".v-axis").forEach((b) => { b.onclick = () => app.viewer.viewAlong(b.dataset.axis!); });
    const ortho = q<HTMLInputElement>(".v-ortho");
    ortho.onchange = () => app.viewer.setOrtho(ortho.checked);
    app.signals.on("toggle-ortho", () => { ortho.checked = !ortho.checked; app.viewer.setOrtho(ortho.checked); });
    q<HTMLInputElement>(".v-surface").oninput = (ev) => { app.surfaceView.setOpacity(Number((ev.target as HTMLInputElement).value)); app.viewer.requestRender(); };
    q<HTMLInputElement>(".v-faces").oninput = (ev) => { app.blocksView.setFaceOpacity(Number((ev.target as HTMLInputElement).value)); app.viewer.requestRender(); };
    q<HTMLInputElement>(".v-blocks").onchange = (ev) => { app.blocksView.visible = (ev.target as HTMLInputElement).checked; app.viewer.requestRender(); };
    q<HTMLInputElement>(".v-seeds").onchange = (ev) => { app.blocksView.setSeedsVisible((ev.target as HTMLInputElement).checked); app.viewer.requestRender(); };
    app.signals.on("blocks", () => app.blocksView.setSeedsVisible(q<HTMLInputElement>(".v-seeds").checked));
  }
}
