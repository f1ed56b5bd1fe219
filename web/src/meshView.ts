// Draws the hex mesh as one merged BufferGeometry: the faces on the border of
// the shown elements (the server's boundary quads when all are shown), each
// quad coloured by its hex (per-hex colours through quad_hex), flat shaded,
// element edges drawn in the fragment shader. Recomputes only what changed:
// colours alone, positions (shrink) or the face list (cut / threshold).
import * as THREE from "three";
import type { MeshBuffer } from "./api";
import { HEX_FACES, faceNeighbours, hexCentroids } from "./meshTopology";

const VERT = /* glsl */ `
attribute vec3 color;
attribute vec2 corner;
varying vec3 vColor;
varying vec2 vCorner;
varying vec3 vView;
#include <clipping_planes_pars_vertex>
void main() {
  vColor = color;
  vCorner = corner;
  vec4 mvPosition = modelViewMatrix * vec4(position, 1.0);
  vView = mvPosition.xyz;
  gl_Position = projectionMatrix * mvPosition;
  #include <clipping_planes_vertex>
}`;

const FRAG = /* glsl */ `
uniform float edgeWidth;
uniform float edgeDarken;
varying vec3 vColor;
varying vec2 vCorner;
varying vec3 vView;
#include <clipping_planes_pars_fragment>
void main() {
  #include <clipping_planes_fragment>
  vec3 n = normalize(cross(dFdx(vView), dFdy(vView)));
  vec3 l = normalize(vec3(0.35, 0.55, 1.0));
  float diffuse = abs(dot(n, l));
  vec3 c = vColor * (0.38 + 0.62 * diffuse);
  vec2 d = min(vCorner, 1.0 - vCorner) / max(fwidth(vCorner), vec2(1e-6));
  float e = 1.0 - smoothstep(0.0, edgeWidth, min(d.x, d.y));
  gl_FragColor = vec4(mix(c, c * (1.0 - edgeDarken), e), 1.0);
}`;

export interface MeshFilter {
  /** Keep hexes whose centroid is on the lower side of the plane (axis 0..2, offset). */
  cut: { axis: number; offset: number; flip: boolean } | null;
  /** Keep hexes for which keep(h) is true (threshold). */
  keep: ((h: number) => boolean) | null;
}

/** True when two meshes have the same nodes, hexes and boundary quads by number (positions aside). */
export function sameTopology(a: MeshBuffer, b: MeshBuffer): boolean {
  if (a.numNodes !== b.numNodes || a.numHexes !== b.numHexes || a.numQuads !== b.numQuads) return false;
  const eq = (x: Uint32Array, y: Uint32Array) => {
    for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return false;
    return true;
  };
  return eq(a.hexes, b.hexes) && eq(a.quads, b.quads) && eq(a.quadHex, b.quadHex);
}

export class MeshView {
  readonly object: THREE.Mesh;
  readonly outline: THREE.LineSegments;
  mesh: MeshBuffer | null = null;
  private geometry = new THREE.BufferGeometry();
  private material: THREE.ShaderMaterial;
  private hexColors: Uint8Array | null = null;
  private baseColor = new THREE.Color(0xd8c9a8);
  private neighbours: Int32Array | null = null;
  private centroids: Float32Array | null = null;
  private filter: MeshFilter = { cut: null, keep: null };
  private shrink = 0;
  /** Hex of every displayed face, and the displayed faces' corner node ids. */
  faceHex: Uint32Array = new Uint32Array(0);
  faceNodes: Uint32Array = new Uint32Array(0);
  shownHexes = 0;
  shownMask: Uint8Array | null = null;
  timings = { faces: 0, positions: 0, colors: 0 };
  /** How many meshes were drawn into the previous geometry (same connectivity; test hook). */
  reusedGeometry = 0;

