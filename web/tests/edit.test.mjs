// Node-only tests of editing the drawing (js/edit.js, js/tools.js), the view (js/view.js) and
// the .excalidraw export (js/excalidraw.js): hit testing, the transforms of each shape kind,
// and one undo step for every edit.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import * as E from '../js/edit.js';
import { SelectTool, Eraser } from '../js/tools.js';
import { Drawing, validateDrawing, serialise } from '../js/drawing.js';
import { View } from '../js/view.js';
import { toExcalidraw } from '../js/excalidraw.js';
import { resample } from '../js/geometry.js';
import { checkExcalidraw } from './excalidraw_schema.mjs';

const near = (a, b, eps = 1e-6) => Math.abs(a - b) < eps;
const nearPt = (p, q, eps = 1e-6) => near(p[0], q[0], eps) && near(p[1], q[1], eps);
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

// Clean items as the engine gives them: a closed outline repeats its first point.
function square(id, cx, cy, half, angle = 0) {
  const pts = resample([[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]].map(([x, y]) => [x * half, y * half]), 41);
  return { id, kind: 'shape', shape: 'square', closed: true, angleDeg: angle, points: pts.map((p) => E.turn(p, angle)).map(([x, y]) => [x + cx, y + cy]) };
}
function circle(id, cx, cy, r) {
  const pts = Array.from({ length: 65 }, (_, k) => [cx + r * Math.cos((2 * Math.PI * k) / 64), cy + r * Math.sin((2 * Math.PI * k) / 64)]);
  return { id, kind: 'shape', shape: 'circle', closed: true, angleDeg: 0, points: pts };
}
const line = (id, a, b) => ({ id, kind: 'shape', shape: 'line', closed: false, angleDeg: Math.atan2(-(b[1] - a[1]), b[0] - a[0]) * 180 / Math.PI, points: [a, b] });
const arrow = (id) => ({ id, kind: 'shape', shape: 'arrow', closed: false, angleDeg: 0, points: [[0, 0], [100, 0], [80, -12], [100, 0], [80, 12]] });
const raw = (id, pts) => ({ id, kind: 'raw', points: pts.map((p, i) => [p[0], p[1], i * 16]) });

function drawingOf(...items) {
  const d = new Drawing();
  d.load(items);
  return d;
}

test('hit testing: within a few px of the ink, not inside an outline; the topmost item wins', () => {
  const sq = square(1, 100, 100, 50);
  const ln = line(2, [0, 150], [200, 150]); // over the square's bottom edge
  const items = [sq, ln];
  assert.equal(E.hitTest(items, [100, 52], 4), sq, 'near the top edge');
  assert.equal(E.hitTest(items, [100, 100], 4), null, 'the middle of the square is empty');
  assert.equal(E.hitTest(items, [100, 150], 4), ln, 'the line is on top');
  assert.equal(E.hitTest(items, [100, 44], 4), null, '6 px off is a miss');
  assert.ok(E.hitTest([{ ...sq, width: 10 }], [100, 44], 4), 'a bold line reaches further');
  // A rubber band takes what lies wholly inside it.
  assert.deepEqual(E.itemsInRect(items, [[40, 40], [160, 160]]).map((i) => i.id), [1]);
  assert.deepEqual(E.itemsInRect(items, [[210, 210], [-10, -10]]).map((i) => i.id), [1, 2]);
  // The eraser's path hits what it crosses, even between two of its samples.
  assert.deepEqual(E.touchedBySegment(items, [100, 0], [100, 300], 3).map((i) => i.id), [1, 2]);
  assert.deepEqual(E.touchedBySegment(items, [90, 90], [110, 110], 3), []);
});

test("an item's frame is its box in its own turn", () => {
  const f = E.itemFrame(square(1, 200, 100, 40, 30));
  assert.ok(near(f.cx, 200, 1e-9) && near(f.cy, 100, 1e-9));
  assert.ok(near(f.hw, 40, 1e-9) && near(f.hh, 40, 1e-9));
  assert.equal(f.angle, 30);
  const many = E.selectionFrame([square(1, 0, 0, 10), square(2, 100, 50, 10)]);
  assert.deepEqual([many.cx, many.cy, many.hw, many.hh, many.angle], [50, 25, 60, 35, 0]);
});

