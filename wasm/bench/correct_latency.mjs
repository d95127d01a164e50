// Latency of the WASM engine in node: model load, then correct() per kind of shape (closed
// outlines, lines, arrows), complete() and completeGroup() of partial strokes, latent() and
// continuesGroup(), through the public wrapper (median, p90 and min of every call, after a
// warm-up).
//   node wasm/bench/correct_latency.mjs [--runs N] [--model FILE] [--compare DIR] [--rounds R]
// --compare DIR: the same calls on a second build (a directory like build/wasm: gancnmp.js,
// gancnmp_wasm.{js,wasm}), interleaved with this one's in R rounds (default 10) so that a change
// in the machine's load hits both alike; prints both and the ratio of their medians (DIR / this).
// Env as for the tests: GANCNMP_WASM_DIR (this build), GANCNMP_TEST_MODEL.
import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';

const argv = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = argv.indexOf(name);
  return i >= 0 && i + 1 < argv.length ? argv[i + 1] : dflt;
};
if (opt('--model')) process.env.GANCNMP_TEST_MODEL = path.resolve(opt('--model'));
const runs = Number(opt('--runs', 1000));
const compareDir = opt('--compare') ? path.resolve(opt('--compare')) : null;
const rounds = compareDir ? Number(opt('--rounds', 10)) : 1;

const { MODEL_FILE, WASM_DIR, loadEngine, makeStroke, readModel, SHAPES, OPEN_SHAPES } = await import('../tests/helpers.mjs');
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
const moduleBytes = (dir) => fs.statSync(path.join(dir, 'gancnmp_wasm.wasm')).size + fs.statSync(path.join(dir, 'gancnmp_wasm.js')).size;

// An engine of the build in `dir` (the page's module), its model, and the calls to time.
async function build(dir) {
  const t0 = performance.now();
  const engine = dir === WASM_DIR
    ? (await loadEngine()).engine
    : await (await import(pathToFileURL(path.join(dir, 'gancnmp.js')).href)).createEngine({
        wasmBinary: fs.readFileSync(path.join(dir, 'gancnmp_wasm.wasm')),
      });
  const init = performance.now() - t0;
  return { dir, engine, init, model: engine.loadModel(readModel()) };
}

// 100-point strokes of every kind, cycled, so that no single input is special.
const closed = SHAPES.flatMap((s, k) => [1, 2, 3].map((seed) => makeStroke(s, 10 * k + seed, { n: 100 })));
const flat = closed.map((s) => Float64Array.from(s.flat()));
const lines = [0, 30, 100, 145].map((a, k) => makeStroke('line', 60 + k, { n: 100, angle: a }));
const arrows = [0, -60, 135, 200].map((a, k) => makeStroke('arrow', 70 + k, { n: 100, angle: a }));
const partial = SHAPES.map((s, k) => makeStroke(s, 50 + k, { n: 100, fraction: 0.6 }));
// A square's first side and corner drawn as one stroke of a group, its second side as another.
const l1 = Array.from({ length: 21 }, (_, i) => [100 + 5 * i, 100, 10 * i]);
const l2 = Array.from({ length: 20 }, (_, i) => [200, 105 + 5 * i, 300 + 10 * i]);

const CASES = [
  ['correct, closed (4 shapes) [[x,y,t]]', (m, i) => m.correct(closed[i % closed.length])],
  ['correct, closed Float64Array', (m, i) => m.correct(flat[i % flat.length])],
  ['correct, lines', (m, i) => m.correct(lines[i % lines.length])],
  ['correct, arrows', (m, i) => m.correct(arrows[i % arrows.length])],
  ['complete, 100 points (60%)', (m, i) => m.complete(partial[i % partial.length])],
  ['completeGroup (2 strokes)', (m) => m.completeGroup([l1, l2])],
  ['latent, 100 points', (m, i) => m.latent(flat[i % flat.length])],
];

const builds = [await build(WASM_DIR)];
if (compareDir) builds.push(await build(compareDir));
const text = readModel();
console.log(`model: ${MODEL_FILE} (${(text.length / 1024).toFixed(0)} KB); node ${process.version}`);
for (const b of builds) {
  console.log(`WASM: ${b.dir}: page module ${moduleBytes(b.dir)} bytes (.wasm + .js); ` +
              `createEngine ${ms(b.init)}; build ${JSON.stringify(b.engine.buildInfo)}`);
}

const tLoad = builds.map(() => []);
for (let i = 0; i < 10; ++i) {
  builds.forEach((b, k) => {
    const t0 = performance.now();
    b.engine.loadModel(text).dispose();
    tLoad[k].push(performance.now() - t0);
  });
}
console.log(`${'loadModel (JSON parse + prepare)'.padEnd(38)} ` +
            `${tLoad.map((t) => `median ${ms(stats(t).median)}`).join('  |  ')}  (10 runs)`);

// samples[case][build]: each round runs every case on every build, runs / rounds calls each.
const perRound = Math.max(1, Math.ceil(runs / rounds));
const samples = CASES.map(() => builds.map(() => []));
for (const b of builds) CASES.forEach(([, fn]) => { for (let i = 0; i < 50; ++i) fn(b.model, i); });  // warm-up
for (let r = 0; r < rounds; ++r) {
  CASES.forEach(([, fn], c) => {
    builds.forEach((b, k) => {
      for (let i = 0; i < perRound; ++i) {
        const t0 = performance.now();
        fn(b.model, r * perRound + i);
        samples[c][k].push(performance.now() - t0);
      }
    });
  });
}
CASES.forEach(([label], c) => {
  const s = samples[c].map(stats);
  const row = s.map((x) => `median ${ms(x.median)}  p90 ${ms(x.p90)}  min ${ms(x.min)}`).join('  |  ');
  const ratio = s.length > 1 ? `  ratio ${(s[1].median / s[0].median).toFixed(3)}` : '';
  console.log(`${label.padEnd(38)} ${row}${ratio}  (${samples[c][0].length} runs)`);
});
{
  const e = builds[0].engine;
  const t = [];
  for (let i = 0; i < runs; ++i) {
    const t0 = performance.now();
    e.continuesGroup([closed[i % 12]], closed[(i + 1) % 12]);
    t.push(performance.now() - t0);
  }
  console.log(`${'continuesGroup (2 strokes)'.padEnd(38)} median ${ms(stats(t).median)}  (${runs} runs)`);
}
for (const b of builds) b.model.dispose();
