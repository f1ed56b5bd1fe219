// Colour map (viridis, 9 control points, linear between them), the legend and
// the histogram. The legend is drawn with the same function the elements use.

const VIRIDIS: [number, number, number][] = [
  [68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141],
  [39, 173, 129], [92, 200, 99], [170, 220, 50], [253, 231, 37],
];
export const UNDEFINED_RGB: [number, number, number] = [150, 150, 150];

/** RGB (0..255) of t in [0, 1]. */
export function colorAt(t: number, out: Uint8Array | number[] = [0, 0, 0], at = 0): Uint8Array | number[] {
  if (!isFinite(t)) { out[at] = UNDEFINED_RGB[0]; out[at + 1] = UNDEFINED_RGB[1]; out[at + 2] = UNDEFINED_RGB[2]; return out; }
  const x = Math.max(0, Math.min(1, t)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(x)), f = x - i;
  const a = VIRIDIS[i], b = VIRIDIS[i + 1];
  out[at] = Math.round(a[0] + f * (b[0] - a[0]));
  out[at + 1] = Math.round(a[1] + f * (b[1] - a[1]));
  out[at + 2] = Math.round(a[2] + f * (b[2] - a[2]));
  return out;
}

/** A defined value: not NaN and not Verdict's 1e30. */
export const defined = (v: number): boolean => Number.isFinite(v) && Math.abs(v) < 1e29;

export function valueRange(values: Float32Array): [number, number] {
  let lo = Infinity, hi = -Infinity;
  for (let i = 0; i < values.length; i++) { const v = values[i]; if (defined(v)) { if (v < lo) lo = v; if (v > hi) hi = v; } }
  if (lo > hi) return [0, 1];
  return [lo, hi];
}

/** RGB per hex (Uint8, 3 per hex) for values mapped over [lo, hi]. */
export function colorsFor(values: Float32Array, lo: number, hi: number): Uint8Array {
  const out = new Uint8Array(3 * values.length);
  const span = hi > lo ? hi - lo : 1;
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    colorAt(defined(v) ? (v - lo) / span : NaN, out, 3 * i);
  }
  return out;
}

/** Draws the legend gradient (left = lo, right = hi) into a canvas. */
export function drawLegend(canvas: HTMLCanvasElement): void {
  const g = canvas.getContext("2d")!;
  const w = canvas.width, h = canvas.height;
  const c = [0, 0, 0];
  for (let x = 0; x < w; x++) {
    colorAt(w > 1 ? x / (w - 1) : 0, c);
    g.fillStyle = `rgb(${c[0]},${c[1]},${c[2]})`;
    g.fillRect(x, 0, 1, h);
  }
}

/** Histogram of the defined values in n bins over [lo, hi]; bars coloured by the map, the threshold marked. */
export function drawHistogram(canvas: HTMLCanvasElement, values: Float32Array, lo: number, hi: number, n: number, threshold: number | null): number[] {
  const bins = new Array(n).fill(0);
  const span = hi > lo ? hi - lo : 1;
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (!defined(v)) continue;
    bins[Math.min(n - 1, Math.max(0, Math.floor((v - lo) / span * n)))]++;
  }
  const g = canvas.getContext("2d")!;
  const w = canvas.width, h = canvas.height;
  g.clearRect(0, 0, w, h);
  const top = Math.max(1, ...bins);
  const c = [0, 0, 0];
  bins.forEach((b, i) => {
    colorAt((i + 0.5) / n, c);
    g.fillStyle = `rgb(${c[0]},${c[1]},${c[2]})`;
    const bh = b ? Math.max(1, Math.sqrt(b / top) * (h - 2)) : 0; // sqrt scale: small bins stay visible
    g.fillRect((i * w) / n + 0.5, h - bh, w / n - 1, bh);
  });
  if (threshold !== null && isFinite(threshold)) {
    const x = ((threshold - lo) / span) * w;
    g.fillStyle = "#ff3b3b";
    g.fillRect(Math.round(x) - 1, 0, 2, h);
  }
  return bins;
}
