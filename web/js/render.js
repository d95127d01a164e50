// Draws the scene on the canvas. Committed items are drawn into an off-screen layer that is
// redrawn only when they change, so a frame while drawing costs one blit plus the overlays.
// The layer is drawn through the view (pan, zoom) with only the items in sight; a pan shifts
// the layer's pixels and draws just the strips that came into sight, so a large drawing pans
// at the cost of a blit.
import { itemBounds, widthOf, frameCorners, fromLocal } from './edit.js';

export const STYLE = { rawWidth: 2.5, shapeWidth: 2.5 };

export function readColors(el = document.documentElement) {
  const css = getComputedStyle(el);
  const v = (name, fallback) => css.getPropertyValue(name).trim() || fallback;
  return {
    bg: v('--canvas-bg', '#ffffff'),
    ink: v('--ink', '#1d2330'),
    faint: v('--faint', 'rgba(29,35,48,0.22)'),
    accent: v('--accent', '#2f6fed'),
    group: v('--group', 'rgba(47,111,237,0.9)'),
    ghost: v('--ghost', 'rgba(47,111,237,0.75)'),
    sigma: v('--sigma', 'rgba(47,111,237,0.16)'),
    hold: v('--hold', '#16a34a'),
  };
}

// Hand-drawn strokes look better through the midpoints (quadratic smoothing);
// shapes from the engine are dense enough to draw as they are.
export function tracePath(ctx, pts, smooth) {
  if (!pts.length) return;
  ctx.moveTo(pts[0][0], pts[0][1]);
  if (pts.length === 1) {
    ctx.lineTo(pts[0][0] + 0.01, pts[0][1]);
    return;
  }
  if (!smooth || pts.length < 3) {
    for (let i = 1; i < pts.length; i++) ctx.lineTo(pts[i][0], pts[i][1]);
    return;
  }
  for (let i = 1; i < pts.length - 1; i++) {
    const mx = (pts[i][0] + pts[i + 1][0]) / 2, my = (pts[i][1] + pts[i + 1][1]) / 2;
    ctx.quadraticCurveTo(pts[i][0], pts[i][1], mx, my);
  }
  const last = pts[pts.length - 1];
  ctx.lineTo(last[0], last[1]);
}

function strokePath(ctx, pts, { color, width, smooth = false, dash = null, closed = false }) {
  ctx.beginPath();
  tracePath(ctx, pts, smooth);
  if (closed) ctx.closePath();
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.setLineDash(dash || []);
  ctx.stroke();
  ctx.setLineDash([]);
}

// The band spans +-sigma along the normal at each point (sigma is per axis, so its extent
// along the normal n is |(n.x * sx, n.y * sy)|).
export function sigmaBand(pts, sigma) {
  const n = pts.length;
  const outer = [], inner = [];
  for (let i = 0; i < n; i++) {
    const a = pts[Math.max(0, i - 1)], b = pts[Math.min(n - 1, i + 1)];
    let tx = b[0] - a[0], ty = b[1] - a[1];
    const tl = Math.hypot(tx, ty) || 1;
    tx /= tl; ty /= tl;
    const nx = -ty, ny = tx;
    const w = Math.hypot(nx * sigma[i][0], ny * sigma[i][1]);
    outer.push([pts[i][0] + nx * w, pts[i][1] + ny * w]);
    inner.push([pts[i][0] - nx * w, pts[i][1] - ny * w]);
  }
  return [...outer, ...inner.reverse()];
}

// An open mark (line, arrow) is a few corners whose path doubles back (an arrow's head), so its
// band is not an outline offset either way: it is the path stroked as wide as its mean sigma
// across it (one stroke() paints overlaps once).
export function openBandWidth(pts, sigma) {
  let sum = 0, n = 0;
  for (let i = 1; i < pts.length; i++) {
    const tx = pts[i][0] - pts[i - 1][0], ty = pts[i][1] - pts[i - 1][1];
    const tl = Math.hypot(tx, ty);
    if (!tl) continue;
    const nx = -ty / tl, ny = tx / tl;
    for (const s of [sigma[i - 1], sigma[i]]) sum += Math.hypot(nx * s[0], ny * s[1]), n++;
  }
  return n ? (2 * sum) / n : 0;
}

