// Autosave to localStorage, export (SVG, PNG, JSON) and import. Nothing here touches the
// drawing directly: callers pass items in and get validated items back.
import { FORMAT, FORMAT_VERSION, itemJSON, validateDrawing } from './drawing.js';
import { bbox } from './geometry.js';
import { drawItems, sigmaBand, openBandWidth, isClosedItem, hasPressure, pressureFactor } from './render.js';
import { DEFAULT_WIDTH, widthOf } from './edit.js';

export const SCENE_KEY = 'gancnmp.scene.v1';
export const SETTINGS_KEY = 'gancnmp.settings.v1';

// localStorage can be missing (privacy modes, file://), throw on access, or be full.
function storage() {
  try {
    const s = window.localStorage;
    return s || null;
  } catch {
    return null;
  }
}

export function readJSON(key) {
  const s = storage();
  if (!s) return { value: null, error: 'storage unavailable' };
  try {
    const text = s.getItem(key);
    return { value: text ? JSON.parse(text) : null, error: null };
  } catch (e) {
    return { value: null, error: e.message };
  }
}

const FULL = 'browser storage is full';

export function writeJSON(key, value) {
  writeText(key, JSON.stringify(value));
}

function writeText(key, text) {
  const s = storage();
  if (!s) throw new Error('browser storage is not available');
  try {
    s.setItem(key, text);
  } catch (e) {
    const full = e && (e.name === 'QuotaExceededError' || e.code === 22 || e.code === 1014);
    throw new Error(full ? FULL : `browser storage refused the save (${e.message})`);
  }
}

// The scene is kept in parts: SCENE_KEY holds { format, version, savedAt, chunks: [key] } and
// each key a run of at most CHUNK_ITEMS items (a JSON array). A save writes only the runs that
// changed since the last save (a stroke: the last run) under new keys, then the list of keys,
// then removes the keys no longer listed, so that the list always names a complete drawing.
// One key for the whole scene cost a 2,000-stroke drawing (3.4 MB) 100-600 ms of the main
// thread per save (setItem alone), a stall 250 ms after every stroke.
export const CHUNK_ITEMS = 64;
const chunkPrefix = `${SCENE_KEY}.`;
// What the storage holds now: [{ key, items }] in order (the items are the page's objects),
// and the list as this page last wrote or read it. When the list in storage is another (the
// page open in a second tab saved since), none of the runs are taken as stored: the save
// writes them all and then removes every run it does not list, so the last save is whole.
let stored = [];
let storedList = null;
let keySeq = 0;
const keyTag = Math.random().toString(36).slice(2, 8);

// The runs of `items` to store: a run stored before is kept where the same items (the same
// objects) follow one another; the rest goes into new runs, a new run taking in a short run
// before it (so that strokes added one by one make full runs, not one run each).
export function planChunks(items, before = []) {
  const byFirst = new Map(before.map((c) => [c.items[0], c]));
  const out = [];
  let fresh = [];
  const flush = () => {
    const last = out[out.length - 1];
    if (fresh.length && last && last.items.length + fresh.length <= CHUNK_ITEMS) fresh = [...out.pop().items, ...fresh];
    for (let i = 0; i < fresh.length; i += CHUNK_ITEMS) out.push({ key: null, items: fresh.slice(i, i + CHUNK_ITEMS) });
    fresh = [];
  };
  for (let i = 0; i < items.length;) {
    const c = byFirst.get(items[i]);
    if (c && i + c.items.length <= items.length && c.items.every((it, k) => items[i + k] === it)) {
      flush();
      out.push(c);
      i += c.items.length;
    } else fresh.push(items[i++]);
  }
  flush();
  return out;
}