  constructor(scene: THREE.Scene) {
    this.material = new THREE.ShaderMaterial({
      vertexShader: VERT, fragmentShader: FRAG, side: THREE.DoubleSide,
      uniforms: { edgeWidth: { value: 1.0 }, edgeDarken: { value: 0.45 } },
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
    });
    this.object = new THREE.Mesh(this.geometry, this.material);
    this.object.frustumCulled = false;
    scene.add(this.object);
    this.outline = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xff2d55, depthTest: false }));
    this.outline.renderOrder = 40;
    this.outline.frustumCulled = false;
    scene.add(this.outline);
  }

  set visible(v: boolean) { this.object.visible = v; }
  get visible(): boolean { return this.object.visible; }

  setMesh(mesh: MeshBuffer): void {
    const same = this.mesh !== null && sameTopology(this.mesh, mesh);
    this.mesh = mesh;
    if (!same) this.neighbours = null; // they depend on the connectivity only
    this.centroids = null;
    if (this.hexColors && this.hexColors.length !== 3 * mesh.numHexes) this.hexColors = null;
    this.highlight([]);
    // Only the positions changed (a vertex moved, the divisions kept) and no
    // cut or threshold depends on them: the drawn faces are the same, so the
    // geometry is kept and only its positions are rewritten and re-uploaded.
    if (same && !this.filter.cut && !this.filter.keep) {
      this.timings.faces = 0;
      this.reusedGeometry++;
      if (this.shrink === 0) { this.faceHex = mesh.quadHex; this.faceNodes = mesh.quads; }
      this.writePositions();
      this.writeColors();
      return;
    }
    this.rebuildFaces();
  }

  /** Per-hex RGB (3 bytes per hex) or null for the plain colour. */
  setColors(colors: Uint8Array | null): void {
    this.hexColors = colors && this.mesh && colors.length === 3 * this.mesh.numHexes ? colors : null;
    this.writeColors();
  }

  setFilter(f: MeshFilter): void { this.filter = f; this.rebuildFaces(); }
  setShrink(s: number): void {
    const had = this.shrink > 0;
    this.shrink = s;
    if (had !== s > 0) this.rebuildFaces(); else this.writePositions();
  }

  hexCentroid(h: number): THREE.Vector3 {
    const c = this.centroidsOf();
    return new THREE.Vector3(c[3 * h], c[3 * h + 1], c[3 * h + 2]);
  }

  centroidsOf(): Float32Array {
    if (!this.centroids && this.mesh) this.centroids = hexCentroids(this.mesh);
    return this.centroids!;
  }

  /** The displayed quad's colour (RGB bytes) of face i (test hook). */
  faceColor(i: number): number[] {
    const c = this.geometry.getAttribute("color") as THREE.BufferAttribute;
    const a = c.array as Uint8Array;
    return [a[12 * i], a[12 * i + 1], a[12 * i + 2]];
  }

  /** The drawn corners of faces i .. i + n - 1, 12 numbers each (test hook). */
  facePositions(i: number, n = 1): number[] {
    const p = (this.geometry.getAttribute("position") as THREE.BufferAttribute).array as Float32Array;
    return Array.from(p.subarray(12 * i, 12 * (i + n)));
  }

  bounds(): THREE.Box3 {
    const b = new THREE.Box3();
    const n = this.mesh?.nodes;
    if (!n) return b;
    for (let i = 0; i < n.length; i += 3) b.expandByPoint(new THREE.Vector3(n[i], n[i + 1], n[i + 2]));
    return b;
  }

  /** The hex of the displayed face first hit by the ray, or -1. */
  pickHex(rc: THREE.Raycaster): number {
    if (!this.mesh || !this.object.visible) return -1;
    const hit = rc.intersectObject(this.object, false)[0];
    return hit && hit.faceIndex != null ? this.faceHex[Math.floor(hit.faceIndex / 2)] : -1;
  }

  /** Outlines hexes (worst elements, picked ones) on top of everything. */
  highlight(hexes: number[]): void {
    const m = this.mesh;
    const p: number[] = [];
    if (m) for (const h of hexes) {
      for (const [a, b] of [[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7]]) {
        for (const k of [a, b]) { const v = 3 * m.hexes[8 * h + k]; p.push(m.nodes[v], m.nodes[v + 1], m.nodes[v + 2]); }
      }
    }
    this.outline.geometry.dispose();
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(p, 3));
    this.outline.geometry = g;
  }

  private rebuildFaces(): void {
    const m = this.mesh;
    if (!m) return;
    const t0 = performance.now();
    const { cut, keep } = this.filter;
    let mask: Uint8Array | null = null;
    if (cut || keep) {
      const c = cut ? this.centroidsOf() : null;
      mask = new Uint8Array(m.numHexes);
      for (let h = 0; h < m.numHexes; h++) {
        let ok = true;
        if (cut && c) { const v = c[3 * h + cut.axis]; ok = cut.flip ? v >= cut.offset : v <= cut.offset; }
        if (ok && keep) ok = keep(h);
        mask[h] = ok ? 1 : 0;
      }
    }
    this.shownMask = mask;
    let faceHex: Uint32Array, faceNodes: Uint32Array;
    if (!mask && this.shrink === 0) {
      faceHex = m.quadHex;
      faceNodes = m.quads;
      this.shownHexes = m.numHexes;
    } else {
      const H = m.numHexes;
      const nb = this.shrink === 0 ? (this.neighbours ??= faceNeighbours(m)) : null;
      let count = 0, shown = 0;
      for (let h = 0; h < H; h++) {
        if (mask && !mask[h]) continue;
        shown++;
        for (let s = 0; s < 6; s++) {
          const o = nb ? nb[6 * h + s] : -1;
          if (o < 0 || (mask && !mask[o])) count++;
        }
      }
      faceHex = new Uint32Array(count);
      faceNodes = new Uint32Array(4 * count);
      let f = 0;
      for (let h = 0; h < H; h++) {
        if (mask && !mask[h]) continue;
        for (let s = 0; s < 6; s++) {
          const o = nb ? nb[6 * h + s] : -1;
          if (!(o < 0 || (mask && !mask[o]))) continue;
          faceHex[f] = h;
          const c = HEX_FACES[s];
          for (let k = 0; k < 4; k++) faceNodes[4 * f + k] = m.hexes[8 * h + c[k]];
          f++;
        }
      }
      this.shownHexes = shown;
    }
    this.faceHex = faceHex;
    this.faceNodes = faceNodes;
    const F = faceHex.length;
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(12 * F), 3));
    g.setAttribute("color", new THREE.BufferAttribute(new Uint8Array(12 * F), 3, true));
    const corner = new Uint8Array(8 * F);
    for (let f = 0; f < F; f++) corner.set([0, 0, 1, 0, 1, 1, 0, 1], 8 * f);
    g.setAttribute("corner", new THREE.BufferAttribute(corner, 2));
    const index = new Uint32Array(6 * F);
    for (let f = 0; f < F; f++) { const b = 4 * f; index.set([b, b + 1, b + 2, b, b + 2, b + 3], 6 * f); }
    g.setIndex(new THREE.BufferAttribute(index, 1));
    this.geometry.dispose();
    this.geometry = g;
    this.object.geometry = g;
    this.timings.faces = performance.now() - t0;
    this.writePositions();
    this.writeColors();
  }

  private writePositions(): void {
    const m = this.mesh;
    if (!m) return;
    const t0 = performance.now();
    const attr = this.geometry.getAttribute("position") as THREE.BufferAttribute;
    const p = attr.array as Float32Array, n = m.nodes, fn = this.faceNodes, F = this.faceHex.length;
    const s = this.shrink;
    const c = s > 0 ? this.centroidsOf() : null;
    for (let f = 0; f < F; f++) {
      for (let k = 0; k < 4; k++) {
        const v = 3 * fn[4 * f + k], o = 12 * f + 3 * k;
        if (c) {
          const h = 3 * this.faceHex[f];
          p[o] = c[h] + (n[v] - c[h]) * (1 - s); p[o + 1] = c[h + 1] + (n[v + 1] - c[h + 1]) * (1 - s); p[o + 2] = c[h + 2] + (n[v + 2] - c[h + 2]) * (1 - s);
        } else { p[o] = n[v]; p[o + 1] = n[v + 1]; p[o + 2] = n[v + 2]; }
      }
    }
    attr.needsUpdate = true;
    this.geometry.computeBoundingSphere();
    this.timings.positions = performance.now() - t0;
  }

  private writeColors(): void {
    const t0 = performance.now();
    const attr = this.geometry.getAttribute("color") as THREE.BufferAttribute | undefined;
    if (!attr) return;
    const a = attr.array as Uint8Array, F = this.faceHex.length, hc = this.hexColors;
    const br = Math.round(this.baseColor.r * 255), bg = Math.round(this.baseColor.g * 255), bb = Math.round(this.baseColor.b * 255);
    for (let f = 0; f < F; f++) {
      let r = br, g = bg, b = bb;
      if (hc) { const h = 3 * this.faceHex[f]; r = hc[h]; g = hc[h + 1]; b = hc[h + 2]; }
      for (let k = 0; k < 4; k++) { const o = 12 * f + 3 * k; a[o] = r; a[o + 1] = g; a[o + 2] = b; }
    }
    attr.needsUpdate = true;
    this.timings.colors = performance.now() - t0;
  }
}