// Whether an item is drawn as a closed outline: raw strokes never, shapes by their kind (items
// saved before open marks existed have no `closed` and were all closed).
export const isClosedItem = (it) => it.kind === 'shape' && it.closed !== false;

function fillBand(ctx, pts, sigma, color, closed = true) {
  if (!closed) {
    strokePath(ctx, pts, { color, width: Math.max(1, openBandWidth(pts, sigma)) });
    return;
  }
  const poly = sigmaBand(pts, sigma);
  ctx.beginPath();
  tracePath(ctx, poly, false);
  ctx.closePath();
  ctx.fillStyle = color;
  ctx.fill('nonzero');
}

// A pen's pressure (0..1, 0.5 for a firm press) scales the ink from 0.3 to 1.7 times the pen
// width; widths are rounded to tenths so that a stroke is a few runs of one width each.
export const pressureFactor = (p) => Math.round((0.3 + 1.4 * Math.min(1, Math.max(0, p))) * 10) / 10;
export const hasPressure = (it) => it.kind === 'raw' && it.points.length > 1 && it.points.every((p) => Number.isFinite(p[3]));

// A pressure stroke as runs of segments of one width: [{ points, width }].
export function pressureRuns(pts, width) {
  const runs = [];
  for (let i = 1; i < pts.length; i++) {
    const w = width * pressureFactor((pts[i - 1][3] + pts[i][3]) / 2);
    const last = runs[runs.length - 1];
    if (last && last.width === w) last.points.push(pts[i]);
    else runs.push({ points: [pts[i - 1], pts[i]], width: w });
  }
  return runs;
}

// Each item's ink as Path2D objects (world coordinates), made once: items never change, and
// the cached layer is redrawn (pan strips, zoom) from these without retracing points.
const pathCache = new WeakMap();
function itemPaths(it) {
  let list = pathCache.get(it);
  if (list) return list;
  const trace = (pts, smooth, closed) => {
    const path = new Path2D();
    tracePath(path, pts, smooth);
    if (closed) path.closePath();
    return path;
  };
  if (hasPressure(it)) list = pressureRuns(it.points, widthOf(it)).map((r) => ({ path: trace(r.points, false, false), width: r.width }));
  else list = [{ path: trace(it.points, it.kind === 'raw', isClosedItem(it)), width: widthOf(it) }];
  pathCache.set(it, list);
  return list;
}

// Whether an item's ink can reach into rect (world { minX, minY, maxX, maxY }).
function meets(it, rect) {
  if (!rect) return true;
  const b = itemBounds(it), w = 2 * widthOf(it) + 2;
  return b.maxX + w >= rect.minX && b.minX - w <= rect.maxX && b.maxY + w >= rect.minY && b.minY - w <= rect.maxY;
}

// What of items is drawn: not the hidden ids (being dragged, or erased), only what meets rect.
const shownItems = (items, hidden, rect) => items.filter((it) => !(hidden && hidden.has(it.id)) && meets(it, rect));

// The drawing in two passes, the uncertainty bands under all the ink: [pass, item] in the
// order painted (a repaint spread over frames paints a stretch of this list each frame).
const paintOrder = (shown, showSigma) => [
  ...(showSigma ? shown.filter((it) => it.kind === 'shape' && it.sigma).map((it) => ['sigma', it]) : []),
  ...shown.map((it) => ['ink', it]),
];

function paintStep(ctx, [pass, it], colors) {
  if (pass === 'sigma') {
    fillBand(ctx, it.points, it.sigma, colors.sigma, isClosedItem(it));
    return;
  }
  ctx.strokeStyle = it.color || colors.ink;
  for (const r of itemPaths(it)) {
    ctx.lineWidth = r.width;
    ctx.stroke(r.path);
  }
}

