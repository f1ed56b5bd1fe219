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

/** Short tick label: 4 significant digits at most. */
function tick(v: number): string {
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-2 || a >= 1e4) ? v.toExponential(1) : String(Number(v.toPrecision(3)));
}

/**
 * Histogram of the defined values in n bins over the values' range joined
 * with the colour range [lo, hi]; bars coloured as the elements are, the
 * threshold marked; axes: x the value (ticks at both ends and the middle), y
 * the number of elements (square-root scale, so single bad elements show;
 * ticks at the tallest bar's count and a quarter of it). Returns
 * {bins, x0, x1}: the counts and the binned range.
 */
export function drawHistogram(canvas: HTMLCanvasElement, values: Float32Array, lo: number, hi: number, n: number, threshold: number | null): { bins: number[]; x0: number; x1: number } {
  let x0 = lo, x1 = hi;
  for (let i = 0; i < values.length; i++) { const v = values[i]; if (defined(v)) { if (v < x0) x0 = v; if (v > x1) x1 = v; } }
  const bins = new Array(n).fill(0);
  const span = x1 > x0 ? x1 - x0 : 1;
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (!defined(v)) continue;
    bins[Math.min(n - 1, Math.max(0, Math.floor((v - x0) / span * n)))]++;
  }
  const g = canvas.getContext("2d")!;
  const W = canvas.width, H = canvas.height;
  const L = 30, B = 16, T = 8, R = 6; // margins: y labels, x labels
  const w = W - L - R, h = H - B - T;
  g.clearRect(0, 0, W, H);
  const top = Math.max(1, ...bins);
  const c = [0, 0, 0];
  const cspan = hi > lo ? hi - lo : 1;
  bins.forEach((b, i) => {
    colorAt((x0 + ((i + 0.5) / n) * span - lo) / cspan, c);
    g.fillStyle = `rgb(${c[0]},${c[1]},${c[2]})`;
    const bh = b ? Math.max(1, Math.sqrt(b / top) * h) : 0;
    g.fillRect(L + (i * w) / n + 0.5, T + h - bh, w / n - 1, bh);
  });
  // Axes, ticks, labels.
  g.strokeStyle = "#8a96a6"; g.fillStyle = "#aeb9c7"; g.lineWidth = 1;
  g.font = "10px system-ui, sans-serif";
  g.beginPath(); g.moveTo(L - 0.5, T); g.lineTo(L - 0.5, T + h + 0.5); g.lineTo(L + w, T + h + 0.5); g.stroke();
  g.textAlign = "right"; g.textBaseline = "middle";
  for (const cnt of [top, Math.round(top / 4)]) {
    if (cnt < 1 || (cnt === Math.round(top / 4) && top < 4)) continue;
    const y = T + h - Math.sqrt(cnt / top) * h;
    g.fillText(String(cnt), L - 3, y);
    g.beginPath(); g.moveTo(L - 3, y + 0.5); g.lineTo(L, y + 0.5); g.stroke();
  }
  g.fillText("0", L - 3, T + h);
  g.textBaseline = "top";
  [[x0, "left"], [(x0 + x1) / 2, "center"], [x1, "right"]].forEach(([v, align]) => {
    const x = L + (((v as number) - x0) / span) * w;
    g.textAlign = align as CanvasTextAlign;
    g.fillText(tick(v as number), x, T + h + 3);
    g.beginPath(); g.moveTo(Math.round(x) + 0.5, T + h); g.lineTo(Math.round(x) + 0.5, T + h + 3); g.stroke();
  });
  // The colour range's ends, dashed, where they are inside the binned range.
  g.setLineDash([2, 2]); g.strokeStyle = "#dde3ea88";
  for (const v of [lo, hi]) {
    if (v <= x0 || v >= x1) continue;
    const x = Math.round(L + ((v - x0) / span) * w) + 0.5;
    g.beginPath(); g.moveTo(x, T); g.lineTo(x, T + h); g.stroke();
  }
  g.setLineDash([]);
  if (threshold !== null && isFinite(threshold)) {
    const x = L + ((threshold - x0) / span) * w;
    g.fillStyle = "#ff3b3b";
    g.fillRect(Math.round(x) - 1, T, 2, h);
  }
  return { bins, x0, x1 };
}
