// The select and eraser tools as small state machines over the drawing: a press, drags and a
// release in world coordinates in, a preview while the gesture lasts, and exactly one commit
// (one undo step) when it ends. No DOM here, so every edit can be tested in node.
import * as E from './edit.js';

export const CLICK_TOL_PX = 5;  // screen px: a click this close to the ink selects it
export const ERASER_PX = 8;     // screen px: the eraser's radius
const SNAP_DEG = 15;

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const angleOf = (c, p) => Math.atan2(-(p[1] - c[1]), p[0] - c[0]) * (180 / Math.PI);

export class SelectTool {
  // drawing: the Drawing; scale(): the view's zoom, so that grab distances are screen pixels.
  constructor(drawing, { scale = () => 1 } = {}) {
    this.drawing = drawing;
    this.scale = scale;
    this.ids = [];
    this.gesture = null;
  }

  // The selected items that still exist (an undo may have taken some away).
  get items() {
    const ids = new Set(this.ids);
    return this.drawing.items.filter((it) => ids.has(it.id));
  }
  set(ids) { this.ids = [...ids]; }
  clear() { this.ids = []; }
  selectAll() { this.ids = this.drawing.items.map((it) => it.id); }
  has(id) { return this.ids.includes(id); }

  // While a gesture lasts: the moved items (id -> item) drawn in place of the committed ones,
  // or the rubber band's corners.
  get preview() { return this.gesture && this.gesture.preview; }
  // The ids the preview replaces (one Set per gesture: the renderer caches by it).
  get hidden() { return this.gesture && this.gesture.preview ? this.gesture.hidden : null; }
  get band() { return this.gesture && this.gesture.type === 'band' ? [this.gesture.from, this.gesture.to] : null; }

  press(p, { shift = false } = {}) {
    const scale = this.scale();
    const sel = this.items;
    // Handles first; then the ink under the pointer (another item inside the selection's box
    // is picked, not moved with it); then the inside of the box moves the selection.
    const h = sel.length ? E.handles(sel, scale) : null;
    const grab = h && E.handleAt(h, p, scale);
    if (grab && grab.type !== 'inside') return this.begin(grab, p, sel, h); // Shift: keep the aspect / snap
    if (grab && shift) grab.type = 'none'; // Shift inside the box: a click that adds, or a band
    const hit = E.hitTest(this.drawing.items, p, CLICK_TOL_PX / scale);
    if (hit) {
      if (shift) {
        this.ids = this.has(hit.id) ? this.ids.filter((id) => id !== hit.id) : [...this.ids, hit.id];
        this.gesture = null;
        return;
      }
      if (!this.has(hit.id)) this.ids = [hit.id];
      const items = this.items;
      return this.begin({ type: 'move' }, p, items, E.handles(items, scale));
    }
    if (grab && grab.type === 'inside') return this.begin({ type: 'move' }, p, sel, h);
    this.gesture = { type: 'band', from: p, to: p, base: shift ? [...this.ids] : [], preview: null };
    if (!shift) this.ids = [];
  }

  begin(grab, p, items, h) {
    const g = { ...grab, start: p, items, frame: h.inner, preview: null, label: null, hidden: new Set(items.map((it) => it.id)) };
    if (grab.type === 'corner') {
      const f = h.inner;
      const corner = E.CORNERS[grab.index];
      g.anchor = [-corner[0] * f.hw, -corner[1] * f.hh];
      g.corner = [corner[0] * f.hw, corner[1] * f.hh];
      g.offset = sub(E.toLocal(f, p), g.corner); // the pointer keeps its place on the handle
    } else if (grab.type === 'rotate') {
      g.centre = [h.inner.cx, h.inner.cy];
      g.from = angleOf(g.centre, p);
    }
    this.gesture = g;
  }

