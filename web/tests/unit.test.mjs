// Node-only tests of the pure modules (no browser, no engine): geometry, drawing model, server.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { rng } from './strokes.mjs';
import { resample, blend, blendOpen, OPEN_BLEND_POINTS, pathLength, concatStrokes, bbox } from '../js/geometry.js';
import { Drawing, validateDrawing, serialise, itemJSON } from '../js/drawing.js';
import { resolveInRoot, createServer } from '../serve.mjs';

const square = (n = 41) => {
  const v = [[0, 0], [100, 0], [100, 100], [0, 100], [0, 0]];
  return resample(v, n);
};

test('resample spaces points evenly by arc length and keeps both ends', () => {
  const r = resample([[0, 0], [10, 0], [10, 30]], 5);
  assert.equal(r.length, 5);
  assert.deepEqual(r[0], [0, 0]);
  assert.deepEqual(r[4], [10, 30]);
  for (let i = 1; i < r.length; i++) assert.ok(Math.abs(Math.hypot(r[i][0] - r[i - 1][0], r[i][1] - r[i - 1][1]) - 10) < 1e-9);
});

test('blend at strength 1 gives the shape, started where the stroke starts and in its direction', () => {
  const shape = square();
  // The stroke starts at the bottom-right corner and runs the other way round.
  const stroke = resample([[100, 100], [100, 0], [0, 0], [0, 100], [100, 100]], 60).map(([x, y]) => [x + 2, y - 1]);
  const b = blend(stroke, shape, null, 1);
  assert.equal(b.points.length, shape.length);
  assert.deepEqual(b.points[0], [100, 100]);
  assert.deepEqual(b.points[1].map(Math.round), [100, 90], 'follows the stroke (up the right side)');
  assert.deepEqual(b.points[b.points.length - 1], b.points[0], 'still closed');
});

test('blend at strength 0 gives the stroke resampled, 0.5 lies half way', () => {
  const shape = square();
  const stroke = resample([[5, 5], [95, 8], [97, 96], [3, 92], [5, 5]], 80);
  const raw = blend(stroke, shape, null, 0).points;
  const rs = resample(stroke, shape.length);
  raw.slice(0, -1).forEach((p, i) => assert.ok(Math.hypot(p[0] - rs[i][0], p[1] - rs[i][1]) < 1e-9));
  const full = blend(stroke, shape, null, 1).points;
  const half = blend(stroke, shape, null, 0.5).points;
  half.slice(0, -1).forEach((p, i) => {
    assert.ok(Math.abs(p[0] - (raw[i][0] + full[i][0]) / 2) < 1e-9 && Math.abs(p[1] - (raw[i][1] + full[i][1]) / 2) < 1e-9);
  });
});

test('blend reorders sigma with the points', () => {
  const shape = square(5); // corners
  const sigma = shape.map((_, i) => [i, i]);
  const stroke = [[100, 0], [100, 100], [0, 100], [0, 0], [100, 0]];
  const b = blend(stroke, shape, sigma, 1);
  assert.deepEqual(b.points[0], [100, 0]);
  assert.deepEqual(b.sigma[0], [1, 1]);
  assert.deepEqual(b.sigma[1], [2, 2]);
});

test('concatStrokes turns a second stroke drawn backwards around', () => {
  const p = concatStrokes([[[0, 0], [10, 0]], [[10, 10], [10, 1]]]);
  assert.deepEqual(p, [[0, 0], [10, 0], [10, 1], [10, 10]]);
  assert.equal(pathLength(p), 20);
  assert.deepEqual(bbox(p).w, 10);
});

test('undo and redo walk the history; a new action drops the redo branch', () => {
  const d = new Drawing();
  const a = { id: d.newId(), kind: 'raw', points: [[0, 0]] };
  d.add(a);
  const s = { id: d.newId(), kind: 'shape', shape: 'circle', points: [[1, 1]] };
  d.replace([a.id], [s], 'correction');
  assert.deepEqual(d.items.map((i) => i.kind), ['shape']);
  assert.equal(d.undo(), 'correction');
  assert.deepEqual(d.items, [a]);
  assert.equal(d.redo(), 'correction');
  d.undo();
  d.add({ id: d.newId(), kind: 'raw', points: [[2, 2]] });
  assert.equal(d.canRedo(), false);
  d.undo();
  d.undo();
  assert.deepEqual(d.items, []);
  assert.equal(d.undo(), null);
});

