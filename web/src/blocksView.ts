// Draws the block structure: a sphere per vertex (cubes for locked ones), the
// edges as lines, the exterior faces (translucent, pickable), the seed points.
// One object per kind (instanced / merged), rebuilt per change: tens of blocks.
import * as THREE from "three";
import type { BlockModel } from "./blockModel";

const COLORS = {
  vertex: new THREE.Color(0xffd23f), locked: new THREE.Color(0xff4d4d), vertexHot: new THREE.Color(0x7dffb0),
  edge: new THREE.Color(0x9ad1ff), edgeHot: new THREE.Color(0xff9f1c), edgeChain: new THREE.Color(0xff4fd8),
  face: new THREE.Color(0x4f8cff), faceHot: new THREE.Color(0xffa53d), faceSel: new THREE.Color(0x52e07a),
};

export class BlocksView {
  readonly group = new THREE.Group();
  model: BlockModel | null = null;
  private spheres: THREE.InstancedMesh | null = null;
  private cubes: THREE.InstancedMesh | null = null;
  private lines: THREE.LineSegments | null = null;
  private faces: THREE.Mesh | null = null;
  private seeds: THREE.Points | null = null;
  /** Vertex id of each sphere / cube instance. */
  sphereIds: number[] = [];
  cubeIds: number[] = [];
  /** Exterior face (index into model.exteriorFaces()) of each face triangle. */
  faceOfTriangle: number[] = [];
  private exterior: { block: number; side: number; vertices: number[] }[] = [];
  hot = { vertex: -1, edge: -1, face: -1, chain: [] as number[] };
  selectedBlocks = new Set<number>();
  faceOpacity = 0.12;
  radius = 0.5;
  // Materials live as long as the view: disposing them would free their GL
  // programs, and every change would compile the shaders again.
  private mat = {
    vertex: new THREE.MeshLambertMaterial({ depthTest: false, transparent: true }),
    line: new THREE.LineBasicMaterial({ vertexColors: true, depthTest: false, transparent: true }),
    face: new THREE.MeshBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.12, side: THREE.DoubleSide, depthWrite: false }),
    seed: new THREE.PointsMaterial({ color: 0xffffff, size: 3, sizeAttenuation: false, depthTest: false, transparent: true }),
  };

  constructor(scene: THREE.Scene) { scene.add(this.group); this.group.renderOrder = 10; }

  set visible(v: boolean) { this.group.visible = v; }

  update(model: BlockModel): void {
    this.model = model;
    // Indices of the old structure mean nothing in the new one (the next hover sets them again).
    this.hot = { vertex: -1, edge: -1, face: -1, chain: [] };
    this.selectedBlocks = new Set([...this.selectedBlocks].filter((b) => model.data.blocks.some((x) => x.id === b)));
    for (const o of [...this.group.children]) {
      this.group.remove(o);
      const m = o as THREE.Mesh;
      m.geometry?.dispose();
      if (m instanceof THREE.InstancedMesh) m.dispose();
    }
    this.radius = Math.max(1e-3, model.size * 0.012);
    const free = [...model.pos.keys()].filter((id) => !model.locked.has(id));
    const locked = [...model.pos.keys()].filter((id) => model.locked.has(id));
    this.sphereIds = free;
    this.cubeIds = locked;
    const mk = (geo: THREE.BufferGeometry, ids: number[]) => {
      const m = new THREE.InstancedMesh(geo, this.mat.vertex, Math.max(1, ids.length));
      m.count = ids.length;
      const mat = new THREE.Matrix4();
      ids.forEach((id, i) => { mat.makeTranslation(...model.pos.get(id)!); m.setMatrixAt(i, mat); m.setColorAt(i, COLORS.vertex); });
      m.renderOrder = 30;
      m.frustumCulled = false;
      this.group.add(m);
      return m;
    };
    this.spheres = mk(new THREE.SphereGeometry(this.radius, 16, 12), free);
    this.cubes = mk(new THREE.BoxGeometry(1.7 * this.radius, 1.7 * this.radius, 1.7 * this.radius), locked);

    const lp = new Float32Array(model.edges.length * 6);
    model.edges.forEach((e, i) => { lp.set(model.pos.get(e.a)!, 6 * i); lp.set(model.pos.get(e.b)!, 6 * i + 3); });
    const lg = new THREE.BufferGeometry();
    lg.setAttribute("position", new THREE.BufferAttribute(lp, 3));
    lg.setAttribute("color", new THREE.BufferAttribute(new Float32Array(lp.length), 3));
    this.lines = new THREE.LineSegments(lg, this.mat.line);
    this.lines.renderOrder = 20;
    this.lines.frustumCulled = false;
    this.group.add(this.lines);

    this.exterior = model.exteriorFaces();
    const fp = new Float32Array(this.exterior.length * 18);
    this.faceOfTriangle = [];
    this.exterior.forEach((f, i) => {
      const q = f.vertices.map((v) => model.pos.get(v)!);
      [q[0], q[1], q[2], q[0], q[2], q[3]].forEach((p, k) => fp.set(p, 18 * i + 3 * k));
      this.faceOfTriangle.push(i, i);
    });
    const fg = new THREE.BufferGeometry();
    fg.setAttribute("position", new THREE.BufferAttribute(fp, 3));
    fg.setAttribute("color", new THREE.BufferAttribute(new Float32Array(fp.length), 3));
    this.faces = new THREE.Mesh(fg, this.mat.face);
    this.faces.renderOrder = 5;
    this.group.add(this.faces);

    const sp: number[] = [];
    model.edges.forEach((_, e) => model.seedPoints(e, sp));
    const sg = new THREE.BufferGeometry();
    sg.setAttribute("position", new THREE.Float32BufferAttribute(sp, 3));
    this.seeds = new THREE.Points(sg, this.mat.seed);
    this.seeds.renderOrder = 25;
    this.seeds.frustumCulled = false;
    this.group.add(this.seeds);
    this.recolor();
  }

  get exteriorFaces() { return this.exterior; }
  get faceMesh(): THREE.Mesh | null { return this.faces; }

  setFaceOpacity(o: number): void {
    this.faceOpacity = o;
    if (this.faces) (this.faces.material as THREE.MeshBasicMaterial).opacity = o;
  }

  setSeedsVisible(v: boolean): void { if (this.seeds) this.seeds.visible = v; }

  /** Applies hover / highlight / selection colours. */
  recolor(): void {
    const m = this.model;
    if (!m || !this.lines || !this.faces || !this.spheres || !this.cubes) return;
    const lc = this.lines.geometry.getAttribute("color") as THREE.BufferAttribute;
    const chain = new Set(this.hot.chain);
    m.edges.forEach((_, i) => {
      const c = i === this.hot.edge ? COLORS.edgeHot : chain.has(i) ? COLORS.edgeChain : COLORS.edge;
      lc.setXYZ(2 * i, c.r, c.g, c.b); lc.setXYZ(2 * i + 1, c.r, c.g, c.b);
    });
    lc.needsUpdate = true;
    const fc = this.faces.geometry.getAttribute("color") as THREE.BufferAttribute;
    this.exterior.forEach((f, i) => {
      const c = i === this.hot.face ? COLORS.faceHot : this.selectedBlocks.has(f.block) ? COLORS.faceSel : COLORS.face;
      for (let k = 0; k < 6; k++) fc.setXYZ(6 * i + k, c.r, c.g, c.b);
    });
    fc.needsUpdate = true;
    const mat = this.faces.material as THREE.MeshBasicMaterial;
    mat.opacity = this.hot.face >= 0 || this.selectedBlocks.size ? Math.max(this.faceOpacity, 0.35) : this.faceOpacity;
    this.sphereIds.forEach((id, i) => this.spheres!.setColorAt(i, id === this.hot.vertex ? COLORS.vertexHot : COLORS.vertex));
    this.cubeIds.forEach((id, i) => this.cubes!.setColorAt(i, id === this.hot.vertex ? COLORS.vertexHot : COLORS.locked));
    if (this.spheres.instanceColor) this.spheres.instanceColor.needsUpdate = true;
    if (this.cubes.instanceColor) this.cubes.instanceColor.needsUpdate = true;
  }

  /** Moves one vertex's sphere and its edges (while a drag waits for the server's reply). */
  previewVertex(id: number, p: THREE.Vector3): void {
    const m = this.model;
    if (!m || !this.spheres || !this.lines) return;
    const i = this.sphereIds.indexOf(id);
    if (i >= 0) { this.spheres.setMatrixAt(i, new THREE.Matrix4().makeTranslation(p.x, p.y, p.z)); this.spheres.instanceMatrix.needsUpdate = true; }
    const lp = this.lines.geometry.getAttribute("position") as THREE.BufferAttribute;
    m.edges.forEach((e, k) => {
      if (e.a === id) lp.setXYZ(2 * k, p.x, p.y, p.z);
      if (e.b === id) lp.setXYZ(2 * k + 1, p.x, p.y, p.z);
    });
    lp.needsUpdate = true;
  }

  /** Pick: the vertex whose sphere centre is nearest the pointer within px pixels. */
  pickVertex(project: (p: [number, number, number]) => { x: number; y: number; z: number }, x: number, y: number, px = 12): number {
    let best = -1, bd = px * px, bz = Infinity;
    for (const [id, p] of this.model?.pos ?? []) {
      const s = project(p);
      if (s.z > 1 || s.z < -1) continue;
      const d = (s.x - x) ** 2 + (s.y - y) ** 2;
      if (d < bd - 1e-6 || (Math.abs(d - bd) < 1e-6 && s.z < bz)) { bd = d; best = id; bz = s.z; }
    }
    return best;
  }

  /** Pick: the edge nearest the pointer within px pixels (screen-space distance to the segment). */
  pickEdge(project: (p: [number, number, number]) => { x: number; y: number; z: number }, x: number, y: number, px = 8): number {
    let best = -1, bd = px;
    this.model?.edges.forEach((e, i) => {
      const a = project(this.model!.pos.get(e.a)!), b = project(this.model!.pos.get(e.b)!);
      const dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
      const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - a.x) * dx + (y - a.y) * dy) / l2)) : 0;
      const d = Math.hypot(a.x + t * dx - x, a.y + t * dy - y);
      if (d < bd) { bd = d; best = i; }
    });
    return best;
  }

  /** Pick: the exterior face hit first by the ray (index into exteriorFaces), or -1. */
  pickFace(rc: THREE.Raycaster): number {
    if (!this.faces) return -1;
    const hit = rc.intersectObject(this.faces, false)[0];
    return hit && hit.faceIndex !== undefined && hit.faceIndex !== null ? this.faceOfTriangle[hit.faceIndex] : -1;
  }
}
