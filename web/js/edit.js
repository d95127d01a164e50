// Editing the drawing: hit testing, each item's frame, and the transforms of the select tool
// (move, resize, rotate, an open mark's ends), duplicate and restyle. Pure functions on plain
// items (see drawing.js), never mutating one: an edit returns new items, so the undo history
// stays a list of old item lists. Coordinates are the canvas's (world) CSS pixels, y down;
// angles are degrees counter-clockwise as seen, like the engine's angleDeg.
import { bbox, distanceToPolyline } from './geometry.js';

// The style choices: the theme's ink (null: dark on light, light on dark) and six colours
// chosen to keep at least 3.4:1 contrast on both the light and the dark canvas; three widths.
export const PALETTE = [
  { name: 'ink', color: null },
  { name: 'red', color: '#e03131' },
  { name: 'orange', color: '#d9480f' },
  { name: 'green', color: '#2f9e44' },
  { name: 'teal', color: '#0c8599' },
  { name: 'blue', color: '#1c7ed6' },
  { name: 'violet', color: '#845ef7' },
];
export const WIDTHS = [
  { name: 'thin', width: 1.5 },
  { name: 'medium', width: 2.5 },
  { name: 'bold', width: 5 },
];
export const DEFAULT_WIDTH = 2.5;
export const widthOf = (it) => (Number.isFinite(it.width) ? it.width : DEFAULT_WIDTH);

const RAD = Math.PI / 180;

// p turned by deg counter-clockwise as seen on a y-down screen.
export function turn(p, deg) {
  if (!deg) return [p[0], p[1]];
  const a = deg * RAD, c = Math.cos(a), s = Math.sin(a);
  return [p[0] * c + p[1] * s, -p[0] * s + p[1] * c];
}

// (-180, 180]
export const normAngle = (deg) => {
  const d = ((((deg + 180) % 360) + 360) % 360) - 180;
  return d === -180 ? 180 : d;
};

// Items never change once made, so what is derived from their points is computed once each.
const boundsCache = new WeakMap();
const frameCache = new WeakMap();

export function itemBounds(it) {
  let b = boundsCache.get(it);
  if (!b) boundsCache.set(it, (b = bbox(it.points)));
  return b;
}

// An item's frame: its box in its own turn (a shape's angleDeg, or the turn given to a stroke
// by the rotate handle), so that a turned square is resized along its own sides, not sheared.
// frame = { cx, cy, hw, hh, angle }: centre, half width and height along its axes, turn.
export function itemFrame(it) {
  let f = frameCache.get(it);
  if (!f) {
    f = frameAt(it, Number.isFinite(it.angleDeg) ? it.angleDeg : 0);
    // A circle has no turn of its own (the engine's is any): its box stays upright until a
    // resize has made it an ellipse, whose axes its angleDeg then follows.
    if (f.angle && it.shape === 'circle' && Math.abs(f.hw - f.hh) < 0.02 * Math.max(f.hw, f.hh)) f = frameAt(it, 0);
    frameCache.set(it, f);
  }
  return f;
}

function frameAt(it, angle) {
  let minU = Infinity, minV = Infinity, maxU = -Infinity, maxV = -Infinity;
  for (const p of it.points) {
    const [u, v] = turn(p, -angle);
    if (u < minU) minU = u;
    if (u > maxU) maxU = u;
    if (v < minV) minV = v;
    if (v > maxV) maxV = v;
  }
  const [cx, cy] = turn([(minU + maxU) / 2, (minV + maxV) / 2], angle);
  return { cx, cy, hw: (maxU - minU) / 2, hh: (maxV - minV) / 2, angle };
}

// The frame of a selection: one item's own frame, or the upright box around several.
export function selectionFrame(items) {
  if (items.length === 1) return itemFrame(items[0]);
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const it of items) {
    const b = itemBounds(it);
    minX = Math.min(minX, b.minX), minY = Math.min(minY, b.minY), maxX = Math.max(maxX, b.maxX), maxY = Math.max(maxY, b.maxY);
  }
  return { cx: (minX + maxX) / 2, cy: (minY + maxY) / 2, hw: (maxX - minX) / 2, hh: (maxY - minY) / 2, angle: 0 };
}

export const toLocal = (f, p) => turn([p[0] - f.cx, p[1] - f.cy], -f.angle);
export const fromLocal = (f, q) => {
  const p = turn(q, f.angle);
  return [p[0] + f.cx, p[1] + f.cy];
};
// nw, ne, se, sw in world coordinates (as seen when the frame is upright).
export const CORNERS = [[-1, -1], [1, -1], [1, 1], [-1, 1]];
export const frameCorners = (f) => CORNERS.map(([a, b]) => fromLocal(f, [a * f.hw, b * f.hh]));

// ---------------------------------------------------------------- hit testing

// Whether p is within r of the item's ink (its line's own half width added).
export function touches(it, p, r) {
  const b = itemBounds(it);
  const reach = r + widthOf(it) / 2;
  if (p[0] < b.minX - reach || p[0] > b.maxX + reach || p[1] < b.minY - reach || p[1] > b.maxY + reach) return false;
  return distanceToPolyline(p, it.points) <= reach;
}

