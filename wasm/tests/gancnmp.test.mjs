// Node tests of the WASM build through its public wrapper (build/wasm/gancnmp.js).
//   cmake --build build/wasm && node --test wasm/tests/
// Env: GANCNMP_WASM_DIR (default build/wasm), GANCNMP_TEST_MODEL (default
// web/models/gan-cnmp.json), GANCNMP_NATIVE_CLI (default build/native/tools/gancnmp).
import { test, describe, before } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import {
  BUILTIN, MODEL_FILE, NATIVE_CLI, OPEN_SHAPES, ROOT, SHAPES, WASM_DIR, angleDiff, extent, loadEngine, makeStroke,
  nativeAvailable, readModel, runNative, runNativeWithModel, sharpestStepTurnDeg, wasmBuilt,
} from './helpers.mjs';

if (!wasmBuilt()) {
  throw new Error(`the WASM build is missing in ${WASM_DIR}: run cmake --preset wasm && cmake --build build/wasm`);
}

const haveModel = fs.existsSync(MODEL_FILE);
const noModel = haveModel ? false : `model file ${MODEL_FILE} does not exist yet (set GANCNMP_TEST_MODEL)`;
const noNative = !haveModel ? noModel : nativeAvailable() ? false : `native CLI ${NATIVE_CLI} is not built`;
if (noModel) console.log(`# SKIPPING model tests: ${noModel}`);
else if (noNative) console.log(`# SKIPPING native comparison: ${noNative}`);

let createEngine;
let engine;
before(async () => {
  ({ createEngine, engine } = await loadEngine());
});

// assert.throws with an Error (never a WebAssembly.RuntimeError / abort) and this message.
function throwsError(fn, message) {
  assert.throws(fn, (e) => {
    assert.ok(e instanceof Error, `expected an Error, got ${e}`);
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `the module aborted: ${e.message}`);
    if (message instanceof RegExp) assert.match(e.message, message);
    else assert.equal(e.message, message);
    return true;
  });
}

describe('module', () => {
  test('loads with SIMD and catchable exceptions', () => {
    const info = engine.buildInfo;
    assert.equal(info.wasmSimd, true);
    assert.equal(info.exceptions, true);
    assert.match(info.eigenSimd, /SSE2/);
  });

  test('createEngine rejects with an Error for a corrupt .wasm', async () => {
    await assert.rejects(createEngine({ wasmBinary: new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 7, 7]) }), (e) => {
      assert.ok(e instanceof Error);
      assert.match(e.message, /could not be loaded/);
      return true;
    });
  });

  test('grouping rules work without a model', () => {
    const l1 = [[0, 0, 0], [100, 0, 10], [100, 100, 20]];
    const l2 = [[100, 100, 500], [0, 100, 510], [0, 0, 520]];
    assert.equal(engine.groupIsClosed([l1]), false);
    assert.equal(engine.continuesGroup([l1], l2), true);
    assert.equal(engine.groupIsClosed([l1, l2]), true);
    assert.equal(engine.continuesGroup([l1], [[500, 500], [600, 600]]), false);
    throwsError(() => engine.groupIsClosed([]), 'group has no strokes');
    throwsError(() => engine.continuesGroup([l1], 'nope'), 'new stroke must be an array of [x, y] or [x, y, t] points');
  });

  test('crossedLines: lines crossing or joined at their middles (an x, a plus, an H) are writing, an L and a T are not', () => {
    const x = [[[0, 0], [100, 100]], [[100, 0], [0, 100]]];
    assert.deepEqual(engine.crossedLines(x), [true, true]);
    assert.deepEqual(engine.crossedLines([[[50, 0], [50, 100]], [[0, 50], [100, 50]], [[300, 0], [400, 0]]]), [true, true, false]);
    assert.deepEqual(engine.crossedLines([[[0, 0], [0, 100]], [[0, 100], [100, 100]]]), [false, false]);  // an L
    assert.deepEqual(engine.crossedLines([[[0, 0], [200, 0]], [[100, 0], [100, 150]]]), [false, false]);  // a T
    assert.deepEqual(engine.crossedLines([[[-10, 0], [100, 0]], [[0, -10], [0, 100]]]), [false, false]);  // a corner drawn past
    assert.deepEqual(engine.crossedLines([[[0, 0], [0, 100]], [[60, 0], [60, 100]], [[2, 50], [58, 52]]]), [true, true, true]);  // an H
    assert.deepEqual(engine.crossedLines([]), []);
    throwsError(() => engine.crossedLines([[[0, 0]]]), 'line 0 must be its two ends, each a finite [x, y]');
    throwsError(() => engine.crossedLines([[[0, 0], [NaN, 1]]]), 'line 0 must be its two ends, each a finite [x, y]');
    throwsError(() => engine.crossedLines('nope'), 'lines must be an array of strokes');
  });

  test('lineOnDrawings: a line with an end on a stroke left as drawn (an F\'s bar on its stem) is part of it', () => {
    const seg = (a, b, n = 20) => Array.from({ length: n + 1 }, (_, i) => [a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n]);
    const stem = [...seg([200, 100], [100, 100]), ...seg([100, 100], [100, 200]).slice(1)];  // an F's arm and stem
    const bar = seg([101, 150], [170, 150]);
    assert.equal(engine.lineOnDrawings(bar, [[101, 150], [170, 150]], [stem]), true);
    assert.equal(engine.lineOnDrawings(bar, [[101, 150], [170, 150]], []), false);
    const apart = seg([140, 250], [200, 250]);  // below the F, touching nothing
    assert.equal(engine.lineOnDrawings(apart, [[140, 250], [200, 250]], [stem]), false);
    throwsError(() => engine.lineOnDrawings(bar, [[101, 150]], [stem]), "the line's path must be its two ends, each a finite [x, y]");
    throwsError(() => engine.lineOnDrawings(bar, [[101, 150], [NaN, 1]], [stem]), "the line's path must be its two ends, each a finite [x, y]");
    throwsError(() => engine.lineOnDrawings([], [[0, 0], [1, 1]], [stem]), "the line's stroke is empty: it needs at least 2 points");
    throwsError(() => engine.lineOnDrawings(bar, [[101, 150], [170, 150]], [stem, [[0, 0], [NaN, 1]]]),
      'drawn stroke 1 point 1 has a coordinate that is not a finite number');
    throwsError(() => engine.lineOnDrawings(bar, [[0, 0], [1, 1]], 'nope'), 'drawn strokes must be an array of strokes');
  });
});