test('move: every point by the drag, time and pressure kept', () => {
  const r = { ...raw(1, [[0, 0], [10, 5]]), points: [[0, 0, 0, 0.5], [10, 5, 16, 0.7]] };
  const m = E.translateItem(r, 3, -4);
  assert.deepEqual(m.points, [[3, -4, 0, 0.5], [13, 1, 16, 0.7]]);
  assert.deepEqual(r.points[0], [0, 0, 0, 0.5], 'the original is untouched');
  const s = { ...square(2, 0, 0, 10), sigma: Array(41).fill([1, 1]) };
  assert.ok(E.translateItem(s, 1, 1).sigma, 'a move keeps the uncertainty');
});

test('resize: a turned square is stretched along its own sides (a rectangle, not a rhombus)', () => {
  const sq = square(1, 0, 0, 50, 30);
  const f = E.itemFrame(sq);
  const [out] = E.resizeItems([sq], f, 2, 1, [-f.hw, -f.hh]); // the far corner dragged out along u
  const g = E.itemFrame(out);
  assert.equal(out.shape, 'square');
  assert.equal(out.angleDeg, 30, 'its turn is kept');
  assert.ok(near(g.hw, 100, 1e-6) && near(g.hh, 50, 1e-6), `${g.hw} x ${g.hh}`);
  // Its corners are right angles: the side vectors are perpendicular.
  const c = E.frameCorners(g);
  const u = [c[1][0] - c[0][0], c[1][1] - c[0][1]], v = [c[3][0] - c[0][0], c[3][1] - c[0][1]];
  assert.ok(near(u[0] * v[0] + u[1] * v[1], 0, 1e-6));
  // The anchor corner stays put.
  assert.ok(nearPt(E.fromLocal(g, [-g.hw, -g.hh]), E.fromLocal(f, [-f.hw, -f.hh]), 1e-6));
  assert.equal(out.sigma, undefined);
});

test('resize: a circle becomes an ellipse; in a selection a turned item keeps its shape', () => {
  const c = circle(1, 0, 0, 50);
  const [e] = E.resizeItems([c], E.itemFrame(c), 2, 0.5, [0, 0]);
  for (const p of e.points) assert.ok(near((p[0] / 100) ** 2 + (p[1] / 25) ** 2, 1, 1e-9));
  assert.equal(e.shape, 'circle');
  // The engine gives a circle some turn: its box is upright all the same, and once stretched
  // its angleDeg is the turn of the axes it was stretched along.
  const spun = { ...circle(2, 0, 0, 50), angleDeg: 27.5 };
  assert.equal(E.itemFrame(spun).angle, 0);
  const [e2] = E.resizeItems([spun], E.itemFrame(spun), 2, 1, [0, 0]);
  assert.deepEqual([e2.angleDeg, E.itemFrame(e2).hw, E.itemFrame(e2).hh].map(Math.round), [0, 100, 50]);
  const r2 = E.rotateItem(e2, [0, 0], 30);
  assert.deepEqual([r2.angleDeg, E.itemFrame(r2).hw, E.itemFrame(r2).hh].map(Math.round), [30, 100, 50], 'a turned ellipse keeps its axes');
  // Two items, one turned 45 degrees: the selection (upright) is stretched 2x across.
  const items = [square(1, 0, 0, 20, 45), square(2, 100, 0, 20)];
  const f = E.selectionFrame(items);
  const out = E.resizeItems(items, f, 2, 1, [-f.hw, 0]);
  const turned = E.itemFrame(out[0]);
  assert.equal(out[0].angleDeg, 45);
  assert.ok(near(turned.hw, turned.hh, 1e-6), 'the turned square is still a square (no shear)');
  const upright = E.itemFrame(out[1]);
  assert.ok(near(upright.hw, 40, 1e-6) && near(upright.hh, 20, 1e-6), 'the upright one is stretched');
});

