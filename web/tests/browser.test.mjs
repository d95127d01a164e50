// End-to-end tests of the page in Debian's Chromium (playwright-core, no browser download).
//   cd web && npm install && npm test        (needs web/wasm/ and web/models/ from the build)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {
  OUT, browserSuite, dims, rng, ideal, sloppy, pieces, drawStroke, settled, bboxOf, inkNear, canvasOrigin,
  distToPolyline,
} from './helpers.mjs';

const suite = browserSuite({ needs: ['wasm/gancnmp.js'] });
// A fixed seed by default, so that CI is repeatable; TEST_SEED=n explores other strokes.
const SEED = Number(process.env.TEST_SEED || 1);
console.log(`# random seed ${SEED} (repeat with TEST_SEED=${SEED})`);
const rand = rng(SEED);

const shapes = (items) => items.filter((i) => i.kind === 'shape');
const raws = (items) => items.filter((i) => i.kind === 'raw');

function noPageErrors(page) {
  assert.deepEqual(page.errors, [], `uncaught errors in the page: ${page.errors.join(' | ')}`);
}

// A random place and size that keeps the shape well inside the canvas.
async function placement(page, min = 150, max = 260) {
  const [, , w, h] = await canvasOrigin(page);
  const size = min + rand() * (max - min);
  const m = size / 2 + 40;
  return { cx: m + rand() * (w - 2 * m), cy: m + rand() * (h - 2 * m), size };
}

async function checkShape(page, item, kind, { cx, cy, size }, ctx, { hollow = true } = {}) {
  assert.equal(item.shape, kind, `${ctx}: drew a ${kind}, got a ${item.shape}`);
  assert.ok(item.confidence >= 0.5, `${ctx}: confidence ${item.confidence}`);
  const b = bboxOf(item.points);
  assert.ok(Math.hypot(b.cx - cx, b.cy - cy) < 0.12 * size, `${ctx}: centre (${b.cx.toFixed(0)}, ${b.cy.toFixed(0)}) vs drawn (${cx.toFixed(0)}, ${cy.toFixed(0)})`);
  const want = dims(kind, size);
  for (const [got, exp, dim] of [[b.w, want.w, 'width'], [b.h, want.h, 'height']]) {
    assert.ok(got > 0.8 * exp && got < 1.2 * exp, `${ctx}: ${dim} ${got.toFixed(0)} vs drawn ${exp.toFixed(0)}`);
  }
  // Pixels: the clean shape is on the canvas where the state says, near the outline drawn, hollow inside.
  const onShape = await inkNear(page, item.points.filter((_, i) => i % 2 === 0), 2);
  assert.ok(onShape > 0.95, `${ctx}: only ${(onShape * 100).toFixed(0)}% of the shape's points have ink`);
  const onIdeal = await inkNear(page, ideal(kind, cx, cy, size, 72), Math.max(6, 0.08 * size));
  assert.ok(onIdeal > 0.9, `${ctx}: only ${(onIdeal * 100).toFixed(0)}% of the intended outline has ink nearby`);
  if (hollow) {
    const inside = await inkNear(page, [[cx, cy + (kind === 'triangle' ? size * 0.1 : 0)]], size * 0.12);
    assert.equal(inside, 0, `${ctx}: ink in the middle of the shape`);
  }
}

for (const kind of ['square', 'circle', 'triangle', 'diamond']) {
  test(`a sloppy ${kind} becomes a clean ${kind} at the right place and size, in either direction`, async () => {
    const page = await suite.open();
    for (const dir of [1, -1]) {
      const where = await placement(page);
      const start = rand();
      const ctx = `${kind} dir ${dir} start ${start.toFixed(2)} seed ${SEED}`;
      await drawStroke(page, sloppy(kind, where.cx, where.cy, where.size, { rand, start, dir }));
      const items = await settled(page);
      assert.equal(items.length, 1, `${ctx}: expected one item, got ${JSON.stringify(items.map((i) => i.kind))}`);
      assert.equal(items[0].kind, 'shape', `${ctx}: the stroke was not corrected`);
      await checkShape(page, items[0], kind, where, ctx);
      const latency = await page.evaluate(() => window.app.lastLatencyMs);
      assert.ok(Number.isFinite(latency) && latency >= 0 && latency < 500, `${ctx}: latency ${latency}`);
      assert.match(await page.locator('#latency').textContent(), /\d+(\.\d)? ms/);
      await page.click('[data-action="clear"]');
      assert.equal((await page.evaluate(() => window.app.state.items)).length, 0, 'clear');
    }
    noPageErrors(page);
    await page.close();
  });
}

test('undo takes back the correction, then the stroke; redo brings both back', async () => {
  const page = await suite.open();
  await drawStroke(page, sloppy('square', 400, 300, 220, { rand }));
  let items = await settled(page);
  assert.deepEqual(items.map((i) => i.kind), ['shape']);
  const shapePts = items[0].points;
  await page.keyboard.press('Control+z');
  items = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(items.map((i) => i.kind), ['raw'], 'first undo reverts the correction');
  await page.keyboard.press('Control+z');
  assert.equal((await page.evaluate(() => window.app.state.items)).length, 0, 'second undo removes the stroke');
  assert.ok(await page.locator('#undo').isDisabled(), 'undo button disabled with nothing to undo');
  await page.keyboard.press('Control+Shift+z');
  assert.deepEqual((await page.evaluate(() => window.app.state.items)).map((i) => i.kind), ['raw']);
  await page.keyboard.press('Control+y');
  items = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(items.map((i) => i.kind), ['shape']);
  assert.deepEqual(items[0].points, shapePts, 'redo restores the same shape');
  // The toolbar buttons do the same.
  await page.waitForTimeout(50);
  await page.click('#undo');
  assert.deepEqual((await page.evaluate(() => window.app.state.items)).map((i) => i.kind), ['raw']);
  await page.click('#redo');
  assert.deepEqual((await page.evaluate(() => window.app.state.items)).map((i) => i.kind), ['shape']);
  noPageErrors(page);
  await page.close();
});

test('one click (or R) reverts a correction to the stroke as drawn', async () => {
  const page = await suite.open();
  const stroke = sloppy('circle', 350, 300, 200, { rand });
  await drawStroke(page, stroke);
  await settled(page);
  const chip = page.locator('#revert');
  await chip.waitFor({ state: 'visible' });
  await chip.click();
  let items = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(items.map((i) => i.kind), ['raw']);
  assert.ok(items[0].points.length >= stroke.length * 0.8, 'the original points are back');
  assert.ok(distToPolyline(stroke[10], items[0].points) < 1.5, 'and they are the ones drawn');
  // The chip is hidden at the next frame the app draws.
  await chip.waitFor({ state: 'hidden', timeout: 2000 }).catch(() => {});
  assert.ok(await chip.isHidden(), 'chip goes away');
  // R does the same, and the faint original goes away at the next action.
  await drawStroke(page, sloppy('triangle', 750, 350, 200, { rand }));
  await settled(page);
  assert.notEqual(await page.evaluate(() => window.app.state.faint), null);
  await page.keyboard.press('r');
  items = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(items.map((i) => i.kind), ['raw', 'raw']);
  noPageErrors(page);
  await page.close();
});

