// Node tests of teaching in the WASM build (model.teach / forget / toJSON, core/teach.hpp):
// a check mark taught from five drawings is named as such on new ones, survives toJSON and
// loadModel, is forgotten again; bad drawings are refused with the core's message; a cancelled
// teaching changes nothing.
//   cmake --build build/wasm && node --test wasm/tests/
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';

import { MODEL_FILE, WASM_DIR, checkMark, loadEngine, readModel, wasmBuilt } from './helpers.mjs';

if (!wasmBuilt()) {
  throw new Error(`the WASM build is missing in ${WASM_DIR}: run cmake --preset wasm && cmake --build build/wasm`);
}
const noModel = fs.existsSync(MODEL_FILE) ? false : `model file ${MODEL_FILE} does not exist yet`;

let engine;
before(async () => {
  ({ engine } = await loadEngine({ teaching: true }));
});

test("the page's module cannot teach, says so, and stays under 420 KB without training", { skip: noModel }, async () => {
  const { engine: pageEngine } = await loadEngine();
  const model = pageEngine.loadModel(readModel());
  assert.throws(() => model.teach('check', drawings(5, 1)), /create it with createEngine\(\{ teaching: true \}\)/);
  assert.throws(() => model.forget('check'), /cannot teach/);
  assert.equal(model.correct(checkMark(99)).shape.length > 0, true);  // and it still corrects
  model.dispose();
  const size = (f) => fs.statSync(`${WASM_DIR}/${f}`).size;
  const page = size('gancnmp_wasm.wasm') + size('gancnmp_wasm.js');  // the budget (wasm/README.md)
  assert.ok(page < 420 * 1024, `the page's module: ${page} bytes of .wasm + .js`);
  assert.ok(size('gancnmp_teach_wasm.wasm') > size('gancnmp_wasm.wasm'), 'the teaching module holds more');
});

const drawings = (n, seed) => Array.from({ length: n }, (_, i) => [checkMark(seed + i)]);

test('a check mark taught from five drawings is named as one, survives toJSON, and is forgotten', { skip: noModel }, () => {
  const model = engine.loadModel(readModel());
  assert.ok(!model.vocabulary().some((s) => s.name === 'check'));
  const seen = [];
  const r = model.teach('check', drawings(5, 100), { steps: 60, onProgress: (p) => { seen.push(p); } });
  assert.deepEqual(r, { name: 'check', closed: false, symmetry: 2, drawings: 5 });
  assert.ok(seen.length >= 1 && seen.at(-1).step === 60 && seen.at(-1).steps === 60, JSON.stringify(seen.at(-1)));
  assert.ok(Number.isFinite(seen.at(-1).rec));
  const entry = model.vocabulary().find((s) => s.name === 'check');
  assert.ok(entry && entry.taught && !entry.closed);
  assert.ok(!model.vocabulary().find((s) => s.name === 'circle').taught);
  let named = 0;
  for (let i = 0; i < 10; ++i) {
    const c = model.correct(checkMark(500 + i));
    named += c.shape === 'check' && c.confidence >= 0.5;
  }
  assert.ok(named >= 8, `${named} of 10 new check marks corrected as check`);

  const again = engine.loadModel(model.toJSON());
  assert.deepEqual(again.vocabulary().map((s) => s.name), model.vocabulary().map((s) => s.name));
  assert.equal(again.correct(checkMark(600)).shape, model.correct(checkMark(600)).shape);

  model.forget('check');
  assert.ok(!model.vocabulary().some((s) => s.name === 'check'));
  assert.throws(() => model.forget('circle'), /built-in shape/);
  assert.throws(() => model.forget('check'), /knows no shape called 'check'/);
  model.dispose();
  again.dispose();
});

test('teaching refuses bad drawings with the core message, and a cancelled one changes nothing', { skip: noModel }, () => {
  const model = engine.loadModel(readModel());
  const names = model.vocabulary().map((s) => s.name);
  assert.throws(() => model.teach('check', []), /no drawings/);
  assert.throws(() => model.teach('circle', drawings(3, 1), { steps: 0 }), /'circle' is a built-in shape/);
  assert.throws(() => model.teach('check', [[checkMark(1)], [[[5, 5]]]], { steps: 0 }), /drawing 2 has only one point/);
  assert.throws(() => model.teach('', drawings(3, 1), { steps: 0 }), /needs a name/);
  assert.throws(() => model.teach('check', drawings(3, 1), { steps: 1.5 }), /steps must be a whole number/);
  assert.throws(() => model.teach('check', [checkMark(1)]), /drawing 1 must be an array of strokes|point/);
  assert.throws(() => model.teach('check', drawings(3, 1), { steps: 200, onProgress: (p) => p.step < 100 }), /cancelled/);
  assert.deepEqual(model.vocabulary().map((s) => s.name), names);
  model.dispose();
});