// Writes the scene: new runs, then the list, then drops what is no longer listed. When the new
// runs do not fit beside the old ones (a move of everything in a large drawing), the old ones
// go first: for those few milliseconds a closing page would leave an incomplete scene, which
// is the price of not failing a save that fits. On a failure the scene stored before stays
// (put back if it had to go).
export function saveScene(items, extra = {}) {
  const s = storage();
  if (!s) throw new Error('browser storage is not available');
  const head = s.getItem(SCENE_KEY);
  const ours = head === storedList;
  if (!ours) stored = [];
  const plan = planChunks(items, stored);
  const listed = new Set(plan.map((c) => c.key).filter(Boolean));
  const chunkText = (c) => `[${c.items.map(itemJSON).join(',')}]`;
  const dropped = stored.filter((c) => !listed.has(c.key));
  const written = [];
  let list = null;
  const write = () => {
    for (const c of plan) {
      if (c.key) continue;
      const key = `${chunkPrefix}${keyTag}${(keySeq++).toString(36)}`;
      writeText(key, chunkText(c));
      written.push(key);
      c.key = key;
    }
    list = JSON.stringify({ format: FORMAT, version: FORMAT_VERSION, ...extra, chunks: plan.map((c) => c.key) });
    writeText(SCENE_KEY, list);
  };
  const undo = () => {
    for (const key of written.splice(0)) s.removeItem(key);
    for (const c of plan) if (!listed.has(c.key)) c.key = null;
  };
  try {
    write();
  } catch (e) {
    undo();
    if (e.message !== FULL) throw e;
    // The old runs (and a scene of one key, from before runs) go first; put back on a failure.
    for (const c of dropped) s.removeItem(c.key);
    if (head !== null) s.removeItem(SCENE_KEY);
    try {
      write();
    } catch (again) {
      undo();
      for (const c of dropped) s.setItem(c.key, chunkText(c));
      if (head !== null) s.setItem(SCENE_KEY, head);
      throw again;
    }
  }
  const now = new Set(plan.map((c) => c.key));
  if (ours) {
    for (const c of dropped) s.removeItem(c.key);
  } else {
    for (const key of chunkKeys(s)) if (!now.has(key)) s.removeItem(key);
  }
  stored = plan;
  storedList = list;
}

const chunkKeys = (s) => {
  const keys = [];
  for (let i = 0; i < s.length; i++) {
    const key = s.key(i);
    if (key && key.startsWith(chunkPrefix)) keys.push(key);
  }
  return keys;
};

// Saves at most every `delay` ms; reports success/failure so the page can show it
// (a failing autosave must be visible, but must never stop drawing).
export function createAutosave(getItems, { delay = 250, onError, onSaved } = {}) {
  let timer = null;
  const save = () => {
    timer = null;
    try {
      saveScene(getItems(), { savedAt: new Date().toISOString() });
      onSaved && onSaved();
    } catch (e) {
      onError && onError(e);
    }
  };
  return {
    schedule() {
      if (timer === null) timer = setTimeout(save, delay);
    },
    flush() {
      if (timer !== null) {
        clearTimeout(timer);
        save();
      }
    },
  };
}

// The scene as stored: { items, error }, and the runs it was read from (the items' objects as
// returned). A scene saved in one key (before runs) is read too; its first save stores runs.
export function readScene() {
  const { value, error } = readJSON(SCENE_KEY);
  if (error) return { items: null, error, chunks: [] };
  if (!value) return { items: null, error: null, chunks: [] };
  try {
    if (!Array.isArray(value.chunks)) return { items: validateDrawing(value), error: null, chunks: [] };
    const parts = value.chunks.map((key) => {
      const part = readJSON(String(key));
      if (part.error || !Array.isArray(part.value)) throw new Error(part.error || `its part ${key} is missing`);
      return part.value;
    });
    const items = validateDrawing({ ...value, items: parts.flat() });
    let at = 0;
    const chunks = parts.map((part, i) => ({ key: value.chunks[i], items: items.slice(at, (at += part.length)) }));
    return { items, error: null, chunks };
  } catch (e) {
    return { items: null, error: `the saved drawing could not be read (${e.message})`, chunks: [] };
  }
}

// The scene at start-up: what readScene gives, and the storage from then on holds just what it
// lists (parts a save left behind when the page closed mid-way are removed).
export function loadScene() {
  const r = readScene();
  const s = storage();
  stored = r.chunks;
  storedList = s ? s.getItem(SCENE_KEY) : null;
  if (s && !r.error) {
    const listed = new Set(r.chunks.map((c) => c.key));
    for (const key of chunkKeys(s)) if (!listed.has(key)) s.removeItem(key);
  }
  return { items: r.items, error: r.error };
}

export function parseDrawingText(text) {
  let obj;
  try {
    obj = JSON.parse(text);
  } catch (e) {
    throw new Error(`not valid JSON (${e.message})`);
  }
  return validateDrawing(obj);
}

