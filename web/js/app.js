// Wires the page together: input -> drawing model -> engine -> renderer, plus the toolbar,
// autosave and the `window.app` handle that the browser tests read.
//
// What happens to a stroke (see also README in this folder):
//   pen-up -> the stroke is committed as 'raw' (one undo step)
//          -> if it continues the open shape in progress (engine.continuesGroup) it joins it
//          -> a closed stroke/group is corrected at once; an open one waits GROUP_PAUSE_MS for
//             a continuation, then is corrected alone (auto mode)
//          -> the correction replaces the raw strokes by one 'shape' (another undo step),
//             unless its confidence is below the threshold
//          -> a stroke that continues the open marks corrected last (a line, then the next side
//             drawn after the pause; a box's top and bottom, then a side) reopens them: they
//             are strokes of the shape in progress again, so that a shape drawn slowly, side by
//             side, is still one shape; if the whole is no shape, the marks are put back (ui.chain)
//          -> open strokes drawn soon after a closed shape that are that shape with it (the side
//             it was closed with before it was drawn) join it (joinLastShape)
// The shapes are the model's vocabulary (engine.vocabulary()): closed outlines (circle, star,
// heart...) and open marks (line, arrow), whose clean result is an open path (a line's two
// ends; an arrow's tail, tip, barb, tip, barb) and is kept and drawn as that path. An open
// stroke waits for a continuation (an arrow's head drawn as one or two more strokes).
import { Engine, MODELS } from './engine.js';
import { Drawing, serialise } from './drawing.js';
import { Renderer, shapePicture } from './render.js';
import { attachPointer, attachToolbar, attachKeys, SHORTCUTS } from './input.js';
import * as store from './storage.js';
import { blend, blendOpen, concatStrokes, pathLength, bbox } from './geometry.js';
import { View } from './view.js';
import { SelectTool, Eraser, CLICK_TOL_PX, ERASER_PX } from './tools.js';
import { PALETTE, WIDTHS, DEFAULT_WIDTH, handles as selectionHandles, handleAt, hitTest } from './edit.js';
import { toExcalidraw, EXCALIDRAW_MIME } from './excalidraw.js';
import { TeachPanel } from './teach_panel.js';
import { openEarly as openTaughtStore } from './taught_store.js';

const GROUP_PAUSE_MS = 700;   // a pause this long after an open stroke ends the shape in progress
const CHAIN_MARKS = 4;        // the open marks corrected last that a later stroke may reopen (a box's sides)
const JOIN_SHAPE_MS = 2000;   // open strokes begun this soon after a closed shape may be its own (joinLastShape)
const GHOST_INTERVAL_MS = 60; // completion is cheap, but 60 ms is as fast as the eye needs
const GHOST_MIN_LENGTH = 60;  // CSS px: shorter strokes say too little about the shape
const GHOST_MIN_POINTS = 8;
const GHOST_MAX_FRACTION = 0.97; // a stroke this complete needs no ghost

const $ = (id) => document.getElementById(id);

// color: null is the theme's ink; width: the pen's, for new strokes.
const settings = { snap: 'auto', threshold: 0.5, strength: 1, sigma: false, model: 'gan-cnmp', color: null, width: DEFAULT_WIDTH };
const isPaletteColor = (c) => PALETTE.some((p) => p.color === c);
const isPenWidth = (w) => WIDTHS.some((p) => p.width === w);
{
  const saved = store.readJSON(store.SETTINGS_KEY).value;
  if (saved && typeof saved === 'object') {
    if (['auto', 'hold', 'off'].includes(saved.snap)) settings.snap = saved.snap;
    if (Number.isFinite(saved.threshold)) settings.threshold = Math.min(1, Math.max(0, saved.threshold));
    if (Number.isFinite(saved.strength)) settings.strength = Math.min(1, Math.max(0, saved.strength));
    if (typeof saved.sigma === 'boolean') settings.sigma = saved.sigma;
    if (saved.model in MODELS) settings.model = saved.model;
    if (isPaletteColor(saved.color)) settings.color = saved.color;
    if (isPenWidth(saved.width)) settings.width = saved.width;
  }
}

// The engine, the model file and the taught shapes' storage start loading before the rest of
// the page is set up (the module compiles off the main thread meanwhile); app.ready, below,
// waits for them.
performance.mark('gancnmp:app-start');
Engine.prefetch(settings.model);
openTaughtStore();
const engineLoading = Engine.create();
engineLoading.catch(() => {}); // handled where app.ready awaits it

const drawing = new Drawing();
const canvas = $('canvas');
const view = new View();
const renderer = new Renderer(canvas, view);
let engine = null;
const TOOLS = ['pen', 'select', 'eraser'];
const select = new SelectTool(drawing, { scale: () => view.scale });
const eraser = new Eraser(drawing, { scale: () => view.scale });
// A new stroke's style: only what differs from the defaults is stored.
const penStyle = () => ({ ...(settings.color ? { color: settings.color } : {}), ...(settings.width !== DEFAULT_WIDTH ? { width: settings.width } : {}) });
// A shape made of strokes takes the style of its first stroke.
const styleOf = (it) => ({ ...(it && it.color ? { color: it.color } : {}), ...(it && Number.isFinite(it.width) ? { width: it.width } : {}) });

const ui = {
  tool: 'pen',      // 'pen' | 'select' | 'eraser'
  pointer: null,    // where the pointer is (world), for the eraser's ring
  current: null,    // points of the stroke being drawn
  group: null,      // { ids: [item ids], timer, reopened } open strokes that may still become one shape
                    // (reopened: { marks, ids }, the open marks it reopened and their strokes' raw ids)
  chain: [],        // ids of the open marks corrected last (at most CHAIN_MARKS), in order
  sign: [],         // ids of the lines kept or put back as drawn last as writing (crossedSign), in order
  lastClosed: null, // { id, at } the closed shape made last and when (performance.now())
  faint: null,      // { id, strokes } last correction: the strokes as drawn, shown faintly
  ghost: null,      // completion result + forId (the raw item it completes, null while drawing)
  holdArmed: false,
  pending: [],      // strokes drawn while the model loads ({ id, heldStill }); null once it is in or failed
  latencyStart: null,
  ghostScheduled: false, // a ghost is being made for the stroke in progress
  strokeSeq: 0,          // counts the strokes begun: a ghost made for an earlier one is dropped
  ghostTimer: null,
  lastGhostAt: 0,
};

