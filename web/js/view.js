// The view onto the drawing: pan and zoom. screen = world * scale + (x, y), in CSS px of the
// canvas. Items are stored in world coordinates, so the model sees a stroke as drawn whatever
// the zoom, and a view change never touches the drawing (nor its undo history).
export const MIN_ZOOM = 0.1;
export const MAX_ZOOM = 8;

export class View {
  constructor() {
    this.scale = 1;
    this.x = 0;
    this.y = 0;
    this.dpr = 1;
    this.zoomedAt = -Infinity; // performance.now() of the last zoom step (the renderer eases big redraws)
    this.listeners = new Set();
  }

  onChange(fn) { this.listeners.add(fn); }
  emit() { for (const fn of this.listeners) fn(); }

  toWorld(p) { return [(p[0] - this.x) / this.scale, (p[1] - this.y) / this.scale]; }
  toScreen(p) { return [p[0] * this.scale + this.x, p[1] * this.scale + this.y]; }

  // The offset is kept on whole device pixels: the renderer then pans by shifting its cached
  // picture, which only stays sharp when it moves by whole pixels.
  snap() {
    this.x = Math.round(this.x * this.dpr) / this.dpr;
    this.y = Math.round(this.y * this.dpr) / this.dpr;
  }

  panBy(dx, dy) {
    if (!dx && !dy) return;
    this.x += dx;
    this.y += dy;
    this.snap();
    this.emit();
  }

  // Zooms by `factor` keeping the world point under the screen point `at` where it is.
  zoomAt(factor, at) {
    const s = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, this.scale * factor));
    if (s === this.scale) return;
    const w = this.toWorld(at);
    this.scale = s;
    this.x = at[0] - w[0] * s;
    this.y = at[1] - w[1] * s;
    this.snap();
    this.zoomedAt = typeof performance === 'object' ? performance.now() : 0;
    this.emit();
  }

  reset() {
    if (this.scale === 1 && this.x === 0 && this.y === 0) return;
    this.scale = 1;
    this.x = 0;
    this.y = 0;
    this.emit();
  }

  // The world rectangle seen in a canvas of width x height CSS px: { minX, minY, maxX, maxY }.
  visible(width, height) {
    const [minX, minY] = this.toWorld([0, 0]);
    const [maxX, maxY] = this.toWorld([width, height]);
    return { minX, minY, maxX, maxY };
  }
}
