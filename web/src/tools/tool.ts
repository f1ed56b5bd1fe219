// What a tool is: a named mode of the pointer in the 3D view, with an
// optional options panel. The input dispatcher (input.ts) calls it.
import type { App } from "../app";

export interface Tool {
  id: string;
  label: string;
  /** Keyboard shortcut (a lower-case letter). */
  key: string;
  hint: string;
  /** Options panel shown while the tool is active. */
  panel?: HTMLElement;
  activate?(): void;
  deactivate?(): void;
  /** A press in the view; return true to take the gesture (no orbit). */
  down?(ev: PointerEvent): boolean;
  move?(ev: PointerEvent): void;
  up?(ev: PointerEvent): void;
  /** Pointer moving with no button: highlight what a click would act on. */
  hover?(ev: PointerEvent): void;
  /** A click (press and release without moving) not taken by down(). */
  click?(ev: PointerEvent): void;
}

export type ToolFactory = (app: App) => Tool;

/** A small form builder for tool panels. */
export function panel(html: string): HTMLElement {
  const d = document.createElement("div");
  d.className = "tool-panel";
  d.innerHTML = html;
  return d;
}

export function num(root: HTMLElement, sel: string): number {
  return Number((root.querySelector(sel) as HTMLInputElement).value);
}

export const pick = {
  vertex: (app: App, ev: PointerEvent) => {
    const p = app.viewer.local(ev);
    return app.blocksView.pickVertex((q) => app.viewer.project(q), p.x, p.y);
  },
  edge: (app: App, ev: PointerEvent) => {
    const p = app.viewer.local(ev);
    return app.blocksView.pickEdge((q) => app.viewer.project(q), p.x, p.y);
  },
  face: (app: App, ev: PointerEvent) => app.blocksView.pickFace(app.viewer.ray(ev)),
};

/** Sets the hover highlight; redraws only when it changed. */
export function setHot(app: App, hot: { vertex?: number; edge?: number; face?: number; chain?: number[] }): void {
  const h = app.blocksView.hot;
  const next = { vertex: hot.vertex ?? -1, edge: hot.edge ?? -1, face: hot.face ?? -1, chain: hot.chain ?? [] };
  if (h.vertex === next.vertex && h.edge === next.edge && h.face === next.face && h.chain.join() === next.chain.join()) return;
  app.blocksView.hot = next;
  app.blocksView.recolor();
  app.viewer.requestRender();
}