test('the model can be switched between GAN-CNMP and CNMP', async () => {
  const page = await suite.open();
  assert.equal(await page.evaluate(() => window.app.modelName), 'gan-cnmp');
  await page.selectOption('#model', 'cnmp');
  await page.waitForFunction(() => window.app.modelName === 'cnmp');
  const info = await page.evaluate(() => window.app.modelInfo);
  if (info && info.mode) assert.equal(info.mode, 'cnmp');
  await drawStroke(page, sloppy('circle', 400, 320, 220, { rand }));
  const items = await settled(page);
  assert.equal(shapes(items).length, 1);
  assert.equal(shapes(items)[0].shape, 'circle');
  await page.keyboard.press('m');
  await page.waitForFunction(() => window.app.modelName === 'gan-cnmp');
  assert.equal(await page.locator('#model').inputValue(), 'gan-cnmp');
  noPageErrors(page);
  await page.close();
});

test('export JSON, import it back; a bad file is refused and the drawing kept', async () => {
  const page = await suite.open();
  await drawStroke(page, sloppy('square', 300, 280, 200, { rand }));
  await settled(page);
  await drawStroke(page, [[600, 200], [640, 230], [700, 260], [760, 240]]); // an open scribble
  await page.waitForTimeout(900);
  const before = await settled(page);
  assert.ok(before.length >= 2);
  const [dl] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Control+s')]);
  assert.match(dl.suggestedFilename(), /\.json$/);
  const file = JSON.parse(fs.readFileSync(await dl.path(), 'utf8'));
  assert.equal(file.format, 'gancnmp-drawing');
  assert.deepEqual(file.items.map((i) => [i.kind, i.shape]), before.map((i) => [i.kind, i.shape]));
  assert.deepEqual(file.items[0].points, before[0].points);

  // SVG and PNG exports produce real files.
  await page.click('#export-btn');
  const [svg] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="exportSVG"]')]);
  const svgText = fs.readFileSync(await svg.path(), 'utf8');
  assert.match(svgText, /^<svg[^>]+xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  assert.equal((svgText.match(/<path class="(raw|shape)"/g) || []).length, before.length);
  await page.click('#export-btn');
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="exportPNG"]')]);
  assert.deepEqual([...fs.readFileSync(await png.path()).subarray(1, 4)], [0x50, 0x4e, 0x47]);

  for (const [name, body] of [['garbage.json', '{not json'], ['wrong.json', '{"format":"gancnmp-drawing","version":1,"items":[{"kind":"shape","shape":7,"points":[[1,2]]}]}']]) {
    await page.setInputFiles('#import-file', { name, mimeType: 'application/json', buffer: Buffer.from(body) });
    await page.locator('#message').waitFor({ state: 'visible' });
    assert.match(await page.locator('#message').textContent(), new RegExp(`${name}.*unchanged`));
    assert.deepEqual(await page.evaluate(() => window.app.state.items), before, `${name} must not change the drawing`);
    await page.click('#message [data-action="dismiss"]');
  }

  await page.click('[data-action="clear"]');
  await page.setInputFiles('#import-file', { name: 'good.json', mimeType: 'application/json', buffer: fs.readFileSync(await dl.path()) });
  await page.waitForFunction((n) => window.app.state.items.length === n, before.length);
  const after = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(after.map((i) => [i.kind, i.shape, i.points]), before.map((i) => [i.kind, i.shape, i.points]));
  await page.keyboard.press('Control+z');
  assert.equal((await page.evaluate(() => window.app.state.items)).length, 0, 'import is undoable');
  noPageErrors(page);
  await page.close();
});

test('the drawing survives a reload', async () => {
  const page = await suite.open();
  await drawStroke(page, sloppy('diamond', 420, 300, 220, { rand }));
  const items = await settled(page);
  await page.waitForFunction(() => window.app.savedItems().some((i) => i.shape === 'diamond'));
  await page.reload();
  await page.evaluate(() => window.app.ready);
  const again = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(again.map((i) => [i.kind, i.shape, i.points]), items.map((i) => [i.kind, i.shape, i.points]));
  await page.waitForTimeout(100);
  assert.ok((await inkNear(page, again[0].points.filter((_, i) => i % 3 === 0), 2)) > 0.95, 'and it is drawn');
  noPageErrors(page);
  await page.close();
});

test('a crash of the WASM module mid-session shows a message, keeps the drawing, and a reload restores it', async () => {
  const page = await suite.open();
  await drawStroke(page, sloppy('square', 300, 300, 160, { rand }));
  assert.equal(shapes(await settled(page)).length, 1);
  // What an aborted module does: every later call into it throws.
  await page.evaluate(() => {
    const m = window.app.engine.model;
    for (const k of ['correct', 'correctGroup', 'complete'])
      m[k] = () => { throw new WebAssembly.RuntimeError('unreachable executed'); };
  });
  await drawStroke(page, sloppy('circle', 650, 300, 160, { rand }));
  const items = await settled(page);
  assert.match(await page.locator('#status').textContent(), /not corrected \(unreachable executed\); kept as drawn/i);
  assert.deepEqual(items.map((i) => i.kind), ['shape', 'raw'], 'the shape stays and the new stroke is kept as drawn');
  await page.waitForFunction((n) => window.app.savedItems().length === n, items.length, { timeout: 5000 });
  await page.reload();
  await page.evaluate(() => window.app.ready);
  const again = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(again.map((i) => [i.kind, i.points]), items.map((i) => [i.kind, i.points]), 'a reload brings both back');
  await page.close();
});

test('a full localStorage shows a message and drawing goes on', async () => {
  const page = await suite.open({
    setup: (p) => p.addInitScript(() => {
      Storage.prototype.setItem = function () {
        throw new DOMException('full', 'QuotaExceededError');
      };
    }),
  });
  await drawStroke(page, sloppy('square', 400, 300, 200, { rand }));
  const items = await settled(page);
  assert.equal(shapes(items).length, 1, 'correction still works');
  await page.locator('#message').waitFor({ state: 'visible' });
  assert.match(await page.locator('#message').textContent(), /storage is full/i);
  noPageErrors(page);
  await page.close();
});