  drag(p, { shift = false } = {}) {
    const g = this.gesture;
    if (!g) return;
    if (g.type === 'band') {
      g.to = p;
      const inside = E.itemsInRect(this.drawing.items, [g.from, g.to]).map((it) => it.id);
      this.ids = [...new Set([...g.base, ...inside])];
      return;
    }
    let changed;
    if (g.type === 'move') {
      const [dx, dy] = sub(p, g.start);
      changed = g.items.map((it) => E.translateItem(it, dx, dy));
      g.label = dx || dy ? 'move' : null;
    } else if (g.type === 'corner') {
      const f = g.frame;
      const q = sub(E.toLocal(f, p), g.offset);
      const span = sub(g.corner, g.anchor);
      let sx = span[0] ? (q[0] - g.anchor[0]) / span[0] : 1;
      let sy = span[1] ? (q[1] - g.anchor[1]) / span[1] : 1;
      if (shift) {
        // Keep the aspect: the pointer projected on the box's diagonal.
        const d = sub(q, g.anchor), l2 = span[0] * span[0] + span[1] * span[1];
        sx = sy = l2 ? (d[0] * span[0] + d[1] * span[1]) / l2 : 1;
      }
      // A box squashed to nothing cannot be grown back.
      const floor = (s) => (Math.abs(s) < 0.02 ? (s < 0 ? -0.02 : 0.02) : s);
      changed = E.resizeItems(g.items, f, floor(sx), floor(sy), g.anchor);
      g.label = 'resize';
    } else if (g.type === 'rotate') {
      let deg = angleOf(g.centre, p) - g.from;
      if (shift) {
        // One item: its own turn lands on a multiple of 15 degrees; several: the turn given.
        const base = g.items.length === 1 ? g.frame.angle : 0;
        deg = Math.round((base + deg) / SNAP_DEG) * SNAP_DEG - base;
      }
      changed = g.items.map((it) => E.rotateItem(it, g.centre, deg));
      g.label = 'rotate';
    } else if (g.type === 'end') {
      changed = [E.moveEnd(g.items[0], g.index, p)];
      g.label = 'move end';
    }
    g.preview = new Map(changed.map((it) => [it.id, it]));
  }

  // Ends the gesture; returns the label of the edit committed, or null.
  release(p, mods) {
    if (p) this.drag(p, mods);
    const g = this.gesture;
    this.gesture = null;
    if (!g || g.type === 'band' || !g.preview || !g.label) return null;
    this.drawing.update(g.preview, g.label);
    return g.label;
  }

  cancel() { this.gesture = null; }

  // ---- keyboard edits of the selection, each one undo step

  nudge(dx, dy) {
    const sel = this.items;
    if (!sel.length) return null;
    this.drawing.update(new Map(sel.map((it) => [it.id, E.translateItem(it, dx, dy)])), 'nudge');
    return 'nudge';
  }

  remove() {
    const sel = this.items;
    if (!sel.length) return null;
    this.drawing.remove(sel.map((it) => it.id), 'delete');
    this.ids = [];
    return 'delete';
  }

  duplicate() {
    const sel = this.items;
    if (!sel.length) return null;
    const copies = E.duplicateItems(sel, () => this.drawing.newId());
    this.drawing.commit('duplicate', [...this.drawing.items, ...copies]);
    this.ids = copies.map((it) => it.id);
    return 'duplicate';
  }

  restyle(style) {
    const sel = this.items;
    if (!sel.length) return null;
    this.drawing.update(new Map(sel.map((it) => [it.id, E.restyle(it, style)])), 'style');
    return 'style';
  }
}

// Drag across the canvas: every item the eraser touches disappears at once (hidden) and is
// removed when the gesture ends, all of them in one undo step.
export class Eraser {
  constructor(drawing, { scale = () => 1 } = {}) {
    this.drawing = drawing;
    this.scale = scale;
    this.erased = null; // Set of ids, while erasing
    this.last = null;
  }

  press(p) {
    this.erased = new Set();
    this.last = p;
    this.drag(p);
  }

  drag(p) {
    if (!this.erased) return;
    const left = this.drawing.items.filter((it) => !this.erased.has(it.id));
    const before = this.erased.size;
    for (const it of E.touchedBySegment(left, this.last, p, ERASER_PX / this.scale())) this.erased.add(it.id);
    // A new Set only when something changed: the renderer redraws its cache on a new one.
    if (this.erased.size !== before) this.erased = new Set(this.erased);
    this.last = p;
  }

  release(p) {
    if (p) this.drag(p);
    const ids = this.erased ? [...this.erased] : [];
    this.erased = null;
    if (!ids.length) return null;
    this.drawing.remove(ids, 'erase');
    return 'erase';
  }

  cancel() { this.erased = null; }
}
