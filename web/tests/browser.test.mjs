// End-to-end tests of the page in Debian's Chromium (playwright-core, no browser download).
//   cd web && npm install && npm test        (needs web/wasm/ and web/models/ from the build)
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import {
  OUT, openPages, dims, startServer, launch, openApp, rng, ideal, sloppy, drawStroke, settled, bboxOf, inkNear, canvasOrigin, distToPolyline,
} from './helpers.mjs';

let server, browser;
// A fixed seed by default, so that CI is repeatable; TEST_SEED=n explores other strokes.
const SEED = Number(process.env.TEST_SEED || 1);
console.log(`# random seed ${SEED} (repeat with TEST_SEED=${SEED})`);
const rand = rng(SEED);

before(async () => {
  server = await startServer();
  if (!process.env.GANCNMP_WEB_OVERRIDE) {
    const r = await fetch(new URL('wasm/gancnmp.js', server.url));
    assert.equal(r.status, 200, 'web/wasm/gancnmp.js is missing: build the wasm target first (it copies the engine into web/wasm/)');
  }
  browser = await launch(server.url);
});

// A failed test leaves its page open; close it so that it cannot disturb the next one.
afterEach(async () => {
  for (const page of [...openPages]) await page.close();
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.stop();
});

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
    const page = await openApp(browser, server.url);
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
  const page = await openApp(browser, server.url);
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
  const page = await openApp(browser, server.url);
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
  const page = await openApp(browser, server.url);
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
  const page = await openApp(browser, server.url);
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

  for (const [name, body] of [['garbage.json', '{not json'], ['wrong.json', '{"format":"gancnmp-drawing","version":1,"items":[{"kind":"shape","shape":"blob","points":[[1,2]]}]}']]) {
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
  const page = await openApp(browser, server.url);
  await drawStroke(page, sloppy('diamond', 420, 300, 220, { rand }));
  const items = await settled(page);
  await page.waitForFunction(() => (localStorage.getItem('gancnmp.scene.v1') || '').includes('"diamond"'));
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
  const page = await openApp(browser, server.url);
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
  await page.waitForFunction((n) => (JSON.parse(localStorage.getItem('gancnmp.scene.v1') || '{}').items || []).length === n, items.length, { timeout: 5000 });
  await page.reload();
  await page.evaluate(() => window.app.ready);
  const again = await page.evaluate(() => window.app.state.items);
  assert.deepEqual(again.map((i) => [i.kind, i.points]), items.map((i) => [i.kind, i.points]), 'a reload brings both back');
  await page.close();
});

test('a full localStorage shows a message and drawing goes on', async () => {
  const page = await openApp(browser, server.url, {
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
  const page = await openApp(browser, server.url, {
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
  const page = await openApp(browser, server.url, {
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
  const page = await openApp(browser, server.url);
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

test('a house (roof, body, door) gives three separate shapes', async () => {
  const page = await openApp(browser, server.url);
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
  const page = await openApp(browser, server.url);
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
  const page = await openApp(browser, server.url);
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
  const page = await openApp(browser, server.url);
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
  const page = await openApp(browser, server.url);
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
