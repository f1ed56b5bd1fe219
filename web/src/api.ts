// The API client of `femesh serve` (docs/server.md): JSON requests and the
// binary buffers (FMSH, FSRF, FQLT) viewed in place as typed arrays.

export type Vec3 = [number, number, number];

export interface VertexDesc { id: number; position: Vec3; locked: boolean }
export interface BlockDesc { id: number; vertices: number[]; divisions: Vec3 }
export interface FaceDesc { block: number; side: number; vertices: number[]; exterior: boolean; neighbours: number[] }
export interface ChainDesc { edge: [number, number]; divisions: number; grading: number; num_edges: number; orientable: boolean }
export interface Diagnostic { severity: "error" | "warning"; item: string; message: string }
export interface Blocks {
  vertices: VertexDesc[]; blocks: BlockDesc[]; faces: FaceDesc[]; chains: ChainDesc[];
  diagnostics: Diagnostic[]; valid: boolean; hexes: number;
}
export interface Change {
  action: string; part: string; revision: number; merged?: boolean; cursor: number; num_states: number;
  can_undo: boolean; can_redo: boolean; valid: boolean; diagnostics: Diagnostic[]; blocks: Blocks;
}
export interface HistoryReply {
  part: string; revision: number; cursor: number; num_states: number; can_undo: boolean; can_redo: boolean;
  steps: { edits: Record<string, unknown>[]; gesture?: string }[];
}
export interface MetricSummary { acceptable: [number, number] | null; min: number; max: number; mean: number; num_outside_acceptable: number; num_undefined: number }
export interface QualitySummary { metrics: Record<string, MetricSummary>; num_hexes: number; num_invalid: number; [k: string]: unknown }
export interface BuildReply {
  part: string; draft: boolean; cached: boolean; revision: number; seconds: number; phases: Record<string, number>;
  mesh: { nodes: number; hexes: number; surface_nodes: number; boundary_quads: number; exterior_block_faces: number; buffer_bytes: number };
  quality: QualitySummary; warnings: unknown[];
}
export interface BuildStatus { running: boolean; part?: string; draft?: boolean; phase?: string; elapsed?: number; revision?: number }
export interface SetsReply {
  part: string; revision: number;
  node_sets: { name: string; count: number; nodes: number[] }[];
  element_sets: { name: string; count: number; hexes: number[] }[];
  surfaces: { name: string; count: number; faces: [number, number][] }[];
  errors: { set: string; message: string }[];
}
export type ModelDef = Record<string, unknown[]> & {
  node_sets: NodeSetDef[]; boundaries: BoundaryDef[]; steps: StepDef[]; materials: unknown[];
};
export interface NodeSetDef {
  name: string; part?: string;
  block_face?: { block: number; side: number };
  box?: { min: Vec3; max: Vec3; surface_only?: boolean };
  sphere?: { centre: Vec3; radius: number; surface_only?: boolean };
  frustum?: { planes: [number, number, number, number][]; surface_only?: boolean };
  nearest?: { point: Vec3 };
  ids?: number[]; union?: string[]; difference?: string[];
}
export interface BoundaryDef { part?: string; node_set: string; dofs: [number, number]; value?: number }
export interface ForceDef { part?: string; node_set: string; total: Vec3; distribution?: "equal" | "area" }
export interface StepDef { name: string; boundaries?: BoundaryDef[]; forces?: ForceDef[]; pressures?: unknown[]; [k: string]: unknown }

/** An error reply of the server: status and its `error` message. */
export class ApiError extends Error {
  constructor(public status: number, message: string) { super(message); }
}

async function check(r: Response): Promise<Response> {
  if (r.ok) return r;
  let msg = `${r.status} ${r.statusText}`;
  try { const j = await r.json(); if (j && j.error) msg = j.error; } catch { /* not JSON */ }
  throw new ApiError(r.status, msg);
}

export async function getJson<T>(path: string): Promise<T> {
  return (await check(await fetch(path))).json() as Promise<T>;
}