const app = {
  lastLatencyMs: null,
  modelName: null,
  modelInfo: null,
  engineError: null,
  ready: null,     // Promise -> true when the engine and model are in
  drawable: null,  // Promise -> true at the first frame: strokes drawn from then on are corrected
  messages: [],
  get state() {
    return {
      items: drawing.items,
      group: ui.group ? [...ui.group.ids] : [],
      ghost: ui.ghost ? {
        shape: ui.ghost.shape, fraction: ui.ghost.fraction, points: ui.ghost.points, forId: ui.ghost.forId,
        closed: ui.ghost.closed, angleDeg: ui.ghost.angleDeg, confidence: ui.ghost.confidence,
      } : null,
      faint: ui.faint ? ui.faint.id : null,
      drawing: !!ui.current,
      canUndo: drawing.canUndo(),
      canRedo: drawing.canRedo(),
      settings: { ...settings },
      tool: ui.tool,
      selection: select.items.map((it) => it.id),
      view: { scale: view.scale, x: view.x, y: view.y },
    };
  },
};
window.app = app;

// ---------------------------------------------------------------- messages and status

let messageKind = null;
function showMessage(text, kind = 'error') {
  const box = $('message');
  $('message-text').textContent = text.charAt(0).toUpperCase() + text.slice(1);
  box.dataset.kind = kind;
  box.hidden = false;
  messageKind = kind;
  app.messages.push(text);
}
function hideMessage(kind) {
  if (kind && messageKind !== kind) return;
  $('message').hidden = true;
  messageKind = null;
}

let statusTimer = null;
function flash(text) {
  const s = $('status');
  s.textContent = text;
  clearTimeout(statusTimer);
  statusTimer = setTimeout(() => { statusTimer = null; s.textContent = idleStatus(); }, 4000);
}
// "a, b, c or d"
function listOf(words, last = 'or') {
  if (words.length < 2) return words.join('');
  return `${words.slice(0, -1).join(', ')} ${last} ${words[words.length - 1]}`;
}
const shapeNames = () => (engine && engine.ready ? engine.vocabulary().map((s) => s.name) : []);
function idleStatus() {
  if (!engine || !engine.ready) return 'Drawing without correction';
  const n = drawing.items.length;
  const names = shapeNames();
  return n ? `${n} item${n === 1 ? '' : 's'}` : names.length ? `Draw a ${listOf(names)}` : 'Draw a shape';
}

// ---------------------------------------------------------------- helpers

const engineReady = () => !!(engine && engine.ready);

// Engine calls are fast but may throw on odd strokes; an exception must never cost a stroke.
function guarded(fn, fallback, what) {
  try {
    return fn();
  } catch (e) {
    if (what) flash(`${what}: ${e.message}`);
    return fallback;
  }
}

function groupStrokes() {
  if (!ui.group) return [];
  return ui.group.ids.map((id) => drawing.get(id)).filter((it) => it && it.kind === 'raw').map((it) => it.points);
}

function cancelGroup() {
  if (ui.group) clearTimeout(ui.group.timer);
  ui.group = null;
}

// "Until the next action": the faint original and a leftover ghost go away.
function clearTransient() {
  ui.faint = null;
  ui.ghost = null;
}

const isDot = (pts) => pts.length < 3 || pathLength(pts) < 4;

// ---------------------------------------------------------------- correction

// chained: an open mark made here may be reopened by a stroke that continues it (settleGroup).
function correctIds(ids, t0, { chained = false } = {}) {
  let items = ids.map((id) => drawing.get(id)).filter((it) => it && it.kind === 'raw');
  if (!items.length || !engineReady()) return false;
  let strokes = items.map((it) => it.points);
  let r;
  try {
    r = engine.correct(strokes);
  } catch (e) {
    flash(`Not corrected (${e.message}); kept as drawn`);
    return false;
  }
  // The shape may stand for the group's outline only: the marks inside it stay as drawn.
  if (r.strokes) {
    items = r.strokes.map((i) => items[i]).filter(Boolean);
    strokes = items.map((it) => it.points);
  }
  const pct = Math.round(r.confidence * 100);
  if (!(r.confidence >= settings.threshold)) {
    flash(`Kept as drawn: ${r.shape} only ${pct}% sure (threshold ${Math.round(settings.threshold * 100)}%)`);
    // Not a shape (a word, a doodle): no dashed suggestion to complete it into one either.
    if (ui.ghost && ids.includes(ui.ghost.forId)) ui.ghost = null;
    return false;
  }
  if (crossedSign(r, items) || onWriting(r, items)) return false;
  const shape = shapeItem(r, strokes, items[0]);
  drawing.replace(items.map((it) => it.id), [shape], 'correction');
  if (shape.closed) ui.lastClosed = { id: shape.id, at: performance.now() };
  if (!shape.closed && chained) {
    // The chain goes on when its marks are the items just before this one, else starts anew.
    const at = drawing.items.findIndex((it) => it.id === shape.id);
    const before = drawing.items.slice(Math.max(0, at - ui.chain.length), at).map((it) => it.id);
    const goesOn = before.length === ui.chain.length && before.every((id, i) => id === ui.chain[i]);
    ui.chain = [...(goesOn ? ui.chain : []), shape.id].slice(-CHAIN_MARKS);
  }
  showCorrection(shape, ids, t0);
  return true;
}

// Whether a correction `r` of the raw `items` is a line of one stroke made in auto mode: what
// crossedSign and onWriting judge (a stroke held still to snap, in hold mode, is corrected as asked).
const autoLineOfOneStroke = (r, items) => settings.snap === 'auto' && !r.closed && r.points.length === 2 && items.length === 1;

