// Sends a drag as a stream of edits with one gesture id (one undo step): at
// most one request in flight; while it runs, later positions coalesce
// (absolute `to` replaces, relative `by` adds up). Drafts build while dragging,
// the full build when the drag ends.
import type { App } from "../app";
import type { Vec3 } from "../api";

let gestureCount = 0;

export class DragSender {
  readonly gesture = `drag-${Date.now().toString(36)}-${++gestureCount}`;
  private pending: Record<string, unknown> | null = null;
  private running: Promise<void> | null = null;
  sent = 0;

  constructor(private app: App) { app.dragging = true; }

  /** Queues an edit; a `by` vector adds to a pending one of the same target. */
  push(edit: Record<string, unknown>): void {
    if (this.pending && edit.by && this.pending.by) {
      const a = this.pending.by as Vec3, b = edit.by as Vec3;
      edit = { ...edit, by: [a[0] + b[0], a[1] + b[1], a[2] + b[2]] };
    }
    this.pending = edit;
    if (!this.running) this.running = this.pump();
  }

  private async pump(): Promise<void> {
    while (this.pending) {
      const e = this.pending;
      this.pending = null;
      this.sent++;
      await this.app.edit(e, this.gesture);
    }
    this.running = null;
  }

  /** Ends the gesture: the last position is sent, then a full build is asked for. */
  async finish(): Promise<void> {
    while (this.running) await this.running;
    this.app.dragging = false;
    this.app.signals.emit("drag-end");
    if (this.sent > 0 && this.app.liveBuild && this.app.blocks?.valid) {
      if (this.app.builder.inFlight) this.app.builder.fullAfterDraft = true;
      this.app.builder.request(false);
    }
  }
}