describe('broken model files', () => {
  const cases = [
    ['not JSON', '{'],
    ['empty text', ''],
    ['not an object', '[1, 2]'],
    ['wrong format', '{"format": "something-else", "version": 1}'],
    ['no architecture', '{"format": "gan-cnmp-model", "version": 1}'],
    ['future version', '{"format": "gan-cnmp-model", "version": 99}'],
    ['a control character', '{"format"\u0001: 1}'],
  ];
  for (const [name, text] of cases) {
    test(`${name}: Error with a message, same as the native CLI`, { skip: false }, (t) => {
      let message;
      assert.throws(() => engine.loadModel(text), (e) => {
        assert.ok(e instanceof Error);
        assert.match(e.message, /^model file: /);
        message = e.message;
        return true;
      });
      if (nativeAvailable()) {
        const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'gancnmp-')), 'bad.json');
        fs.writeFileSync(file, text);
        const r = runNativeWithModel('correct', file);
        assert.equal(r.status, 1);
        assert.equal(r.stderr.trim(), `gancnmp correct: ${message}`);
      } else {
        t.diagnostic('native CLI not built: message not compared');
      }
    });
  }
  test('a truncated real model file', { skip: noModel }, () => {
    const text = readModel();
    throwsError(() => engine.loadModel(text.slice(0, text.length >> 1)), /^model file: not valid JSON: .+ at byte \d+$/);
  });
  test('a model with a wrong weight shape', { skip: noModel }, () => {
    const j = JSON.parse(readModel());
    const layer = j.weights.cnmp.encoder[0];
    layer.W = Array.isArray(layer.W) ? layer.W.slice(0, -1) : layer.W.slice(0, -8); // numbers, or base64 float32 bytes
    throwsError(() => engine.loadModel(JSON.stringify(j)), /^model file: weights/);
  });
  // The WASM build reads every decimal through fast_float (wasm/compat/fast_strtod.cpp), libc's
  // strtod not linked: zero, underflow to zero, subnormal and overflowing numbers as natively.
  test('numbers at the ends of a double read as natively', { skip: noModel }, (t) => {
    const j = JSON.parse(readModel());
    j.vocabulary[0].prior = 12345.678;  // a place holder, replaced by the text of each number
    const withPrior = (text) => JSON.stringify(j).replace('12345.678', text);
    const stroke = makeStroke('circle', 11);
    const zero = engine.loadModel(withPrior('0'));
    try {
      for (const text of ['0.0', '-0', '-0.0e5', '1e-400', '-2.5e-330', '4.9e-324', '2.2e-310']) {
        const m = engine.loadModel(withPrior(text));
        assert.deepEqual(m.correct(stroke), zero.correct(stroke), text);
        m.dispose();
      }
    } finally {
      zero.dispose();
    }
    for (const text of ['1e999', '-1.5e400']) {
      const message = 'model file: vocabulary[0].prior: must be a finite number in [-0.1, 0.1]';
      throwsError(() => engine.loadModel(withPrior(text)), message);
      if (!nativeAvailable()) {
        t.diagnostic('native CLI not built: message not compared');
        continue;
      }
      const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'gancnmp-')), 'edge.json');
      fs.writeFileSync(file, withPrior(text));
      assert.equal(runNativeWithModel('correct', file).stderr.trim(), `gancnmp correct: ${message}`);
    }
  });
  test('not a string', () => {
    throwsError(() => engine.loadModel(42), 'model file: must be JSON text (a string) or its UTF-8 bytes (a Uint8Array)');
  });
  test('the file as UTF-8 bytes loads the same model as its text', { skip: noModel }, () => {
    const text = readModel();
    const stroke = makeStroke('square', 3, { n: 80 });
    const fromText = engine.loadModel(text), fromBytes = engine.loadModel(new TextEncoder().encode(text));
    const fromBuffer = engine.loadModel(new TextEncoder().encode(text).buffer);
    try {
      assert.deepEqual(fromBytes.correct(stroke), fromText.correct(stroke));
      assert.deepEqual(fromBuffer.correct(stroke), fromText.correct(stroke));
      assert.deepEqual(fromBytes.info, fromText.info);
      assert.equal(fromBytes.info.format, 'gan-cnmp-model');
    } finally {
      for (const m of [fromText, fromBytes, fromBuffer]) m.dispose();
    }
    // A broken file as bytes is refused with the same message as its text.
    throwsError(() => engine.loadModel(new TextEncoder().encode(text.slice(0, 1000))),
      "model file: not valid JSON: expected ',' or ']', found the end at byte 1000");
  });
});