// Lines crossing in their middles are a sign written in strokes (an x, a plus, a hash), and a
// line joining two at their middles a letter's (an H's bar), as `gancnmp group` finds
// (core/grouping.hpp, leave_crossed_lines): a line just found (`r`, for the raw `items`) that is
// so with the lines drawn just before it (the open marks corrected last, and the lines already
// put back so) stays as drawn, and so do the corrected lines it crosses or joins, put back as
// drawn. True if it did. A line is judged by its ends as drawn.
// Only in auto mode: a stroke held still to snap (hold mode) is corrected as asked.
function crossedSign(r, items) {
  if (!autoLineOfOneStroke(r, items)) return false;
  const ends = (pts) => [pts[0], pts[pts.length - 1]];
  // (a line: an open shape of the vocabulary whose clean path is its two ends)
  const straight = new Set(engine.vocabulary().filter((v) => !v.closed && v.outline.length === 2).map((v) => v.name));
  const marks = ui.chain.map((id) => drawing.get(id))
    .filter((m) => m && m.kind === 'shape' && straight.has(m.shape) && Array.isArray(m.source) && m.source.length === 1);
  const kept = ui.sign.map((id) => drawing.get(id)).filter((it) => it && it.kind === 'raw');
  const before = [...marks, ...kept];
  if (!before.length) return false;
  const crossed = guarded(() => engine.crossedLines([ends(items[0].points), ...before.map((it) => ends(it.source ? it.source[0] : it.points))]), []);
  if (!crossed[0]) return false;
  const putBack = marks.filter((m, i) => crossed[i + 1]);
  const raws = putBack.map((m) => rawItemsOf(m, m.source)[0]);
  if (putBack.length) drawing.replace(putBack.map((m) => m.id), raws, 'correction');
  ui.chain = ui.chain.filter((id) => drawing.get(id));
  ui.sign = [...kept.map((it) => it.id), ...raws.map((it) => it.id), items[0].id].slice(-CHAIN_MARKS);
  if (ui.ghost && ui.ghost.forId === items[0].id) ui.ghost = null;
  flash('Kept as drawn: lines crossing or joined at their middles are writing (x, +, #, H)');
  return true;
}

// A line drawn on a stroke just left as drawn, one of its ends on that stroke's ink (an F's or
// an E's bar on the stroke of its stem, an A's bar across its caret), is part of that writing,
// as `gancnmp group` finds (core/grouping.hpp, leave_lines_on_drawings): a line just found
// (`r`, for the raw `items`) stays as drawn when it is so with the strokes left as drawn among
// the items just before it. True if it did. Only in auto mode, as crossedSign.
function onWriting(r, items) {
  if (!autoLineOfOneStroke(r, items)) return false;
  const at = drawing.items.findIndex((it) => it.id === items[0].id);
  const before = drawing.items.slice(Math.max(0, at - (CHAIN_MARKS - 1)), at).filter((it) => it.kind === 'raw' && !isDot(it.points));
  if (!before.length || !guarded(() => engine.lineOnDrawings(items[0].points, r.points, before.map((it) => it.points)), false)) return false;
  if (ui.ghost && ui.ghost.forId === items[0].id) ui.ghost = null;
  flash('Kept as drawn: a line drawn on writing is part of it (an F\'s bar, an A\'s)');
  return true;
}

// A correction just made (`shape`, in place of the items `ids`): its strokes as drawn shown
// faintly, a ghost for one of them dropped, the latency timed, and a word of it.
function showCorrection(shape, ids, t0) {
  ui.faint = { id: shape.id, strokes: shape.source };
  if (ui.ghost && ids.includes(ui.ghost.forId)) ui.ghost = null;
  ui.latencyStart = t0;
  const n = shape.source.length;
  flash(`${shape.shape} · ${Math.round(shape.confidence * 100)}%${n > 1 ? ` · ${n} strokes` : ''} — R reverts`);
}

// The drawing's item for a correction `r` of `strokes`, in the style of `like`.
function shapeItem(r, strokes, like) {
  const raw = strokes.length === 1 ? strokes[0] : concatStrokes(strokes);
  // Open marks stay open paths: at full strength exactly the clean path (straight shaft,
  // symmetric head), never blended into a loop.
  const b = r.closed ? blend(raw, r.points, r.sigma, settings.strength) : blendOpen(raw, r.points, r.sigma, settings.strength);
  return {
    id: drawing.newId(),
    kind: 'shape',
    points: b.points,
    sigma: b.sigma,
    shape: r.shape,
    confidence: r.confidence,
    closed: r.closed,
    angleDeg: r.angleDeg,
    via: strokes.length > 1 ? 'group' : 'correct',
    source: strokes,
    ...styleOf(like),
  };
}

// Open strokes begun soon after a closed shape was made, right after it, that are the same shape
// with it, standing for all their strokes (the side a hexagon drawn side by side was closed
// with before it was drawn), are that shape: it replaces them both (one step), as `gancnmp
// group` joins two groups that together are one closed shape. True if it did.
function joinLastShape(g, t0) {
  const last = ui.lastClosed;
  if (settings.snap !== 'auto' || g.reopened || !last || !(g.began - last.at <= JOIN_SHAPE_MS)) return false;
  const items = g.ids.map((id) => drawing.get(id));
  if (!items.length || !items.every((it) => it && it.kind === 'raw')) return false;
  const shape = drawing.items[drawing.items.findIndex((it) => it.id === items[0].id) - 1];
  if (!shape || shape.id !== last.id || shape.kind !== 'shape' || !Array.isArray(shape.source)) return false;
  const strokes = [...shape.source, ...items.map((it) => it.points)];
  const r = guarded(() => engine.correct(strokes), null);
  if (!r || r.shape !== shape.shape || !r.closed || r.strokes || !(r.confidence >= settings.threshold)) return false;
  const merged = shapeItem(r, strokes, shape);
  drawing.replace([shape.id, ...g.ids], [merged], 'correction');
  ui.lastClosed = { id: merged.id, at: last.at };
  showCorrection(merged, g.ids, t0);
  return true;
}

// The shape in progress is over: correct it (auto mode) or leave it as drawn.
function settleGroup(t0) {
  const g = ui.group;
  if (!g) return;
  clearTimeout(g.timer);
  ui.group = null;
  if (settings.snap === 'auto') correctGroup(g, t0);
  renderer.request();
}