// hidden: ids not drawn (being dragged, or erased); rect: only what meets it is drawn.
export function drawItems(ctx, items, colors, { showSigma = false, hidden = null, rect = null } = {}) {
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  ctx.setLineDash([]);
  for (const step of paintOrder(shownItems(items, hidden, rect), showSigma)) paintStep(ctx, step, colors);
}

// A small picture of a vocabulary shape from its clean outline (y up, about [-1, 1]^2), as an
// inline SVG element of `size` CSS px: closed outlines as loops, open marks as open paths.
export function shapePicture(shape, size = 28, doc = document) {
  const NS = 'http://www.w3.org/2000/svg';
  const svg = doc.createElementNS(NS, 'svg');
  svg.setAttribute('viewBox', '-1.25 -1.25 2.5 2.5');
  svg.setAttribute('width', String(size));
  svg.setAttribute('height', String(size));
  svg.setAttribute('aria-hidden', 'true');
  svg.classList.add('shape-picture');
  const pts = shape.outline || [];
  if (pts.length >= 2) {
    // Fit the outline into [-1, 1]^2 (it is about that already), keeping its aspect; y flipped.
    let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
    for (const [x, y] of pts) minX = Math.min(minX, x), maxX = Math.max(maxX, x), minY = Math.min(minY, y), maxY = Math.max(maxY, y);
    const k = 2 / Math.max(maxX - minX, maxY - minY, 1e-9);
    const cx = (minX + maxX) / 2, cy = (minY + maxY) / 2;
    const f = (v) => (Math.round(v * 1000) / 1000).toString();
    const d = pts.map(([x, y], i) => `${i ? 'L' : 'M'}${f((x - cx) * k)} ${f(-(y - cy) * k)}`).join(' ') + (shape.closed ? ' Z' : '');
    const path = doc.createElementNS(NS, 'path');
    path.setAttribute('d', d);
    path.setAttribute('fill', 'none');
    path.setAttribute('stroke', 'currentColor');
    path.setAttribute('stroke-width', String(0.16 * Math.max(1, 28 / size)));
    path.setAttribute('stroke-linecap', 'round');
    path.setAttribute('stroke-linejoin', 'round');
    svg.append(path);
  }
  return svg;
}

// The items of `after` past the end of `before` when `after` is `before` with items appended
// (the same objects in the same order), else null.
function appendedItems(before, after) {
  if (after.length <= before.length) return null;
  for (let i = 0; i < before.length; i++) if (before[i] !== after[i]) return null;
  return after.slice(before.length);
}

const ZOOM_SETTLE_MS = 180; // a zoom gesture is taken as over after this long without a step
const REPAINT_BUDGET_MS = 8; // a repaint of the whole layer paints this long a frame...
const REPAINT_CHUNK = 16;    // ...in stretches of this many items, the time looked at after each

export class Renderer {
  constructor(canvas, view) {
    this.canvas = canvas;
    this.view = view;
    this.ctx = canvas.getContext('2d', { alpha: false, desynchronized: true }) || canvas.getContext('2d');
    // Two layers: a pan draws the one into the other, shifted.
    this.layer = document.createElement('canvas');
    this.spare = document.createElement('canvas');
    this.colors = readColors();
    this.width = 0;
    this.height = 0;
    this.dpr = 1;
    this.layerState = null; // what the layer shows: { items, hidden, sigma, scale, x, y }
    this.frameRequested = false;
    this.scene = null; // set by the app: () => scene
    this.afterFrame = null;
  }