test('rotate: about the centre, the turn added to angleDeg', () => {
  const sq = square(1, 50, 50, 20);
  const r = E.rotateItem(sq, [50, 50], 90);
  assert.equal(r.angleDeg, 90);
  assert.ok(nearPt(r.points[0], [50 + (-20) * 0 + (-20) * 1, 50 - (-20) * 1 + (-20) * 0], 1e-9), `${r.points[0]}`);
  const f = E.itemFrame(r);
  assert.ok(near(f.cx, 50, 1e-9) && near(f.hw, 20, 1e-9));
  assert.equal(E.normAngle(190), -170);
  assert.equal(E.normAngle(-180), 180);
});

test("a line's end moves alone; an arrow's end keeps a clean symmetric head", () => {
  const l = line(1, [0, 0], [100, 0]);
  const l2 = E.moveEnd(l, 1, [0, -50]);
  assert.deepEqual(l2.points, [[0, 0], [0, -50]]);
  assert.ok(near(l2.angleDeg, 90));
  const a = arrow(2);
  const a2 = E.moveEnd(a, 1, [0, 100]); // the tip swung to straight down
  const [tail, tip, b1, tip2, b2] = a2.points;
  assert.deepEqual(tail, [0, 0]);
  assert.deepEqual(tip, [0, 100]);
  assert.deepEqual(tip2, tip);
  assert.ok(near(dist(b1, tip), dist(a.points[2], a.points[1])) && near(dist(b2, tip), dist(b1, tip)), 'the barbs keep their length');
  assert.ok(near(b1[1], 80) && near(b2[1], 80) && near(b1[0], -b2[0]) && near(Math.abs(b1[0]), 12), `head ${b1} ${b2}`);
  assert.ok(near(a2.angleDeg, -90));
  const moved = E.moveEnd(a, 0, [50, 0]);
  assert.deepEqual(moved.points.slice(0, 2), [[50, 0], [100, 0]]);
  assert.ok(nearPt(moved.points[2], [80, -12]) && nearPt(moved.points[4], [80, 12]));
  // Not a clean mark (a raw stroke, a blended arrow): no end handles, nothing moves.
  assert.equal(E.openEnds(raw(3, [[0, 0], [1, 1]])), null);
  assert.equal(E.moveEnd(raw(3, [[0, 0], [1, 1]]), 1, [5, 5]).points[1][0], 1);
});

test('handles: corners and a rotate knob, end knobs for a line; what a press grabs', () => {
  const h = E.handles([square(1, 100, 100, 50)], 1);
  assert.equal(h.corners.length, 4);
  const pad = E.PAD_PX;
  assert.deepEqual(h.corners[0], [50 - pad, 50 - pad]);
  assert.deepEqual(E.handleAt(h, [50 - pad + 2, 50 - pad], 1), { type: 'corner', index: 0 });
  assert.deepEqual(E.handleAt(h, h.rotate, 1), { type: 'rotate' });
  assert.deepEqual(E.handleAt(h, [100, 100], 1), { type: 'inside' });
  assert.equal(E.handleAt(h, [300, 300], 1), null);
  // At 200% the handles are the same size on screen: half in world units.
  const h2 = E.handles([square(1, 100, 100, 50)], 2);
  assert.deepEqual(E.handleAt(h2, [50 - pad / 2 + 3, 50 - pad / 2], 2), { type: 'corner', index: 0 });
  assert.deepEqual(E.handleAt(h2, [50 - pad / 2 + 5, 50 - pad / 2], 2), { type: 'inside' }, '10 screen px off the corner');
  const lh = E.handles([line(2, [0, 0], [100, 0])], 1);
  assert.deepEqual(lh.corners, []);
  assert.deepEqual(E.handleAt(lh, [99, 1], 1), { type: 'end', index: 1 });
});

// ---------------------------------------------------------------- the select tool: one undo step per edit

function undoRestores(d, before, what) {
  assert.notDeepEqual(d.items, before, `${what} changed the drawing`);
  d.undo();
  assert.deepEqual(d.items, before, `one undo takes back the ${what}`);
  d.redo();
  assert.notDeepEqual(d.items, before, `redo does the ${what} again`);
}

