// Pointer and keyboard dispatch: the active tool (and plane widgets) get a
// press before the orbit controls; a press a tool does not take orbits.
import type { App } from "./app";
import type { Tool } from "./tools/tool";

export interface Grabber { pointerDown(ev: PointerEvent): boolean; pointerMove(ev: PointerEvent): boolean; pointerUp(): boolean }

export class Input {
  tools: Tool[] = [];
  active: Tool | null = null;
  grabbers: Grabber[] = [];
  private owner: Tool | Grabber | null = null;
  private downAt: { x: number; y: number } | null = null;
  private hoverQueued: PointerEvent | null = null;

  /** Set once the app exists (the canvas listeners are installed before it). */
  app!: App;

  /** Installs the canvas listeners; call before the orbit controls exist. */
  attach(canvas: HTMLCanvasElement): void {
    canvas.addEventListener("pointerdown", (ev) => this.down(ev, canvas));
    canvas.addEventListener("pointermove", (ev) => this.move(ev));
    canvas.addEventListener("pointerup", (ev) => this.up(ev, canvas));
    canvas.addEventListener("pointerleave", () => this.active?.hover?.(new PointerEvent("pointermove", { clientX: -1e4, clientY: -1e4 })));
    canvas.addEventListener("contextmenu", (ev) => ev.preventDefault());
  }

  setTool(id: string): void {
    const t = this.tools.find((x) => x.id === id);
    if (!t || t === this.active) return;
    this.active?.deactivate?.();
    this.active = t;
    t.activate?.();
    this.app.signals.emit("tool");
    this.app.status(t.hint);
  }

  private down(ev: PointerEvent, canvas: HTMLCanvasElement): void {
    this.downAt = { x: ev.clientX, y: ev.clientY };
    if (ev.button !== 0 || ev.ctrlKey || ev.metaKey) return;
    for (const g of this.grabbers) {
      if (g.pointerDown(ev)) { this.claim(ev, canvas, g); return; }
    }
    if (this.active?.down?.(ev)) this.claim(ev, canvas, this.active);
  }

  private claim(ev: PointerEvent, canvas: HTMLCanvasElement, who: Tool | Grabber): void {
    this.owner = who;
    ev.stopImmediatePropagation();
    ev.preventDefault();
    canvas.setPointerCapture(ev.pointerId);
    this.app.viewer.controls.enabled = false;
  }

  private move(ev: PointerEvent): void {
    if (this.owner) {
      if ("pointerMove" in this.owner) this.owner.pointerMove(ev); else this.owner.move?.(ev);
      return;
    }
    if (ev.buttons !== 0) return;
    // Hover at most once per frame.
    const first = this.hoverQueued === null;
    this.hoverQueued = ev;
    if (first) requestAnimationFrame(() => { const e = this.hoverQueued!; this.hoverQueued = null; this.active?.hover?.(e); });
  }

  private up(ev: PointerEvent, canvas: HTMLCanvasElement): void {
    const o = this.owner;
    const moved = this.downAt ? Math.hypot(ev.clientX - this.downAt.x, ev.clientY - this.downAt.y) : 99;
    if (o) {
      this.owner = null;
      if (canvas.hasPointerCapture(ev.pointerId)) canvas.releasePointerCapture(ev.pointerId);
      this.app.viewer.controls.enabled = true;
      if ("pointerUp" in o) o.pointerUp(); else o.up?.(ev);
      return;
    }
    if (ev.button === 0 && moved < 4) this.active?.click?.(ev);
  }
}
