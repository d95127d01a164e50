// Autosave to localStorage, export (SVG, PNG, JSON) and import. Nothing here touches the
// drawing directly: callers pass items in and get validated items back.
import { serialise, validateDrawing } from './drawing.js';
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

export function writeJSON(key, value) {
  const s = storage();
  if (!s) throw new Error('browser storage is not available');
  try {
    s.setItem(key, JSON.stringify(value));
  } catch (e) {
    const full = e && (e.name === 'QuotaExceededError' || e.code === 22 || e.code === 1014);
    throw new Error(full ? 'browser storage is full' : `browser storage refused the save (${e.message})`);
  }
}

// Saves at most every `delay` ms; reports success/failure so the page can show it
// (a failing autosave must be visible, but must never stop drawing).
export function createAutosave(getItems, { delay = 250, onError, onSaved } = {}) {
  let timer = null;
  const save = () => {
    timer = null;
    try {
      writeJSON(SCENE_KEY, serialise(getItems(), { savedAt: new Date().toISOString() }));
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

export function loadScene() {
  const { value, error } = readJSON(SCENE_KEY);
  if (error) return { items: null, error };
  if (!value) return { items: null, error: null };
  try {
    return { items: validateDrawing(value), error: null };
  } catch (e) {
    return { items: null, error: `the saved drawing could not be read (${e.message})` };
  }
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