test('select tool: click selects, shift-click adds, a band selects what it surrounds', () => {
  const d = drawingOf(square(1, 100, 100, 50), square(2, 300, 100, 50), raw(3, [[500, 100], [520, 120]]));
  const s = new SelectTool(d);
  s.press([100, 50]);
  assert.equal(s.release([100, 50]), null, 'a click edits nothing');
  assert.deepEqual(s.ids, [1]);
  s.press([300, 50], { shift: true });
  s.release();
  assert.deepEqual(s.ids, [1, 2]);
  s.press([300, 50], { shift: true });
  assert.deepEqual(s.ids, [1], 'shift-click on a selected item takes it out');
  s.press([700, 300]);
  assert.deepEqual(s.ids, [], 'a press on nothing clears');
  s.drag([240, 40]);
  assert.deepEqual(s.band, [[700, 300], [240, 40]]);
  s.release([240, 40]);
  assert.deepEqual(s.ids.sort(), [2, 3]);
  assert.equal(d.canUndo(), false, 'selecting is not an edit');
  s.selectAll();
  assert.deepEqual(s.ids, [1, 2, 3]);
});

test('select tool: move, resize (Shift keeps the aspect), rotate (Shift snaps to 15 degrees), end drag: one undo step each', () => {
  const sq = square(1, 100, 100, 50);
  const d = drawingOf(sq, line(2, [300, 100], [400, 100]));
  const s = new SelectTool(d);
  // Move by the drag.
  let before = d.items;
  s.press([100, 50]);
  s.drag([110, 60]);
  assert.ok(s.preview.get(1), 'a preview while dragging');
  assert.deepEqual(d.items, before, 'nothing committed while dragging');
  assert.equal(s.release([130, 70]), 'move');
  assert.ok(near(E.itemFrame(d.get(1)).cx, 130) && near(E.itemFrame(d.get(1)).cy, 120), 'moved by the drag');
  undoRestores(d, before, 'move');

  // Resize by the se corner: to twice the width, the nw corner fixed.
  before = d.items;
  let h = E.handles(s.items, 1);
  const se = h.corners[2];
  s.press(se);
  assert.equal(s.release([se[0] + 100, se[1]]), 'resize');
  let f = E.itemFrame(d.get(1));
  assert.ok(near(f.hw, 100, 1e-6) && near(f.hh, 50, 1e-6), `${f.hw} x ${f.hh}`);
  assert.ok(near(f.cx - f.hw, 80, 1e-6) && near(f.cy - f.hh, 70, 1e-6), 'nw corner kept');
  undoRestores(d, before, 'resize');
  d.undo();
  // With Shift: the aspect kept.
  s.press(se);
  s.release([se[0] + 100, se[1]], { shift: true });
  f = E.itemFrame(d.get(1));
  assert.ok(near(f.hw, f.hh, 1e-6) && near(f.hw, 75, 1e-6), `${f.hw} x ${f.hh}`);
  d.undo();

  // Rotate by the knob: a quarter turn about the centre, and with Shift onto 15 degrees.
  before = d.items;
  h = E.handles(s.items, 1);
  const c = [h.inner.cx, h.inner.cy];
  s.press(h.rotate);
  const r = dist(h.rotate, c);
  assert.equal(s.release([c[0] - r, c[1]]), 'rotate'); // from straight up to the left: +90
  assert.ok(near(d.get(1).angleDeg, 90, 1e-6));
  undoRestores(d, before, 'rotate');
  d.undo();
  s.press(h.rotate);
  const t = (11 * Math.PI) / 180; // 11 degrees past straight up
  s.release([c[0] - r * Math.sin(t), c[1] - r * Math.cos(t)], { shift: true });
  assert.ok(near(d.get(1).angleDeg, 15, 1e-9), `snapped: ${d.get(1).angleDeg}`);
  d.undo();

  // A line's end handle moves that end.
  s.set([2]);
  before = d.items;
  s.press([400, 100]);
  assert.equal(s.release([400, 200]), 'move end');
  assert.deepEqual(d.get(2).points, [[300, 100], [400, 200]]);
  undoRestores(d, before, 'end drag');
});