describe('shipped model', { skip: noModel }, () => {
  let model;
  let M;
  before(() => {
    model = engine.loadModel(readModel());
    M = model.info.architecture.timesteps;
  });

  test('info comes from the file', () => {
    const j = JSON.parse(readModel());
    assert.deepEqual(model.info.architecture, j.architecture);
    assert.deepEqual(model.info.training, j.training);
    assert.equal(model.info.format, 'gan-cnmp-model');
    assert.equal(model.info.weights, undefined);
  });

  // The number of points of an open mark's clean path: a line's two ends; an arrow's tail,
  // tip, barb, tip, barb. A star drawn as a pentagram comes back as one: its five points and
  // the first again; other closed shapes have the model's M points.
  const pathPoints = (shape) => ({ line: [2], arrow: [5], star: [M, 6] })[shape] || [M];

  function checkResult(r, stroke) {
    assert.equal(typeof r.closed, 'boolean');
    assert.equal(r.closed, !OPEN_SHAPES.includes(r.shape), `${r.shape}: closed ${r.closed}`);
    const allowed = pathPoints(r.shape);
    const n = r.points.length;
    assert.ok(allowed.includes(n), `${r.shape}: ${n} points`);
    assert.equal(r.sigma.length, n);
    for (const p of r.points) assert.ok(Number.isFinite(p[0]) && Number.isFinite(p[1]));
    for (const s of r.sigma) assert.ok(s[0] > 0 && s[1] > 0);
    if (r.closed) assert.deepEqual(r.points[0], r.points[n - 1]);
    else assert.notDeepEqual(r.points[0], r.points[n - 1], 'an open mark is not a loop');
    assert.ok(r.confidence >= 0 && r.confidence <= 1, `confidence ${r.confidence}`);
    assert.ok(BUILTIN.includes(r.shape), r.shape);
    assert.ok(Number.isFinite(r.angleDeg) && r.angleDeg > -180 && r.angleDeg <= 180, `angleDeg ${r.angleDeg}`);
    // The result is where the stroke is, about its size.
    const e = extent(stroke);
    const d = Math.hypot(r.points[0][0] - stroke[0][0], r.points[0][1] - stroke[0][1]);
    assert.ok(d < 0.5 * e, `result starts ${d} away from the stroke (size ${e})`);
    const re = extent(r.points);
    assert.ok(re > 0.5 * e && re < 2 * e, `result size ${re} for a stroke of size ${e}`);
  }

  for (const shape of SHAPES) {
    test(`correct: ${shape} strokes come back as ${shape}s`, () => {
      let right = 0;
      const seeds = [1, 2, 3, 4, 5, 6];
      for (const seed of seeds) {
        const stroke = makeStroke(shape, 100 * SHAPES.indexOf(shape) + seed);
        const r = model.correct(stroke);
        checkResult(r, stroke);
        if (r.shape === shape) ++right;
      }
      assert.ok(right >= seeds.length - 1, `${right} of ${seeds.length} ${shape}s recognised`);
    });

    test(`complete: the first 60% of a ${shape}`, () => {
      const stroke = makeStroke(shape, 1000 + SHAPES.indexOf(shape), { fraction: 0.6, n: 60 });
      const r = model.complete(stroke);
      assert.equal(r.points.length, M);
      for (const p of r.points) assert.ok(Number.isFinite(p[0]) && Number.isFinite(p[1]));
      assert.ok(r.fraction > 0.2 && r.fraction < 0.95, `fraction ${r.fraction}`);
      assert.ok(SHAPES.includes(r.shape));
    });
  }

  // The page's ghost is the network's output cleaned (clean_outline): a circle's is smooth. As
  // decoded, the shipped GAN-CNMP's ghosts of these 12 turn 20.8-43.5 degrees at their sharpest
  // 1% step (real drawings' median 29.5, docs/RESULTS.md); cleaned 4.2-5.4, but for one (27.6)
  // whose decode has a kink that the cleaning keeps as a corner (as for 11 of 103 real circles).
  test('complete: the ghost of a partial circle is cleaned, not faceted', () => {
    const sharpest = [];
    for (let seed = 0; seed < 12; ++seed) {
      const r = model.complete(makeStroke('circle', 1300 + seed, { fraction: 0.6, n: 60 }));
      assert.equal(r.shape, 'circle', `seed ${seed}`);
      sharpest.push(sharpestStepTurnDeg(r.points));
    }
    const shown = sharpest.map((d) => d.toFixed(1)).join(', ');
    assert.ok(sharpest.filter((d) => d < 8).length >= 10, `the ghosts' sharpest 1% steps: ${shown} degrees`);
    assert.ok([...sharpest].sort((a, b) => a - b)[6] < 6, `the ghosts' sharpest 1% steps: ${shown} degrees`);
  });

  test('vocabulary(): the nine built-in shapes, from the file', () => {
    const v = model.vocabulary();
    assert.deepEqual(v.map((s) => s.name), BUILTIN);
    const j = JSON.parse(readModel());
    assert.deepEqual(v.map((s) => s.name), j.vocabulary.map((s) => s.name), 'in the file\'s order');
    for (const s of v) {
      assert.equal(s.closed, !OPEN_SHAPES.includes(s.name), `${s.name}: closed`);
      assert.ok(s.outline.length >= (s.closed ? 3 : 2), `${s.name}: ${s.outline.length} outline points`);
      for (const p of s.outline) assert.ok(p.length === 2 && p.every((x) => Number.isFinite(x) && Math.abs(x) <= 2), `${s.name}: ${p}`);
      assert.ok(Number.isInteger(s.symmetry) && s.symmetry >= 1, `${s.name}: symmetry ${s.symmetry}`);
      assert.equal(typeof s.turns, 'boolean');
      const spec = j.vocabulary.find((x) => x.name === s.name);
      assert.deepEqual(s.outline, spec.outlines[0], `${s.name}: the file's first outline`);
      assert.equal(s.symmetry, spec.symmetry);
      assert.equal(s.turns, spec.turns);
    }
    // Open marks run from tail to head along +x.
    const line = v.find((s) => s.name === 'line').outline;
    assert.ok(line[0][0] < line[line.length - 1][0]);
    assert.equal(model.vocabulary(), v, 'read once, the same frozen list');
    assert.ok(Object.isFrozen(v) && Object.isFrozen(v[0]) && Object.isFrozen(v[0].outline));
  });

  test('vocabulary(): a version 1 file (no vocabulary) has the paper\'s four shapes', () => {
    const j = JSON.parse(readModel());
    j.version = 1;
    delete j.vocabulary;
    const m1 = engine.loadModel(JSON.stringify(j));
    try {
      assert.deepEqual(m1.vocabulary().map((s) => s.name), SHAPES);
      assert.ok(m1.vocabulary().every((s) => s.closed));
      const r = m1.correct(makeStroke('square', 3));
      assert.ok(SHAPES.includes(r.shape));
      assert.equal(r.points.length, M);
    } finally {
      m1.dispose();
    }
  });

  // Clean-ish strokes of the new shapes, turned away from their snapping angles (a result
  // within 8 degrees of a multiple of 90, or 45 for lines and arrows, is turned onto it). A
  // regular hexagon is itself every 60 degrees (its vocabulary symmetry, 2, allows for
  // stretching). Arrows: the right name and direction; their confidence is the model's
  // quality (still being tuned: clean arrows score 0.4-0.6), not the module's, so not tested.
  const TURNED = [
    ['square', 30, 4], ['hexagon', 20, 6], ['star', 20, 5], ['heart', 25, 1], ['heart', -20, 1],
    ['line', 30, 2], ['line', -115, 2], ['arrow', -60, 1], ['arrow', 160, 1],
  ];
  for (const [shape, angle, symmetry] of TURNED) {
    const a = /^[aeiou]/.test(shape) ? 'an' : 'a';
    test(`correct: ${a} ${shape} turned ${angle} degrees is ${a} ${shape} at ${angle} degrees`, () => {
      let right = 0;
      const seeds = [1, 2, 3, 4];
      const notes = [];
      for (const seed of seeds) {
        const stroke = makeStroke(shape, 3000 + 37 * seed + angle, { angle, noise: 0.008 });
        const r = model.correct(stroke);
        checkResult(r, stroke);
        const off = angleDiff(r.angleDeg, angle, symmetry);
        notes.push(`${r.shape} ${r.angleDeg.toFixed(1)} (${r.confidence.toFixed(2)})`);
        if (r.shape === shape && off < 4 && (OPEN_SHAPES.includes(shape) || r.confidence >= 0.5)) ++right;
      }
      assert.ok(right >= seeds.length - 1, `${right} of ${seeds.length}: ${notes.join(', ')}`);
    });
  }

  test('correct: open marks are clean open paths from where the pen started', () => {
    const stroke = makeStroke('line', 71, { angle: 30, noise: 0.005 });
    const r = model.correct(stroke);
    assert.equal(r.shape, 'line');
    assert.equal(r.closed, false);
    assert.equal(r.points.length, 2);
    const [a, b] = r.points;
    const e = extent(stroke);
    assert.ok(Math.hypot(a[0] - stroke[0][0], a[1] - stroke[0][1]) < 0.1 * e, 'the first end is where the pen started');
    const last = stroke[stroke.length - 1];
    assert.ok(Math.hypot(b[0] - last[0], b[1] - last[1]) < 0.1 * e, 'the second where it ended');
    // On screen (y down) a line turned 30 degrees counter-clockwise goes up to the right.
    assert.ok(Math.abs(Math.atan2(a[1] - b[1], b[0] - a[0]) * 180 / Math.PI - r.angleDeg) < 0.5);

    const arrow = makeStroke('arrow', 72, { angle: -60, noise: 0.005 });
    const q = model.correct(arrow).points;
    assert.equal(q.length, 5);
    const [tail, tip, b1, tip2, b2] = q;
    assert.deepEqual(tip, tip2, 'the head is drawn from one tip');
    assert.ok(Math.hypot(tail[0] - arrow[0][0], tail[1] - arrow[0][1]) < 0.1 * extent(arrow), 'the tail is where the pen started');
    // A symmetric head: both barbs as far from the tip, mirrored about the shaft.
    const len = (p, o) => Math.hypot(p[0] - o[0], p[1] - o[1]);
    assert.ok(Math.abs(len(b1, tip) - len(b2, tip)) < 1e-6 * len(tail, tip), `barbs ${len(b1, tip)} and ${len(b2, tip)}`);
    const shaft = [tip[0] - tail[0], tip[1] - tail[1]];
    const cross = (p) => shaft[0] * (p[1] - tail[1]) - shaft[1] * (p[0] - tail[0]);
    assert.ok(Math.abs(cross(b1) + cross(b2)) < 1e-6 * len(tail, tip) ** 2, 'the barbs on either side of the shaft, mirrored');
  });

  test('complete: a straight partial stroke gives the clean line', () => {
    const stroke = makeStroke('line', 73, { angle: 30, noise: 0.005, fraction: 0.6 });
    const r = model.complete(stroke);
    assert.equal(r.shape, 'line');
    assert.equal(r.closed, false);
    assert.equal(r.points.length, 2);
    assert.ok(angleDiff(r.angleDeg, 30, 2) < 3, `angle ${r.angleDeg}`);
  });

  test('correctGroup: an arrow drawn as a shaft and two barbs is one arrow', () => {
    // y down: the shaft to the right, the barbs drawn from the tip back.
    const shaft = [], barb1 = [], barb2 = [];
    for (let i = 0; i <= 30; ++i) shaft.push([100 + 10 * i, 300, 10 * i]);
    for (let i = 0; i <= 10; ++i) barb1.push([400 - 6.75 * i, 300 - 3.75 * i, 1000 + 10 * i]);
    for (let i = 0; i <= 10; ++i) barb2.push([400 - 6.75 * i, 300 + 3.75 * i, 2000 + 10 * i]);
    assert.equal(engine.continuesGroup([shaft], barb1), true);
    assert.equal(engine.groupIsClosed([shaft, barb1]), false);
    assert.equal(engine.continuesGroup([shaft, barb1], barb2), true);
    assert.equal(engine.groupIsClosed([shaft, barb1, barb2]), false);
    const r = model.correctGroup([shaft, barb1, barb2]);
    checkResult(r, [...shaft, ...barb1, ...barb2]);
    assert.equal(r.shape, 'arrow');
    assert.ok(r.confidence >= 0.5, `confidence ${r.confidence}`);
    assert.ok(angleDiff(r.angleDeg, 0) < 2, `angle ${r.angleDeg}`);
  });

  test('observations: what correct() feeds the network, in the best pose', () => {
    const stroke = makeStroke('square', 81, { angle: 30, noise: 0.005 });
    const obs = model.observations(stroke);
    assert.ok(obs instanceof Float64Array);
    assert.equal(obs.length, 3 * M);
    for (let j = 0; j < M; ++j) assert.equal(obs[3 * j], Math.fround(j / (M - 1)));
    // In the square's frame at its turn, the stroke is the upright unit square: its corners at
    // (+-0.5, +-0.5), every point on its edges.
    let far = 0;
    for (let j = 0; j < M; ++j) far = Math.max(far, Math.min(Math.abs(Math.abs(obs[3 * j + 1]) - 0.5), Math.abs(Math.abs(obs[3 * j + 2]) - 0.5)));
    assert.ok(far < 0.05, `a point ${far} off the unit square's edges`);
    const pose = model.observationsPose(stroke);
    assert.equal(pose.shape, 'square');
    assert.ok(angleDiff(pose.turnDeg, 30, 4) < 3, `turn ${pose.turnDeg}`);
    // The network on them is the network correct() runs (finite, M steps).
    const d = model.decode(obs);
    assert.equal(d.mu.length, 2 * M);
    assert.ok(d.mu.every(Number.isFinite));
    // A line's observations are its upper then lower envelope, in the line's frame: flat.
    const lineObs = model.observations(makeStroke('line', 82, { angle: 30, noise: 0.005 }));
    assert.equal(model.observationsPose(makeStroke('line', 82, { angle: 30, noise: 0.005 })).shape, 'line');
    for (let j = 0; j < M; ++j) assert.ok(Math.abs(lineObs[3 * j + 2]) < 0.05, `v ${lineObs[3 * j + 2]}`);
  });

  test('correctGroup: a square drawn as two L strokes', () => {
    const l1 = [];
    const l2 = [];
    for (let i = 0; i <= 20; ++i) l1.push([100 + 5 * i, 100, i * 10]);
    for (let i = 1; i <= 20; ++i) l1.push([200, 100 + 5 * i, 200 + i * 10]);
    for (let i = 0; i <= 20; ++i) l2.push([200 - 5 * i, 200, 1000 + i * 10]);
    for (let i = 1; i <= 20; ++i) l2.push([100, 200 - 5 * i, 1200 + i * 10]);
    assert.equal(engine.continuesGroup([l1], l2), true);
    assert.equal(engine.groupIsClosed([l1, l2]), true);
    const r = model.correctGroup([l1, l2]);
    assert.equal(r.points.length, M);
    assert.equal(r.shape, 'square');
    const c = model.completeGroup([l1]);
    assert.equal(c.points.length, M);
  });

  test('latent: a Float32Array of the hidden width', () => {
    const z = model.latent(makeStroke('circle', 7));
    assert.ok(z instanceof Float32Array);
    assert.equal(z.length, model.info.architecture.hidden);
    assert.ok(z.every(Number.isFinite));
    // Its own copy: a later call does not change it.
    const copy = Float32Array.from(z);
    model.latent(makeStroke('square', 8));
    assert.deepEqual(z, copy);
  });

  test('every stroke form gives the same result', () => {
    const stroke = makeStroke('triangle', 42);
    const a = model.correct(stroke);
    const b = model.correct(Float64Array.from(stroke.flat()));
    const c = model.correct(stroke.map(([x, y, t]) => ({ x, y, t })));
    assert.deepEqual(b, a);
    assert.deepEqual(c, a);
    // Missing t: the same as NaN (unknown), accepted.
    const d = model.correct(stroke.map(([x, y]) => [x, y]));
    const e = model.correct(Float64Array.from(stroke.flatMap(([x, y]) => [x, y, NaN])));
    assert.deepEqual(d, e);
    assert.equal(d.points.length, M);
  });

  test('results are independent copies', () => {
    const a = model.correct(makeStroke('circle', 9));
    const saved = JSON.stringify(a);
    model.correct(makeStroke('diamond', 10));
    assert.equal(JSON.stringify(a), saved);
  });

  test('yDown: false mirrors the frame', () => {
    const s = makeStroke('triangle', 11);
    const r = model.correct(s, { yDown: false });
    assert.equal(r.points.length, M);
  });

  describe('bad strokes give an Error with the core message', () => {
    const good = makeStroke('circle', 3);
    const cases = [
      ['empty', [], 'stroke is empty: it needs at least 2 points'],
      ['one point', [[1, 2, 3]], 'stroke has only one point: it needs at least 2'],
      ['NaN coordinate', [[0, 0], [NaN, 1], [2, 2]], 'stroke point 1 has a coordinate that is not a finite number'],
      ['infinite coordinate', [[0, 0], [1, Infinity]], 'stroke point 1 has a coordinate that is not a finite number'],
      ['zero size', [[5, 5, 0], [5, 5, 1], [5, 5, 2]], 'stroke has zero size: all its points are at the same place'],
      ['out of range', [[0, 0], [2e7, 1]], 'stroke point 1 is out of range: coordinates must be within +-1e7'],
      ['time going back', [[0, 0, 10], [5, 5, 5]], 'stroke point 1 has a time earlier than the point before it'],
      ['not an array', 'circle', 'stroke must be an array of [x, y] or [x, y, t] points'],
      ['bad point', [[0, 0], [1]], 'stroke point 1 must be [x, y] or [x, y, t]'],
      ['string value', [[0, 0], ['1', 2]], 'stroke point 1 has a value that is not a number'],
      ['flat array not triples', new Float64Array([1, 2, 3, 4]), 'stroke data must be (x, y, t) triples'],
    ];
    for (const [name, stroke, message] of cases) {
      test(name, () => {
        throwsError(() => model.correct(stroke), message);
        throwsError(() => model.complete(stroke), message);
        throwsError(() => model.latent(stroke), message);
      });
    }
    test('bad groups', () => {
      throwsError(() => model.correctGroup([]), 'group has no strokes');
      throwsError(() => model.correctGroup([good, []]), 'stroke 1 of the group is empty');
      throwsError(() => model.correctGroup('x'), 'group must be an array of strokes');
    });
    test('the module still works after errors', () => {
      for (let i = 0; i < 50; ++i) assert.throws(() => model.correct([]));
      assert.equal(model.correct(good).points.length, M);
    });
  });

  test('dispose: later calls throw, dispose twice is fine', () => {
    const m2 = engine.loadModel(readModel());
    assert.equal(m2.correct(makeStroke('square', 5)).points.length, M);
    m2.dispose();
    m2.dispose();
    assert.equal(m2.disposed, true);
    throwsError(() => m2.correct(makeStroke('square', 5)), 'the model has been disposed');
  });

  test('loading and disposing many times does not leak WASM memory', () => {
    const text = readModel();
    const probe = () => {
      const m = engine.loadModel(text);
      m.correct(makeStroke('circle', 1));
      m.dispose();
    };
    for (let i = 0; i < 3; ++i) probe();
    const before = process.memoryUsage().arrayBuffers;
    for (let i = 0; i < 10; ++i) probe();
    const grown = process.memoryUsage().arrayBuffers - before;
    assert.ok(grown < 32 << 20, `WASM memory grew by ${grown} bytes over 10 load/dispose cycles`);
  });
});

