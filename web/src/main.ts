// The editor page: wires the view, the tools and the panels together.
import "./style.css";
import { session } from "./api";
import { App } from "./app";
import { Input } from "./input";
import { installKeys } from "./keys";
import { BuildPanel } from "./panels/build";
import { ExportPanel } from "./panels/exportSave";
import { HelpPanel } from "./panels/help";
import { HistoryPanel } from "./panels/history";
import { MaterialsPanel } from "./panels/materials";
import { ModelEditor } from "./panels/modelEditor";
import { QualityPanel } from "./panels/quality";
import { RuleForms } from "./panels/ruleForms";
import { SetsPanel } from "./panels/sets";
import { ViewPanel } from "./panels/view";
import { installTestHook } from "./testHook";
import { deleteTool } from "./tools/deleteBlock";
import { densityTool } from "./tools/density";
import { extrudeTool } from "./tools/extrude";
import { lockTool } from "./tools/lock";
import { mirrorTool } from "./tools/mirror";
import { moveTool } from "./tools/move";
import { nodesTool } from "./tools/nodes";
import { ogridTool } from "./tools/ogrid";
import { splitTool } from "./tools/split";
import { Viewer } from "./viewer";

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

const input = new Input();
const viewer = new Viewer($("view"), (canvas) => input.attach(canvas));
const app = new App(viewer);
input.app = app;

const quality = new QualityPanel(app, $("panel-quality"), input);
const sets = new SetsPanel(app, $("panel-sets"));
new ModelEditor(app, sets, $("panel-sets"));
new RuleForms(app, sets, $("panel-sets"));
new ViewPanel(app, $("panel-view"));
const build = new BuildPanel(app, $("panel-build"));
new HistoryPanel(app, $("panel-history"), $("undo"), $("redo"));
new MaterialsPanel(app, $("panel-materials"), quality);
new ExportPanel(app, $("panel-export"));

input.tools = [moveTool(app), lockTool(app), splitTool(app), extrudeTool(app), deleteTool(app),
  mirrorTool(app, input), ogridTool(app), densityTool(app), nodesTool(app, sets)];

const bar = $("tools");
for (const t of input.tools) {
  const b = document.createElement("button");
  b.className = "tool";
  b.dataset.tool = t.id;
  b.innerHTML = `${t.label} <kbd>${t.key.toUpperCase()}</kbd>`;
  b.title = t.hint;
  b.onclick = () => input.setTool(t.id);
  bar.appendChild(b);
}
app.signals.on("tool", () => {
  for (const b of bar.querySelectorAll<HTMLElement>(".tool")) b.classList.toggle("active", b.dataset.tool === input.active?.id);
  const opts = $("tool-options");
  opts.replaceChildren(...(input.active?.panel ? [input.active.panel] : []));
  opts.hidden = !input.active?.panel;
  $("hover-info").textContent = "";
});
new HelpPanel(app, $("help"), input, $("help-button"));
const partSelect = $<HTMLSelectElement>("part-select");
app.signals.on("project", () => {
  partSelect.innerHTML = app.parts.map((p) => `<option>${p}</option>`).join("");
  partSelect.value = session.part || app.parts[0];
  partSelect.hidden = app.parts.length < 2;
});
partSelect.onchange = () => { void app.switchPart(partSelect.value); partSelect.blur(); };
input.setTool("move");
installKeys(app, input, () => build.build(false));
installTestHook(app, quality, sets);

app.load().then(() => { document.body.dataset.ready = "1"; app.watchOtherTabs(); }).catch((e) => app.status(`loading the project: ${(e as Error).message}`, "error"));