  // Matches the backing store to CSS size x devicePixelRatio, so lines stay crisp on high-DPI.
  resize() {
    const rect = this.canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(rect.width * dpr)), h = Math.max(1, Math.round(rect.height * dpr));
    if (w === this.canvas.width && h === this.canvas.height && dpr === this.dpr) return;
    const first = this.width === 0;
    this.canvas.width = this.layer.width = this.spare.width = w;
    this.canvas.height = this.layer.height = this.spare.height = h;
    this.width = rect.width;
    this.height = rect.height;
    this.dpr = dpr;
    this.view.dpr = dpr;
    // The layer gets its pixels in the next frame, which draws into it; the spare one when the
    // page is idle (at start-up once the app says it is ready, see warmSpare).
    if (!first) this.warmSpare();
    this.layerState = null;
    this.request();
  }

  // Gives the spare layer (pans, zooms) its pixels when the page is idle, not at the first pan
  // (a stall of a frame or more) nor on the way to the first stroke: a layer of 3 M device
  // pixels costs 20-200 ms to allocate here (software canvas, a loaded machine).
  warmSpare() {
    const c = this.spare, w = c.width, h = c.height;
    const warm = () => {
      if (c.width === w && c.height === h) c.getContext('2d').fillRect(0, 0, 1, 1);
    };
    if (typeof requestIdleCallback === 'function') requestIdleCallback(warm, { timeout: 2000 });
    else setTimeout(warm, 200);
  }

  themeChanged() {
    this.colors = readColors();
    this.layerState = null;
    this.request();
  }

  request() {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      this.draw();
      if (this.afterFrame) this.afterFrame();
    });
  }

  // Draws the items meeting the device-pixel rectangle (x, y, w, h) of the layer into it.
  paintLayer(s, x, y, w, h, target = this.layer) {
    const ctx = target.getContext('2d');
    const v = this.view, d = this.dpr;
    ctx.save();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.beginPath();
    ctx.rect(x, y, w, h);
    ctx.clip();
    ctx.fillStyle = this.colors.bg;
    ctx.fillRect(x, y, w, h);
    ctx.setTransform(d * v.scale, 0, 0, d * v.scale, d * v.x, d * v.y);
    const [minX, minY] = v.toWorld([x / d, y / d]);
    const [maxX, maxY] = v.toWorld([(x + w) / d, (y + h) / d]);
    drawItems(ctx, s.items, this.colors, { showSigma: s.showSigma, hidden: s.hidden, rect: { minX, minY, maxX, maxY } });
    ctx.restore();
  }

  // Paints items over the layer as it stands (they come last in the paint order).
  paintOver(s, items) {
    const ctx = this.layer.getContext('2d');
    const v = this.view, d = this.dpr;
    ctx.save();
    ctx.setTransform(d * v.scale, 0, 0, d * v.scale, d * v.x, d * v.y);
    const [minX, minY] = v.toWorld([0, 0]), [maxX, maxY] = v.toWorld([this.width, this.height]);
    drawItems(ctx, items, this.colors, { hidden: s.hidden, rect: { minX, minY, maxX, maxY } });
    ctx.restore();
  }

  // Brings the layer up to date with the scene and the view. Returns true when it is; false
  // while a zoom gesture goes on or a repaint is under way (the spare layer not yet complete),
  // when the layer as it is (scaled) stands in for it.
  drawLayer(s) {
    const v = this.view, L = this.layerState;
    const job = this.job;
    this.job = null; // whatever is done below, a repaint in progress goes on only if it says so
    const W = this.layer.width, H = this.layer.height;
    const sameItems = L && L.items === s.items && L.hidden === s.hidden && L.sigma === s.showSigma;
    const wait = ZOOM_SETTLE_MS - (performance.now() - v.zoomedAt);
    if (sameItems && L.scale !== v.scale && wait > 0) {
      // Redrawing every item at each step of a zoom would cost a large drawing its frame rate:
      // the old picture is scaled until the zoom rests, then drawn anew.
      clearTimeout(this.settleTimer);
      this.settleTimer = setTimeout(() => this.request(), wait + 5);
      return false;
    }
    const same = sameItems && L.scale === v.scale;
    if (same && L.x === v.x && L.y === v.y) return true;
    if (L && !sameItems && L.sigma === s.showSigma && L.scale === v.scale && L.x === v.x && L.y === v.y) {
      // Items only added on top (a stroke, a pen-up's shape): painted over the layer as it is,
      // which is what a repaint of their rectangle would give. Repainting that rectangle of a
      // large drawing meant redrawing the dozens of strokes under it (3-5 ms of a pen-up on
      // 2,000 strokes here); with the bands shown they go under all ink, so that path does.
      const added = L.hidden === s.hidden && !s.showSigma ? appendedItems(L.items, s.items) : null;
      if (added) {
        this.paintOver(s, added);
        this.layerState = { ...L, items: s.items };
        return true;
      }
      // An edit (a stroke, a correction, a move, an erased item): only where items changed is
      // drawn anew, so that an edit costs a large drawing no more than a small one.
      const r = this.changedRect(L, s);
      if (r) {
        if (r.w > 0 && r.h > 0) this.paintLayer(s, r.x, r.y, r.w, r.h);
        this.layerState = { ...L, items: s.items, hidden: s.hidden };
        return true;
      }
    }
    const dx = same ? (v.x - L.x) * this.dpr : 0, dy = same ? (v.y - L.y) * this.dpr : 0;
    const whole = (a) => Math.abs(a - Math.round(a)) < 1e-6;
    if (same && whole(dx) && whole(dy) && Math.abs(dx) < W / 2 && Math.abs(dy) < H / 2) {
      // A pan: shift what is drawn, then draw the strips that came into sight.
      const ix = Math.round(dx), iy = Math.round(dy);
      const sctx = this.spare.getContext('2d');
      sctx.setTransform(1, 0, 0, 1, 0, 0);
      sctx.drawImage(this.layer, ix, iy);
      [this.layer, this.spare] = [this.spare, this.layer];
      if (ix > 0) this.paintLayer(s, 0, 0, ix, H);
      if (ix < 0) this.paintLayer(s, W + ix, 0, -ix, H);
      if (iy > 0) this.paintLayer(s, 0, 0, W, iy);
      if (iy < 0) this.paintLayer(s, 0, H + iy, W, -iy);
    } else if (L) {
      // All of it anew (a zoom has rested, a large change): a large drawing takes longer than a
      // frame, so the new picture is painted into the spare layer a stretch of items at a time,
      // as many a frame as are expected to fit in the budget, while the old picture (scaled)
      // stands in; it takes the old one's place when it is complete. By items, not by bands of
      // the layer: a band of a zoomed-out drawing of 2,000 strokes met hundreds of them and cost
      // 30-70 ms alone (on a loaded machine), and an item crossing several bands was drawn in each.
      const key = { items: s.items, hidden: s.hidden, sigma: s.showSigma, scale: v.scale, x: v.x, y: v.y };
      const same = job && Object.keys(key).every((k) => job.key[k] === key[k]);
      const ctx = this.spare.getContext('2d');
      if (same) this.job = job;
      else {
        const [minX, minY] = v.toWorld([0, 0]), [maxX, maxY] = v.toWorld([W / this.dpr, H / this.dpr]);
        this.job = { key, next: 0, stepMs: 0, steps: paintOrder(shownItems(s.items, s.hidden, { minX, minY, maxX, maxY }), s.showSigma) };
        ctx.setTransform(1, 0, 0, 1, 0, 0);
        ctx.fillStyle = this.colors.bg;
        ctx.fillRect(0, 0, W, H);
      }
      const J = this.job, t0 = performance.now();
      ctx.save();
      ctx.setTransform(this.dpr * v.scale, 0, 0, this.dpr * v.scale, this.dpr * v.x, this.dpr * v.y);
      ctx.lineCap = 'round';
      ctx.lineJoin = 'round';
      ctx.setLineDash([]);
      // A stretch is painted only when it is expected to end within the budget (its cost guessed
      // from the slowest stretch so far), and at least one a frame.
      for (let first = true; J.next < J.steps.length; first = false) {
        if (!first && performance.now() - t0 + J.stepMs > REPAINT_BUDGET_MS) break;
        const b0 = performance.now(), end = Math.min(J.steps.length, J.next + REPAINT_CHUNK);
        for (; J.next < end; J.next++) paintStep(ctx, J.steps[J.next], this.colors);
        // The canvas defers its drawing until its pixels are needed: reading one makes the
        // stretch's real cost fall here, where the budget can see it.
        ctx.getImageData(0, 0, 1, 1);
        J.stepMs = Math.max(J.stepMs, performance.now() - b0);
      }
      ctx.restore();
      if (J.next < J.steps.length) {
        this.request();
        return false;
      }
      this.job = null;
      [this.layer, this.spare] = [this.spare, this.layer];
    } else {
      this.paintLayer(s, 0, 0, W, H);
    }
    this.layerState = { items: s.items, hidden: s.hidden, sigma: s.showSigma, scale: v.scale, x: v.x, y: v.y };
    return true;
  }

  // The device-pixel rectangle of the layer that the change from state L to scene s touches:
  // items added or removed (an edited item is both: a new object), hidden or shown again.
  // null when that is most of the layer (then it is all drawn anew).
  changedRect(L, s) {
    const changed = [];
    if (L.items !== s.items) {
      const before = new Set(L.items), after = new Set(s.items);
      for (const it of L.items) if (!after.has(it)) changed.push(it);
      for (const it of s.items) if (!before.has(it)) changed.push(it);
    }
    if (L.hidden !== s.hidden) {
      const a = L.hidden || new Set(), b = s.hidden || new Set();
      const flipped = new Set([...a].filter((id) => !b.has(id)).concat([...b].filter((id) => !a.has(id))));
      for (const it of [...L.items, ...s.items]) if (flipped.has(it.id)) changed.push(it);
    }
    let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
    for (const it of changed) {
      const b = itemBounds(it), w = 2 * widthOf(it) + 2; // as far as meets() reaches
      minX = Math.min(minX, b.minX - w), minY = Math.min(minY, b.minY - w);
      maxX = Math.max(maxX, b.maxX + w), maxY = Math.max(maxY, b.maxY + w);
    }
    const W = this.layer.width, H = this.layer.height;
    if (!changed.length) return { x: 0, y: 0, w: 0, h: 0 };
    const [x0, y0] = this.view.toScreen([minX, minY]).map((q) => Math.max(0, Math.floor(q * this.dpr) - 1));
    const [x1, y1] = this.view.toScreen([maxX, maxY]).map((q) => Math.ceil(q * this.dpr) + 1);
    const r = { x: x0, y: y0, w: Math.min(W, x1) - x0, h: Math.min(H, y1) - y0 };
    return r.w * r.h > 0.6 * W * H ? null : r;
  }

  draw() {
    if (!this.scene) return;
    const s = this.scene();
    const ctx = this.ctx;
    const c = this.colors;
    const v = this.view, d = this.dpr;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (this.drawLayer(s)) ctx.drawImage(this.layer, 0, 0);
    else {
      // Layer pixel p shows world w = (p / d - L.x) / L.scale, now on screen at d (w s + x).
      const L = this.layerState, k = v.scale / L.scale;
      ctx.fillStyle = c.bg;
      ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
      ctx.setTransform(k, 0, 0, k, d * (v.x - L.x * k), d * (v.y - L.y * k));
      // Unfiltered: a stand-in for a few frames, and filtering a whole layer costs frames.
      ctx.imageSmoothingEnabled = false;
      ctx.drawImage(this.layer, 0, 0);
      ctx.imageSmoothingEnabled = true;
    }
    // Overlays in world coordinates.
    ctx.setTransform(d * v.scale, 0, 0, d * v.scale, d * v.x, d * v.y);
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    // Items being moved, resized or turned, in place of their committed selves.
    if (s.preview) drawItems(ctx, [...s.preview.values()], c, { showSigma: s.showSigma });
    // The stroke as drawn, under the shape that replaced it, until the next action.
    if (s.faint) for (const st of s.faint) strokePath(ctx, st, { color: c.faint, width: STYLE.rawWidth, smooth: true });
    // The strokes of a shape in progress are highlighted until the group is corrected.
    if (s.group) for (const st of s.group) strokePath(ctx, st, { color: c.group, width: STYLE.rawWidth + 0.5, smooth: true });
    if (s.ghost) {
      const closed = s.ghost.closed !== false;
      if (s.showSigma && s.ghost.sigma) fillBand(ctx, s.ghost.points, s.ghost.sigma, c.sigma, closed);
      strokePath(ctx, s.ghost.points, { color: c.ghost, width: 2, dash: [6, 6], closed });
    }
    if (s.current && s.current.length) {
      const pen = s.pen || {};
      const live = { kind: 'raw', points: s.current, color: pen.color, width: pen.width };
      if (hasPressure(live)) {
        for (const r of pressureRuns(s.current, widthOf(live))) strokePath(ctx, r.points, { color: pen.color || c.ink, width: r.width });
      } else {
        strokePath(ctx, s.current, { color: s.groupLive ? c.group : pen.color || c.ink, width: widthOf(live), smooth: true });
      }
      if (s.holdArmed) {
        const p = s.current[s.current.length - 1];
        ctx.beginPath();
        ctx.arc(p[0], p[1], 9 / v.scale, 0, Math.PI * 2);
        ctx.strokeStyle = c.hold;
        ctx.lineWidth = 2 / v.scale;
        ctx.stroke();
      }
    }
    if (s.eraser) {
      ctx.beginPath();
      ctx.arc(s.eraser.at[0], s.eraser.at[1], s.eraser.r, 0, Math.PI * 2);
      ctx.strokeStyle = c.faint;
      ctx.lineWidth = 1.5 / v.scale;
      ctx.stroke();
    }
    // Overlays in screen coordinates: the selection's box and handles, the rubber band.
    ctx.setTransform(d, 0, 0, d, 0, 0);
    if (s.handles) drawHandles(ctx, s.handles, v, c);
    if (s.band) {
      const [a, b] = s.band.map((p) => v.toScreen(p));
      ctx.fillStyle = c.sigma;
      ctx.fillRect(Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1]));
      ctx.strokeStyle = c.accent;
      ctx.lineWidth = 1;
      ctx.strokeRect(Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1]));
    }
  }
}

// The selection box (a polygon: a turned item's box is turned), the corner squares, the
// rotate knob on its stalk and a line's or arrow's end knobs; fixed sizes on screen.
function drawHandles(ctx, h, view, c) {
  const S = (p) => view.toScreen(p);
  const box = frameCorners(h.frame).map(S);
  ctx.strokeStyle = c.accent;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.beginPath();
  box.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1])));
  ctx.closePath();
  ctx.stroke();
  const top = S(fromLocal(h.frame, [0, -h.frame.hh]));
  const rot = S(h.rotate);
  ctx.beginPath();
  ctx.moveTo(top[0], top[1]);
  ctx.lineTo(rot[0], rot[1]);
  ctx.stroke();
  ctx.fillStyle = c.bg;
  const knob = (p, r) => {
    ctx.beginPath();
    ctx.arc(p[0], p[1], r, 0, Math.PI * 2);
    ctx.fill();
    ctx.stroke();
  };
  knob(rot, 5);
  for (const p of h.ends.map(S)) knob(p, 6);
  for (const p of h.corners.map(S)) {
    ctx.fillRect(p[0] - 4.5, p[1] - 4.5, 9, 9);
    ctx.strokeRect(p[0] - 4.5, p[1] - 4.5, 9, 9);
  }
}