// Corrects the shape in progress; its open mark, if it is one, may be reopened by the next
// stroke (ui.chain). When the group reopened marks and the whole is no shape, the marks are put
// back as they were (in the reopening stroke's step, if nothing came after it), then the strokes
// after them are corrected; unless those are no shape either (a D's bowl drawn on from its stem
// after a pause): then the marks and they are one drawing, left as drawn whole, as `gancnmp
// group` leaves strokes that join but make no shape when one of them is none.
function correctGroup(g, t0) {
  if (joinLastShape(g, t0) || correctIds(g.ids, t0, { chained: true }) || !g.reopened) return;
  const { marks, ids, step } = g.reopened;
  if (!ids.every((id) => drawing.get(id))) return;
  const rest = g.ids.filter((id) => !ids.includes(id)).map((id) => drawing.get(id)).filter((it) => it && it.kind === 'raw' && !isDot(it.points));
  const r = rest.length ? guarded(() => engine.correct(rest.map((it) => it.points)), null) : null;
  if (r && !(r.confidence >= settings.threshold)) return;
  // Put back within the reopening stroke's own step when nothing came after it: undo then takes
  // the stroke back, not the marks' strokes as drawn.
  if (!drawing.amendLast(step, ids, marks)) drawing.replace(ids, marks, 'correction');
  ui.chain = marks.map((m) => m.id);
  correctIds(g.ids.filter((id) => !ids.includes(id)), t0, { chained: true });
}

// A shape's strokes as drawn, as new raw items in its style (a revert, a reopened mark).
function rawItemsOf(shape, strokes) {
  return strokes.map((points) => ({ id: drawing.newId(), kind: 'raw', points, ...styleOf(shape) }));
}

// The open marks corrected last, as the drawing's last items in order, unchanged; else none.
function chainedMarks() {
  const n = ui.chain.length, tail = drawing.items.slice(-n);
  const ok = n > 0 && tail.length === n && tail.every((it, i) => it.id === ui.chain[i] && it.kind === 'shape' && !it.closed && Array.isArray(it.source));
  if (!ok) ui.chain = [];
  return ok ? tail : [];
}

// A stroke that continues the open marks corrected last reopens them: their strokes as drawn
// and the new one are the shape in progress (one undo step, as the stroke's). True if it did.
function reopenChain(item) {
  if (settings.snap !== 'auto') return false;
  const marks = chainedMarks();
  if (!marks.length) return false;
  const sources = marks.flatMap((m) => m.source);
  if (!guarded(() => engine.continuesGroup(sources, item.points), false)) return false;
  const reopened = marks.map((m) => rawItemsOf(m, m.source));
  drawing.replace(marks.map((m) => m.id), [...reopened.flat(), item], 'stroke');
  ui.chain = [];
  ui.faint = null;
  const ids = reopened.flat().map((it) => it.id);
  ui.group = { ids: [...ids, item.id], timer: null, reopened: { marks, ids, step: drawing.lastStep() } };
  return true;
}

function armGroupTimer() {
  clearTimeout(ui.group.timer);
  ui.group.timer = setTimeout(() => settleGroup(performance.now()), GROUP_PAUSE_MS);
}

// The dashed suggestion for a stroke in progress. A closed shape: the rest of its outline (not
// when the stroke is all but complete). A straight stroke so far: the engine says it is a
// line and gives the clean line itself (fraction 1), shown when it is confident about it.
const ghostWorth = (points) => engineReady() && points.length >= GHOST_MIN_POINTS && pathLength(points) >= GHOST_MIN_LENGTH;
// The completion shown as the ghost, or null: an open mark only when the engine is sure of it,
// a closed shape only when some of it is missing.
function ghostOf(r) {
  if (!r) return null;
  if (!r.closed) return r.confidence >= settings.threshold ? r : null;
  if (!(r.fraction < GHOST_MAX_FRACTION)) return null;
  return r;
}
function completion(points) {
  return ghostWorth(points) ? ghostOf(guarded(() => engine.complete(points), null)) : null;
}

// The ghost of the stroke in progress, at most every GHOST_INTERVAL_MS, made by the engine's
// completion worker (engine.completeLater): the page's thread only draws it. One request at a
// time; a result is shown only if its stroke is still being drawn.
function scheduleGhost() {
  if (ui.ghostScheduled || !engineReady()) return;
  const wait = GHOST_INTERVAL_MS - (performance.now() - ui.lastGhostAt);
  if (wait > 0) {
    // Too soon: come back when the interval is over, so that the ghost always catches up with
    // the stroke's last points (the pen may have stopped moving meanwhile).
    if (!ui.ghostTimer) ui.ghostTimer = setTimeout(() => { ui.ghostTimer = null; if (ui.current) scheduleGhost(); }, wait);
    return;
  }
  const points = ui.current, n = points.length, stroke = ui.strokeSeq;
  ui.lastGhostAt = performance.now();
  if (!ghostWorth(points)) return;
  ui.ghostScheduled = true; // until the answer is in
  const shown = (r) => {
    ui.ghostScheduled = false;
    if (!ui.current || ui.strokeSeq !== stroke) return;
    ui.ghost = r ? { ...r, forId: null } : null;
    renderer.request();
    if (ui.current.length > n) scheduleGhost(); // the pen went on meanwhile
  };
  engine.completeLater(points).then((r) => shown(ghostOf(r)), () => shown(null));
}

function acceptGhost() {
  const g = ui.ghost;
  if (!g) return false;
  let stroke, rawId;
  if (pointer.drawing) {
    stroke = pointer.abort();
    ui.current = null;
    ui.holdArmed = false;
    if (ui.group) settleGroup(performance.now());
    rawId = drawing.newId();
    drawing.add({ id: rawId, kind: 'raw', points: stroke, ...penStyle() });
  } else {
    const it = g.forId != null ? drawing.get(g.forId) : null;
    if (!it || it.kind !== 'raw') {
      ui.ghost = null;
      return false;
    }
    stroke = it.points;
    rawId = it.id;
    if (ui.group && ui.group.ids.includes(rawId)) cancelGroup();
  }
  const shape = {
    id: drawing.newId(),
    kind: 'shape',
    points: g.points,
    sigma: g.sigma,
    shape: g.shape,
    confidence: g.confidence,
    closed: g.closed,
    angleDeg: g.angleDeg,
    via: 'complete',
    source: [stroke],
    ...(g.forId != null ? styleOf(drawing.get(rawId)) : penStyle()),
  };
  drawing.replace([rawId], [shape], 'completion');
  ui.ghost = null;
  ui.faint = { id: shape.id, strokes: [stroke] };
  ui.latencyStart = performance.now();
  flash(`Completed as ${g.shape} — R reverts`);
  return true;
}

