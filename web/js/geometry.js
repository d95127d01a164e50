// Pure helpers on point lists. A point is [x, y] or [x, y, t]; lists are plain arrays so that
// everything here can be unit-tested in node and serialised as is.

export const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

export function pathLength(pts) {
  let len = 0;
  for (let i = 1; i < pts.length; i++) len += dist(pts[i - 1], pts[i]);
  return len;
}

export function bbox(pts) {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const p of pts) {
    if (p[0] < minX) minX = p[0];
    if (p[0] > maxX) maxX = p[0];
    if (p[1] < minY) minY = p[1];
    if (p[1] > maxY) maxY = p[1];
  }
  return { minX, minY, maxX, maxY, w: maxX - minX, h: maxY - minY };
}

// n points evenly spaced by arc length, first and last points kept.
export function resample(pts, n) {
  if (pts.length === 0 || n < 1) return [];
  if (pts.length === 1 || n === 1) return Array.from({ length: n }, () => [pts[0][0], pts[0][1]]);
  const total = pathLength(pts);
  if (total === 0) return Array.from({ length: n }, () => [pts[0][0], pts[0][1]]);
  const out = [[pts[0][0], pts[0][1]]];
  const step = total / (n - 1);
  let seg = 1, segStart = 0; // arc length at pts[seg - 1]
  for (let k = 1; k < n - 1; k++) {
    const target = k * step;
    while (seg < pts.length - 1 && segStart + dist(pts[seg - 1], pts[seg]) < target) {
      segStart += dist(pts[seg - 1], pts[seg]);
      seg++;
    }
    const a = pts[seg - 1], b = pts[seg];
    const d = dist(a, b);
    const u = d > 0 ? Math.min(1, Math.max(0, (target - segStart) / d)) : 0;
    out.push([a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u]);
  }
  out.push([pts[pts.length - 1][0], pts[pts.length - 1][1]]);
  return out;
}

// Joins the strokes of a multi-stroke shape into one path, flipping a stroke when its far
// end is the one that meets the path so far (people draw the second half of a shape in
// either direction).
export function concatStrokes(strokes) {
  const out = [];
  for (const s of strokes) {
    if (!s.length) continue;
    let seq = s;
    if (out.length) {
      const end = out[out.length - 1];
      if (dist(end, s[s.length - 1]) < dist(end, s[0])) seq = [...s].reverse();
    } else if (strokes.length > 1) {
      // Orient the first stroke so that its end meets the second stroke.
      const next = strokes[1];
      if (next && next.length) {
        const dEnd = Math.min(dist(s[s.length - 1], next[0]), dist(s[s.length - 1], next[next.length - 1]));
        const dStart = Math.min(dist(s[0], next[0]), dist(s[0], next[next.length - 1]));
        if (dStart < dEnd) seq = [...s].reverse();
      }
    }
    for (const p of seq) out.push([p[0], p[1]]);
  }
  return out;
}

const isClosedList = (pts) => pts.length > 2 && dist(pts[0], pts[pts.length - 1]) < 1e-6;

// Reorders a shape's points (and the matching sigma list) so that it starts where the raw
// stroke starts and runs in the same direction: the blend is point-wise, and a shape that
// starts on the other side would be blended into a knot.
export function alignShape(raw, shape, sigma) {
  const n = shape.length;
  const closed = isClosedList(shape);
  const rawN = resample(raw, n);
  const cost = (pts) => {
    let c = 0;
    for (let i = 0; i < n; i++) c += dist(pts[i], rawN[i]);
    return c;
  };
  const candidates = [];
  if (closed) {
    const ring = shape.slice(0, -1);
    let k = 0, best = Infinity;
    ring.forEach((p, i) => {
      const d = dist(p, raw[0]);
      if (d < best) { best = d; k = i; }
    });
    for (const dir of [1, -1]) {
      const idx = ring.map((_, i) => (((k + dir * i) % ring.length) + ring.length) % ring.length);
      idx.push(idx[0]);
      candidates.push(idx);
    }
  } else {
    const fwd = shape.map((_, i) => i);
    candidates.push(fwd, [...fwd].reverse());
  }
  let bestIdx = candidates[0], bestCost = Infinity;
  for (const idx of candidates) {
    const c = cost(idx.map((i) => shape[i]));
    if (c < bestCost) { bestCost = c; bestIdx = idx; }
  }
  return {
    points: bestIdx.map((i) => [shape[i][0], shape[i][1]]),
    sigma: sigma ? bestIdx.map((i) => [sigma[i][0], sigma[i][1]]) : null,
    raw: rawN,
  };
}