test('amendLast folds a replace into the last step while it is still the last one, and no further', () => {
  const d = new Drawing();
  const line = { id: d.newId(), kind: 'shape', shape: 'line', points: [[0, 0], [1, 0]] };
  d.add(line, 'correction');
  const raw = { id: d.newId(), kind: 'raw', points: [[0, 0], [1, 0]] }, next = { id: d.newId(), kind: 'raw', points: [[1, 0], [1, 1]] };
  d.replace([line.id], [raw, next], 'stroke'); // a stroke reopening the line: its stroke as drawn again
  const step = d.lastStep();
  assert.equal(d.amendLast(step, [raw.id], [line]), true); // the line put back within that step
  assert.deepEqual(d.items, [line, next]);
  assert.equal(d.undo(), 'stroke');
  assert.deepEqual(d.items, [line]); // the stroke taken back at once: the line never shown as drawn
  d.redo();
  d.add({ id: d.newId(), kind: 'raw', points: [[2, 2]] });
  assert.equal(d.amendLast(step, [line.id], []), false); // a step came after it: left alone
  assert.equal(d.items.length, 3);
  assert.equal(d.amendLast(null, [line.id], []), false);
});

test('a saved drawing round-trips; bad files are refused with a message that says where', () => {
  const items = [
    { id: 7, kind: 'raw', points: [[1, 2, 0], [3, 4, 16]] },
    { id: 9, kind: 'shape', shape: 'square', confidence: 0.9, points: [[0, 0], [1, 0]], sigma: [[1, 1], [2, 2]] },
  ];
  const back = validateDrawing(JSON.parse(JSON.stringify(serialise(items))));
  assert.deepEqual(back.map((i) => [i.kind, i.shape, i.points]), items.map((i) => [i.kind, i.shape, i.points]));
  const bad = (obj, re) => assert.throws(() => validateDrawing(obj), re);
  bad(null, /JSON object/);
  bad({ format: 'x', version: 1, items: [] }, /format/);
  bad({ format: 'gancnmp-drawing', version: 99, items: [] }, /version/);
  bad({ format: 'gancnmp-drawing', version: 1, items: [{ kind: 'raw', points: [[0, 'a']] }] }, /item 0: point 0/);
  bad({ format: 'gancnmp-drawing', version: 1, items: [{ kind: 'shape', shape: 7, points: [[0, 0]] }] }, /item 0: "shape" must be a shape's name/);
  bad({ format: 'gancnmp-drawing', version: 1, items: [{ kind: 'shape', shape: ' ', points: [[0, 0]] }] }, /"shape" must be/);
  bad({ format: 'gancnmp-drawing', version: 1, items: [{ kind: 'raw', points: [] }] }, /non-empty/);
});

// localStorage as the page has it, counting what is written; `quota`: characters it holds.
function fakeStorage(quota = Infinity) {
  const m = new Map();
  const used = () => [...m].reduce((n, [k, v]) => n + k.length + v.length, 0);
  return {
    m, written: 0,
    get length() { return m.size; },
    key: (i) => [...m.keys()][i] ?? null,
    getItem: (k) => (m.has(k) ? m.get(k) : null),
    setItem(k, v) {
      if (used() - (m.has(k) ? k.length + m.get(k).length : 0) + k.length + v.length > quota) throw new DOMException('full', 'QuotaExceededError');
      m.set(k, String(v));
      this.written += v.length;
    },
    removeItem: (k) => m.delete(k),
  };
}

test('the autosave writes only the parts of the scene that changed, and a reload reads the whole scene back', async () => {
  const ls = fakeStorage();
  globalThis.window = { localStorage: ls };
  const store = await import('../js/storage.js');
  const r = rng(5);
  const stroke = (i) => ({ id: i, kind: 'raw', points: Array.from({ length: 40 }, (_, k) => [Math.round(r() * 9000) / 10, Math.round(r() * 9000) / 10, k * 8]) });
  const d = new Drawing();
  d.load(Array.from({ length: 300 }, (_, i) => stroke(i + 1)));
  const size = (items) => items.reduce((n, it) => n + itemJSON(it).length, 0);
  const back = () => store.readScene().items.map((it) => it.points);
  // What a save wrote besides the list of parts.
  const save = () => {
    ls.written = 0;
    store.saveScene(d.items, { savedAt: 'now' });
    assert.deepEqual(back(), d.items.map((it) => it.points), 'what is read back is the drawing');
    return ls.written - ls.getItem(store.SCENE_KEY).length;
  };
  assert.ok(save() >= size(d.items), 'the first save writes it all');
  for (let k = 0; k < 70; k++) {
    d.add(stroke(1000 + k));
    const w = save();
    assert.ok(w <= size(d.items.slice(-store.CHUNK_ITEMS)) + store.CHUNK_ITEMS + 1, `a stroke added (${k}): ${w} chars written, at most a part of CHUNK_ITEMS items`);
  }
  d.remove([d.items[150].id]);
  assert.ok(save() <= size(d.items.slice(0, store.CHUNK_ITEMS)) + store.CHUNK_ITEMS + 1, 'one removed in the middle: its part rewritten');
  d.update(new Map([[d.items[10].id, { ...d.items[10], color: '#1c7ed6' }]]), 'style');
  assert.ok(save() <= size(d.items.slice(0, store.CHUNK_ITEMS)) + store.CHUNK_ITEMS + 1, 'one restyled: its part rewritten');
  const parts = [...ls.m.keys()].filter((k) => k.startsWith(`${store.SCENE_KEY}.`));
  assert.equal(parts.length, JSON.parse(ls.getItem(store.SCENE_KEY)).chunks.length, 'no part is left behind');
  assert.ok(parts.length <= Math.ceil(d.items.length / store.CHUNK_ITEMS) + 3, `${parts.length} parts for ${d.items.length} items`);
  // A reload: the parts read are the parts kept, and a part left by a save cut short goes.
  ls.setItem(`${store.SCENE_KEY}.leftover`, '[]');
  const loaded = store.loadScene();
  assert.equal(ls.getItem(`${store.SCENE_KEY}.leftover`), null);
  const e = new Drawing();
  e.load(loaded.items);
  e.add(stroke(5000));
  ls.written = 0;
  store.saveScene(e.items);
  assert.ok(ls.written <= size(e.items.slice(-store.CHUNK_ITEMS)) + store.CHUNK_ITEMS + 1, 'after a reload a stroke still writes one part');
  // A scene saved in one key (before parts) is read, and its first save stores parts.
  ls.m.clear();
  ls.setItem(store.SCENE_KEY, JSON.stringify(serialise(d.items)));
  assert.deepEqual(store.loadScene().items.map((it) => it.points), d.items.map((it) => it.points));
  // The page in two tabs: each save leaves a whole scene, whichever tab saved last.
  const other = await import('../js/storage.js?second-tab');
  store.loadScene();
  other.loadScene();
  const f = new Drawing();
  f.load(d.items.slice(0, 100));
  store.saveScene(d.items);
  other.saveScene(f.items);
  assert.equal(store.readScene().items.length, 100, 'the second tab saved last');
  d.add(stroke(7000));
  store.saveScene(d.items);
  assert.deepEqual(back(), d.items.map((it) => it.points), 'then the first tab: its whole drawing');
  assert.equal([...ls.m.keys()].filter((k) => k.startsWith(`${store.SCENE_KEY}.`)).length, JSON.parse(ls.getItem(store.SCENE_KEY)).chunks.length);
  f.add(stroke(7001));
  other.saveScene(f.items);
  assert.deepEqual(back(), f.items.map((it) => it.points), 'and the second again');
  // Near the quota: a scene of one key (from before parts) moves into parts, and a change of
  // every item, which does not fit beside the old parts, is saved.
  const all = JSON.stringify(serialise(d.items)).length;
  globalThis.window = { localStorage: fakeStorage(1.5 * all) };
  window.localStorage.setItem(store.SCENE_KEY, JSON.stringify(serialise(d.items)));
  store.loadScene();
  store.saveScene(d.items);
  assert.ok(Array.isArray(JSON.parse(window.localStorage.getItem(store.SCENE_KEY)).chunks));
  d.update(new Map(d.items.map((it) => [it.id, { ...it, color: '#e03131' }])), 'style');
  store.saveScene(d.items);
  assert.ok(store.readScene().items.every((it) => it.color === '#e03131'));
  // Over it: the save fails with the reason and the scene saved before is still read.
  d.add({ id: 9999, kind: 'raw', points: Array.from({ length: 40000 }, (_, k) => [k, k, k]) });
  assert.throws(() => store.saveScene(d.items), /browser storage is full/);
  assert.equal(store.readScene().items.length, d.items.length - 1);
  delete globalThis.window;
});

test('open shapes (lines, arrows) keep their kind, path and angle through a saved file; any vocabulary name is read', () => {
  const items = [
    { id: 1, kind: 'shape', shape: 'arrow', closed: false, angleDeg: -60, confidence: 0.7, points: [[0, 0], [100, 0], [80, -10], [100, 0], [80, 10]] },
    { id: 2, kind: 'shape', shape: 'heart', closed: true, angleDeg: 25, points: [[0, 0], [1, 0], [1, 1], [0, 0]] },
    { id: 3, kind: 'shape', shape: 'square', points: [[0, 0], [1, 0], [0, 0]] }, // saved before open marks: closed
  ];
  const back = validateDrawing(JSON.parse(JSON.stringify(serialise(items))));
  assert.deepEqual(back.map((i) => [i.shape, i.closed, i.angleDeg, i.points]), [
    ['arrow', false, -60, items[0].points], ['heart', true, 25, items[1].points], ['square', true, undefined, items[2].points],
  ]);
});

test("blendOpen keeps an open mark's clean path at full strength and blends along it below", () => {
  const path = [[0, 0], [100, 0], [80, -10], [100, 0], [80, 10]];
  const sigma = path.map((_, i) => [i + 1, i + 1]);
  const stroke = resample([[2, 3], [50, -2], [98, 2], [82, -9], [99, 1], [81, 11]], 50);
  const full = blendOpen(stroke, path, sigma, 1);
  assert.deepEqual(full.points, path, 'exactly the clean path: straight shaft, the head as given');
  assert.deepEqual(full.sigma, sigma);
  const none = blendOpen(stroke, path, sigma, 0);
  assert.equal(none.points.length, OPEN_BLEND_POINTS);
  const rs = resample(stroke, OPEN_BLEND_POINTS);
  none.points.forEach((p, i) => assert.ok(Math.hypot(p[0] - rs[i][0], p[1] - rs[i][1]) < 1e-9));
  assert.equal(none.sigma.length, OPEN_BLEND_POINTS);
  // A stroke drawn from the other end: the path is taken that way round.
  const rev = [...stroke].reverse();
  const back = blendOpen(rev, path, sigma, 0.5).points;
  assert.ok(Math.hypot(back[0][0] - rev[0][0], back[0][1] - rev[0][1]) < 2, `starts where that stroke starts (${back[0]})`);
  assert.notDeepEqual(back[0], back[back.length - 1], 'still open');
});

test('the server never leaves its folder', () => {
  const root = path.resolve('/srv/web');
  assert.equal(resolveInRoot(root, '/js/app.js'), path.join(root, 'js/app.js'));
  for (const p of ['/../etc/passwd', '/%2e%2e/etc/passwd', '/..%2fetc', '/..\\..\\etc', '/a/../../etc', '/%00', '/%E0%A4%A']) {
    assert.equal(resolveInRoot(root, p), null, p);
  }
});

test('the server sends the right MIME types and 404s', async () => {
  const server = createServer(path.resolve(import.meta.dirname, '..'));
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const base = `http://127.0.0.1:${server.address().port}`;
  try {
    const types = {};
    for (const p of ['/', '/js/app.js', '/style.css', '/serve.mjs', '/package.json']) {
      const r = await fetch(base + p);
      assert.equal(r.status, 200, p);
      types[p] = r.headers.get('content-type');
    }
    assert.match(types['/'], /^text\/html/);
    assert.match(types['/js/app.js'], /^text\/javascript/);
    assert.match(types['/serve.mjs'], /^text\/javascript/);
    assert.match(types['/style.css'], /^text\/css/);
    assert.equal((await fetch(base + '/nope.wasm')).status, 404);
    const dir = await fetch(base + '/js', { redirect: 'manual' });
    assert.equal(dir.status, 301);
    assert.equal(dir.headers.get('location'), '/js/');
    assert.equal((await fetch(base + '/js/')).status, 404, 'no directory listings');
  } finally {
    server.close();
  }
});

test('the server sends .wasm as application/wasm (needed for streaming compilation)', async () => {
  const root = fs.mkdtempSync(path.join(os.tmpdir(), 'serve-test-'));
  fs.writeFileSync(path.join(root, 'm.wasm'), Buffer.from([0, 0x61, 0x73, 0x6d]));
  const server = createServer(root);
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  try {
    const r = await fetch(`http://127.0.0.1:${server.address().port}/m.wasm`);
    assert.equal(r.headers.get('content-type'), 'application/wasm');
    assert.equal((await r.arrayBuffer()).byteLength, 4);
  } finally {
    server.close();
    fs.rmSync(root, { recursive: true, force: true });
  }
});

test('index.html preloads every module app.js imports, directly or not (one wave of fetches, not one per level)', () => {
  const web = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
  const graph = new Set();
  const walk = (file) => {
    if (graph.has(file)) return;
    graph.add(file);
    const src = fs.readFileSync(path.join(web, file), 'utf8');
    for (const m of src.matchAll(/^\s*(?:import|export)\s[^'"]*?from\s+'(\.[^']+)'/gm)) walk(path.posix.join(path.posix.dirname(file), m[1]));
  };
  walk('js/app.js');
  graph.delete('js/app.js');
  assert.ok(graph.has('js/taught_store.js') && graph.size >= 12, `the import graph as read here: ${[...graph].join(', ')}`);
  const html = fs.readFileSync(path.join(web, 'index.html'), 'utf8');
  const preloaded = new Set([...html.matchAll(/<link rel="modulepreload" href="([^"]+)">/g)].map((m) => m[1]));
  const missing = [...graph].filter((f) => !preloaded.has(f));
  assert.deepEqual(missing, [], 'modules without a <link rel="modulepreload"> in index.html');
  for (const f of preloaded) if (f.startsWith('js/')) assert.ok(fs.existsSync(path.join(web, f)), `index.html preloads ${f}, which does not exist`);
});
