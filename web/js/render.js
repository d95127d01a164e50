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

function fillBand(ctx, pts, sigma, color) {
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
    for (const it of items) if (it.kind === 'shape' && it.sigma) fillBand(ctx, it.points, it.sigma, colors.sigma);
  }
  for (const it of items) {
    strokePath(ctx, it.points, {
      color: colors.ink,
      width: it.kind === 'shape' ? STYLE.shapeWidth : STYLE.rawWidth,
      smooth: it.kind === 'raw',
    });
  }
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
      if (s.showSigma && s.ghost.sigma) fillBand(ctx, s.ghost.points, s.ghost.sigma, c.sigma);
      strokePath(ctx, s.ghost.points, { color: c.ghost, width: 2, dash: [6, 6] });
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
