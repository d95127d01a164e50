// Latency of the WASM engine in node: model load, correct() and complete() of a 100-point
// stroke (median and p90 over 1000 runs each, after a warm-up), through the public wrapper.
//   node wasm/bench/correct_latency.mjs [--runs N] [--model FILE]
// Env as for the tests: GANCNMP_WASM_DIR, GANCNMP_TEST_MODEL.
import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';

const argv = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = argv.indexOf(name);
  return i >= 0 && i + 1 < argv.length ? argv[i + 1] : dflt;
};
if (opt('--model')) process.env.GANCNMP_TEST_MODEL = path.resolve(opt('--model'));
const runs = Number(opt('--runs', 1000));

const { MODEL_FILE, WASM_DIR, loadEngine, makeStroke, readModel, SHAPES } = await import('../tests/helpers.mjs');
if (!fs.existsSync(MODEL_FILE)) {
  console.error(`no model file at ${MODEL_FILE} (use --model FILE)`);
  process.exit(2);
}

function stats(samples) {
  const s = [...samples].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  return { median: q(0.5), p90: q(0.9), min: s[0], max: s[s.length - 1] };
}
const ms = (x) => `${x.toFixed(3)} ms`;

function time(label, n, fn) {
  for (let i = 0; i < Math.min(50, n); ++i) fn(i);  // warm-up (JIT tiers, caches)
  const t = new Array(n);
  for (let i = 0; i < n; ++i) {
    const t0 = performance.now();
    fn(i);
    t[i] = performance.now() - t0;
  }
  const s = stats(t);
  console.log(`${label.padEnd(34)} median ${ms(s.median)}  p90 ${ms(s.p90)}  min ${ms(s.min)}  (${n} runs)`);
  return s;
}

const t0 = performance.now();
const { engine } = await loadEngine();
const tInit = performance.now() - t0;
const text = readModel();

console.log(`WASM: ${WASM_DIR} (${(fs.statSync(path.join(WASM_DIR, 'gancnmp_wasm.wasm')).size / 1024).toFixed(0)} KB .wasm)`);
console.log(`build: ${JSON.stringify(engine.buildInfo)}`);
console.log(`model: ${MODEL_FILE} (${(text.length / 1024).toFixed(0)} KB)`);
console.log(`node ${process.version}; createEngine (compile + instantiate): ${ms(tInit)}`);

time('loadModel (JSON parse + prepare)', 10, () => engine.loadModel(text).dispose());
const model = engine.loadModel(text);

// 100-point strokes of every class, cycled, so that no single input is special.
const strokes = SHAPES.flatMap((s, k) => [1, 2, 3].map((seed) => makeStroke(s, 10 * k + seed, { n: 100 })));
const flat = strokes.map((s) => Float64Array.from(s.flat()));
const partial = SHAPES.map((s, k) => makeStroke(s, 50 + k, { n: 100, fraction: 0.6 }));

time('correct, 100 points [[x,y,t]]', runs, (i) => model.correct(strokes[i % strokes.length]));
time('correct, 100 points Float64Array', runs, (i) => model.correct(flat[i % flat.length]));
time('complete, 100 points (60%)', runs, (i) => model.complete(partial[i % partial.length]));
time('latent, 100 points', runs, (i) => model.latent(flat[i % flat.length]));
time('continuesGroup (2 strokes)', runs, (i) => engine.continuesGroup([strokes[i % 12]], strokes[(i + 1) % 12]));
model.dispose();