// Both builds must come from the same core sources; say so when one is older than them.
function staleBuilds() {
  const newest = Math.max(...fs.readdirSync(path.join(ROOT, 'core')).map((f) => fs.statSync(path.join(ROOT, 'core', f)).mtimeMs));
  const old = [NATIVE_CLI, path.join(WASM_DIR, 'gancnmp_wasm.wasm')].filter((f) => fs.statSync(f).mtimeMs < newest);
  return old.length ? `built before the latest change in core/ (rebuild): ${old.join(', ')}` : '';
}

describe('native vs WASM', { skip: noNative }, () => {
  let model;
  before(() => {
    model = engine.loadModel(readModel());
    const stale = staleBuilds();
    if (stale) console.log(`# WARNING: ${stale}`);
  });

  // Points and sigma within 1e-3 of the stroke's size, confidence within 1e-3, same class.
  function compare(wasm, native, stroke, label) {
    assert.equal(native.error, undefined, `${label}: native error ${native.error}`);
    const tol = 1e-3 * extent(stroke);
    assert.equal(wasm.points.length, native.points.length, label);
    let worst = 0;
    for (const key of ['points', 'sigma']) {
      for (let i = 0; i < wasm[key].length; ++i) {
        for (let k = 0; k < 2; ++k) worst = Math.max(worst, Math.abs(wasm[key][i][k] - native[key][i][k]));
      }
    }
    assert.ok(worst <= tol, `${label}: largest difference ${worst} > ${tol}`);
    assert.ok(Math.abs(wasm.confidence - native.confidence) <= 1e-3, `${label}: confidence ${wasm.confidence} vs ${native.confidence}`);
    assert.equal(wasm.shape, native.shape, label);
    assert.equal(wasm.closed, native.closed, `${label}: closed`);
    assert.ok(angleDiff(wasm.angleDeg, native.angle_deg) <= 1e-2, `${label}: angle ${wasm.angleDeg} vs ${native.angle_deg}`);
    assert.ok(Math.abs(wasm.fraction - native.fraction) <= 1e-3, `${label}: fraction ${wasm.fraction} vs ${native.fraction}`);
    return worst / extent(stroke);
  }

  const strokes = [];
  for (const shape of SHAPES) {
    for (let seed = 0; seed < 5; ++seed) strokes.push([`${shape} ${seed}`, makeStroke(shape, 500 + 10 * SHAPES.indexOf(shape) + seed)]);
  }
  // The rest of the vocabulary, turned; open marks.
  for (const [shape, angle] of [['hexagon', 20], ['star', 20], ['pentagram', -35], ['heart', 25], ['square', 30], ['line', 30], ['line', 100], ['arrow', -60], ['arrow', 135]]) {
    for (let seed = 0; seed < 2; ++seed) strokes.push([`${shape} ${angle} ${seed}`, makeStroke(shape, 700 + angle + seed, { angle })]);
  }
  // Also no times, and a short stroke.
  strokes.push(['circle without t', makeStroke('circle', 77).map(([x, y]) => [x, y])]);
  strokes.push(['square of 12 points', makeStroke('square', 78, { n: 12 })]);

  test('correct', (t) => {
    const { answers } = runNative('correct', strokes.map(([, s]) => ({ points: s })));
    let worst = 0;
    strokes.forEach(([label, s], i) => {
      worst = Math.max(worst, compare(model.correct(s), answers[i], s, label));
    });
    t.diagnostic(`largest difference: ${worst.toExponential(2)} of the stroke size`);
  });

  // The page's ghost is the native one cleaned (`gancnmp complete --clean-network-output`), and
  // not the decode as it is (the native default): cleaning moves a ghost by about 2% of its size.
  test('complete: the ghost, cleaned', (t) => {
    const partial = SHAPES.flatMap((shape, k) =>
      [0.5, 0.7].map((f) => [`${shape} ${f}`, makeStroke(shape, 900 + k * 7 + f * 10, { fraction: f, n: 70 })]));
    const requests = partial.map(([, s]) => ({ points: s }));
    const { answers } = runNative('complete', requests, ['--clean-network-output']);
    const raw = runNative('complete', requests).answers;
    let worst = 0, movedMost = 0;
    partial.forEach(([label, s], i) => {
      const w = model.complete(s);
      worst = Math.max(worst, compare(w, answers[i], s, label));
      const moved = Math.max(...w.points.map((p, j) => Math.hypot(p[0] - raw[i].points[j][0], p[1] - raw[i].points[j][1])));
      movedMost = Math.max(movedMost, moved / extent(s));
    });
    assert.ok(movedMost > 0.01, `the ghosts are within ${movedMost} of the stroke size of the uncleaned ones`);
    t.diagnostic(`largest difference: ${worst.toExponential(2)} of the stroke size; cleaning moved a ghost by up to ${movedMost.toFixed(3)}`);
  });

  test('completeGroup: the ghost, cleaned', () => {
    const l1 = Array.from({ length: 21 }, (_, i) => [100 + 5 * i, 100, 10 * i]);
    const l2 = Array.from({ length: 12 }, (_, i) => [200, 105 + 5 * i, 300 + 10 * i]);
    const { answers } = runNative('complete', [{ strokes: [l1, l2] }], ['--clean-network-output']);
    compare(model.completeGroup([l1, l2]), answers[0], [...l1, ...l2], 'an L in two strokes');
  });

  test('correct group', () => {
    const l1 = [[100, 100, 0], [150, 100, 50], [200, 100, 100], [200, 150, 150], [200, 200, 200]];
    const l2 = [[200, 200, 900], [150, 200, 950], [100, 200, 1000], [100, 150, 1050], [100, 100, 1100]];
    const shaft = [[100, 300, 0], [250, 290, 50], [400, 300, 100]];
    const barb1 = [[330, 260, 900], [365, 280, 950], [400, 300, 1000]];
    const barb2 = [[400, 300, 1500], [365, 320, 1550], [330, 340, 1600]];
    // A gem as two V's and a facet across it, which breaks the joined chain: its outline alone.
    const top = [[0, 50, 0], [25, 25, 20], [50, 0, 40], [75, 25, 60], [100, 50, 80]];
    const bottom = [[100, 50, 400], [75, 75, 420], [50, 100, 440], [25, 75, 460], [0, 50, 480]];
    const facet = [[8, 52, 800], [50, 52, 820], [92, 52, 840]];
    const { answers } = runNative('correct', [{ strokes: [l1, l2] }, { strokes: [shaft, barb1, barb2] }, { strokes: [top, bottom, facet] }]);
    compare(model.correctGroup([l1, l2]), answers[0], [...l1, ...l2], 'two Ls');
    compare(model.correctGroup([shaft, barb1, barb2]), answers[1], [...shaft, ...barb1, ...barb2], 'arrow in three strokes');
    const gem = model.correctGroup([top, bottom, facet]);
    compare(gem, answers[2], [...top, ...bottom, ...facet], 'gem with a facet');
    assert.deepEqual(gem.strokes, [0, 1]);
    assert.deepEqual(answers[2].strokes, [0, 1]);
    assert.equal(model.correctGroup([l1, l2]).strokes, undefined);
  });

  test('the same error messages', () => {
    const bad = [[], [[1, 2, 3]], [[5, 5, 0], [5, 5, 1]], [[0, 0], [2e7, 1]], [[0, 0, 10], [5, 5, 5]]];
    const { answers, status } = runNative('correct', bad.map((s) => ({ points: s })));
    assert.equal(status, 1);
    bad.forEach((s, i) => {
      assert.equal(typeof answers[i].error, 'string');
      throwsError(() => model.correct(s), answers[i].error);
    });
  });
});

test('node: createEngine() without wasmBinary reads the .wasm beside gancnmp.js', async () => {
  const e = await createEngine();
  assert.equal(e.buildInfo.wasmSimd, true);
});
