// The help panel (H, or the Help button): the tools, the mouse, the keys and
// a first project step by step. Built from the tools' own list, so it names
// every tool with its key.
import type { App } from "../app";
import type { Input } from "../input";

export class HelpPanel {
  constructor(app: App, root: HTMLElement, input: Input, button: HTMLButtonElement) {
    const tools = input.tools.map((t) => `<tr><td><kbd>${t.key.toUpperCase()}</kbd></td><td><b>${t.label}</b></td><td>${t.hint.replace(/^[^:]*: /, "")}</td></tr>`).join("");
    root.innerHTML = `<div class="help-head"><b>femesh editor: help</b> <button class="help-close" title="close (Escape or H)">×</button></div>
      <div class="help-body">
      <h4>A first project</h4>
      <ol>
        <li>The bone is drawn translucent, the building block around it in yellow (vertices) and blue (edges); the mesh is built at once.</li>
        <li><b>Move</b> (V): drag a vertex sphere to fit the block to the bone; the mesh rebuilds when you let go (a <i>draft</i> while dragging).</li>
        <li><b>Split</b> (S) an edge, or <b>Extrude</b> (E) a face, to follow the shape with more blocks; <b>O-grid</b> (K) wraps blocks in a layer for round sections.</li>
        <li><b>Density</b> (G): click an edge chain and set its divisions or element size.</li>
        <li>Check the <b>Quality</b> panel: the worst elements (click one to fly to it), the histogram, colour by a metric.</li>
        <li><b>Nodes</b> (N): drag a rubber band or click a block face to make a node set; add a boundary condition and a load on it, and a material. Element sets, sections and steps have their forms under the <b>model tree</b>, where ✎ edits any item (as JSON; a rename follows its references) and × deletes it.</li>
        <li><b>Export</b>: download the .inp deck and run <code>ccx</code>. The project is saved after every edit.</li>
      </ol>
      <h4>Tools</h4><table>${tools}</table>
      <h4>Mouse</h4>
      <table><tr><td>left drag on empty space</td><td>orbit</td></tr>
        <tr><td>right drag, Ctrl + left drag</td><td>pan</td></tr>
        <tr><td>wheel</td><td>zoom</td></tr>
        <tr><td>click / drag on a vertex, edge, face</td><td>the active tool</td></tr>
        <tr><td>Shift + drag a face (Move)</td><td>move the face</td></tr></table>
      <h4>Keys</h4>
      <table><tr><td><kbd>Ctrl+Z</kbd> <kbd>Ctrl+Shift+Z</kbd> <kbd>Ctrl+Y</kbd></td><td>undo, redo, redo</td></tr>
        <tr><td><kbd>F</kbd></td><td>fit the view</td></tr><tr><td><kbd>O</kbd></td><td>orthographic / perspective</td></tr>
        <tr><td><kbd>B</kbd></td><td>full build</td></tr><tr><td><kbd>H</kbd></td><td>this help</td></tr>
        <tr><td><kbd>Escape</kbd></td><td>back to Move, focus to the view, close this help</td></tr></table>
      <p class="hint">Keys work wherever the focus is except in a text field; Escape leaves a text field. Hover a control for what it does.</p>
      </div>`;
    const toggle = (show?: boolean) => { root.hidden = show === undefined ? !root.hidden : !show; };
    button.onclick = () => toggle();
    root.querySelector(".help-close")!.addEventListener("click", () => toggle(false));
    app.signals.on("toggle-help", () => toggle());
    app.signals.on("escape", () => toggle(false));
  }
}