test('a broken model file shows an error in the page, and raw drawing still works', async () => {
  const page = await suite.open({
    expectReady: false,
    setup: (p) => p.route('**/models/gan-cnmp.json', (r) => r.fulfill({ status: 200, contentType: 'application/json', body: '\u0000garbage{{' })),
  });
  assert.equal(await page.evaluate(() => window.app.ready), false);
  const msg = page.locator('#message');
  await msg.waitFor({ state: 'visible' });
  assert.match(await msg.textContent(), /model.*gan-cnmp\.json/i);
  assert.match(await msg.textContent(), /not corrected/i);
  await drawStroke(page, sloppy('square', 400, 300, 200, { rand }));
  await page.waitForTimeout(900);
  const items = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(items.map((i) => i.kind), ['raw']);
  assert.ok((await inkNear(page, items[0].points.filter((_, i) => i % 4 === 0), 3)) > 0.9, 'the raw stroke is drawn');
  // The other model still loads.
  await page.selectOption('#model', 'cnmp');
  await page.waitForFunction(() => window.app.modelName === 'cnmp');
  noPageErrors(page);
  await page.close();
});

test('a missing engine shows an error in the page, and raw drawing still works', async () => {
  const page = await suite.open({
    expectReady: false,
    setup: (p) => p.route('**/wasm/gancnmp.js', (r) => r.fulfill({ status: 404, body: 'nope' })),
  });
  await page.locator('#message').waitFor({ state: 'visible' });
  assert.match(await page.locator('#message').textContent(), /engine/i);
  await drawStroke(page, sloppy('circle', 400, 300, 200, { rand }));
  const items = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(items.map((i) => i.kind), ['raw']);
  noPageErrors(page);
  await page.close();
});

test('a diamond drawn as two V strokes becomes one diamond; undo splits it again', async () => {
  const page = await suite.open();
  const cx = 450, cy = 320, size = 240;
  const start = 0.75; // the diamond's left vertex; the perimeter runs clockwise from the top
  await drawStroke(page, sloppy('diamond', cx, cy, size, { rand, start, from: 0, to: 0.5, n: 60 }));
  await drawStroke(page, sloppy('diamond', cx, cy, size, { rand, start, from: 0.5, to: 1.02, n: 60 }));
  const items = await settled(page);
  assert.deepEqual(items.map((i) => i.kind), ['shape'], 'the two strokes make one shape');
  await checkShape(page, items[0], 'diamond', { cx, cy, size }, 'two Vs');
  assert.equal(items[0].source.length, 2);
  await page.keyboard.press('Control+z');
  assert.deepEqual((await page.evaluate(() => window.app.state.items)).map((i) => i.kind), ['raw', 'raw'], 'undo takes back the correction');
  await page.keyboard.press('Control+z');
  assert.deepEqual((await page.evaluate(() => window.app.state.items)).map((i) => i.kind), ['raw'], 'then the last stroke');
  noPageErrors(page);
  await page.close();
});

test('a triangle drawn side by side, pausing after each side, is one triangle; two sides alone stay two lines', async () => {
  const rand = rng(SEED * 100 + 20);
  const page = await suite.open();
  const where = { cx: 450, cy: 330, size: 260 };
  const side = (from, to) => sloppy('triangle', where.cx, where.cy, where.size, { rand, start: 0, from, to, n: 50 });
  const kinds = async () => (await page.evaluate(() => window.app.state.items)).map((i) => [i.kind, i.shape || null, (i.source || []).length]);
  await drawStroke(page, side(0, 1 / 3));
  await page.waitForTimeout(900); // past the pause: the side is corrected alone, as a line
  assert.deepEqual(await kinds(), [['shape', 'line', 1]]);
  await drawStroke(page, side(1 / 3, 2 / 3));
  await page.waitForTimeout(900); // the two sides are no shape together: each is its line again
  assert.deepEqual(await kinds(), [['shape', 'line', 1], ['shape', 'line', 1]]);
  // Undo takes back the second line's correction, then its stroke: the first line was put back
  // within the stroke's step, never shown as drawn. Redo brings both back.
  await page.keyboard.press('Control+z');
  assert.deepEqual(await kinds(), [['shape', 'line', 1], ['raw', null, 0]]);
  await page.keyboard.press('Control+z');
  assert.deepEqual(await kinds(), [['shape', 'line', 1]]);
  await page.keyboard.press('Control+Shift+z');
  await page.keyboard.press('Control+Shift+z');
  assert.deepEqual(await kinds(), [['shape', 'line', 1], ['shape', 'line', 1]]);
  await drawStroke(page, side(2 / 3, 1.02)); // the last side closes it: one triangle at once
  const items = await settled(page);
  assert.deepEqual(items.map((i) => [i.kind, i.shape, i.source.length]), [['shape', 'triangle', 3]]);
  await checkShape(page, items[0], 'triangle', where, 'triangle drawn slowly');
  // One undo gives the three sides as drawn, the next the two lines before the third side.
  await page.keyboard.press('Control+z');
  assert.deepEqual(await kinds(), [['raw', null, 0], ['raw', null, 0], ['raw', null, 0]]);
  await page.keyboard.press('Control+z');
  assert.deepEqual(await kinds(), [['shape', 'line', 1], ['shape', 'line', 1]]);
  noPageErrors(page);
  await page.close();
});

// Draws `strokes` with a pause after each (past the page's pause for a continuation), then
// checks that they came out as one `shape` of all of them, where it was drawn.
async function oneShapeDrawnSlowly(page, strokes, shape, where, label) {
  for (const stroke of strokes) {
    await drawStroke(page, stroke);
    await page.waitForTimeout(900);
  }
  const items = await settled(page);
  assert.deepEqual(items.map((i) => [i.kind, i.shape, i.source.length]), [['shape', shape, strokes.length]], JSON.stringify(items.map((i) => [i.kind, i.shape, i.confidence])));
  await checkShape(page, items[0], shape, where, label);
}

test('a box drawn top, bottom, then its sides, pausing after each, is one square', async () => {
  const rand = rng(SEED * 100 + 22);
  const page = await suite.open();
  const where = { cx: 450, cy: 330, size: 260 };
  // The square's perimeter runs clockwise from its top-left corner: top 0-0.25, right, bottom, left.
  const side = (from, to) => sloppy('square', where.cx, where.cy, where.size, { rand, start: 0, from, to, n: 40 });
  const sides = [[0, 0.25], [0.75, 0.5], [1, 0.75], [0.25, 0.5]].map(([from, to]) => (from < to ? side(from, to) : side(to, from).reverse()));
  await oneShapeDrawnSlowly(page, sides, 'square', where, 'box drawn top, bottom, sides');
  noPageErrors(page);
  await page.close();
});

