// The in-page half of the browser benchmark (web/bench/index.html); browser_bench.mjs drives
// it with playwright and prints the numbers. Everything is timed here, in the page, with
// performance.now() (5 us resolution when the page is cross-origin isolated, as
// browser_bench.mjs serves it; ~100 us otherwise).
//
//   window.bench.setup(opts)   engine, model, strokes, TF.js network; returns load timings
//   window.bench.check()       max |mu_TF.js - mu_WASM| (and sigma) on the canonical observations
//   window.bench.latency(opts) interleaved rounds of every timed call; returns samples stats
//   window.bench.all()         all of the above (for use by hand from the console)
import { createEngine } from '../wasm/gancnmp.js';
import { rng, sloppy } from '../tests/strokes.mjs';

const MODEL_URL = '../models/gan-cnmp.json';
const TFJS_WASM_DIR = '../node_modules/@tensorflow/tfjs-backend-wasm/dist/';
const SHAPES = ['circle', 'square', 'triangle', 'diamond'];

export function stats(samples) {
  const s = Float64Array.from(samples).sort();
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  let sum = 0;
  for (const x of s) sum += x;
  return { n: s.length, median: q(0.5), p90: q(0.9), p99: q(0.99), min: s[0], max: s[s.length - 1], mean: sum / s.length };
}

// ---------------------------------------------------------------- strokes

// A hand-drawn-looking closed stroke of n points from the tests' one stroke generator
// (web/tests/strokes.mjs: wobbly, jittery, any start, either direction, a little overshoot), at
// a random place and size, as the Float64Array [x, y, t, ...] correct() takes (t: 8 ms apart).
export function makeStroke(kind, seed, n = 100) {
  const rand = rng(seed);
  const size = 120 + 160 * rand(), cx = 300 + 200 * rand(), cy = 250 + 100 * rand();
  const out = new Float64Array(3 * n);
  sloppy(kind, cx, cy, size, { rand, dir: rand() < 0.5 ? 1 : -1, n: n - 1 }).forEach((p, k) => {
    out.set([p[0], p[1], 8 * k], 3 * k);
  });
  return out;
}

// ---------------------------------------------------------------- TF.js network

// The plain paper formulation, no rewrites: encoder 3-128-128-128 (ReLU, ReLU, linear) on
// every observation, mean, decoder 129-128-128-128-4 on [r, t] for each of the T queries,
// mu = out[:, 0:2], sigma = softplus(out[:, 2:4]) + sigma_floor.
class TfCnmp {
  constructor(cnmpWeights, { timesteps, sigmaFloor }) {
    // The file's W is in x out column-major: (i, o) at W[i + in * o]. tf wants row-major.
    // Version 3 files hold each array as base64 of its little-endian float32s (version 2: numbers).
    const floats = (v, n) => {
      if (typeof v !== 'string') return Float32Array.from(v);
      const bytes = Uint8Array.from(atob(v), (c) => c.charCodeAt(0));
      const view = new DataView(bytes.buffer);
      const out = new Float32Array(n);
      for (let k = 0; k < n; ++k) out[k] = view.getFloat32(4 * k, true);
      return out;
    };
    const dense = (l) => {
      const W = floats(l.W, l.in * l.out);
      const w = new Float32Array(l.in * l.out);
      for (let i = 0; i < l.in; ++i) for (let o = 0; o < l.out; ++o) w[i * l.out + o] = W[i + l.in * o];
      return { W: tf.tensor2d(w, [l.in, l.out]), b: tf.tensor1d(floats(l.b, l.out)) };
    };
    this.enc = cnmpWeights.encoder.map(dense);
    this.dec = cnmpWeights.decoder.map(dense);
    this.T = timesteps;
    const tq = new Float32Array(timesteps);
    for (let j = 0; j < timesteps; ++j) tq[j] = j / (timesteps - 1);
    this.tq = tf.tensor2d(tq, [timesteps, 1]);
    this.floor = tf.scalar(sigmaFloor);
  }

  // obs: Float64Array [t, u, v, ...] -> { mu, sigma }: Float32Array [x0, y0, ...] each.
  run(obs) {
    const [mu, sigma] = tf.tidy(() => {
      // TF.js takes Float32Array (not Float64Array): the conversion is part of "JS in".
      const x = tf.tensor2d(obs instanceof Float32Array ? obs : Float32Array.from(obs), [obs.length / 3, 3]);
      const [e0, e1, e2] = this.enc;
      let h = tf.fused.matMul({ a: x, b: e0.W, bias: e0.b, activation: 'relu' });
      h = tf.fused.matMul({ a: h, b: e1.W, bias: e1.b, activation: 'relu' });
      h = tf.fused.matMul({ a: h, b: e2.W, bias: e2.b });
      const r = tf.mean(h, 0, true);                             // [1, 128]
      let d = tf.concat([tf.tile(r, [this.T, 1]), this.tq], 1);  // [T, 129]
      const last = this.dec.length - 1;
      this.dec.forEach((l, k) => {
        d = tf.fused.matMul({ a: d, b: l.W, bias: l.b, activation: k < last ? 'relu' : 'linear' });
      });
      return [tf.slice(d, [0, 0], [this.T, 2]), tf.add(tf.softplus(tf.slice(d, [0, 2], [this.T, 2])), this.floor)];
    });
    const out = { mu: mu.dataSync(), sigma: sigma.dataSync() };
    mu.dispose();
    sigma.dispose();
    return out;
  }
}

// ---------------------------------------------------------------- state and phases

const S = {};