// Exports keep the page's coordinates but crop to the drawing plus a margin.
function exportBounds(items, width, height, margin = 16) {
  const all = items.flatMap((it) => it.points);
  if (!all.length) return { x: 0, y: 0, w: Math.max(1, width), h: Math.max(1, height) };
  const b = bbox(all);
  return { x: b.minX - margin, y: b.minY - margin, w: b.w + 2 * margin, h: b.h + 2 * margin };
}

const fmt = (v) => (Math.round(v * 100) / 100).toString();

// Shapes are clean vector paths: a closed outline ends with Z (its repeated first point
// dropped), an open mark (line, arrow) is its corners only, never closed. Raw strokes are the
// points as drawn.
const escapeAttr = (v) => String(v).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

export function toSVG(items, colors, { width, height, showSigma = false } = {}) {
  const b = exportBounds(items, width, height);
  const d = (pts, close) => {
    let list = pts;
    if (close && list.length > 2 && list[0][0] === list[list.length - 1][0] && list[0][1] === list[list.length - 1][1]) list = list.slice(0, -1);
    return list.map((p, i) => `${i ? 'L' : 'M'}${fmt(p[0])} ${fmt(p[1])}`).join(' ') + (close ? ' Z' : '');
  };
  const lines = [
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${fmt(b.x)} ${fmt(b.y)} ${fmt(b.w)} ${fmt(b.h)}" width="${fmt(b.w)}" height="${fmt(b.h)}">`,
    `<rect x="${fmt(b.x)}" y="${fmt(b.y)}" width="${fmt(b.w)}" height="${fmt(b.h)}" fill="${colors.bg}"/>`,
  ];
  if (showSigma) {
    for (const it of items) {
      if (it.kind !== 'shape' || !it.sigma) continue;
      if (isClosedItem(it)) lines.push(`<path class="sigma" fill="${colors.sigma}" d="${d(sigmaBand(it.points, it.sigma), true)}"/>`);
      else {
        lines.push(`<path class="sigma" fill="none" stroke="${colors.sigma}" stroke-width="${fmt(Math.max(1, openBandWidth(it.points, it.sigma)))}" ` +
          `stroke-linecap="round" stroke-linejoin="round" d="${d(it.points, false)}"/>`);
      }
    }
  }
  lines.push(`<g fill="none" stroke="${colors.ink}" stroke-width="${DEFAULT_WIDTH}" stroke-linecap="round" stroke-linejoin="round">`);
  for (const it of items) {
    const closed = isClosedItem(it);
    const attrs = it.kind === 'shape' ? ` data-shape="${escapeAttr(it.shape)}" data-closed="${closed}"` : '';
    // An item's own colour and width, where it has them; a pen stroke at its mean pressure.
    let width = widthOf(it);
    if (hasPressure(it)) width *= it.points.reduce((a, p) => a + pressureFactor(p[3]), 0) / it.points.length;
    const style = (it.color ? ` stroke="${escapeAttr(it.color)}"` : '') + (width !== DEFAULT_WIDTH ? ` stroke-width="${fmt(width)}"` : '');
    lines.push(`<path class="${it.kind}"${attrs} d="${d(it.points, closed)}"${style}/>`);
  }
  lines.push('</g>');
  lines.push('</svg>');
  return lines.join('\n');
}

export function toPNGBlob(items, colors, { width, height, scale = 2, showSigma = false } = {}) {
  const b = exportBounds(items, width, height);
  const canvas = document.createElement('canvas');
  canvas.width = Math.max(1, Math.ceil(b.w * scale));
  canvas.height = Math.max(1, Math.ceil(b.h * scale));
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = colors.bg;
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.setTransform(scale, 0, 0, scale, -b.x * scale, -b.y * scale);
  drawItems(ctx, items, colors, { showSigma });
  return new Promise((resolve, reject) =>
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('PNG encoding failed'))), 'image/png'),
  );
}

export function download(filename, data, type) {
  const blob = data instanceof Blob ? data : new Blob([data], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

export function stamp() {
  const d = new Date();
  const p = (n) => String(n).padStart(2, '0');
  return `${d.getFullYear()}${p(d.getMonth() + 1)}${p(d.getDate())}-${p(d.getHours())}${p(d.getMinutes())}`;
}