test('a hexagon drawn top, bottom, then its sides, pausing after each, is one hexagon', async () => {
  const rand = rng(SEED * 100 + 23);
  const page = await suite.open();
  const where = { cx: 450, cy: 330, size: 260 };
  // The hexagon's perimeter runs from its east corner, counter-clockwise as seen: a sixth a side.
  const side = (k) => sloppy('hexagon', where.cx, where.cy, where.size, { rand, start: 0, from: k / 6, to: (k + 1) / 6, n: 30 });
  // top, bottom, the left two, the right two
  await oneShapeDrawnSlowly(page, [1, 4, 2, 3, 5, 0].map(side), 'hexagon', where, 'hexagon drawn top, bottom, sides');
  // A line drawn on from its east corner, soon after, is a line of its own beside it.
  await drawStroke(page, sloppy('line', where.cx + 230, where.cy, 200, { rand, n: 40 }));
  const after = await settled(page);
  assert.deepEqual(after.map((i) => [i.shape, i.source.length]), [['hexagon', 6], ['line', 1]], JSON.stringify(after.map((i) => [i.kind, i.shape, i.confidence])));
  noPageErrors(page);
  await page.close();
});

test('an arrow whose shaft rests before its head is drawn is still one arrow', async () => {
  const rand = rng(SEED * 100 + 21);
  const page = await suite.open();
  const angle = -30;
  const where = { cx: 450, cy: 330, size: 340, angle };
  const [shaft, barb1, , barb2] = pieces('arrow');
  const opts = { rand, angle, wobble: 0.01, n: 50 };
  await drawStroke(page, sloppy('arrow', where.cx, where.cy, where.size, { ...opts, from: shaft[0], to: shaft[1] }));
  await page.waitForTimeout(900); // the shaft is corrected alone, as a line
  assert.deepEqual((await page.evaluate(() => window.app.state.items)).map((i) => i.shape), ['line']);
  await drawStroke(page, sloppy('arrow', where.cx, where.cy, where.size, { ...opts, from: barb1[1], to: barb1[0] }));
  await drawStroke(page, sloppy('arrow', where.cx, where.cy, where.size, { ...opts, from: barb2[1], to: barb2[0] }));
  const items = await settled(page);
  assert.deepEqual(items.map((i) => [i.kind, i.shape, i.source.length]), [['shape', 'arrow', 3]], JSON.stringify(items.map((i) => [i.kind, i.shape, i.confidence])));
  await checkTurned(page, items[0], 'arrow', where, `arrow drawn slowly seed ${SEED}`);
  noPageErrors(page);
  await page.close();
});

test('a house (roof, body, door) gives three separate shapes', async () => {
  const page = await suite.open();
  const body = { cx: 450, cy: 420, size: 240 };
  const roof = { cx: 450, cy: 300 - (Math.sqrt(3) / 4) * 260, size: 260 }; // base on the body's top edge
  const door = { cx: 450, cy: 500, size: 80 }; // standing on the body's bottom edge
  await drawStroke(page, sloppy('square', body.cx, body.cy, body.size, { rand, start: 0.8 }));
  await drawStroke(page, sloppy('triangle', roof.cx, roof.cy, roof.size, { rand, start: 0 }));
  await drawStroke(page, sloppy('square', door.cx, door.cy, door.size, { rand, start: 0 }));
  const items = await settled(page);
  assert.deepEqual(items.map((i) => i.kind), ['shape', 'shape', 'shape'], JSON.stringify(items.map((i) => [i.kind, i.shape])));
  await checkShape(page, items[0], 'square', body, 'house body', { hollow: false }); // the door is inside
  await checkShape(page, items[1], 'triangle', roof, 'house roof');
  assert.equal(items[2].shape, 'square', 'door');
  const d = bboxOf(items[2].points);
  assert.ok(Math.abs(d.w - door.size) < 0.25 * door.size && Math.hypot(d.cx - door.cx, d.cy - door.cy) < 0.15 * door.size, 'door in place');
  fs.mkdirSync(OUT, { recursive: true });
  await page.screenshot({ path: path.join(OUT, 'app.png') });
  noPageErrors(page);
  await page.close();
});

test('hold-to-snap corrects only strokes that rest before the pen lifts', async () => {
  const page = await suite.open();
  await page.click('[data-action="snap"][data-value="hold"]');
  await drawStroke(page, sloppy('square', 300, 300, 200, { rand }));
  await page.waitForTimeout(900);
  let items = await settled(page);
  assert.deepEqual(items.map((i) => i.kind), ['raw'], 'lifted at once: stays as drawn');
  await drawStroke(page, sloppy('circle', 720, 320, 200, { rand }), { holdMs: 650 });
  items = await settled(page);
  assert.deepEqual(items.map((i) => [i.kind, i.shape]), [['raw', undefined], ['shape', 'circle']]);
  await page.keyboard.press('o');
  await drawStroke(page, sloppy('triangle', 500, 300, 150, { rand }), { holdMs: 650 });
  await page.waitForTimeout(900);
  items = await settled(page);
  assert.equal(raws(items).length, 2, 'snap off: nothing is corrected');
  noPageErrors(page);
  await page.close();
});

test('below the confidence threshold a stroke stays as drawn', async () => {
  const page = await suite.open();
  await page.click('[data-action="toggle"][data-value="tune-pop"]');
  await page.locator('#threshold').fill('1');
  assert.equal(await page.evaluate(() => window.app.settings.threshold), 1);
  await page.keyboard.press('Escape');
  await drawStroke(page, sloppy('square', 400, 300, 200, { rand }));
  await page.waitForTimeout(900);
  const items = await settled(page);
  assert.deepEqual(items.map((i) => i.kind), ['raw']);
  assert.match(await page.locator('#status').textContent(), /kept as drawn/i);
  noPageErrors(page);
  await page.close();
});