export async function sendJson<T>(method: "POST" | "PUT", path: string, body: unknown): Promise<T> {
  const r = await fetch(path, { method, headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  return (await check(r)).json() as Promise<T>;
}

/** GET that resolves to null on a 404 (an endpoint this server does not have yet). */
export async function getOptional<T>(path: string): Promise<T | null> {
  try { return await getJson<T>(path); } catch (e) {
    if (e instanceof ApiError && e.status === 404) return null;
    throw e;
  }
}

export function query(params: Record<string, string | number | boolean | undefined>): string {
  const q = Object.entries(params).filter(([, v]) => v !== undefined && v !== "" && v !== false)
    .map(([k, v]) => `${k}=${encodeURIComponent(v === true ? "1" : String(v))}`);
  return q.length ? "?" + q.join("&") : "";
}

// ---- binary buffers -------------------------------------------------------

export interface MeshBuffer {
  numNodes: number; numHexes: number; numQuads: number; draft: boolean; revision: number;
  nodes: Float32Array; hexes: Uint32Array; hexBlock: Int32Array; quads: Uint32Array; quadHex: Uint32Array;
  bytes: number;
  /** False when the request that fetched it built it (X-Femesh-Cached: 0). */
  cached?: boolean;
}

function header(buf: ArrayBuffer, magic: string): Uint32Array {
  if (buf.byteLength < 32) throw new Error(`${magic}: buffer too short`);
  const h = new Uint32Array(buf, 0, 8);
  const m = String.fromCharCode(...new Uint8Array(buf, 0, 4));
  if (m !== magic) throw new Error(`expected a ${magic} buffer, got "${m}"`);
  if (h[1] !== 1) throw new Error(`${magic}: unknown layout version ${h[1]}`);
  return h;
}

export function parseMesh(buf: ArrayBuffer, revision = -1): MeshBuffer {
  const h = header(buf, "FMSH");
  const [nN, nH, nQ] = [h[2], h[3], h[4]];
  let at = h[5];
  const expect = at + 4 * (3 * nN + 9 * nH + 5 * nQ);
  if (buf.byteLength !== expect) throw new Error(`FMSH: ${buf.byteLength} bytes, expected ${expect}`);
  const nodes = new Float32Array(buf, at, 3 * nN); at += 12 * nN;
  const hexes = new Uint32Array(buf, at, 8 * nH); at += 32 * nH;
  const hexBlock = new Int32Array(buf, at, nH); at += 4 * nH;
  const quads = new Uint32Array(buf, at, 4 * nQ); at += 16 * nQ;
  const quadHex = new Uint32Array(buf, at, nQ);
  return { numNodes: nN, numHexes: nH, numQuads: nQ, draft: (h[6] & 1) === 1, revision, nodes, hexes, hexBlock, quads, quadHex, bytes: buf.byteLength };
}

export interface SurfaceBuffer { points: Float32Array; triangles: Uint32Array }

export function parseSurface(buf: ArrayBuffer): SurfaceBuffer {
  const h = header(buf, "FSRF");
  const at = h[5];
  return { points: new Float32Array(buf, at, 3 * h[2]), triangles: new Uint32Array(buf, at + 12 * h[2], 3 * h[3]) };
}

export interface QualityBuffer { values: Float32Array; metricIndex: number }

export function parseQuality(buf: ArrayBuffer): QualityBuffer {
  const h = header(buf, "FQLT");
  return { values: new Float32Array(buf, h[5], h[2]), metricIndex: h[3] };
}

// ---- endpoints ------------------------------------------------------------

/** The part the page edits ("" = the first); every part-wise request carries it. */
export const session = { part: "" };
const withPart = <T extends object>(o: T): T & { part?: string } => (session.part ? { ...o, part: session.part } : o);
const q = (params: Record<string, string | number | boolean | undefined>) => query(withPart(params));

/** A mesh's revision as a query value (none for a mesh of an unknown revision). */
const rev = (r?: number) => (r !== undefined && Number.isInteger(r) && r >= 0 ? r : undefined);

/** A 409: the build of that revision is no longer on the server (the page has moved on). */
export const isStale = (e: unknown) => e instanceof ApiError && e.status === 409;

export const api = {
  project: () => getJson<{ revision: number; file: string; root: string; project: any; description: any }>("/api/project"),
  edit: (edit: Record<string, unknown>, gesture?: string) =>
    sendJson<Change>("POST", "/api/edit", withPart(gesture ? { ...edit, gesture } : edit)),
  undo: () => sendJson<Change>("POST", "/api/undo", withPart({})),
  redo: () => sendJson<Change>("POST", "/api/redo", withPart({})),
  history: () => getJson<HistoryReply>("/api/history" + q({})),
  blocks: (part?: string) => getJson<{ part: string; revision: number; parts: string[]; valid: boolean; diagnostics: Diagnostic[]; blocks: Blocks }>(
    "/api/blocks" + query({ part: part ?? session.part })),
  build: (draft: boolean) => sendJson<BuildReply>("POST", "/api/build", withPart({ draft })),
  buildStatus: () => getOptional<BuildStatus>("/api/build/status"),
  async mesh(draft: boolean): Promise<MeshBuffer> {
    const r = await check(await fetch("/api/mesh" + q({ draft })));
    const rev = Number(r.headers.get("X-Femesh-Revision") ?? -1);
    const m = parseMesh(await r.arrayBuffer(), rev);
    m.cached = r.headers.get("X-Femesh-Cached") !== "0";
    return m;
  },
  /**
   * A build and its mesh buffer, asked for side by side: the server builds
   * once (GET /api/mesh waits for the build POST /api/build runs and takes it
   * from the cache), and the buffer's request does not wait for the build's
   * reply. Times in ms from the start: the build's reply, the mesh received.
   */
  async built(draft: boolean): Promise<{ build: BuildReply; mesh: MeshBuffer; buildMs: number; meshMs: number }> {
    const t0 = performance.now();
    let buildMs = 0, meshMs = 0;
    const [build, mesh] = await Promise.all([
      api.build(draft).then((b) => { buildMs = performance.now() - t0; return b; }),
      api.mesh(draft).then((m) => { meshMs = performance.now() - t0; return m; }),
    ]);
    // Built now when either request built it (the other then found it cached).
    return { build: { ...build, cached: build.cached && mesh.cached !== false }, mesh, buildMs, meshMs };
  },
  async surface(part?: string): Promise<SurfaceBuffer | null> {
    const r = await fetch("/api/surface" + query({ part: part ?? session.part }));
    if (r.status === 404) return null;
    return parseSurface(await (await check(r)).arrayBuffer());
  },
  // `revision` (the X-Femesh-Revision of a mesh drawn): that build's values,
  // from the server's cache only; a 409 when it is gone (a newer mesh follows).
  async quality(metric: string, draft: boolean, revision?: number): Promise<QualityBuffer> {
    const r = await check(await fetch("/api/quality" + q({ metric, draft, revision: rev(revision) })));
    return parseQuality(await r.arrayBuffer());
  },
  qualitySummary: (draft: boolean, revision?: number) =>
    getJson<{ part: string; draft: boolean; revision: number; quality: QualitySummary; metrics: string[] }>("/api/quality/summary" + q({ draft, revision: rev(revision) })),
  model: () => getJson<{ revision: number; model: ModelDef; parts: string[] }>("/api/model"),
  putModel: (model: unknown) => sendJson<Change>("PUT", "/api/model", model),
  sets: (draft: boolean, revision?: number) => getOptional<SetsReply>("/api/sets" + q({ draft, revision: rev(revision) })),
  materials: () => getOptional<{ part: string; materials: Record<string, unknown> | null }>("/api/materials" + q({})),
  putMaterials: (materials: Record<string, unknown> | null) =>
    sendJson<Change & { summary?: unknown }>("PUT", "/api/materials", withPart({ materials })),
  save: (path: string) => sendJson<{ saved: string }>("POST", "/api/save", { path }),
  exportTo: (path: string) => sendJson<{ exported: string; build?: "none" | "current" | "built"; build_seconds: number }>("POST", "/api/export", { path }),
};
