// Keyboard shortcuts: Ctrl+Z undo, Ctrl+Shift+Z / Ctrl+Y redo, a tool's letter,
// F fit, B build, O orthographic, Escape back to Move. Ignored while typing in a field.
import type { App } from "./app";
import type { Input } from "./input";

export function installKeys(app: App, input: Input, build: () => void): void {
  window.addEventListener("keydown", (ev) => {
    const t = ev.target as HTMLElement;
    if (t && (t.tagName === "INPUT" || t.tagName === "SELECT" || t.tagName === "TEXTAREA")) return;
    const k = ev.key.toLowerCase();
    if ((ev.ctrlKey || ev.metaKey) && k === "z") { ev.preventDefault(); void (ev.shiftKey ? app.redo() : app.undo()); return; }
    if ((ev.ctrlKey || ev.metaKey) && k === "y") { ev.preventDefault(); void app.redo(); return; }
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (k === "escape") { input.setTool("move"); return; }
    if (k === "f") { app.viewer.fit(); return; }
    if (k === "b") { build(); return; }
    if (k === "o") { app.signals.emit("toggle-ortho"); return; }
    const tool = input.tools.find((x) => x.key === k);
    if (tool) input.setTool(tool.id);
  });
}
