// The drawing as plain data: a list of items plus an undo/redo history of whole item lists.
// Items are never mutated once committed, so a history entry is just the previous array
// (shared item objects, no deep copies) and the whole thing serialises with JSON.stringify.
//
// item = {
//   id: number,
//   kind: 'raw' | 'shape',
//   points: [[x, y, t?], ...]      CSS pixels of the canvas, y down; t in ms from stroke start
//   shape?: string                  (kind 'shape' only) a name of the model's vocabulary:
//                                   'circle', 'square', ..., 'heart', 'line', 'arrow'
//   closed?: boolean                the shape's kind: true (or absent, in older files) an
//                                   outline whose last point repeats the first; false an open
//                                   mark: its clean path (a line's two ends, an arrow's tail,
//                                   tip, barb, tip, barb), never closed
//   angleDeg?: number               its turn, counter-clockwise as seen (a line's direction)
//   confidence?: number,
//   sigma?: [[sx, sy], ...] | null  one per point: the model's uncertainty
//   source?: [stroke, ...]          the strokes as drawn, kept so that a shape can be reverted
//   via?: 'correct' | 'group' | 'complete'
//   color?: '#rrggbb'               its ink (absent: the theme's ink, light or dark)
//   width?: number                  its pen width in CSS px (absent: 2.5)
// }
// A raw stroke drawn with a pen keeps the pen's pressure (0..1) as a fourth value of each
// point, [x, y, t, pressure]; a raw stroke turned by the select tool has an angleDeg too.
import { isFinitePoint } from './geometry.js';

// The shapes are the model's data (its vocabulary), so a drawing may name any shape; a name is
// what a vocabulary allows (1 to 64 characters, not only spaces).
export const isShapeName = (v) => typeof v === 'string' && v.length >= 1 && v.length <= 64 && v.trim() !== '';
const HISTORY_LIMIT = 300;
export const FORMAT = 'gancnmp-drawing';
export const FORMAT_VERSION = 1;

export class Drawing {
  constructor() {
    this.items = [];
    this.undoStack = []; // [{ label, items }]
    this.redoStack = [];
    this.nextId = 1;
    this.listeners = new Set();
  }

  onChange(fn) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  emit(reason) {
    for (const fn of this.listeners) fn(reason);
  }

  newId() {
    return this.nextId++;
  }

  get(id) {
    return this.items.find((it) => it.id === id) || null;
  }

  // Every change goes through here, so every change is undoable.
  commit(label, items) {
    this.undoStack.push({ label, items: this.items });
    if (this.undoStack.length > HISTORY_LIMIT) this.undoStack.shift();
    this.redoStack = [];
    this.items = items;
    this.emit(label);
  }

  add(item, label = 'stroke') {
    this.commit(label, [...this.items, item]);
  }

  // Replaces the items with the given ids by `replacement` (inserted where the first was).
  replace(ids, replacement, label) {
    this.commit(label, this.replaced(ids, replacement));
  }

  // The last step taken (undo takes it back), to name it to amendLast later.
  lastStep() {
    return this.undoStack.length ? this.undoStack[this.undoStack.length - 1] : null;
  }

  // replace() folded into the last step when that is still `step` (nothing done since): no
  // step of its own, so that undo goes from here to where `step` began. True if it did.
  amendLast(step, ids, replacement) {
    if (!step || this.lastStep() !== step) return false;
    this.items = this.replaced(ids, replacement);
    this.redoStack = [];
    this.emit(step.label);
    return true;
  }

  replaced(ids, replacement) {
    const drop = new Set(ids);
    const at = this.items.findIndex((it) => drop.has(it.id));
    const kept = this.items.filter((it) => !drop.has(it.id));
    const insertAt = at < 0 ? kept.length : this.items.slice(0, at).filter((it) => !drop.has(it.id)).length;
    kept.splice(insertAt, 0, ...replacement);
    return kept;
  }

  // Puts the changed items (a Map id -> item) in place of the ones with their ids.
  update(changed, label) {
    if (!changed.size) return;
    this.commit(label, this.items.map((it) => changed.get(it.id) || it));
  }

  remove(ids, label = 'delete') {
    const drop = new Set(ids);
    const kept = this.items.filter((it) => !drop.has(it.id));
    if (kept.length !== this.items.length) this.commit(label, kept);
  }

  clear() {
    if (this.items.length) this.commit('clear', []);
  }

  canUndo() { return this.undoStack.length > 0; }
  canRedo() { return this.redoStack.length > 0; }