test('strength 0 keeps the geometry of the stroke, strength 0.5 lies in between', async () => {
  const page = await suite.open();
  await page.evaluate(() => window.app.setSetting('strength', 0));
  const stroke = sloppy('circle', 400, 300, 220, { rand, wobble: 0.06 });
  await drawStroke(page, stroke);
  let items = await settled(page);
  assert.equal(items[0].kind, 'shape');
  const far = items[0].points.map((p) => distToPolyline(p, stroke));
  assert.ok(Math.max(...far) < 2, `strength 0: shape points up to ${Math.max(...far).toFixed(1)} px off the stroke`);
  await page.click('[data-action="clear"]');

  await page.evaluate(() => window.app.setSetting('strength', 1));
  await drawStroke(page, stroke);
  items = await settled(page);
  const full = items[0].points;
  await page.click('[data-action="clear"]');
  await page.evaluate(() => window.app.setSetting('strength', 0.5));
  await drawStroke(page, stroke);
  items = await settled(page);
  const half = items[0].points;
  assert.equal(half.length, full.length);
  const dRaw = half.map((p) => distToPolyline(p, stroke)), dShape = half.map((p) => distToPolyline(p, full));
  const mean = (a) => a.reduce((s, v) => s + v, 0) / a.length;
  const gap = mean(full.map((p) => distToPolyline(p, stroke)));
  assert.ok(gap > 2, 'the clean circle differs from the wobbly stroke');
  assert.ok(mean(dRaw) < 0.75 * gap && mean(dShape) < 0.75 * gap, `half blend between the two (raw ${mean(dRaw).toFixed(1)}, shape ${mean(dShape).toFixed(1)}, gap ${gap.toFixed(1)})`);
  noPageErrors(page);
  await page.close();
});

test('Tab accepts the dashed completion of a partial stroke', async () => {
  const page = await suite.open();
  // Its own generator, so that this stroke does not depend on which tests ran before it.
  const part = sloppy('circle', 420, 320, 220, { rand: rng(SEED), start: 0.1, from: 0, to: 0.7, n: 90 });
  await drawStroke(page, part, { release: false });
  // The ghost follows the pen frame by frame: let it catch up with the last point (a loaded
  // machine may still show the ghost of an earlier, shorter part of the stroke).
  await page.waitForTimeout(400);
  await page.waitForFunction(() => window.app.state.ghost !== null, null, { timeout: 2000 });
  const ghost = await page.evaluate(() => window.app.state.ghost);
  assert.ok(ghost.fraction > 0.3 && ghost.fraction < 0.97, `fraction ${ghost.fraction}`);
  await page.waitForTimeout(50);
  // The dashed ghost is on screen beyond the drawn part (the missing 30% of the circle).
  const missing = ideal('circle', 420, 320, 220, 100).filter((_, k) => ((k / 100 - 0.1 + 1) % 1) > 0.8 && ((k / 100 - 0.1 + 1) % 1) < 0.95);
  const ghostInk = await inkNear(page, missing, 12, 200);
  // The ghost is dashed: about half of the arc carries ink even when it lies exactly on it.
  assert.ok(ghostInk > 0.3, `ghost drawn over only ${(ghostInk * 100).toFixed(0)}% of the missing arc`);
  await page.keyboard.press('Tab');
  await page.mouse.up();
  const items = await settled(page);
  assert.deepEqual(items.map((i) => [i.kind, i.shape]), [['shape', 'circle']]);
  assert.equal(items[0].via, 'complete');
  await page.keyboard.press('Control+z');
  assert.deepEqual((await page.evaluate(() => window.app.state.items)).map((i) => i.kind), ['raw'], 'undo gives the partial stroke back');
  noPageErrors(page);
  await page.close();
});

// ---------------------------------------------------------------- the whole vocabulary, at any turn

// The smallest difference of two angles (degrees) for a shape that is itself every 360 / symmetry.
function angleDiff(a, b, symmetry = 1) {
  const period = 360 / symmetry;
  const d = (((a - b) % period) + period) % period;
  return Math.min(d, period - d);
}
const meanOf = (a) => a.reduce((s, v) => s + v, 0) / a.length;
// The result's points, closer together (an open mark is a few corners).
function densify(pts, per = 12) {
  const out = [];
  for (let i = 0; i + 1 < pts.length; i++) for (let k = 0; k < per; k++) out.push([pts[i][0] + ((pts[i + 1][0] - pts[i][0]) * k) / per, pts[i][1] + ((pts[i + 1][1] - pts[i][1]) * k) / per]);
  out.push(pts[pts.length - 1]);
  return out;
}
const gap = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

// The shape `kind` at `angle` where it was drawn: its name, its confidence, its reported turn,
// and its points on the turned ideal outline (and the outline on its points), on screen too.
async function checkTurned(page, item, kind, { cx, cy, size, angle, symmetry = 1, as = kind, outline = as, threshold = 0.5 }, ctx) {
  assert.equal(item.kind, 'shape', `${ctx}: the stroke was not corrected`);
  assert.equal(item.shape, as, `${ctx}: drew a ${as}, got a ${item.shape} at ${item.angleDeg?.toFixed(1)} degrees (${item.confidence?.toFixed(2)})`);
  assert.ok(item.confidence >= threshold, `${ctx}: confidence ${item.confidence}`);
  const off = angleDiff(item.angleDeg, angle, symmetry);
  assert.ok(off < 4, `${ctx}: at ${item.angleDeg.toFixed(1)} degrees, drawn at ${angle}`);
  const want = ideal(outline, cx, cy, size, 200, { angle }); // a pentagram's clean form is the star's outline
  const got = densify(item.points, item.closed === false ? 24 : 1);
  const onIdeal = meanOf(got.map((p) => distToPolyline(p, want)));
  const covered = meanOf(want.map((p) => distToPolyline(p, got)));
  assert.ok(onIdeal < 0.04 * size && covered < 0.04 * size,
    `${ctx}: ${onIdeal.toFixed(1)} px from the drawn ${kind} on average, which is ${covered.toFixed(1)} px from it (size ${size.toFixed(0)})`);
  const ink = await inkNear(page, got.filter((_, i) => i % 2 === 0), 2);
  assert.ok(ink > 0.95, `${ctx}: only ${(ink * 100).toFixed(0)}% of the shape's points have ink`);
}

// An open mark is its clean path, drawn open: a line's two ends from where the pen started;
// an arrow's tail, tip, barb, tip, barb (a straight shaft, a head symmetric about it) and no
// segment back from the last barb to the tail.
async function checkOpenMark(page, item, kind, stroke, ctx) {
  assert.equal(item.closed, false, `${ctx}: an open mark`);
  const p = item.points;
  assert.equal(p.length, kind === 'line' ? 2 : 5, `${ctx}: ${p.length} points`);
  const size = gap(p[0], p[1]);
  assert.ok(gap(p[0], stroke[0]) < 0.1 * size, `${ctx}: starts ${gap(p[0], stroke[0]).toFixed(1)} px from where the pen started`);
  let mid;
  if (kind === 'arrow') {
    const [tail, tip, b1, tip2, b2] = p;
    assert.deepEqual(tip, tip2, `${ctx}: both barbs from the one tip`);
    assert.ok(Math.abs(gap(b1, tip) - gap(b2, tip)) < 0.01 * size, `${ctx}: barbs ${gap(b1, tip).toFixed(1)} and ${gap(b2, tip).toFixed(1)} px`);
    const ax = [(tip[0] - tail[0]) / size, (tip[1] - tail[1]) / size];
    const side = (q) => ax[0] * (q[1] - tail[1]) - ax[1] * (q[0] - tail[0]);
    assert.ok(Math.abs(side(b1) + side(b2)) < 0.01 * size && Math.abs(side(b1)) > 0.05 * size, `${ctx}: the head mirrored about the shaft`);
    mid = [(b2[0] + tail[0]) / 2, (b2[1] + tail[1]) / 2];
  } else {
    mid = null;
  }
  if (mid) {
    const closing = await inkNear(page, [mid], 3);
    assert.equal(closing, 0, `${ctx}: ink half way from the last barb back to the tail (a closing segment)`);
  }
}