test('select tool: nudge, delete, duplicate, restyle; the eraser: one undo step each', () => {
  const d = drawingOf(square(1, 100, 100, 50), raw(2, [[300, 100], [320, 140], [340, 100]]));
  const s = new SelectTool(d);
  s.set([1]);
  let before = d.items;
  assert.equal(s.nudge(10, 0), 'nudge');
  assert.ok(near(E.itemFrame(d.get(1)).cx, 110));
  undoRestores(d, before, 'nudge');

  before = d.items;
  assert.equal(s.duplicate(), 'duplicate');
  assert.equal(d.items.length, 3);
  const copy = d.items[2];
  assert.notEqual(copy.id, 1);
  assert.deepEqual(s.ids, [copy.id], 'the copy is selected');
  assert.ok(near(E.itemFrame(copy).cx, E.itemFrame(d.get(1)).cx + 16));
  undoRestores(d, before, 'duplicate');
  d.undo();

  s.set([1, 2]);
  before = d.items;
  assert.equal(s.restyle({ color: '#e03131', width: 5 }), 'style');
  assert.deepEqual(d.items.map((i) => [i.color, i.width]), [['#e03131', 5], ['#e03131', 5]]);
  undoRestores(d, before, 'style');
  assert.equal(E.restyle(d.get(1), { color: null }).color, undefined, 'the default ink is no colour');

  before = d.items;
  assert.equal(s.remove(), 'delete');
  assert.deepEqual(d.items, []);
  assert.deepEqual(s.items, []);
  undoRestores(d, before, 'delete');
  d.undo();

  // The eraser: a gesture across both items removes both, in one step.
  const er = new Eraser(d);
  before = d.items;
  er.press([100, 0]);
  er.drag([100, 30]);
  assert.equal(er.erased.size, 0);
  er.drag([100, 200]);
  assert.deepEqual([...er.erased], [1]);
  er.drag([320, 200]);
  er.drag([320, 90]);
  assert.equal(er.release([320, 90]), 'erase');
  assert.deepEqual(d.items, []);
  d.undo();
  assert.deepEqual(d.items, before, 'one undo brings both back');
  er.press([700, 700]);
  assert.equal(er.release(), null, 'erasing nothing is no edit');
});