  undo() {
    const entry = this.undoStack.pop();
    if (!entry) return null;
    this.redoStack.push({ label: entry.label, items: this.items });
    this.items = entry.items;
    this.emit('undo');
    return entry.label;
  }

  redo() {
    const entry = this.redoStack.pop();
    if (!entry) return null;
    this.undoStack.push({ label: entry.label, items: this.items });
    this.items = entry.items;
    this.emit('redo');
    return entry.label;
  }

  // Loading a saved scene replaces it without history (startup), importing is undoable.
  load(items, { undoable = false } = {}) {
    this.nextId = Math.max(this.nextId, 1 + items.reduce((m, it) => Math.max(m, it.id), 0));
    if (undoable) this.commit('import', items);
    else {
      this.items = items;
      this.undoStack = [];
      this.redoStack = [];
      this.emit('load');
    }
  }

  toJSON() {
    return serialise(this.items);
  }
}

export function serialise(items, extra = {}) {
  return { format: FORMAT, version: FORMAT_VERSION, ...extra, items };
}

// JSON.stringify(item), made once per item: committed items are never mutated, and the
// autosave of a 2,000-stroke drawing (3.4 MB) spent ~100 ms of the main thread stringifying
// items it had stringified before.
const itemText = new WeakMap();
export function itemJSON(it) {
  let t = itemText.get(it);
  if (t === undefined) itemText.set(it, (t = JSON.stringify(it)));
  return t;
}

const MAX_POINTS = 100000;
const MAX_WIDTH = 64;
const isColor = (v) => typeof v === 'string' && /^#[0-9a-f]{6}$/i.test(v);

function checkPoints(pts, what) {
  if (!Array.isArray(pts) || pts.length === 0) throw new Error(`${what}: "points" must be a non-empty list`);
  if (pts.length > MAX_POINTS) throw new Error(`${what}: too many points (${pts.length})`);
  pts.forEach((p, j) => {
    if (!isFinitePoint(p)) throw new Error(`${what}: point ${j} is not [x, y] with finite numbers`);
  });
}

// Validates a parsed drawing file and returns clean items (fresh ids, only known fields),
// or throws an Error whose message says what is wrong and where.
export function validateDrawing(obj) {
  if (!obj || typeof obj !== 'object' || Array.isArray(obj)) throw new Error('not a drawing: expected a JSON object');
  if (obj.format !== FORMAT) throw new Error(`not a drawing: "format" should be "${FORMAT}"`);
  if (typeof obj.version !== 'number' || obj.version > FORMAT_VERSION) {
    throw new Error(`unsupported drawing version ${JSON.stringify(obj.version)} (this page reads ${FORMAT_VERSION})`);
  }
  if (!Array.isArray(obj.items)) throw new Error('not a drawing: "items" must be a list');
  return obj.items.map((it, i) => {
    const what = `item ${i}`;
    if (!it || typeof it !== 'object') throw new Error(`${what} is not an object`);
    if (it.kind !== 'raw' && it.kind !== 'shape') throw new Error(`${what}: "kind" must be "raw" or "shape"`);
    checkPoints(it.points, what);
    const out = { id: i + 1, kind: it.kind, points: it.points.map((p) => p.slice(0, it.kind === 'raw' ? 4 : 3).map(Number)) };
    if (isColor(it.color)) out.color = it.color.toLowerCase();
    if (Number.isFinite(it.width) && it.width > 0 && it.width <= MAX_WIDTH) out.width = it.width;
    if (it.kind === 'raw' && Number.isFinite(it.angleDeg)) out.angleDeg = it.angleDeg;
    if (it.kind === 'shape') {
      if (!isShapeName(it.shape)) throw new Error(`${what}: "shape" must be a shape's name, not ${JSON.stringify(it.shape)}`);
      out.shape = it.shape;
      out.confidence = Number.isFinite(it.confidence) ? it.confidence : null;
      out.closed = it.closed !== false;
      if (Number.isFinite(it.angleDeg)) out.angleDeg = it.angleDeg;
      out.via = typeof it.via === 'string' ? it.via : 'correct';
      if (Array.isArray(it.sigma) && it.sigma.length === it.points.length && it.sigma.every(isFinitePoint)) {
        out.sigma = it.sigma.map((s) => [s[0], s[1]]);
      }
      if (Array.isArray(it.source)) {
        it.source.forEach((s, k) => checkPoints(s, `${what} source ${k}`));
        out.source = it.source;
      }
    }
    return out;
  });
}
