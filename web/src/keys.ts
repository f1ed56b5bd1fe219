// Keyboard shortcuts: Ctrl+Z undo, Ctrl+Shift+Z / Ctrl+Y redo, a tool's letter,
// F fit, B build, O orthographic, H help, Escape back to Move. They work
// wherever the focus is, except in a text field (typing there types); a
// checkbox, slider, select or button that was touched keeps them working.
// Escape, even in a text field, gives the focus back to the view.
import type { App } from "./app";
import type { Input } from "./input";

const TEXT_INPUTS = new Set(["text", "number", "search", "email", "password", "url", "tel", ""]);

/** True when typing in `t` types text (so letters are not shortcuts). */
export function isTextField(t: EventTarget | null): boolean {
  if (!(t instanceof HTMLElement)) return false;
  if (t.isContentEditable || t.tagName === "TEXTAREA") return true;
  return t.tagName === "INPUT" && TEXT_INPUTS.has((t as HTMLInputElement).type);
}

export function installKeys(app: App, input: Input, build: () => void): void {
  // Capture phase: a focused select or slider would otherwise take the letter
  // (a select jumps to the option starting with it) before the page sees it.
  window.addEventListener("keydown", (ev) => {
    const k = ev.key.toLowerCase();
    if (k === "escape") {
      const a = document.activeElement as HTMLElement | null;
      if (a && a !== app.viewer.canvas) a.blur();
      app.viewer.canvas.focus({ preventScroll: true });
      app.signals.emit("escape");
      input.setTool("move");
      return;
    }
    if (isTextField(ev.target)) return;
    // Arrows, space, enter, tab keep their meaning on sliders, selects, buttons.
    if (k.startsWith("arrow") || k === " " || k === "enter" || k === "tab" || k === "home" || k === "end" || k.startsWith("page")) return;
    const handled = (): void => { ev.preventDefault(); ev.stopPropagation(); };
    if ((ev.ctrlKey || ev.metaKey) && k === "z") { handled(); void (ev.shiftKey ? app.redo() : app.undo()); return; }
    if ((ev.ctrlKey || ev.metaKey) && k === "y") { handled(); void app.redo(); return; }
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (k === "f") { handled(); app.viewer.fit(); return; }
    if (k === "b") { handled(); build(); return; }
    if (k === "o") { handled(); app.signals.emit("toggle-ortho"); return; }
    if (k === "h" || k === "?" || k === "f1") { handled(); app.signals.emit("toggle-help"); return; }
    const tool = input.tools.find((x) => x.key === k);
    if (tool) { handled(); input.setTool(tool.id); }
  }, true);
}