// n points evenly spaced by arc length along an open path, with per-point values (sigma)
// interpolated alongside; corners of the path between samples are cut, so this is for blends
// only, never for the clean shape itself.
function resampleWithValues(pts, values, n) {
  const lens = [0];
  for (let i = 1; i < pts.length; i++) lens.push(lens[i - 1] + dist(pts[i - 1], pts[i]));
  const total = lens[lens.length - 1];
  const out = [], vals = values ? [] : null;
  let seg = 1;
  for (let k = 0; k < n; k++) {
    const target = n > 1 ? (total * k) / (n - 1) : 0;
    while (seg < pts.length - 1 && lens[seg] < target) seg++;
    const a = pts[seg - 1], b = pts[seg];
    const d = lens[seg] - lens[seg - 1];
    const u = d > 0 ? Math.min(1, Math.max(0, (target - lens[seg - 1]) / d)) : 0;
    out.push([a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u]);
    if (vals) {
      const va = values[seg - 1], vb = values[seg];
      vals.push([va[0] + (vb[0] - va[0]) * u, va[1] + (vb[1] - va[1]) * u]);
    }
  }
  return { points: out, values: vals };
}

// The blend for open marks (lines, arrows), whose clean result is a short path of corners
// (a line's two ends; an arrow's tail, tip, barb, tip, barb). Strength 1 keeps that path
// exactly, a clean vector shape; below 1 both the path and the stroke are resampled by arc
// length and blended point by point, the path taken the way round the stroke was drawn.
export const OPEN_BLEND_POINTS = 96;
export function blendOpen(raw, path, sigma, strength) {
  const s = Math.min(1, Math.max(0, strength));
  if (s >= 1) {
    return { points: path.map((p) => [p[0], p[1]]), sigma: sigma ? sigma.map((q) => [q[0], q[1]]) : null };
  }
  const n = OPEN_BLEND_POINTS;
  const rawN = resample(raw, n);
  const fwd = resampleWithValues(path, sigma, n);
  const rev = resampleWithValues([...path].reverse(), sigma ? [...sigma].reverse() : null, n);
  const cost = (r) => r.points.reduce((c, p, i) => c + dist(p, rawN[i]), 0);
  const best = cost(fwd) <= cost(rev) ? fwd : rev;
  const pts = best.points.map((p, i) => [rawN[i][0] + (p[0] - rawN[i][0]) * s, rawN[i][1] + (p[1] - rawN[i][1]) * s]);
  return { points: pts, sigma: best.values };
}

// strength 0 = the stroke as drawn (resampled), 1 = the clean shape.
export function blend(raw, shape, sigma, strength) {
  const s = Math.min(1, Math.max(0, strength));
  const a = alignShape(raw, shape, sigma);
  const pts = a.points.map((p, i) => [a.raw[i][0] + (p[0] - a.raw[i][0]) * s, a.raw[i][1] + (p[1] - a.raw[i][1]) * s]);
  if (isClosedList(shape) && pts.length > 2) pts[pts.length - 1] = [pts[0][0], pts[0][1]];
  return { points: pts, sigma: a.sigma };
}

// Distance from p to the polyline pts.
export function distanceToPolyline(p, pts) {
  let best = Infinity;
  for (let i = 1; i < pts.length; i++) {
    const a = pts[i - 1], b = pts[i];
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const l2 = dx * dx + dy * dy;
    const u = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(a[0] + u * dx - p[0], a[1] + u * dy - p[1]));
  }
  if (pts.length === 1) best = dist(p, pts[0]);
  return best;
}

export const isFinitePoint = (p) => Array.isArray(p) && p.length >= 2 && Number.isFinite(p[0]) && Number.isFinite(p[1]);