test('a heart and a star, turned, come out as that shape at that turn', async () => {
  const rand = rng(SEED * 100 + 1);
  const page = await suite.open();
  for (const [kind, angle, symmetry, as] of [['heart', 25, 1, 'heart'], ['heart', -20, 1, 'heart'], ['pentagram', 20, 5, 'star'], ['star', -15, 5, 'star']]) {
    const where = { cx: 450, cy: 330, size: 240, angle, symmetry, as };
    const ctx = `${kind} at ${angle} seed ${SEED}`;
    await drawStroke(page, sloppy(kind, where.cx, where.cy, where.size, { rand, angle }));
    const items = await settled(page);
    assert.equal(items.length, 1, `${ctx}: ${JSON.stringify(items.map((i) => [i.kind, i.shape]))}`);
    await checkTurned(page, items[0], kind, where, ctx);
    assert.equal(items[0].closed, true);
    await page.click('[data-action="clear"]');
  }
  noPageErrors(page);
  await page.close();
});

test('a square turned 30 degrees is a square at 30 degrees', async () => {
  const rand = rng(SEED * 100 + 2);
  const page = await suite.open();
  for (const angle of [30, -30]) {
    const where = { cx: 450, cy: 330, size: 220, angle, symmetry: 4 };
    // Drawn a little more carefully than the upright squares above: see the next test.
    await drawStroke(page, sloppy('square', where.cx, where.cy, where.size, { rand, angle, wobble: 0.01 }));
    const items = await settled(page);
    await checkTurned(page, items[0], 'square', where, `square at ${angle} seed ${SEED}`);
    await page.click('[data-action="clear"]');
  }
  noPageErrors(page);
  await page.close();
});

// The engine (this model) takes a sloppy square turned 30 degrees for a diamond turned -12 (the
// most a diamond may turn): the upright prior outweighs the turn. Kept as a TODO until it does not.
test('a sloppy square turned 30 degrees is a square, not a diamond', async () => {
  const rand = rng(SEED * 100 + 3);
  const page = await suite.open();
  const where = { cx: 450, cy: 330, size: 220, angle: 30, symmetry: 4 };
  await drawStroke(page, sloppy('square', where.cx, where.cy, where.size, { rand, angle: 30 }));
  const items = await settled(page);
  await checkTurned(page, items[0], 'square', where, `sloppy square at 30 seed ${SEED}`);
  await page.close();
});

test('a line: the ghost while drawing is the clean line, and on pen-up (after the pause) it is corrected as an open line', async () => {
  const rand = rng(SEED * 100 + 4);
  const page = await suite.open();
  const where = { cx: 450, cy: 330, size: 360, angle: 30, symmetry: 2 };
  const stroke = sloppy('line', where.cx, where.cy, where.size, { rand, angle: 30, n: 80 });
  await drawStroke(page, stroke, { release: false });
  await page.waitForFunction(() => window.app.state.ghost && window.app.state.ghost.shape === 'line', null, { timeout: 2000 });
  await page.waitForTimeout(150);
  const ghost = await page.evaluate(() => window.app.state.ghost);
  assert.equal(ghost.closed, false);
  assert.equal(ghost.points.length, 2, 'the ghost is the clean line: two ends');
  assert.ok(angleDiff(ghost.angleDeg, 30, 2) < 4, `ghost at ${ghost.angleDeg}`);
  await page.mouse.up();
  const items = await settled(page);
  assert.equal(items.length, 1);
  await checkTurned(page, items[0], 'line', where, `line seed ${SEED}`);
  await checkOpenMark(page, items[0], 'line', stroke, 'line');
  assert.ok(angleDiff(items[0].angleDeg, 30) < 4, `the direction the pen went: ${items[0].angleDeg}`);
  // Tab takes the ghost as it is: the clean line (undo the correction and draw it again).
  await page.click('[data-action="clear"]');
  await drawStroke(page, stroke, { release: false });
  await page.waitForFunction(() => window.app.state.ghost && window.app.state.ghost.shape === 'line', null, { timeout: 2000 });
  await page.keyboard.press('Tab');
  await page.mouse.up();
  const accepted = await settled(page);
  assert.deepEqual(accepted.map((i) => [i.kind, i.shape, i.via, i.closed, i.points.length]), [['shape', 'line', 'complete', false, 2]]);
  noPageErrors(page);
  await page.close();
});

// An arrow in one stroke (tail, tip, one barb, back to the tip, the other barb). This model names
// it rightly and at its angle, but only 42-63% sure (measured: the head retraced in one stroke
// tilts the stroke's main axis about 1 degree towards the first barb, and the model's own arrow
// is not clean yet), so at the default threshold most are kept as drawn: the page's part is
// tested at a threshold of 0.35 (the Tune slider), the default one is a TODO below.
async function oneStrokeArrows(page, rand, threshold = 0.5) {
  for (const angle of [-60, 150]) {
    const where = { cx: 450, cy: 330, size: 340, angle, threshold };
    const ctx = `arrow at ${angle} seed ${SEED}`;
    const stroke = sloppy('arrow', where.cx, where.cy, where.size, { rand, angle, wobble: 0.01, n: 140 });
    await drawStroke(page, stroke);
    const items = await settled(page);
    assert.equal(items.length, 1, `${ctx}: ${JSON.stringify(items.map((i) => [i.kind, i.shape]))}`);
    await checkTurned(page, items[0], 'arrow', where, ctx);
    await checkOpenMark(page, items[0], 'arrow', stroke, ctx);
    await page.click('[data-action="clear"]');
  }
}

test('an arrow drawn in one stroke is one clean open arrow at its angle (threshold 0.35)', async () => {
  const page = await suite.open();
  await page.evaluate(() => window.app.setSetting('threshold', 0.35));
  await oneStrokeArrows(page, rng(SEED * 100 + 5), 0.35);
  noPageErrors(page);
  await page.close();
});

