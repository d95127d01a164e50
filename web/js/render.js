// Draws the scene on the canvas. Committed items are drawn into an off-screen layer that is
// redrawn only when they change, so a frame while drawing costs one blit plus the overlays.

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

export function drawItems(ctx, items, colors, { showSigma = false } = {}) {
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  if (showSigma) {
    for (const it of items) if (it.kind === 'shape' && it.sigma) fillBand(ctx, it.points, it.sigma, colors.sigma, isClosedItem(it));
  }
  for (const it of items) {
    strokePath(ctx, it.points, {
      color: colors.ink,
      width: it.kind === 'shape' ? STYLE.shapeWidth : STYLE.rawWidth,
      smooth: it.kind === 'raw',
      closed: isClosedItem(it),
    });
  }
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

export class Renderer {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d', { alpha: false, desynchronized: true }) || canvas.getContext('2d');
    this.layer = document.createElement('canvas');
    this.layerCtx = this.layer.getContext('2d');
    this.colors = readColors();
    this.width = 0;
    this.height = 0;
    this.dpr = 1;
    this.layerKey = null;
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
    this.canvas.width = this.layer.width = w;
    this.canvas.height = this.layer.height = h;
    this.width = rect.width;
    this.height = rect.height;
    this.dpr = dpr;
    this.layerKey = null;
    this.request();
  }

  themeChanged() {
    this.colors = readColors();
    this.layerKey = null;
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

  drawLayer(items, showSigma) {
    const key = items;
    if (this.layerKey === key && this.layerSigma === showSigma) return;
    const ctx = this.layerCtx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = this.colors.bg;
    ctx.fillRect(0, 0, this.layer.width, this.layer.height);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    drawItems(ctx, items, this.colors, { showSigma });
    this.layerKey = key;
    this.layerSigma = showSigma;
  }

  draw() {
    if (!this.scene) return;
    const s = this.scene();
    const ctx = this.ctx;
    const c = this.colors;
    this.drawLayer(s.items, s.showSigma);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.layer, 0, 0);
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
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
      strokePath(ctx, s.current, { color: s.groupLive ? c.group : c.ink, width: STYLE.rawWidth, smooth: true });
      if (s.holdArmed) {
        const p = s.current[s.current.length - 1];
        ctx.beginPath();
        ctx.arc(p[0], p[1], 9, 0, Math.PI * 2);
        ctx.strokeStyle = c.hold;
        ctx.lineWidth = 2;
        ctx.stroke();
      }
    }
  }
}