// The topmost item whose ink is within tol of p (a click selects what it lands on, not what
// is under the inside of an outline).
export function hitTest(items, p, tol) {
  for (let i = items.length - 1; i >= 0; i--) if (touches(items[i], p, tol)) return items[i];
  return null;
}

// The items an eraser moved from a to b (radius r) touches: the segment is sampled finely
// enough that a stroke cannot slip between two samples.
export function touchedBySegment(items, a, b, r) {
  const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
  const n = Math.min(400, Math.max(1, Math.ceil(len / Math.max(0.5, r / 2))));
  const minX = Math.min(a[0], b[0]) - r, maxX = Math.max(a[0], b[0]) + r;
  const minY = Math.min(a[1], b[1]) - r, maxY = Math.max(a[1], b[1]) + r;
  const out = [];
  for (const it of items) {
    const bb = itemBounds(it), w = widthOf(it) / 2;
    if (bb.maxX + w < minX || bb.minX - w > maxX || bb.maxY + w < minY || bb.minY - w > maxY) continue;
    for (let k = 0; k <= n; k++) {
      const p = [a[0] + ((b[0] - a[0]) * k) / n, a[1] + ((b[1] - a[1]) * k) / n];
      if (touches(it, p, r)) {
        out.push(it);
        break;
      }
    }
  }
  return out;
}

// Items lying wholly inside the rectangle (a rubber band picks what it surrounds).
export function itemsInRect(items, rect) {
  const minX = Math.min(rect[0][0], rect[1][0]), maxX = Math.max(rect[0][0], rect[1][0]);
  const minY = Math.min(rect[0][1], rect[1][1]), maxY = Math.max(rect[0][1], rect[1][1]);
  return items.filter((it) => {
    const b = itemBounds(it);
    return b.minX >= minX && b.maxX <= maxX && b.minY >= minY && b.maxY <= maxY;
  });
}

// ---------------------------------------------------------------- open marks

// A line's two ends or an arrow's tail and tip, when the item is that clean path (at full
// strength: a line [a, b]; an arrow [tail, tip, barb, tip, barb]); null for anything else.
export function openEnds(it) {
  if (it.kind !== 'shape' || it.closed !== false) return null;
  const p = it.points;
  if (it.shape === 'line' && p.length === 2) return { tail: p[0], tip: p[1] };
  if (it.shape === 'arrow' && p.length === 5 && p[1][0] === p[3][0] && p[1][1] === p[3][1]) return { tail: p[0], tip: p[1] };
  return null;
}

const directionDeg = (a, b) => Math.atan2(-(b[1] - a[1]), b[0] - a[0]) / RAD;

// The line or arrow with one end (0 the tail, 1 the tip) moved to p. An arrow keeps its head:
// each barb as far back along the shaft and out across it as before, the two made symmetric,
// so the head stays clean whatever the new direction.
export function moveEnd(it, which, p) {
  const ends = openEnds(it);
  if (!ends) return it;
  const tail = which === 0 ? [p[0], p[1]] : ends.tail;
  const tip = which === 1 ? [p[0], p[1]] : ends.tip;
  if (tail[0] === tip[0] && tail[1] === tip[1]) return it; // a mark needs a length
  const out = { ...it, angleDeg: normAngle(directionDeg(tail, tip)) };
  delete out.sigma; // the model's uncertainty was about the shape it gave, not this one
  delete out.source;
  if (it.shape === 'line') {
    out.points = [tail, tip];
    return out;
  }
  const axes = (a, b) => {
    const l = Math.hypot(b[0] - a[0], b[1] - a[1]) || 1;
    const d = [(b[0] - a[0]) / l, (b[1] - a[1]) / l];
    return { d, n: [-d[1], d[0]] };
  };
  const old = axes(ends.tail, ends.tip);
  const head = [it.points[2], it.points[4]].map((q) => {
    const r = [q[0] - ends.tip[0], q[1] - ends.tip[1]];
    return { back: -(r[0] * old.d[0] + r[1] * old.d[1]), side: r[0] * old.n[0] + r[1] * old.n[1] };
  });
  const back = (head[0].back + head[1].back) / 2;
  const side = (Math.abs(head[0].side) + Math.abs(head[1].side)) / 2 * (head[0].side < 0 ? -1 : 1);
  const { d, n } = axes(tail, tip);
  const barb = (s) => [tip[0] - back * d[0] + s * n[0], tip[1] - back * d[1] + s * n[1]];
  out.points = [tail, tip, barb(side), [tip[0], tip[1]], barb(-side)];
  return out;
}

// ---------------------------------------------------------------- transforms

// The item with every point (and its drawn strokes, kept for revert) mapped by fn; t, pressure
// and whatever else follows x, y in a point is kept.
function mapItem(it, fn, changes, keepSigma) {
  const map = (p) => {
    const q = fn(p);
    return p.length > 2 ? [q[0], q[1], ...p.slice(2)] : q;
  };
  const out = { ...it, ...changes, points: it.points.map(map) };
  if (it.source) out.source = it.source.map((s) => s.map(map));
  if (!keepSigma) delete out.sigma; // per-axis uncertainty has no meaning once turned or stretched
  return out;
}