// ---------------------------------------------------------------- input

function strokeEnded(points, info) {
  ui.current = null;
  ui.holdArmed = false;
  ui.ghost = null; // the live ghost is recomputed below for strokes that stay open
  const item = { id: drawing.newId(), kind: 'raw', points, ...penStyle() };
  if (isDot(points)) {
    settleGroup(info.upTime);
    drawing.add(item);
    return;
  }
  if (!engineReady()) {
    drawing.add(item);
    // Drawn before the model is in: corrected when it is (correctPending), as if drawn then.
    if (ui.pending) ui.pending.push({ id: item.id, heldStill: info.heldStill });
    return;
  }
  routeStroke(item, info);
}

// A finished stroke into the pipeline: it joins the shape in progress or starts one; a closed
// one is corrected at once, an open one waits for a continuation. `added`: the item is in the
// drawing already (a stroke drawn before the model was in).
function routeStroke(item, { heldStill, upTime }, added = false) {
  const points = item.points;
  let joined = false;
  if (ui.group) {
    const strokes = groupStrokes();
    joined = strokes.length > 0 && guarded(() => engine.continuesGroup(strokes, points), false);
  }
  if (ui.group && !joined) settleGroup(upTime);
  if (!joined && !added && reopenChain(item)) joined = true;
  else {
    if (!added) drawing.add(item);
    if (joined) ui.group.ids.push(item.id);
    else ui.group = { ids: [item.id], timer: null, began: upTime - (points.at(-1)?.[2] ?? 0) };
  }

  const closed = guarded(() => engine.groupIsClosed(groupStrokes()), false);
  const snap = settings.snap === 'auto' || (settings.snap === 'hold' && heldStill);
  if (snap && (closed || settings.snap === 'hold')) {
    const g = ui.group;
    cancelGroup();
    correctGroup(g, upTime);
    return;
  }
  if (closed) {
    cancelGroup();
    const r = completion(points);
    ui.ghost = r ? { ...r, forId: item.id } : null;
    return;
  }
  // Open: maybe the next stroke finishes it. Keep the ghost so that Tab can still accept it.
  const r = completion(points);
  ui.ghost = r ? { ...r, forId: item.id } : null;
  armGroupTimer();
}

// The model is in: the strokes drawn while it loaded go through the pipeline now, in the order
// drawn (those erased or undone meanwhile are left out), as if they had just been drawn.
function correctPending() {
  const list = ui.pending || [];
  ui.pending = null;
  if (!engineReady()) return;
  for (const p of list) {
    const it = drawing.get(p.id);
    if (it && it.kind === 'raw') routeStroke(it, { heldStill: p.heldStill, upTime: performance.now() }, true);
  }
  if (list.length) renderer.request();
}

const CURSORS = { corner: ['nwse-resize', 'nesw-resize'], rotate: 'grab', end: 'crosshair', inside: 'move' };
function cursorFor(p) {
  const sel = select.items;
  const grab = sel.length ? handleAt(selectionHandles(sel, view.scale), p, view.scale) : null;
  if (grab && grab.type === 'corner') return CURSORS.corner[grab.index % 2];
  if (grab) return CURSORS[grab.type];
  return hitTest(drawing.items, p, CLICK_TOL_PX / view.scale) ? 'pointer' : '';
}

// The select and eraser tools: a gesture is one edit, committed (one undo step) at its end.
const toolGesture = {
  begin(p, { shiftKey }) {
    clearTransient();
    closePopovers();
    if (ui.tool === 'select') select.press(p, { shift: shiftKey });
    else eraser.press(p);
    renderer.request();
    return true;
  },
  move(points, { shiftKey }) {
    const p = points[points.length - 1];
    ui.pointer = p;
    if (ui.tool === 'select') select.drag(p, { shift: shiftKey });
    else eraser.drag(p);
    renderer.request();
  },
  end(points, { shiftKey }) {
    const p = points[points.length - 1];
    const label = ui.tool === 'select' ? select.release(p, { shift: shiftKey }) : eraser.release(p);
    if (label) flash(`${label[0].toUpperCase()}${label.slice(1)} — Ctrl+Z undoes`);
    renderer.request();
  },
  cancel() {
    select.cancel();
    eraser.cancel();
    renderer.request();
  },
};

const pointer = attachPointer(canvas, {
  begin(p, info) {
    if (ui.tool !== 'pen') {
      cancelGroup();
      return toolGesture.begin(p, info);
    }
    if (ui.group) clearTimeout(ui.group.timer); // the pause is over; decide at pen-up
    clearTransient();
    closePopovers();
    ui.current = [p];
    ui.strokeSeq++;
    ui.lastGhostAt = performance.now();
    renderer.request();
    return true;
  },
  move(points, info) {
    if (ui.tool !== 'pen') return toolGesture.move(points, info);
    ui.current = points;
    scheduleGhost();
    renderer.request();
  },
  end(points, info) {
    if (ui.tool !== 'pen') return toolGesture.end(points, info);
    try {
      strokeEnded(points, info);
    } catch (e) {
      // Whatever went wrong, the stroke must survive.
      if (!drawing.items.some((it) => it.points === points)) drawing.add({ id: drawing.newId(), kind: 'raw', points });
      cancelGroup();
      showMessage(`Something went wrong while correcting (${e.message}). The stroke is kept as drawn.`, 'warn');
    }
    renderer.request();
  },
  cancel() {
    if (ui.tool !== 'pen') return toolGesture.cancel();
    ui.current = null;
    ui.ghost = null;
    ui.holdArmed = false;
    if (ui.group) armGroupTimer();
    renderer.request();
  },
  // The cursor says what a press would grab; the eraser shows its reach.
  hover(p) {
    ui.pointer = p;
    if (ui.tool === 'select' && p) canvas.style.cursor = cursorFor(p);
    else if (canvas.style.cursor) canvas.style.cursor = '';
    if (ui.tool === 'eraser') renderer.request();
  },
  holdChanged(armed) {
    if (settings.snap !== 'hold') return;
    ui.holdArmed = armed;
    renderer.request();
  },
}, view);