test('an arrow drawn in one stroke is corrected at the default threshold', async () => {
  const page = await suite.open();
  await oneStrokeArrows(page, rng(SEED * 100 + 5));
  await page.close();
});

test('an arrow drawn as a shaft and two barbs is one arrow, corrected once', async () => {
  const rand = rng(SEED * 100 + 6);
  const page = await suite.open();
  const angle = 120;
  const where = { cx: 450, cy: 330, size: 340, angle };
  // The arrow's pieces: the shaft (tail to tip), tip to one barb, back, tip to the other barb.
  const [shaft, barb1, , barb2] = pieces('arrow');
  const opts = { rand, angle, wobble: 0.01, n: 50 };
  const strokes = [
    sloppy('arrow', where.cx, where.cy, where.size, { ...opts, from: shaft[0], to: shaft[1] }),
    sloppy('arrow', where.cx, where.cy, where.size, { ...opts, from: barb1[1], to: barb1[0] }), // a barb, drawn to the tip
    sloppy('arrow', where.cx, where.cy, where.size, { ...opts, from: barb2[1], to: barb2[0] }), // the other one
  ];
  for (const st of strokes) await drawStroke(page, st);
  // The shape in progress grows stroke by stroke and is corrected once, after the pause.
  await page.waitForFunction(() => window.app.state.group.length === 3, null, { timeout: 2000 });
  const items = await settled(page);
  assert.deepEqual(items.map((i) => [i.kind, i.shape]), [['shape', 'arrow']], `one arrow: ${JSON.stringify(items.map((i) => [i.kind, i.shape, i.confidence]))}`);
  assert.equal(items[0].via, 'group');
  assert.equal(items[0].source.length, 3, 'made of the three strokes');
  await checkTurned(page, items[0], 'arrow', where, `three-stroke arrow seed ${SEED}`);
  await checkOpenMark(page, items[0], 'arrow', strokes[0], 'three-stroke arrow');
  // Corrected once: one undo gives the three strokes back as drawn.
  await page.keyboard.press('Control+z');
  assert.deepEqual((await page.evaluate(() => window.app.state.items)).map((i) => i.kind), ['raw', 'raw', 'raw']);
  noPageErrors(page);
  await page.close();
});

test('a handwritten word stays exactly as written', async () => {
  const rand = rng(SEED * 100 + 7);
  const page = await suite.open();
  const word = sloppy('word', 450, 330, 460, { rand, n: 300, wobble: 0.02 });
  await drawStroke(page, word);
  await page.waitForTimeout(900); // past the pause that waits for a continuation
  const items = await settled(page);
  assert.deepEqual(items.map((i) => i.kind), ['raw'], `kept as drawn: ${JSON.stringify(items.map((i) => [i.kind, i.shape, i.confidence]))}`);
  const far = word.map((p) => distToPolyline(p, items[0].points));
  assert.ok(Math.max(...far) < 1.5, `the points are the ones written (up to ${Math.max(...far).toFixed(1)} px off)`);
  assert.match(await page.locator('#status').textContent(), /kept as drawn/i);
  assert.equal(await page.evaluate(() => window.app.state.ghost), null, 'no ghost left');
  noPageErrors(page);
  await page.close();
});

test('an x, a plus, a hash and an H written in strokes stay as written; an L and a T stay lines', async () => {
  const rand = rng(SEED * 100 + 9);
  const page = await suite.open();
  // a straight stroke from a to b, its points a little off the line
  const line = (a, b) => Array.from({ length: 31 }, (_, i) => [a[0] + (i / 30) * (b[0] - a[0]) + (rand() - 0.5) * 1.5,
    a[1] + (i / 30) * (b[1] - a[1]) + (rand() - 0.5) * 1.5]);
  const signs = [
    [[[150, 150], [250, 250]], [[250, 150], [150, 250]]],                                        // x, quickly
    [[[400, 140], [400, 260]], [[340, 200], [460, 200]]],                                        // +
    [[[570, 140], [570, 260]], [[630, 140], [630, 260]], [[530, 180], [670, 180]], [[530, 220], [670, 220]]],  // #
    [[[760, 140], [760, 260]], [[840, 140], [840, 260]], [[762, 200], [838, 202]]],                             // H
  ];
  for (const [k, sign] of signs.entries()) {
    for (const [i, [a, b]] of sign.entries()) {
      await drawStroke(page, line(a, b));
      // the x's second stroke comes before the pause is over; the others' after it (each a line first)
      if (k > 0 || i === sign.length - 1) await page.waitForTimeout(900);
    }
    const items = await settled(page);
    assert.ok(items.every((it) => it.kind === 'raw'), `sign ${k}: kept as drawn: ${JSON.stringify(items.map((i) => [i.kind, i.shape]))}`);
  }
  assert.match(await page.locator('#status').textContent(), /crossing/i);
  // An L: two lines meeting at their ends, and a T: a line ending on another, stay two lines each.
  const before = (await settled(page)).length;
  for (const pair of [[[[150, 400], [150, 550]], [[150, 550], [300, 550]]], [[[400, 400], [600, 400]], [[500, 400], [500, 550]]]]) {
    for (const [a, b] of pair) {
      await drawStroke(page, line(a, b));
      await page.waitForTimeout(900);
    }
  }
  const items = (await settled(page)).slice(before);
  assert.deepEqual(items.map((i) => [i.kind, i.shape]), [['shape', 'line'], ['shape', 'line'], ['shape', 'line'], ['shape', 'line']]);
  // In hold mode an x whose strokes are held still to snap is two lines, as asked.
  await page.click('[data-action="snap"][data-value="hold"]');
  for (const [a, b] of [[[750, 420], [850, 520]], [[850, 420], [750, 520]]]) await drawStroke(page, line(a, b), { holdMs: 650 });
  const held = (await settled(page)).slice(before + 4);
  assert.deepEqual(held.map((i) => [i.kind, i.shape]), [['shape', 'line'], ['shape', 'line']]);
  noPageErrors(page);
  await page.close();
});