export const translateItem = (it, dx, dy) => mapItem(it, (p) => [p[0] + dx, p[1] + dy], {}, true);

export function rotateItem(it, centre, deg) {
  const fn = (p) => {
    const q = turn([p[0] - centre[0], p[1] - centre[1]], deg);
    return [q[0] + centre[0], q[1] + centre[1]];
  };
  return mapItem(it, fn, { angleDeg: normAngle((Number.isFinite(it.angleDeg) ? it.angleDeg : 0) + deg) }, false);
}

// Scaled by sx, sy along the axes of frame f, about the point `anchor` (local to f).
// The item's angleDeg becomes its own frame's turn, so that its frame afterwards is the box it
// was stretched along.
export function scaleInFrame(it, f, sx, sy, anchor = [0, 0]) {
  const fn = (p) => {
    const q = toLocal(f, p);
    return fromLocal(f, [anchor[0] + (q[0] - anchor[0]) * sx, anchor[1] + (q[1] - anchor[1]) * sy]);
  };
  return mapItem(it, fn, { angleDeg: itemFrame(it).angle }, false);
}

// Whether two turns share their axes (a multiple of 90 degrees apart).
const alignedTurns = (a, b) => {
  const d = (((a - b) % 90) + 90) % 90;
  return Math.min(d, 90 - d) < 1e-6;
};

// Resizes a selection: its frame f scaled by sx, sy about `anchor` (local to f). An item
// turned against the selection's axes would be sheared by that map; it is scaled in its own
// frame instead (by the stretch the map gives along its axes) and its centre moved with the
// map, so a turned square stays a rectangle and a circle an ellipse.
export function resizeItems(items, f, sx, sy, anchor) {
  return items.map((it) => {
    const own = itemFrame(it);
    if (alignedTurns(own.angle, f.angle)) return scaleInFrame(it, f, sx, sy, anchor);
    const a = (own.angle - f.angle) * RAD, c = Math.cos(a), s = Math.sin(a);
    const su = Math.hypot(sx * c, sy * s), sv = Math.hypot(sx * s, sy * c);
    const q = toLocal(f, [own.cx, own.cy]);
    const centre = fromLocal(f, [anchor[0] + (q[0] - anchor[0]) * sx, anchor[1] + (q[1] - anchor[1]) * sy]);
    const scaled = scaleInFrame(it, own, su, sv, [0, 0]);
    return mapItem(scaled, (p) => [p[0] + centre[0] - own.cx, p[1] + centre[1] - own.cy], {}, false);
  });
}

// Copies with fresh ids, moved by (dx, dy) so that they are seen beside the originals.
export function duplicateItems(items, newId, dx = 16, dy = 16) {
  return items.map((it) => ({ ...translateItem(it, dx, dy), id: newId() }));
}

// The item in the given colour and/or pen width; the default colour (the theme's ink, which
// follows light and dark mode) is no colour at all.
export function restyle(it, { color, width } = {}) {
  const out = { ...it };
  if (color !== undefined) {
    if (color) out.color = color;
    else delete out.color;
  }
  if (width !== undefined) out.width = width;
  return out;
}

// ---------------------------------------------------------------- handles

export const HANDLE_PX = 7;   // screen px: a handle's grab radius
export const ROTATE_PX = 26;  // screen px from the frame's top edge to the rotate handle
export const PAD_PX = 6;      // screen px: the box is this much larger than the ink

// Where a selection's handles are (world coordinates) at the view's scale: the frame padded so
// that thin items still have a box to grab, corners (not for a clean line or arrow, which has
// its two end handles instead), the rotate handle above the top edge.
export function handles(items, scale) {
  const f0 = selectionFrame(items);
  const pad = PAD_PX / scale;
  const frame = { ...f0, hw: f0.hw + pad, hh: f0.hh + pad };
  const ends = items.length === 1 ? openEnds(items[0]) : null;
  return {
    frame,
    inner: f0,
    corners: ends ? [] : frameCorners(frame),
    ends: ends ? [ends.tail, ends.tip] : [],
    rotate: fromLocal(frame, [0, -frame.hh - ROTATE_PX / scale]),
  };
}

// What a press at p grabs of the selection: { type: 'end', index } | { type: 'corner', index }
// | { type: 'rotate' } | { type: 'inside' } | null.
export function handleAt(h, p, scale) {
  const r = HANDLE_PX / scale;
  const near = (q) => Math.hypot(q[0] - p[0], q[1] - p[1]) <= r;
  for (let i = 0; i < h.ends.length; i++) if (near(h.ends[i])) return { type: 'end', index: i };
  for (let i = 0; i < h.corners.length; i++) if (near(h.corners[i])) return { type: 'corner', index: i };
  if (near(h.rotate)) return { type: 'rotate' };
  const q = toLocal(h.frame, p);
  if (Math.abs(q[0]) <= h.frame.hw && Math.abs(q[1]) <= h.frame.hh) return { type: 'inside' };
  return null;
}
