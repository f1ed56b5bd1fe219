// Boundary conditions and loads drawn in the view, on the nodes and faces the
// server evaluated (GET /api/sets): a cone per fixed degree of freedom
// (pointing along its axis, at most MAX_PER_SET nodes of a set), an arrow per
// loaded node along the force, its length scaled by the force's magnitude
// (the largest load gets LOAD_LENGTH of the model's size), and hatching
// (two diagonals) over each face of a pressure's surface, red for positive
// (pushing in) and blue for suction.
import * as THREE from "three";
import type { BoundaryDef, ForceDef, MeshBuffer, ModelDef, SetsReply } from "./api";

const MAX_PER_SET = 150;
const LOAD_LENGTH = 0.12;
const AXES = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];

export interface GlyphCounts { cones: number; arrows: number; hatched: number }

/** Every `step`-th item of a list so that at most `max` are kept. */
function thin<T>(a: T[], max: number): T[] {
  if (a.length <= max) return a;
  const step = a.length / max;
  return Array.from({ length: max }, (_, i) => a[Math.floor(i * step)]);
}

export class ModelGlyphs {
  readonly group = new THREE.Group();
  counts: GlyphCounts = { cones: 0, arrows: 0, hatched: 0 };
  private coneGeo = new THREE.ConeGeometry(0.5, 1.4, 10).translate(0, -0.7, 0); // tip at the origin
  private coneMat = new THREE.MeshLambertMaterial({ color: 0x3fd0ff });
  private arrowMat = new THREE.MeshLambertMaterial({ color: 0xff9f1c });

  constructor(scene: THREE.Scene) {
    this.group.renderOrder = 30;
    scene.add(this.group);
  }

  /** Length of each drawn force arrow (the y scale of its shaft). */
  arrowLengths(): number[] {
    const m = this.group.getObjectByName("load-arrows") as THREE.InstancedMesh | undefined;
    if (!m) return [];
    const out: number[] = [];
    const x = new THREE.Matrix4(), p = new THREE.Vector3(), r = new THREE.Quaternion(), s = new THREE.Vector3();
    for (let i = 0; i < m.count; i++) { m.getMatrixAt(i, x); x.decompose(p, r, s); out.push(s.y); }
    return out;
  }

  private clear(): void {
    for (const o of [...this.group.children]) {
      this.group.remove(o);
      if (o instanceof THREE.InstancedMesh) o.dispose();
      if (o instanceof THREE.LineSegments) o.geometry.dispose();
    }
    this.counts = { cones: 0, arrows: 0, hatched: 0 };
  }

  /** Redraws every glyph of the model on the mesh; `hidden` names sets not to draw. */
  update(model: ModelDef | null, sets: SetsReply | null, nodesOf: Map<string, number[]>, mesh: MeshBuffer | null, size: number, hidden: Set<string>): void {
    this.clear();
    if (!model || !mesh) return;
    const n = mesh.nodes;
    const at = (v: number) => new THREE.Vector3(n[3 * v], n[3 * v + 1], n[3 * v + 2]);
    const scale = Math.max(1e-6, 0.018 * size);
    // Fixed dofs: a cone per dof and node, its tip on the node, pointing along the axis.
    const bcs: BoundaryDef[] = [...(model.boundaries ?? []), ...(model.steps ?? []).flatMap((s) => s.boundaries ?? [])];
    const cones: THREE.Matrix4[] = [];
    const q = new THREE.Quaternion(), up = new THREE.Vector3(0, 1, 0), s3 = new THREE.Vector3(scale, scale, scale);
    for (const b of bcs) {
      if (hidden.has(b.node_set)) continue;
      const nodes = thin(nodesOf.get(b.node_set) ?? [], MAX_PER_SET);
      for (let d = b.dofs[0]; d <= b.dofs[1]; d++) {
        if (d < 1 || d > 3) continue;
        q.setFromUnitVectors(up, AXES[d - 1]);
        for (const v of nodes) cones.push(new THREE.Matrix4().compose(at(v), q, s3));
      }
    }
    if (cones.length) {
      const m = new THREE.InstancedMesh(this.coneGeo, this.coneMat, cones.length);
      cones.forEach((x, i) => m.setMatrixAt(i, x));
      m.name = "bc-cones";
      this.group.add(m);
      this.counts.cones = cones.length;
    }
    // Forces: arrows at the loaded nodes, pointing along the force, ending at the node.
    const forces: ForceDef[] = (model.steps ?? []).flatMap((s) => s.forces ?? []);
    const maxF = Math.max(1e-30, ...forces.map((f) => Math.hypot(...f.total)));
    const arrows: THREE.Matrix4[] = [];
    for (const f of forces) {
      if (hidden.has(f.node_set)) continue;
      const mag = Math.hypot(...f.total);
      if (!(mag > 0)) continue;
      const dir = new THREE.Vector3(...f.total).normalize();
      const len = Math.max(0.2, mag / maxF) * LOAD_LENGTH * size;
      q.setFromUnitVectors(up, dir);
      const nodes = thin(nodesOf.get(f.node_set) ?? [], MAX_PER_SET / 3);
      for (const v of nodes) {
        // The shaft's base at node - len * dir, its head at the node.
        arrows.push(new THREE.Matrix4().compose(at(v).addScaledVector(dir, -len / 2), q, new THREE.Vector3(scale * 0.35, len, scale * 0.35)));
      }
    }
    if (arrows.length) {
      const shaft = new THREE.CylinderGeometry(0.5, 0.5, 1, 6);
      const m = new THREE.InstancedMesh(shaft, this.arrowMat, arrows.length);
      arrows.forEach((x, i) => m.setMatrixAt(i, x));
      m.name = "load-arrows";
      this.group.add(m);
      // Heads: cones with the tip on the node.
      const heads = new THREE.InstancedMesh(this.coneGeo, this.arrowMat, arrows.length);
      arrows.forEach((x, i) => {
        const p = new THREE.Vector3(), r = new THREE.Quaternion(), s = new THREE.Vector3();
        x.decompose(p, r, s);
        const dir = new THREE.Vector3(0, 1, 0).applyQuaternion(r);
        heads.setMatrixAt(i, new THREE.Matrix4().compose(p.addScaledVector(dir, s.y / 2), r, new THREE.Vector3(scale * 1.2, scale * 1.2, scale * 1.2)));
      });
      heads.name = "load-heads";
      this.group.add(heads);
      this.counts.arrows = arrows.length;
    }
    // Pressures: the two diagonals of every face of the surface.
    const pressures = (model.steps ?? []).flatMap((s) => (s.pressures ?? []) as { surface: string; value: number }[]);
    for (const p of pressures) {
      if (hidden.has(p.surface)) continue;
      const surf = sets?.surfaces.find((x) => x.name === p.surface) as { quads?: number[] } | undefined;
      const quads = surf?.quads ?? [];
      const pts: number[] = [];
      for (let f = 0; f + 3 < quads.length; f += 4) {
        const c = [0, 1, 2, 3].map((k) => at(quads[f + k]));
        pts.push(...c[0].toArray(), ...c[2].toArray(), ...c[1].toArray(), ...c[3].toArray());
      }
      if (!pts.length) continue;
      const g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.Float32BufferAttribute(pts, 3));
      const lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: p.value >= 0 ? 0xff4d6d : 0x4d8dff, depthTest: false, transparent: true }));
      lines.renderOrder = 36;
      lines.name = "pressure-hatch";
      this.group.add(lines);
      this.counts.hatched += quads.length / 4;
    }
  }
}
