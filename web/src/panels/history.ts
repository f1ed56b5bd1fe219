// Undo / redo buttons and the history list (GET /api/history after each change).
// Clicking a step undoes or redoes up to it.
import { api, type HistoryReply } from "../api";
import type { App } from "../app";
import { faceName, type BlockModel } from "../blockModel";

/** A history step in the user's words: faces by the direction they face ("top (+z) face of block 0"), edges as "3–7". */
export function describe(e: Record<string, unknown>, model: BlockModel | null = null): string {
  const t = String(e.type);
  const edge = (x: unknown) => (Array.isArray(x) ? x.join("–") : String(x));
  const f = (k: string) => (e[k] === undefined ? "" : ` ${k} ${k === "edge" ? edge(e[k]) : JSON.stringify(e[k])}`);
  const face = () => faceName(model, Number(e.block), Number(e.side));
  switch (t) {
    case "move_vertex": return `move vertex ${e.vertex}`;
    case "move_edge": return `move edge ${edge(e.edge)}`;
    case "move_face": return `move the ${face()}`;
    case "split_block": return `split block ${e.block}${e.edge !== undefined ? ` at edge ${edge(e.edge)}` : ""}${f("axis")}`;
    case "extrude_face": return `extrude the ${face()} by ${e.distance} mm`;
    case "lock_vertex": return `lock vertex ${e.vertex}`;
    case "unlock_vertex": return `unlock vertex ${e.vertex}`;
    case "delete_block": return `delete block ${e.block}`;
    case "mirror": return `mirror ${Array.isArray(e.blocks) && e.blocks.length ? `blocks ${(e.blocks as number[]).join(", ")}` : "all blocks"} about ${e.plane ?? "a plane"}${e.offset !== undefined ? ` = ${e.offset}` : ""}`;
    case "ogrid": return `O-grid of ${Array.isArray(e.blocks) && e.blocks.length ? `blocks ${(e.blocks as number[]).join(", ")}` : "all blocks"} (core ${e.core ?? 0.5})`;
    case "set_divisions": return `divisions${e.all ? " of all chains" : e.edge ? ` of the chain of edge ${edge(e.edge)}` : ` of block ${e.block} axis ${e.axis}`}: ${e.count !== undefined ? e.count : `element size ${e.element_size} mm`}`;
    case "set_grading": return `grading${e.edge ? ` of the chain of edge ${edge(e.edge)}` : ""} ${e.ratio}`;
    default: return t.replace(/_/g, " ") + f("block") + f("vertex") + f("edge") + f("count") + f("element_size") + f("ratio");
  }
}

export class HistoryPanel {
  history: HistoryReply | null = null;
  private ticket = 0;
  private deferred = false;

  constructor(private app: App, private root: HTMLElement, private undoBtn: HTMLButtonElement, private redoBtn: HTMLButtonElement) {
    undoBtn.onclick = () => void app.undo();
    redoBtn.onclick = () => void app.redo();

    app.signals.on("history", () => void this.refresh());
    app.signals.on("timeline", () => void this.refresh());
    app.signals.on("drag-end", () => { if (this.deferred) void this.refresh(); });
  }

  async refresh(): Promise<void> {
    // During a drag every step is the same undo step: refresh once it ends.
    if (this.app.dragging) { this.deferred = true; return; }
    this.deferred = false;
    const t = ++this.ticket;
    let h: HistoryReply;
    try { h = await api.history(); } catch (e) { this.app.status(`history: ${(e as Error).message}`, "error"); return; }
    if (t !== this.ticket) return;
    this.history = h;
    const tl = this.app.timeline, tc = this.app.tcursor;
    this.undoBtn.disabled = !h.can_undo && !(tc > 0 && tl[tc - 1].kind === "model");
    this.redoBtn.disabled = !h.can_redo && !(tc < tl.length && tl[tc].kind === "model");
    const ol = document.createElement("ol");
    ol.start = 0;
    const items = [{ label: "initial structure" }, ...h.steps.map((s) => ({ label: s.edits.length > 1 ? `${describe(s.edits[0], this.app.model)} (${s.edits.length} edits, one drag)` : describe(s.edits[0] ?? {}, this.app.model) }))];
    items.forEach((it, i) => {
      const li = document.createElement("li");
      li.textContent = it.label;
      li.className = i === h.cursor ? "current" : i > h.cursor ? "redo" : "";
      li.title = i === h.cursor ? "current state" : "click: go to this state";
      li.onclick = () => void this.goTo(i);
      ol.appendChild(li);
    });
    const steps = this.app.modelSteps;
    if (steps.length) {
      const h4 = document.createElement("div");
      h4.className = "hint";
      h4.textContent = "model changes in this tab (Ctrl+Z / Ctrl+Shift+Z undo and redo them in order with the block steps):";
      const ml = document.createElement("ul");
      ml.className = "model-steps";
      for (const s of steps) {
        const li = document.createElement("li");
        li.textContent = s.label;
        li.className = s.applied ? "" : "redo";
        ml.appendChild(li);
      }
      this.root.replaceChildren(ol, h4, ml);
    } else this.root.replaceChildren(ol);
  }

  private async goTo(i: number): Promise<void> {
    let h = this.history;
    while (h && h.cursor !== i) {
      if (i < h.cursor) await this.app.undo(); else await this.app.redo();
      h = await api.history();
      this.history = h;
    }
  }
}