// ---------------------------------------------------------------- actions

function undo() {
  cancelGroup();
  clearTransient();
  const label = drawing.undo();
  flash(label ? `Undid ${label}` : 'Nothing to undo');
}
function redo() {
  cancelGroup();
  clearTransient();
  const label = drawing.redo();
  flash(label ? `Redid ${label}` : 'Nothing to redo');
}
function revert() {
  const f = ui.faint;
  const shape = f && drawing.get(f.id);
  if (!shape) return flash('Nothing to revert');
  cancelGroup();
  const raws = rawItemsOf(shape, shape.source || f.strokes);
  drawing.replace([shape.id], raws, 'revert');
  ui.faint = null;
  flash('Reverted to the stroke as drawn');
}
function clearAll() {
  if (!drawing.items.length) return;
  cancelGroup();
  clearTransient();
  drawing.clear();
  flash('Cleared — Ctrl+Z brings it back');
}

function setTool(name) {
  if (!TOOLS.includes(name) || pointer.drawing) return;
  if (name !== 'select') select.clear();
  if (name !== 'pen') {
    settleGroup(performance.now());
    clearTransient();
  }
  ui.tool = name;
  canvas.dataset.tool = name;
  canvas.style.cursor = '';
  syncControls();
  renderer.request();
}
function selectAll() {
  setTool('select');
  select.selectAll();
  renderer.request();
}
// Keyboard edits of the selection; each returns whether it did something (else the key is
// left to the browser).
function editSelection(fn) {
  if (pointer.drawing || !select.items.length) return false;
  clearTransient();
  const label = fn();
  if (label) flash(`${label[0].toUpperCase()}${label.slice(1)} — Ctrl+Z undoes`);
  renderer.request();
  return !!label;
}
const nudge = (dx, dy) => editSelection(() => select.nudge(dx, dy));
const deleteSelection = () => editSelection(() => select.remove());
const duplicate = () => editSelection(() => select.duplicate());
// Delete / Backspace: deletes the selection; with nothing selected it does nothing to the
// drawing (clearing the page is the toolbar's Clear), it only says so.
function deleteKey() {
  if (deleteSelection()) return true;
  if (!pointer.drawing && !select.items.length) flash('Nothing selected: Clear is in the toolbar');
  return false;
}
function escape() {
  select.clear();
  closePopovers();
  renderer.request();
}
function zoomBy(factor) {
  view.zoomAt(factor, [renderer.width / 2, renderer.height / 2]);
}

function saveSettings() {
  guarded(() => store.writeJSON(store.SETTINGS_KEY, settings), null);
}

function setSetting(name, value) {
  if (name === 'snap' && ['auto', 'hold', 'off'].includes(value)) {
    settings.snap = value;
    if (value !== 'auto' && ui.group) cancelGroup();
    flash({ auto: 'Snap: on pen-up', hold: 'Snap: rest the pen ½ s before lifting', off: 'Snap: off (Tab still accepts completions)' }[value]);
  } else if (name === 'threshold' || name === 'strength') {
    settings[name] = Math.min(1, Math.max(0, Number(value)));
  } else if (name === 'sigma') {
    settings.sigma = !!value;
  } else if (name === 'color' || name === 'width') {
    // The pen's style for new strokes, and the selection's.
    const v = name === 'color' ? (value === 'ink' || !value ? null : value) : Number(value);
    if (name === 'color' ? v !== null && !isPaletteColor(v) : !isPenWidth(v)) return;
    settings[name] = v;
    if (select.items.length) editSelection(() => select.restyle({ [name]: v }));
  } else if (name === 'model') {
    setModel(value);
    return;
  } else return;
  saveSettings();
  syncControls();
  renderer.request();
}

async function setModel(name) {
  if (!(name in MODELS)) return false;
  if (!engine) {
    showMessage(`Cannot switch model: ${app.engineError || 'the engine is not loaded'}`);
    syncControls();
    return false;
  }
  $('model').disabled = true;
  flash(`Loading ${MODELS[name].label}…`);
  try {
    const info = await teach.loadInto(engine, name); // the person's taught shapes, if any were kept
    app.modelName = name;
    app.modelInfo = info;
    showVocabulary();
    settings.model = name;
    saveSettings();
    hideMessage('model');
    flash(`Model: ${MODELS[name].label}`);
    return true;
  } catch (e) {
    showMessage(`${e.message}. ${engine.ready ? `Still using ${MODELS[engine.modelName].label}.` : 'Drawing works, but strokes are not corrected.'}`, 'model');
    return false;
  } finally {
    $('model').disabled = false;
    syncControls();
  }
}

function exportJSON() {
  closePopovers();
  const data = serialise(drawing.items, {
    canvas: { width: renderer.width, height: renderer.height },
    model: app.modelName,
  });
  store.download(`drawing-${store.stamp()}.json`, JSON.stringify(data, null, 1), 'application/json');
  flash('Exported JSON');
}
async function exportPNG() {
  closePopovers();
  try {
    const blob = await store.toPNGBlob(drawing.items, renderer.colors, { width: renderer.width, height: renderer.height, showSigma: settings.sigma });
    store.download(`drawing-${store.stamp()}.png`, blob);
    flash('Exported PNG');
  } catch (e) {
    showMessage(`PNG export failed: ${e.message}`, 'warn');
  }
}
function exportSVG() {
  closePopovers();
  const svg = store.toSVG(drawing.items, renderer.colors, { width: renderer.width, height: renderer.height, showSigma: settings.sigma });
  store.download(`drawing-${store.stamp()}.svg`, svg, 'image/svg+xml');
  flash('Exported SVG');
}
function exportExcalidraw() {
  closePopovers();
  const data = toExcalidraw(drawing.items);
  store.download(`drawing-${store.stamp()}.excalidraw`, JSON.stringify(data, null, 1), EXCALIDRAW_MIME);
  flash('Exported .excalidraw');
}
function importJSON() {
  $('import-file').click();
}
$('import-file').addEventListener('change', async (e) => {
  const file = e.target.files && e.target.files[0];
  e.target.value = '';
  if (!file) return;
  try {
    if (file.size > 50 * 1024 * 1024) throw new Error('file is larger than 50 MB');
    const items = store.parseDrawingText(await file.text());
    cancelGroup();
    clearTransient();
    drawing.load(items, { undoable: true });
    hideMessage('import');
    flash(`Imported ${items.length} item${items.length === 1 ? '' : 's'} from ${file.name} — Ctrl+Z undoes`);
  } catch (err) {
    showMessage(`Could not import ${file.name}: ${err.message}. Your drawing is unchanged.`, 'import');
  }
});

