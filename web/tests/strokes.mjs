// The test strokes of the JS tests, shared by the browser tests (web/tests/) and the WASM tests
// (wasm/tests/): one stroke generator, not one per test folder. Screen coordinates (y down,
// CSS pixels). Deterministic for a seed (rng).

// Small deterministic PRNG (mulberry32), so every run draws the same strokes.
export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// The test strokes' shapes, on screen (y down), unit half-size. The first four as before; the
// others follow the engine's built-in clean forms (core/vocabulary.cpp, y flipped): a regular
// hexagon with a corner east, the pentagram's ten-corner outline (and the pentagram itself,
// as people draw it), the classic heart curve from its notch, a line and an arrow (tail, tip,
// barb, tip, barb) along +x, and a handwritten word (cursive loops along a line).
const VERTS = {
  square: [[-1, -1], [1, -1], [1, 1], [-1, 1]],
  diamond: [[0, -1], [0.7, 0], [0, 1], [-0.7, 0]],  // diagonals unequal: a right-angled rhombus is a square turned 45 degrees
  // Equilateral, apex up, like the engine's prototype: bbox 2 wide, sqrt(3) high.
  triangle: [[0, -Math.sqrt(3) / 2], [1, Math.sqrt(3) / 2], [-1, Math.sqrt(3) / 2]],
};
const polar = (deg, r = 1) => [r * Math.cos((deg * Math.PI) / 180), -r * Math.sin((deg * Math.PI) / 180)];
VERTS.hexagon = Array.from({ length: 6 }, (_, k) => polar(60 * k));
VERTS.star = Array.from({ length: 10 }, (_, k) => polar(90 + 36 * k, k % 2 ? 0.381966 : 1));
VERTS.pentagram = Array.from({ length: 5 }, (_, k) => polar(90 + 144 * k));
VERTS.heart = Array.from({ length: 96 }, (_, k) => {
  const t = (2 * Math.PI * k) / 96, sn = Math.sin(t);
  const y = 13 * Math.cos(t) - 5 * Math.cos(2 * t) - 2 * Math.cos(3 * t) - Math.cos(4 * t);
  return [sn * sn * sn, -(y + 6) / 11.5];
});
// Open paths: drawn from their first point to their last, never wrapped round.
const OPEN = {
  line: [[-1, 0], [1, 0]],
  arrow: [[-1, 0], [1, 0], [0.55, -0.25], [1, 0], [0.55, 0.25]],
  // Cursive-like handwriting ("elle"...): six loops of varied heights along a baseline, each
  // crossing itself near its top (a prolate trochoid).
  word: Array.from({ length: 241 }, (_, k) => {
    const u = k / 240, t = 2 * Math.PI * 6 * u;
    const height = 0.28 + 0.1 * Math.sin(5.3 * u * Math.PI) + (Math.floor(6 * u) % 3 === 1 ? 0.2 : 0);
    return [-1 + 2 * u + 0.1 * Math.sin(t), -height * (1 - Math.cos(t)) / 2];
  }),
};
const isOpen = (kind) => kind in OPEN;

// The segments' cumulative arc length of a polyline (closed: back to its first point).
function arcTable(v, closed) {
  const n = closed ? v.length : v.length - 1;
  const seg = Array.from({ length: n }, (_, i) => Math.hypot(v[(i + 1) % v.length][0] - v[i][0], v[(i + 1) % v.length][1] - v[i][1]));
  return { seg, total: seg.reduce((a, b) => a + b, 0) };
}
const tables = new Map();

// Point at perimeter parameter u of the ideal shape, unit half-size: any real, period 1, for
// closed shapes; clamped to [0, 1] (first to last point) for open ones.
function unitAt(kind, u) {
  const open = isOpen(kind);
  u = open ? Math.min(1, Math.max(0, u)) : ((u % 1) + 1) % 1;
  if (kind === 'circle') return [Math.cos(2 * Math.PI * u), Math.sin(2 * Math.PI * u)];
  const v = open ? OPEN[kind] : VERTS[kind];
  if (!v) throw new Error(`no test outline for "${kind}"`);
  if (!tables.has(kind)) tables.set(kind, arcTable(v, !open));
  const { seg, total } = tables.get(kind);
  let t = u * total;
  let i = 0;
  while (t > seg[i] && i < seg.length - 1) t -= seg[i++];
  const a = v[i], b = v[(i + 1) % v.length], f = Math.min(1, t / seg[i]);
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f];
}

// Where the pieces of an open path start and end, as perimeter parameters: [[0, u1], [u1, u2],
// ...], one per segment (an arrow: shaft, tip to barb, barb to tip, tip to barb). A piece drawn
// the other way round is sloppy(..., { from: u2, to: u1 }).
export function pieces(kind) {
  const v = OPEN[kind];
  if (!v) throw new Error(`"${kind}" is not an open path`);
  const { seg, total } = arcTable(v, false);
  let acc = 0;
  return seg.map((l) => [acc / total, (acc += l) / total]);
}

// Bounding box of the ideal shape of the given size (the width is `size`; a diamond, drawn
// taller than wide as people draw it, 0.7 of it).
export const dims = (kind, size) => ({ w: kind === 'diamond' ? 0.7 * size : size, h: kind === 'triangle' ? (size * Math.sqrt(3)) / 2 : size });