export async function setup({ strokes = 12, loads = 7, tfThreads = false } = {}) {
  const info = { crossOriginIsolated: self.crossOriginIsolated, userAgent: navigator.userAgent };
  let t0 = performance.now();
  S.engine = await createEngine();
  info.createEngineMs = performance.now() - t0;
  info.buildInfo = S.engine.buildInfo;

  t0 = performance.now();
  const res = await fetch(MODEL_URL, { cache: 'no-store' });
  S.text = await res.text();
  info.modelFetchMs = performance.now() - t0;
  info.modelBytes = S.text.length;

  // loadModel of the 1 MB JSON: the first (cold) one, then the median of the next ones.
  const loadTimes = [];
  for (let i = 0; i < loads; ++i) {
    t0 = performance.now();
    const m = S.engine.loadModel(S.text);
    loadTimes.push(performance.now() - t0);
    m.dispose();
  }
  info.loadModelFirstMs = loadTimes[0];
  info.loadModel = stats(loadTimes.slice(1));
  // Where loadModel's time goes (in-WASM timers; see wasm/adapters.cpp load_profile).
  const prof = [];
  for (let i = 0; i < loads; ++i) prof.push(S.engine.loadProfile(S.text));
  info.loadProfile = Object.fromEntries(Object.keys(prof[0]).map((k) => [k, stats(prof.map((p) => p[k])).median]));
  // For scale: the browser's own JSON.parse of the same text (gancnmp.js also does one, for
  // model.info).
  const parseTimes = [];
  for (let i = 0; i < loads; ++i) {
    t0 = performance.now();
    JSON.parse(S.text);
    parseTimes.push(performance.now() - t0);
  }
  info.jsJsonParseMs = stats(parseTimes).median;

  S.model = S.engine.loadModel(S.text);
  S.strokes = Array.from({ length: strokes }, (_, i) => makeStroke(SHAPES[i % SHAPES.length], 1000 + i));
  S.obs = S.strokes.map((s) => S.model.observations(s));

  // TF.js: wasm backend, SIMD; single-threaded unless asked (the page is cross-origin
  // isolated for the fine timer, which would otherwise let TF.js pick its threaded build).
  t0 = performance.now();
  tf.wasm.setWasmPaths(TFJS_WASM_DIR);
  if (!tfThreads) tf.env().set('WASM_HAS_MULTITHREAD_SUPPORT', false);
  if (!(await tf.setBackend('wasm'))) throw new Error('TF.js: the wasm backend did not start');
  await tf.ready();
  info.tf = {
    version: tf.version_core,
    backend: tf.getBackend(),
    simd: await tf.env().getAsync('WASM_HAS_SIMD_SUPPORT'),
    threads: await tf.env().getAsync('WASM_HAS_MULTITHREAD_SUPPORT'),
    wasmFile: performance.getEntriesByType('resource').map((e) => e.name).filter((n) => n.endsWith('.wasm') && n.includes('tfjs')).map((n) => n.split('/').pop()),
  };
  const j = JSON.parse(S.text);
  S.tf = new TfCnmp(j.weights.cnmp, { timesteps: j.architecture.timesteps, sigmaFloor: j.architecture.sigma_floor });
  S.tf.run(S.obs[0]);
  info.tf.setupMs = performance.now() - t0;
  info.strokes = strokes;
  info.pointsPerStroke = S.strokes[0].length / 3;
  info.timerResolutionMs = timerResolution();
  return info;
}

function timerResolution() {
  let best = Infinity;
  for (let i = 0; i < 50; ++i) {
    const a = performance.now();
    let b = a;
    while (b === a) b = performance.now();
    best = Math.min(best, b - a);
  }
  return best;
}

// Max abs differences, TF.js vs the WASM network on the canonical observations of every stroke.
export function check() {
  let mu = 0, sigma = 0, rows = 0;
  for (const obs of S.obs) {
    const w = S.model.decode(obs);
    const t = S.tf.run(obs);
    for (let i = 0; i < w.mu.length; ++i) mu = Math.max(mu, Math.abs(w.mu[i] - t.mu[i]));
    for (let i = 0; i < w.sigma.length; ++i) sigma = Math.max(sigma, Math.abs(w.sigma[i] - t.sigma[i]));
    rows += w.mu.length / 2;
  }
  return { strokes: S.obs.length, rows, maxAbsMu: mu, maxAbsSigma: sigma };
}

// Every case is timed call by call; the cases take turns in rounds, so that a change of the
// machine's load (shared cores) hits them all alike.
export function latency({ runs = 2000, warmup = 300, rounds = 10 } = {}) {
  const n = S.strokes.length;
  const cases = {
    wasmCorrect: (i) => S.model.correct(S.strokes[i % n]),
    wasmObservations: (i) => S.model.observations(S.strokes[i % n]),
    wasmDecode: (i) => S.model.decode(S.obs[i % n]),
    tfjs: (i) => S.tf.run(S.obs[i % n]),
  };
  const samples = Object.fromEntries(Object.keys(cases).map((k) => [k, []]));
  for (const fn of Object.values(cases)) for (let i = 0; i < warmup; ++i) fn(i);
  const per = Math.ceil(runs / rounds);
  let sink = 0;
  for (let r = 0; r < rounds; ++r) {
    for (const [k, fn] of Object.entries(cases)) {
      const out = samples[k];
      for (let i = r * per; i < (r + 1) * per; ++i) {
        const t0 = performance.now();
        const res = fn(i);
        out.push(performance.now() - t0);
        sink += res ? 1 : 0;
      }
    }
  }
  const result = Object.fromEntries(Object.entries(samples).map(([k, v]) => [k, stats(v)]));
  result.sink = sink;
  return result;
}

export async function all(opts = {}) {
  const r = { setup: await setup(opts), check: check(), latency: latency(opts) };
  document.getElementById('out').textContent = JSON.stringify(r, null, 2);
  return r;
}

window.bench = { setup, check, latency, all, stats, makeStroke };
window.benchReady = true;