// ---------------------------------------------------------------- toolbar and popovers

function closePopovers(except) {
  document.querySelectorAll('.popover').forEach((p) => {
    if (p !== except) p.hidden = true;
  });
  document.querySelectorAll('[data-action="toggle"]').forEach((b) => {
    const pop = $(b.dataset.value);
    b.setAttribute('aria-expanded', String(!!pop && !pop.hidden));
  });
}
function togglePopover(id) {
  const pop = $(id);
  pop.hidden = !pop.hidden;
  closePopovers(pop);
}
document.addEventListener('pointerdown', (e) => {
  if (!e.target.closest('.popover, [data-action="toggle"]')) closePopovers();
});

$('shortcuts').append(
  ...SHORTCUTS.map(([keys, what]) => {
    const row = document.createElement('div');
    const dt = document.createElement('dt');
    dt.append(...keys.split(', ').flatMap((k, i) => {
      const kbd = document.createElement('kbd');
      kbd.textContent = k;
      return i ? [', ', kbd] : [kbd];
    }));
    const dd = document.createElement('dd');
    dd.textContent = what;
    row.append(dt, dd);
    return row;
  }),
);

// The style buttons, from the one list of colours and widths.
{
  const cap = (w) => w[0].toUpperCase() + w.slice(1);
  $('palette').append(...PALETTE.map((p) => {
    const b = document.createElement('button');
    Object.assign(b.dataset, { action: 'color', value: p.color || 'ink' });
    b.className = 'swatch';
    b.title = p.color ? cap(p.name) : 'Ink (follows light and dark mode)';
    b.setAttribute('aria-label', cap(p.name));
    b.style.setProperty('--swatch', p.color || 'var(--ink)');
    return b;
  }));
  $('widths').append(...WIDTHS.map((w) => {
    const b = document.createElement('button');
    Object.assign(b.dataset, { action: 'width', value: String(w.width) });
    b.className = 'width';
    b.title = `${cap(w.name)} pen`;
    b.setAttribute('aria-label', cap(w.name));
    b.style.setProperty('--w', `${w.width}px`);
    b.append(document.createElement('i'));
    return b;
  }));
}

// The help lists the shapes the loaded model knows (its vocabulary), each with a small picture
// drawn from its clean outline.
function showVocabulary() {
  const shapes = engineReady() ? engine.vocabulary() : [];
  const list = $('vocabulary');
  list.replaceChildren(
    ...shapes.map((s) => {
      const li = document.createElement('li');
      li.dataset.shape = s.name;
      li.dataset.closed = String(s.closed);
      li.title = s.closed ? `${s.name}: a closed outline` : `${s.name}: an open mark (one stroke, or several)`;
      const name = document.createElement('span');
      name.textContent = s.name;
      li.append(shapePicture(s, 28), name);
      return li;
    }),
  );
  const names = shapes.map((s) => s.name);
  $('help-draw').textContent = names.length
    ? `Draw a ${listOf(names)} — in one stroke or several, at any size and turn. The clean shape replaces it when you lift the pen; the stroke you drew stays faint until your next action. Anything else (a word, a letter or a sign like x or + in strokes, a doodle) stays as drawn.`
    : 'No model is loaded: strokes stay as drawn.';
}

const actions = {
  undo, redo, revert, clear: clearAll,
  accept: () => acceptGhost(),
  exportJSON, exportPNG, exportSVG, exportExcalidraw, importJSON,
  tool: setTool, selectAll, duplicate, nudge, deleteKey,
  color: (v) => setSetting('color', v),
  width: (v) => setSetting('width', v),
  resetView: () => view.reset(),
  zoom: (f) => zoomBy(Number(f)),
  setting: setSetting,
  snap: (v) => setSetting('snap', v),
  toggleSigma: () => setSetting('sigma', !settings.sigma),
  toggleModel: () => setModel(settings.model === 'gan-cnmp' ? 'cnmp' : 'gan-cnmp'),
  toggle: (id) => togglePopover(id),
  teach: () => teach.toggle(),
  help: () => togglePopover('help-pop'),
  dismiss: () => hideMessage(),
  escape,
};
attachToolbar(document.body, actions);
attachKeys(actions);

function syncControls() {
  document.querySelectorAll('[data-action="snap"]').forEach((b) => b.setAttribute('aria-pressed', String(b.dataset.value === settings.snap)));
  $('sigma').setAttribute('aria-pressed', String(settings.sigma));
  $('model').value = settings.model;
  $('strength').value = settings.strength;
  $('strength-out').textContent = settings.strength.toFixed(2);
  $('threshold').value = settings.threshold;
  $('threshold-out').textContent = settings.threshold.toFixed(2);
  document.querySelectorAll('[data-action="tool"]').forEach((b) => b.setAttribute('aria-pressed', String(b.dataset.value === ui.tool)));
  document.querySelectorAll('[data-action="color"]').forEach((b) => b.setAttribute('aria-pressed', String((b.dataset.value === 'ink' ? null : b.dataset.value) === settings.color)));
  document.querySelectorAll('[data-action="width"]').forEach((b) => b.setAttribute('aria-pressed', String(Number(b.dataset.value) === settings.width)));
  $('model-status').textContent = app.modelName
    ? `${MODELS[app.modelName].label}${app.modelInfo && app.modelInfo.mode ? ` (${app.modelInfo.mode})` : ''}`
    : app.engineError ? 'no engine' : 'no model';
}