// A point of the unit shape turned by `angle` degrees counter-clockwise as seen on screen.
function turned([x, y], angle) {
  if (!angle) return [x, y];
  const a = (angle * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return [x * c + y * s, -x * s + y * c];
}

export function ideal(kind, cx, cy, size, n = 80, { angle = 0 } = {}) {
  const h = size / 2;
  return Array.from({ length: n }, (_, k) => {
    const p = turned(unitAt(kind, isOpen(kind) ? k / (n - 1) : k / n), angle);
    return [cx + p[0] * h, cy + p[1] * h];
  });
}

// A hand-drawn-looking stroke, the one generator of the tests' strokes. Closed shapes: wobbly
// (low-frequency radial noise), jittery, starting anywhere on the outline, in either direction,
// overshooting the start a little. Open ones (line, arrow, word): from their first point to
// their last (or the part from..to, either way), wavering a little across the path. `angle`
// turns the shape counter-clockwise as seen (degrees).
export function sloppy(kind, cx, cy, size, { rand, start, dir = 1, n = 110, from = 0, to, wobble = 0.025, angle = 0 } = {}) {
  const open = isOpen(kind);
  if (start === undefined) start = open ? 0 : rand();
  if (to === undefined) to = open ? 1 : 1.04;
  const h = size / 2;
  const phases = [rand() * 6.28, rand() * 6.28];
  const pts = [];
  for (let k = 0; k <= n; k++) {
    const s = from + (to - from) * (k / n);
    let p = unitAt(kind, start + dir * s);
    const w = wobble * (Math.sin(2 * Math.PI * 2 * s + phases[0]) + 0.5 * Math.sin(2 * Math.PI * 5 * s + phases[1]));
    p = open ? [p[0], p[1] + 0.5 * w] : [p[0] * (1 + w), p[1] * (1 + w)];
    p = turned(p, angle);
    pts.push([cx + p[0] * h + (rand() - 0.5) * 1.2, cy + p[1] * h + (rand() - 0.5) * 1.2]);
  }
  return pts;
}

// A check mark as a person draws it (y down): a short stroke down, a long one up, 60 points
// 10 ms apart, with a little wobble; at a random place (200-400 px) and size (40-100 px) unless
// cx, cy or size are given (the wobble is the same either way).
export function checkMark(seed, { cx, cy, size } = {}) {
  const r = rng(seed);
  const x0 = 200 + 200 * r(), y0 = 200 + 200 * r(), s0 = 40 + 60 * r();
  cx = cx === undefined ? x0 : cx;
  cy = cy === undefined ? y0 : cy;
  size = size === undefined ? s0 : size;
  const corners = [[-1, 0.1], [-0.45, -0.5], [1, 0.9]];
  const out = [];
  for (let i = 0; i < 60; ++i) {
    const s = (2 * i) / 59;
    const k = Math.min(Math.floor(s), 1), f = s - k;
    const x = corners[k][0] + f * (corners[k + 1][0] - corners[k][0]) + 0.02 * (r() - 0.5);
    const y = corners[k][1] + f * (corners[k + 1][1] - corners[k][1]) + 0.02 * (r() - 0.5);
    out.push([cx + size * x, cy - size * y, 10 * i]);
  }
  return out;
}

// How faceted an outline looks, as the core measures it (core/smoothness.cpp,
// sharpest_step_turn_deg): the outline ([[x, y], ...], a closed one's last point may repeat its
// first) resampled at 100 equal steps of its length, and the largest turn (degrees) between
// neighbouring steps. A smooth circle turns 3.6 degrees at each; a polygon its corners' turns.
export function sharpestStepTurnDeg(points, { closed = true, steps = 100 } = {}) {
  const pts = points.map((p) => [p[0], p[1]]);
  if (closed && pts.length > 1) pts.push(pts[0]);
  const cum = [0];
  for (let i = 1; i < pts.length; ++i) cum.push(cum[i - 1] + Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]));
  const total = cum[cum.length - 1];
  if (!(total > 0)) return 0;
  const at = [];
  for (let k = 0, i = 1; k < (closed ? steps : steps + 1); ++k) {
    const d = (total * k) / steps;
    while (i < pts.length - 1 && cum[i] < d) ++i;
    const a = cum[i] > cum[i - 1] ? (d - cum[i - 1]) / (cum[i] - cum[i - 1]) : 0;
    at.push([pts[i - 1][0] + a * (pts[i][0] - pts[i - 1][0]), pts[i - 1][1] + a * (pts[i][1] - pts[i - 1][1])]);
  }
  let sharpest = 0;
  const n = at.length;
  for (let i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
    const p = at[(i + n - 1) % n], q = at[i], r = at[(i + 1) % n];
    let d = Math.atan2(r[1] - q[1], r[0] - q[0]) - Math.atan2(q[1] - p[1], q[0] - p[0]);
    while (d > Math.PI) d -= 2 * Math.PI;
    while (d < -Math.PI) d += 2 * Math.PI;
    sharpest = Math.max(sharpest, (Math.abs(d) * 180) / Math.PI);
  }
  return sharpest;
}
