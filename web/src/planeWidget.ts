// A coordinate plane shown in the view (mirror plane, cutting plane): a
// translucent square through `offset` on axis x, y or z, sized to a box,
// draggable along its normal.
import * as THREE from "three";
import type { Viewer } from "./viewer";

export class PlaneWidget {
  readonly object: THREE.Mesh;
  private frame: THREE.LineSegments;
  axis = 0;
  offset = 0;
  private box = new THREE.Box3(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
  onChange: ((offset: number, final: boolean) => void) | null = null;
  private drag: { start: number; t0: number } | null = null;

  constructor(private viewer: Viewer, color: number) {
    this.object = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.MeshBasicMaterial({
      color, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false,
    }));
    this.frame = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.PlaneGeometry(1, 1)), new THREE.LineBasicMaterial({ color }));
    this.object.add(this.frame);
    this.object.renderOrder = 15;
    this.object.visible = false;
    viewer.scene.add(this.object);
  }

  get visible(): boolean { return this.object.visible; }
  set visible(v: boolean) { this.object.visible = v; this.viewer.requestRender(); }

  set(axis: number, offset: number, box?: THREE.Box3): void {
    this.axis = axis; this.offset = offset;
    if (box && !box.isEmpty()) this.box = box.clone().expandByScalar(box.getSize(new THREE.Vector3()).length() * 0.05);
    const size = this.box.getSize(new THREE.Vector3()), c = this.box.getCenter(new THREE.Vector3());
    const o = this.object;
    o.rotation.set(0, 0, 0);
    if (axis === 0) { o.rotation.y = Math.PI / 2; o.scale.set(size.z, size.y, 1); }
    else if (axis === 1) { o.rotation.x = Math.PI / 2; o.scale.set(size.x, size.z, 1); }
    else o.scale.set(size.x, size.y, 1);
    o.position.copy(c).setComponent(axis, offset);
    this.viewer.requestRender();
  }

  /** Starts a drag if the pointer is on the plane; returns whether it did. */
  pointerDown(ev: PointerEvent): boolean {
    if (!this.object.visible) return false;
    const hit = this.viewer.ray(ev).intersectObject(this.object, false)[0];
    if (!hit) return false;
    this.drag = { start: this.axisParam(ev, hit.point), t0: this.offset };
    return true;
  }

  pointerMove(ev: PointerEvent): boolean {
    if (!this.drag) return false;
    const t = this.axisParam(ev, this.object.position);
    this.set(this.axis, this.drag.t0 + (t - this.drag.start));
    this.onChange?.(this.offset, false);
    return true;
  }

  pointerUp(): boolean {
    if (!this.drag) return false;
    this.drag = null;
    this.onChange?.(this.offset, true);
    return true;
  }

  /** Position along the axis of the point of the axis line nearest the pointer ray. */
  private axisParam(ev: PointerEvent, through: THREE.Vector3): number {
    const ray = this.viewer.ray(ev).ray;
    const d = new THREE.Vector3().setComponent(this.axis, 1);
    // closest points between ray (o + s r) and line (p + t d)
    const w0 = ray.origin.clone().sub(through);
    const a = ray.direction.dot(ray.direction), b = ray.direction.dot(d), c = 1;
    const dd = ray.direction.dot(w0), e = d.dot(w0);
    const den = a * c - b * b;
    const t = Math.abs(den) < 1e-9 ? 0 : (a * e - b * dd) / den;
    return through.getComponent(this.axis) + t;
  }
}