// WCAG's contrast ratio of two #rrggbb colours (relative luminance of sRGB).
function contrast(a, b) {
  const lum = (hex) => {
    const [r, g, bl] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255).map((c) => (c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4));
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

test('the palette: 6-8 colours, each readable on the light and the dark canvas of style.css; three pen widths', () => {
  const css = fs.readFileSync(new URL('../style.css', import.meta.url), 'utf8');
  const dark = css.slice(css.indexOf('prefers-color-scheme: dark'));
  const varOf = (text, name) => text.match(new RegExp(`--${name}:\\s*(#[0-9a-f]{6})`, 'i'))[1];
  const themes = [['light', varOf(css, 'canvas-bg'), varOf(css, 'ink')], ['dark', varOf(dark, 'canvas-bg'), varOf(dark, 'ink')]];
  assert.notEqual(themes[0][1], themes[1][1], 'two canvases');
  assert.ok(E.PALETTE.length >= 6 && E.PALETTE.length <= 8, `${E.PALETTE.length} colours`);
  assert.equal(E.PALETTE.filter((p) => p.color === null).length, 1, "one of them the theme's ink");
  for (const [theme, bg, ink] of themes) {
    assert.ok(contrast(ink, bg) >= 7, `the ink on the ${theme} canvas: ${contrast(ink, bg).toFixed(2)}:1`);
    for (const p of E.PALETTE.filter((q) => q.color)) {
      assert.ok(contrast(p.color, bg) >= 3.4, `${p.name} ${p.color} on the ${theme} canvas ${bg}: ${contrast(p.color, bg).toFixed(2)}:1`);
    }
  }
  assert.equal(contrast('#777777', '#ffffff') < 4.5 && contrast('#ffffff', '#000000') > 20, true, 'the measure itself');
  assert.deepEqual(E.WIDTHS.map((w) => w.width), [1.5, 2.5, 5]);
  assert.ok(E.WIDTHS.some((w) => w.width === E.DEFAULT_WIDTH));
});

test('styles, turned strokes and pen pressure survive a saved file', () => {
  const items = [
    { id: 1, kind: 'raw', points: [[0, 0, 0, 0.25], [5, 5, 16, 0.75]], color: '#2F9E44', width: 5, angleDeg: 20 },
    { ...square(2, 0, 0, 10), color: '#e03131', width: 1.5 },
    { id: 3, kind: 'raw', points: [[0, 0], [1, 1]], color: 'red', width: -1 },
  ];
  const back = validateDrawing(JSON.parse(JSON.stringify(serialise(items))));
  assert.deepEqual(back[0].points, items[0].points);
  assert.deepEqual([back[0].color, back[0].width, back[0].angleDeg], ['#2f9e44', 5, 20]);
  assert.deepEqual([back[1].color, back[1].width], ['#e03131', 1.5]);
  assert.deepEqual([back[2].color, back[2].width], [undefined, undefined], 'a bad colour or width is dropped');
});

test('the view: zoom about the pointer keeps the point under it, 10% to 800%, pan by whole device pixels', () => {
  const v = new View();
  v.dpr = 2;
  const w = v.toWorld([300, 200]);
  v.zoomAt(2, [300, 200]);
  assert.ok(nearPt(v.toWorld([300, 200]), w, 0.5));
  assert.equal(v.scale, 2);
  for (let i = 0; i < 20; i++) v.zoomAt(2, [0, 0]);
  assert.equal(v.scale, 8);
  for (let i = 0; i < 40; i++) v.zoomAt(0.5, [0, 0]);
  assert.equal(v.scale, 0.1);
  v.reset();
  v.panBy(10.3, -4.6);
  assert.deepEqual([v.x, v.y], [10.5, -4.5]);
  assert.deepEqual(v.toScreen(v.toWorld([7, 9])), [7, 9]);
  const seen = v.visible(100, 50);
  assert.deepEqual([seen.minX, seen.minY, seen.maxX, seen.maxY], [-10.5, 4.5, 89.5, 54.5]);
});

// ---------------------------------------------------------------- .excalidraw

test('.excalidraw: corrected shapes as Excalidraw rectangles, ellipses, diamonds, lines and arrows; the rest as freedraw; valid by the schema', () => {
  const diamond = { ...square(3, 400, 100, 40), shape: 'diamond' };
  const items = [
    { ...square(1, 100, 100, 50, 30), color: '#e03131', width: 5 },
    circle(2, 250, 100, 40),
    diamond,
    line(4, [0, 300], [100, 250]),
    { ...arrow(5), width: 1.5 },
    { id: 6, kind: 'shape', shape: 'heart', closed: true, angleDeg: 0, points: [[0, 0], [10, 0], [5, 8], [0, 0]] },
    { id: 7, kind: 'raw', points: [[10, 10, 0, 0.2], [20, 30, 16, 0.9]] },
    raw(8, [[50, 50], [60, 40], [70, 55]]),
  ];
  const file = JSON.parse(JSON.stringify(toExcalidraw(items, { now: 1700000000000 })));
  assert.deepEqual(checkExcalidraw(file), []);
  assert.deepEqual(file.elements.map((e) => e.type), ['rectangle', 'ellipse', 'diamond', 'line', 'arrow', 'freedraw', 'freedraw', 'freedraw']);
  const [rect, ell, , ln, ar, , pen] = file.elements;
  assert.deepEqual([rect.x, rect.y, rect.width, rect.height], [50, 50, 100, 100]);
  assert.ok(near(rect.angle, 2 * Math.PI - Math.PI / 6, 1e-9), 'turned 30 degrees counter-clockwise = 330 clockwise');
  assert.deepEqual([rect.strokeColor, rect.strokeWidth], ['#e03131', 4]);
  assert.deepEqual([ell.x, ell.y, ell.width, ell.height, ell.strokeColor, ell.strokeWidth], [210, 60, 80, 80, '#1e1e1e', 2]);
  assert.deepEqual([ln.x, ln.y, ln.points], [0, 300, [[0, 0], [100, -50]]]);
  assert.deepEqual([ar.points, ar.endArrowhead, ar.startArrowhead, ar.strokeWidth], [[[0, 0], [100, 0]], 'arrow', null, 1]);
  assert.deepEqual(pen.pressures, [0.2, 0.9]);
  // The checker itself refuses what Excalidraw would not read.
  assert.ok(checkExcalidraw({ ...file, version: 1 }).length);
  assert.ok(checkExcalidraw({ ...file, elements: [{ ...rect, angle: -1 }] }).length);
  assert.ok(checkExcalidraw({ ...file, elements: [{ ...ln, points: [[1, 1], [2, 2]] }] }).length);
});

