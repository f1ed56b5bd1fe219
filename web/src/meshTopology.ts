// Hex mesh topology the viewer needs to show a subset of the elements (cutting
// plane, threshold): the hex across each of the 6 faces, found once per mesh
// with an open-addressing hash table over typed arrays (no strings, no Map).
import type { MeshBuffer } from "./api";

/** The 6 faces of a VTK hexahedron (sides u0 u1 v0 v1 w0 w1), outward. */
export const HEX_FACES = [
  [0, 4, 7, 3], [1, 2, 6, 5], [0, 1, 5, 4], [3, 7, 6, 2], [0, 3, 2, 1], [4, 5, 6, 7],
];

/** neighbour[6h + s] = the hex across side s of hex h, or -1 (boundary). */
export function faceNeighbours(mesh: MeshBuffer): Int32Array {
  const H = mesh.numHexes, F = 6 * H, hx = mesh.hexes;
  const nb = new Int32Array(F).fill(-1);
  let size = 1;
  while (size < 2 * F) size <<= 1;
  const mask = size - 1;
  const table = new Int32Array(size).fill(-1);
  const key = new Uint32Array(3 * F); // the 3 smallest corner ids of each face identify it
  const corners = new Uint8Array(HEX_FACES.flat());
  for (let f = 0; f < F; f++) {
    const h = (f / 6) | 0, base = 8 * h, o = 4 * (f - 6 * h);
    let a = hx[base + corners[o]], b = hx[base + corners[o + 1]], c = hx[base + corners[o + 2]], d = hx[base + corners[o + 3]], t;
    // sorting network for 4; the 3 smallest ids identify the face
    if (a > b) { t = a; a = b; b = t; }
    if (c > d) { t = c; c = d; d = t; }
    if (a > c) { t = a; a = c; c = t; }
    if (b > d) { t = b; b = d; d = t; }
    if (b > c) { t = b; b = c; c = t; }
    key[3 * f] = a; key[3 * f + 1] = b; key[3 * f + 2] = c;
    // murmur3's finaliser over a combination of the 3 ids: the low bits well mixed
    let x = Math.imul(a, 0x9e3779b1) ^ Math.imul(b + 0x7f4a7c15, 0x85ebca77) ^ Math.imul(c + 0x165667b1, 0xc2b2ae3d);
    x ^= x >>> 16; x = Math.imul(x, 0x85ebca6b); x ^= x >>> 13; x = Math.imul(x, 0xc2b2ae35); x ^= x >>> 16;
    let slot = x & mask;
    for (;;) {
      const g = table[slot];
      if (g === -1) { table[slot] = f; break; }
      if (g >= 0 && key[3 * g] === a && key[3 * g + 1] === b && key[3 * g + 2] === c) {
        nb[f] = (g / 6) | 0; nb[g] = h; table[slot] = -2; // matched: the slot stays taken (a face has at most 2 hexes)
        break;
      }
      slot = (slot + 1) & mask;
    }
  }
  return nb;
}

/** The centroid of every hex. */
export function hexCentroids(mesh: MeshBuffer): Float32Array {
  const H = mesh.numHexes, c = new Float32Array(3 * H), n = mesh.nodes, hx = mesh.hexes;
  for (let h = 0; h < H; h++) {
    let x = 0, y = 0, z = 0;
    for (let k = 0; k < 8; k++) { const v = 3 * hx[8 * h + k]; x += n[v]; y += n[v + 1]; z += n[v + 2]; }
    c[3 * h] = x / 8; c[3 * h + 1] = y / 8; c[3 * h + 2] = z / 8;
  }
  return c;
}

/** Marks the mesh's surface nodes: those of the boundary quads. */
export function surfaceNodes(mesh: MeshBuffer): Uint8Array {
  const m = new Uint8Array(mesh.numNodes);
  for (let i = 0; i < mesh.quads.length; i++) m[mesh.quads[i]] = 1;
  return m;
}