// Chips float next to what they act on; positions follow the scene after each frame.
function place(chip, pts) {
  if (!pts || !pts.length) {
    chip.hidden = true;
    return;
  }
  const b = bbox(pts.map((p) => view.toScreen(p)));
  chip.hidden = false;
  const w = chip.offsetWidth, h = chip.offsetHeight;
  const x = Math.min(Math.max(4, b.maxX + 8), renderer.width - w - 4);
  const y = Math.min(Math.max(4, b.minY - h - 6), renderer.height - h - 4);
  chip.style.transform = `translate(${Math.round(x)}px, ${Math.round(y)}px)`;
}

function afterFrame() {
  if (ui.latencyStart !== null) {
    app.lastLatencyMs = performance.now() - ui.latencyStart;
    ui.latencyStart = null;
    $('latency').textContent = `pen-up → shape ${app.lastLatencyMs.toFixed(1)} ms`;
  }
  $('undo').disabled = !drawing.canUndo();
  $('redo').disabled = !drawing.canRedo();
  const faintShape = ui.faint && drawing.get(ui.faint.id);
  place($('revert'), !ui.current && faintShape ? faintShape.points : null);
  place($('accept'), ui.ghost && !ui.current ? ui.ghost.points : null);
  $('accept-tool').disabled = !ui.ghost;
  $('zoom').textContent = `${Math.round(view.scale * 100)}%`;
}

// The selection's box follows the items while they are dragged (the preview), and the
// items dragged or erased are left out of the cached layer (hidden) while the gesture lasts.
function selectionScene() {
  if (ui.tool !== 'select') return { handles: null, preview: null, hidden: null, band: null };
  const preview = select.preview;
  const items = select.items.map((it) => (preview && preview.get(it.id)) || it);
  return {
    handles: items.length ? selectionHandles(items, view.scale) : null,
    preview,
    hidden: select.hidden,
    band: select.band,
  };
}

renderer.scene = () => ({
  ...selectionScene(),
  ...(ui.tool === 'eraser' && eraser.erased ? { hidden: eraser.erased } : {}),
  pen: { color: settings.color, width: settings.width },
  eraser: ui.tool === 'eraser' && ui.pointer ? { at: ui.pointer, r: ERASER_PX / view.scale } : null,
  items: drawing.items,
  showSigma: settings.sigma,
  faint: ui.faint && drawing.get(ui.faint.id) ? ui.faint.strokes : null,
  group: ui.group && ui.group.ids.length > 1 ? groupStrokes() : null,
  groupLive: false,
  ghost: ui.ghost,
  current: ui.current,
  holdArmed: ui.holdArmed,
});
renderer.afterFrame = afterFrame;

// ---------------------------------------------------------------- persistence

const autosave = store.createAutosave(() => drawing.items, {
  onError: (e) => showMessage(`Autosave failed: ${e.message}. Keep drawing; use Export → JSON to keep your work.`, 'storage'),
  onSaved: () => hideMessage('storage'),
});
drawing.onChange(() => {
  // The buttons follow the history at once (not a frame later).
  $('undo').disabled = !drawing.canUndo();
  $('redo').disabled = !drawing.canRedo();
  autosave.schedule();
  renderer.request();
  if (!statusTimer) $('status').textContent = idleStatus();
});
window.addEventListener('pagehide', () => autosave.flush());
document.addEventListener('visibilitychange', () => document.visibilityState === 'hidden' && autosave.flush());

{
  const { items, error } = store.loadScene();
  if (items) drawing.load(items);
  if (error && error !== 'storage unavailable') showMessage(`${error}. Starting with an empty page.`, 'storage');
  if (error === 'storage unavailable') showMessage('Browser storage is unavailable: the drawing will not survive a reload. Use Export → JSON to keep it.', 'storage');
}

// ---------------------------------------------------------------- teaching a shape

// The Teach panel (teach_panel.js) learns shapes in a Web Worker and hands the page's engine
// the taught model; the page then lists the new shape and corrects it like the others.
const teach = new TeachPanel({
  engine: () => engine,
  selection: () => select.items,
  drawing: () => pointer.drawing, // a stroke or a drag in progress
  modelLoaded: (info) => {
    app.modelInfo = info;
    showVocabulary();
    syncControls();
    if (!statusTimer) $('status').textContent = idleStatus();
  },
  flash,
  warn: (text) => showMessage(text, 'warn'),
});

// ---------------------------------------------------------------- start

view.onChange(() => renderer.request());
canvas.dataset.tool = ui.tool;
new ResizeObserver(() => renderer.resize()).observe(canvas);
window.addEventListener('resize', () => renderer.resize()); // devicePixelRatio changes (zoom)
matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => renderer.themeChanged());
renderer.resize();
syncControls();
$('status').textContent = 'Loading the model… (what you draw now is corrected when it is in)';
// The page takes strokes from its first frame on, before the engine and model are in (they are
// corrected then): app.drawable resolves at that frame (mark gancnmp:drawable).
app.drawable = new Promise((resolve) => requestAnimationFrame(() => {
  performance.mark('gancnmp:drawable');
  resolve(true);
}));

app.ready = (async () => {
  try {
    engine = await engineLoading;
    performance.mark('gancnmp:engine-created');
  } catch (e) {
    app.engineError = e.message;
    showMessage(`${e.message}. Drawing works, but strokes are not corrected.`, 'engine');
    showVocabulary();
    syncControls();
    $('status').textContent = idleStatus();
    return false;
  }
  const ok = await setModel(settings.model);
  if (!ok && settings.model !== 'gan-cnmp' && !engine.ready) await setModel('gan-cnmp');
  if (!engine.ready) showVocabulary();
  $('status').textContent = idleStatus();
  renderer.request();
  performance.mark('gancnmp:ready');
  return engine.ready;
})();
app.ready.then(() => {
  correctPending();
  renderer.warmSpare(); // the pans' layer, off the way to the first stroke
});

// Exposed for tests and the console; the UI does not use these.
Object.assign(app, { drawing, settings, view, select, renderer, teach, undo, redo, revert, clear: clearAll, accept: acceptGhost, setModel, setSetting, setTool });
app.savedItems = () => store.readScene().items || []; // what a reload would bring back
Object.defineProperty(app, 'engine', { get: () => engine }); // tests simulate a crashed module through it