test('an F, an A and a D written in strokes stay as written: a bar drawn on a stroke left as drawn, a bowl drawn on from a stem, are part of it', async () => {
  const rand = rng(SEED * 100 + 10);
  const page = await suite.open();
  // a stroke through the corners `pts`, its points a little off the path
  const path = (pts) => pts.slice(1).flatMap((b, k) => {
    const a = pts[k];
    return Array.from({ length: 31 }, (_, i) => [a[0] + (i / 30) * (b[0] - a[0]) + (rand() - 0.5) * 1.5,
      a[1] + (i / 30) * (b[1] - a[1]) + (rand() - 0.5) * 1.5]).slice(k ? 1 : 0);
  });
  const letters = [
    [[[300, 150], [200, 150], [200, 300]], [[202, 225], [280, 225]]],  // F: its arm and stem, then its bar
    [[[450, 300], [525, 150], [600, 300]], [[487, 230], [563, 230]]],  // A: its caret, then its bar
  ];
  for (const [k, strokes] of letters.entries()) {
    for (const pts of strokes) {
      await drawStroke(page, path(pts));
      await page.waitForTimeout(900);
    }
    const items = await settled(page);
    assert.ok(items.every((it) => it.kind === 'raw'), `letter ${k}: kept as drawn: ${JSON.stringify(items.map((i) => [i.kind, i.shape]))}`);
  }
  assert.match(await page.locator('#status').textContent(), /writing/i);
  // A D written slowly: its stem is a line, then the bowl drawn on from its end reopens it; the
  // two are no shape, nor is the bowl: one letter, both strokes as drawn.
  const bowl = Array.from({ length: 41 }, (_, k) => {
    const a = Math.PI * (0.5 - k / 40);
    return [700 + 60 * Math.cos(a) + (rand() - 0.5) * 1.5, 225 - 75 * Math.sin(a) + (rand() - 0.5) * 1.5];
  });
  const d0 = (await settled(page)).length;
  await drawStroke(page, path([[700, 150], [700, 300]]));
  await page.waitForTimeout(900);
  assert.deepEqual((await settled(page)).slice(d0).map((i) => [i.kind, i.shape]), [['shape', 'line']]);
  await drawStroke(page, bowl);
  await page.waitForTimeout(900);
  const dee = (await settled(page)).slice(d0);
  assert.deepEqual(dee.map((i) => i.kind), ['raw', 'raw'], `the D: ${JSON.stringify(dee.map((i) => [i.kind, i.shape]))}`);
  // A box, then a connector from its side: a square and a line.
  const before = (await settled(page)).length;
  await drawStroke(page, path([[200, 400], [350, 400], [350, 520], [200, 520], [200, 400]]));
  await page.waitForTimeout(900);
  await drawStroke(page, path([[352, 460], [520, 460]]));
  await page.waitForTimeout(900);
  const items = (await settled(page)).slice(before);
  assert.deepEqual(items.map((i) => [i.kind, i.shape]), [['shape', 'square'], ['shape', 'line']]);
  noPageErrors(page);
  await page.close();
});

test('open shapes stay open through export (SVG, JSON), import and reload', async () => {
  const rand = rng(SEED * 100 + 8);
  const page = await suite.open();
  const line = sloppy('line', 300, 250, 300, { rand, angle: 30, n: 80 });
  await drawStroke(page, line);
  await page.waitForTimeout(900);
  await drawStroke(page, sloppy('heart', 700, 400, 200, { rand }));
  const items = await settled(page);
  assert.deepEqual(items.map((i) => [i.kind, i.shape, i.closed]), [['shape', 'line', false], ['shape', 'heart', true]]);

  await page.click('#export-btn');
  const [svg] = await Promise.all([page.waitForEvent('download'), page.click('[data-action="exportSVG"]')]);
  const svgText = fs.readFileSync(await svg.path(), 'utf8');
  const paths = [...svgText.matchAll(/<path class="shape" data-shape="(\w+)" data-closed="(\w+)" d="([^"]+)"\/>/g)];
  assert.deepEqual(paths.map((m) => [m[1], m[2]]), [['line', 'false'], ['heart', 'true']]);
  assert.match(paths[0][3], /^M[\d. -]+ L[\d. -]+$/, 'the line is one open segment');
  assert.match(paths[1][3], / Z$/, 'the heart is closed');

  const [dl] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Control+s')]);
  const file = JSON.parse(fs.readFileSync(await dl.path(), 'utf8'));
  assert.deepEqual(file.items.map((i) => [i.shape, i.closed, i.points.length]), items.map((i) => [i.shape, i.closed, i.points.length]));
  await page.click('[data-action="clear"]');
  await page.setInputFiles('#import-file', { name: 'open.json', mimeType: 'application/json', buffer: fs.readFileSync(await dl.path()) });
  await page.waitForFunction(() => window.app.state.items.length === 2);
  await page.reload();
  await page.evaluate(() => window.app.ready);
  const again = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(again.map((i) => [i.shape, i.closed, i.angleDeg, i.points]), items.map((i) => [i.shape, i.closed, i.angleDeg, i.points]));
  await page.waitForTimeout(100);
  const [a, b] = again[0].points;
  assert.ok((await inkNear(page, densify([a, b], 20), 2)) > 0.95, 'the line is drawn');
  noPageErrors(page);
  await page.close();
});

test('the help lists the model\'s shapes with a picture of each (nine for GAN-CNMP, four for the old CNMP file)', async () => {
  const page = await suite.open();
  const vocabulary = await page.evaluate(() => window.app.engine.vocabulary().map((s) => s.name));
  assert.deepEqual(vocabulary, ['circle', 'square', 'triangle', 'diamond', 'hexagon', 'star', 'heart', 'line', 'arrow']);
  await page.keyboard.press('?');
  await page.locator('#help-pop').waitFor({ state: 'visible' });
  const listed = () => page.$$eval('#vocabulary li', (lis) => lis.map((li) => ({
    name: li.dataset.shape, text: li.textContent.trim(), d: li.querySelector('svg path')?.getAttribute('d') || '',
    box: li.querySelector('svg').getBoundingClientRect().width,
  })));
  const shown = await listed();
  assert.deepEqual(shown.map((s) => s.name), vocabulary);
  for (const s of shown) {
    assert.equal(s.text, s.name);
    assert.ok(s.box >= 16, `${s.name}: picture ${s.box} px wide`);
    assert.match(s.d, /^M/, `${s.name}: a path`);
    assert.equal(/Z$/.test(s.d), !['line', 'arrow'].includes(s.name), `${s.name}: closed or open (${s.d.slice(-12)})`);
  }
  assert.match(await page.locator('#help-draw').textContent(), /heart, line or arrow/);
  await page.keyboard.press('Escape');
  // The old version 1 model file stores no vocabulary: the paper's four shapes.
  await page.selectOption('#model', 'cnmp');
  await page.waitForFunction(() => window.app.modelName === 'cnmp');
  const old = await page.$$eval('#vocabulary li', (lis) => lis.map((li) => li.dataset.shape));
  const expected = await page.evaluate(() => window.app.engine.vocabulary().map((s) => s.name));
  assert.deepEqual(old, expected);
  assert.ok(old.length >= 4 && ['circle', 'square', 'triangle', 'diamond'].every((n) => old.includes(n)), JSON.stringify(old));
  noPageErrors(page);
  await page.close();
});
