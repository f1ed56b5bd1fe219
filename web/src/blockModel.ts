// Derived views of a block structure reply (`blocks` of a change): vertex
// lookup, unique edges, edge chains with their orientation, seed points.
// All small (a structure has tens of blocks), recomputed per change.
import type { Blocks, Vec3 } from "./api";

/** Block edges by axis, as corner pairs (VTK_HEXAHEDRON order), oriented along the axis. */
export const AXIS_EDGES: [number, number][][] = [
  [[0, 1], [3, 2], [4, 5], [7, 6]],
  [[0, 3], [1, 2], [4, 7], [5, 6]],
  [[0, 4], [1, 5], [2, 6], [3, 7]],
];
export const SIDE_NAMES = ["u0", "u1", "v0", "v1", "w0", "w1"];
/** Corners of each block side (VTK_HEXAHEDRON corner indices), u0 u1 v0 v1 w0 w1. */
const SIDE_CORNERS = [[0, 3, 7, 4], [1, 2, 6, 5], [0, 1, 5, 4], [3, 2, 6, 7], [0, 1, 2, 3], [4, 5, 6, 7]];
const DIRECTION_NAMES = [["left (−x)", "right (+x)"], ["front (−y)", "back (+y)"], ["bottom (−z)", "top (+z)"]];

/**
 * A user-facing name of a block side, from the direction it faces in space:
 * "top (+z) face of block 0" (its outward direction's dominant axis).
 */
export function faceName(model: BlockModel | null, block: number, side: number): string {
  const b = model?.data.blocks.find((x) => x.id === block);
  if (!b || !model) return `face ${SIDE_NAMES[side] ?? side} of block ${block}`;
  const c = (ids: number[]) => [0, 1, 2].map((k) => ids.reduce((s, i) => s + model.pos.get(b.vertices[i])![k], 0) / ids.length);
  const centre = c([0, 1, 2, 3, 4, 5, 6, 7]), face = c(SIDE_CORNERS[side]);
  const d = face.map((x, k) => x - centre[k]);
  const axis = [0, 1, 2].reduce((a, k) => (Math.abs(d[k]) > Math.abs(d[a]) ? k : a), 0);
  return `${DIRECTION_NAMES[axis][d[axis] >= 0 ? 1 : 0]} face of block ${block}`;
}

export const edgeKey = (a: number, b: number): string => (a < b ? `${a}-${b}` : `${b}-${a}`);

export interface Edge { a: number; b: number; key: string; blocks: number[]; axis: number }

export class BlockModel {
  readonly pos = new Map<number, Vec3>();
  readonly locked = new Set<number>();
  readonly edges: Edge[] = [];
  readonly edgeIndex = new Map<string, number>();
  /** Chain id of each edge, and whether the edge (a<b) runs against its chain's direction. */
  chainOf: Int32Array;
  flip: Uint8Array;
  /** Per chain: divisions and grading along the chain's own direction. */
  chainSeed: { divisions: number; grading: number }[] = [];
  readonly size: number;

  constructor(readonly data: Blocks) {
    for (const v of data.vertices) { this.pos.set(v.id, v.position); if (v.locked) this.locked.add(v.id); }
    for (const b of data.blocks) {
      AXIS_EDGES.forEach((pairs, axis) => {
        for (const [i, j] of pairs) {
          const a = b.vertices[i], c = b.vertices[j], k = edgeKey(a, c);
          let e = this.edgeIndex.get(k);
          if (e === undefined) {
            e = this.edges.length;
            this.edgeIndex.set(k, e);
            this.edges.push({ a: Math.min(a, c), b: Math.max(a, c), key: k, blocks: [], axis });
          }
          this.edges[e].blocks.push(b.id);
        }
      });
    }
    // Chains: union-find with parity (edges parallel in a block run the same way).
    const n = this.edges.length;
    const parent = Int32Array.from({ length: n }, (_, i) => i);
    const par = new Uint8Array(n); // parity relative to parent
    const find = (x: number): [number, number] => {
      let p = 0, r = x;
      while (parent[r] !== r) { p ^= par[r]; r = parent[r]; }
      // path compression
      let y = x, py = p;
      while (parent[y] !== y) { const next = parent[y], pn = py ^ par[y]; parent[y] = r; par[y] = py; y = next; py = pn; }
      return [r, p];
    };
    for (const b of data.blocks) {
      for (const pairs of AXIS_EDGES) {
        const f0 = this.flipOf(b.vertices[pairs[0][0]], b.vertices[pairs[0][1]]);
        const e0 = this.edgeIndex.get(edgeKey(b.vertices[pairs[0][0]], b.vertices[pairs[0][1]]))!;
        for (const [i, j] of pairs.slice(1)) {
          const e1 = this.edgeIndex.get(edgeKey(b.vertices[i], b.vertices[j]))!;
          const f1 = this.flipOf(b.vertices[i], b.vertices[j]);
          const [r0, p0] = find(e0), [r1, p1] = find(e1);
          if (r0 !== r1) { parent[r1] = r0; par[r1] = p0 ^ p1 ^ f0 ^ f1; }
        }
      }
    }
    this.chainOf = new Int32Array(n);
    this.flip = new Uint8Array(n);
    const roots = new Map<number, number>();
    for (let e = 0; e < n; e++) {
      const [r, p] = find(e);
      if (!roots.has(r)) roots.set(r, roots.size);
      this.chainOf[e] = roots.get(r)!;
      this.flip[e] = p;
    }
    this.chainSeed = Array.from({ length: roots.size }, () => ({ divisions: 1, grading: 1 }));
    for (const c of data.chains) {
      const e = this.edgeIndex.get(edgeKey(c.edge[0], c.edge[1]));
      if (e === undefined) continue;
      // c.grading is along c.edge (smaller id first); store it along the chain's direction.
      const g = this.flip[e] ? 1 / c.grading : c.grading;
      this.chainSeed[this.chainOf[e]] = { divisions: c.divisions, grading: g };
    }
    let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (const p of this.pos.values()) for (let i = 0; i < 3; i++) { lo[i] = Math.min(lo[i], p[i]); hi[i] = Math.max(hi[i], p[i]); }
    this.size = this.pos.size ? Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]) : 1;
  }

  private flipOf(from: number, to: number): number { return from > to ? 1 : 0; }

  /** Edges in the chain of edge e. */
  chainEdges(e: number): number[] {
    const c = this.chainOf[e], out: number[] = [];
    for (let i = 0; i < this.edges.length; i++) if (this.chainOf[i] === c) out.push(i);
    return out;
  }

  /** Divisions and grading of edge e along a -> b (a < b). */
  seedOf(e: number): { divisions: number; grading: number } {
    const s = this.chainSeed[this.chainOf[e]];
    return { divisions: s.divisions, grading: this.flip[e] ? 1 / s.grading : s.grading };
  }

  /** Interior seed points of edge e (divisions - 1 points; graded geometrically, first/last = grading). */
  seedPoints(e: number, out: number[]): void {
    const { divisions: n, grading: g } = this.seedOf(e);
    if (n < 2) return;
    const r = Math.pow(g, -1 / (n - 1));
    let total = 0;
    for (let i = 0; i < n; i++) total += Math.pow(r, i);
    const pa = this.pos.get(this.edges[e].a)!, pb = this.pos.get(this.edges[e].b)!;
    let acc = 0;
    for (let i = 0; i < n - 1; i++) {
      acc += Math.pow(r, i);
      const t = acc / total;
      out.push(pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1]), pa[2] + t * (pb[2] - pa[2]));
    }
  }

  exteriorFaces() { return this.data.faces.filter((f) => f.exterior); }
}
