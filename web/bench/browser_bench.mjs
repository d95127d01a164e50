#!/usr/bin/env node
// Browser benchmark of the GAN-CNMP page, in Debian's headless Chromium (playwright-core):
//   (a) correct() of a 100-point stroke through the page's JS API (wasm/gancnmp.js), with
//       its two halves: canonical observations, and the network alone (decode);
//   (b) the same network in TensorFlow.js 4.22, wasm backend (SIMD), in the same browser run,
//       plain paper formulation, checked against the WASM network (max |d mu| <= 1e-3);
//   (c) page load of the app (web/index.html): navigation -> window.app.ready resolved, and
//       engine.loadModel of the 1 MB model JSON (with where its time goes);
//   (d) pen-up -> shape on screen in the app (window.app.lastLatencyMs), strokes drawn with
//       page.mouse.
// Prints the numbers and writes them as JSON (default build/results/browser_bench.json).
//
//   node web/bench/browser_bench.mjs [--runs 2000] [--loads 15] [--pens 30] [--out FILE]
//                                    [--no-isolation] [--tf-threads] [--quick] [--wasm-dir DIR]
// --wasm-dir serves /wasm/* from DIR (e.g. build/wasm, or a side build with other flags)
// instead of web/wasm/. Env: CHROMIUM (default /usr/bin/chromium).
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { createServer } from '../serve.mjs';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const WEB = path.resolve(HERE, '..');
const ROOT = path.resolve(WEB, '..');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

// ---------------------------------------------------------------- options

const argv = process.argv.slice(2);
const flag = (name) => argv.includes(name);
const opt = (name, dflt) => {
  const i = argv.indexOf(name);
  return i >= 0 && i + 1 < argv.length ? argv[i + 1] : dflt;
};
if (flag('--help') || flag('-h')) {
  console.log('usage: node web/bench/browser_bench.mjs [--runs 2000] [--loads 15] [--pens 30] [--out FILE] [--no-isolation] [--tf-threads] [--quick]');
  process.exit(0);
}
const quick = flag('--quick');
const RUNS = Number(opt('--runs', quick ? 300 : 2000));
const LOADS = Number(opt('--loads', quick ? 3 : 15));
const PENS = Number(opt('--pens', quick ? 5 : 30));
const OUT = path.resolve(opt('--out', path.join(ROOT, 'build/results/browser_bench.json')));
// Cross-origin isolation (COOP + COEP on the bench page only) gives performance.now() 5 us
// resolution instead of 100 us; the app page is always served exactly as serve.mjs serves it.
const ISOLATE = !flag('--no-isolation');
const TF_THREADS = flag('--tf-threads');
const WASM_DIR = path.resolve(opt('--wasm-dir', path.join(WEB, 'wasm')));

for (const f of ['gancnmp.js', 'gancnmp_wasm.js', 'gancnmp_wasm.wasm']) {
  if (!fs.existsSync(path.join(WASM_DIR, f))) {
    console.error(`browser_bench: ${path.join(WASM_DIR, f)} is missing (build the wasm module first, see wasm/README.md)`);
    process.exit(2);
  }
}
for (const f of ['models/gan-cnmp.json',
  'node_modules/@tensorflow/tfjs-core/dist/tf-core.es2017.min.js',
  'node_modules/@tensorflow/tfjs-backend-wasm/dist/tfjs-backend-wasm-simd.wasm']) {
  if (!fs.existsSync(path.join(WEB, f))) {
    console.error(`browser_bench: web/${f} is missing (${f.startsWith('node_modules') ? 'run: npm ci --prefix web' : 'no model'})`);
    process.exit(2);
  }
}

// ---------------------------------------------------------------- server and browser

// The project's static server (serve.mjs), in this process on a free port; only the bench
// page's own document gets the isolation headers.
async function startServer() {
  const inner = createServer(WEB).listeners('request')[0];
  const wasmInner = createServer(WASM_DIR).listeners('request')[0];
  const server = http.createServer((req, res) => {
    if (WASM_DIR !== path.join(WEB, 'wasm') && (req.url || '').startsWith('/wasm/')) {
      req.url = req.url.slice('/wasm'.length);
      return wasmInner(req, res);
    }
    if (ISOLATE && /^\/bench\/(index\.html)?(\?.*)?$/.test(req.url || '')) {
      res.setHeader('Cross-Origin-Opener-Policy', 'same-origin');
      res.setHeader('Cross-Origin-Embedder-Policy', 'require-corp');
    }
    inner(req, res);
  });
  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', resolve);
  });
  return { url: `http://127.0.0.1:${server.address().port}/`, close: () => new Promise((r) => server.close(r)) };
}

async function launch() {
  const home = fs.mkdtempSync(path.join(os.tmpdir(), 'gancnmp-bench-'));
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
    env: { ...process.env, HOME: home },
  });
  return {
    browser,
    close: async () => {
      await browser.close();
      fs.rmSync(home, { recursive: true, force: true });
    },
  };
}

function stats(samples) {
  const s = [...samples].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * s.length))];
  return { n: s.length, median: q(0.5), p90: q(0.9), min: s[0], max: s[s.length - 1] };
}

// ---------------------------------------------------------------- (a) + (b): bench page

async function benchPage(browser, url) {
  const context = await browser.newContext();
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(new URL('bench/index.html', url).href);
  await page.waitForFunction(() => window.benchReady === true || false, null, { timeout: 30000 }).catch(() => {
    throw new Error(`the bench page did not start: ${errors.join(' | ')}`);
  });
  const setup = await page.evaluate((o) => window.bench.setup(o), { tfThreads: TF_THREADS });
  const check = await page.evaluate(() => window.bench.check());
  const latency = await page.evaluate((o) => window.bench.latency(o), { runs: RUNS, warmup: Math.min(300, RUNS), rounds: 10 });
  delete latency.sink;
  await context.close();
  return { setup, check, latency, errors };
}

// ---------------------------------------------------------------- (c) + (d): the app

// Runs before the app's scripts: records when window.app.ready resolves, every value written
// to app.lastLatencyMs, and every pointerup, on the page's own clock (ms from navigation).
const HOOK = () => {
  const B = (window.__bench = { ups: [], latencies: [] });
  let app;
  Object.defineProperty(window, 'app', {
    configurable: true,
    get: () => app,
    set(v) {
      app = v;
      let ready = v.ready;
      Object.defineProperty(v, 'ready', {
        configurable: true, enumerable: true, get: () => ready,
        set(p) {
          ready = p;
          if (p && typeof p.then === 'function') {
            p.then((ok) => { B.readyAt = performance.now(); B.readyValue = ok; },
              (e) => { B.readyAt = performance.now(); B.readyError = String(e); });
          }
        },
      });
      let lat = v.lastLatencyMs;
      Object.defineProperty(v, 'lastLatencyMs', {
        configurable: true, enumerable: true, get: () => lat,
        set(x) { lat = x; B.latencies.push({ value: x, at: performance.now() }); },
      });
    },
  });
  window.addEventListener('pointerup', (e) => B.ups.push({ timeStamp: e.timeStamp, at: performance.now() }), true);
};

function loadMetrics() {
  const B = window.__bench;
  const nav = performance.getEntriesByType('navigation')[0];
  const res = performance.getEntriesByType('resource');
  const find = (re) => res.find((e) => re.test(e.name));
  const span = (e) => (e ? { start: e.startTime, end: e.responseEnd, bytes: e.encodedBodySize } : null);
  const model = find(/\/models\/[^/]+\.json/);
  return {
    readyAt: B.readyAt,
    ready: B.readyValue,
    readyError: B.readyError || null,
    messages: window.app && window.app.messages ? [...window.app.messages] : [],
    domContentLoaded: nav ? nav.domContentLoadedEventEnd : null,
    load: nav ? nav.loadEventEnd : null,
    documentEnd: nav ? nav.responseEnd : null,
    appJs: span(find(/\/js\/app\.js/)),
    gancnmpJs: span(find(/\/wasm\/gancnmp_wasm\.js/)),
    wasm: span(find(/\/wasm\/gancnmp_wasm\.wasm/)),
    model: span(model),
    // After the model's last byte: engine.loadModel (string into WASM, JSON parse, checks,
    // prepare; gancnmp.js's JSON.parse for model.info) and the app's bookkeeping.
    afterModelMs: model ? B.readyAt - model.responseEnd : null,
  };
}

async function pageLoads(browser, url) {
  const cold = [], warm = [];
  for (let i = 0; i < LOADS; ++i) {
    const context = await browser.newContext({ viewport: { width: 1100, height: 760 } });
    await context.addInitScript(HOOK);
    const page = await context.newPage();
    await page.goto(url);
    await page.waitForFunction(() => window.__bench && window.__bench.readyAt !== undefined, null, { timeout: 30000 });
    cold.push(await page.evaluate(loadMetrics));
    // The same again in this context: a reload (HTTP cache revalidated, V8/WASM code caches warm).
    await page.reload();
    await page.waitForFunction(() => window.__bench && window.__bench.readyAt !== undefined, null, { timeout: 30000 });
    warm.push(await page.evaluate(loadMetrics));
    await context.close();
  }
  const bad = [...cold, ...warm].find((m) => m.ready !== true);
  if (bad) throw new Error(`the app did not get ready: ${bad.readyError || bad.messages.join(' | ')}`);
  const summary = (list) => ({
    readyMs: stats(list.map((m) => m.readyAt)),
    domContentLoadedMs: stats(list.map((m) => m.domContentLoaded)).median,
    wasmFetchedAtMs: stats(list.map((m) => m.wasm && m.wasm.end)).median,
    modelFetchStartMs: stats(list.map((m) => m.model && m.model.start)).median,
    modelFetchedAtMs: stats(list.map((m) => m.model && m.model.end)).median,
    afterModelMs: stats(list.map((m) => m.afterModelMs)).median,
  });
  return { cold: summary(cold), warm: summary(warm), samples: { cold, warm } };
}

// A hand-drawn-looking closed stroke in CSS px of the canvas (y down), n points.
function penStroke(kind, k, cx, cy, size, n = 100) {
  const start = (k * 0.37) % 1, dir = k % 2 ? -1 : 1;
  const at = (u) => {
    u = ((u % 1) + 1) % 1;
    if (kind === 'circle') return [Math.cos(2 * Math.PI * u), Math.sin(2 * Math.PI * u)];
    const v = kind === 'square' ? [[-1, -1], [1, -1], [1, 1], [-1, 1]] : [[0, -1], [1, 0], [0, 1], [-1, 0]];
    const s = u * 4, i = Math.floor(s), f = s - i, a = v[i % 4], b = v[(i + 1) % 4];
    return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f];
  };
  return Array.from({ length: n }, (_, j) => {
    const s = 1.03 * (j / (n - 1));
    const p = at(start + dir * s);
    const r = 1 + 0.02 * Math.sin(4 * Math.PI * s + k);
    return [cx + (p[0] * size) / 2 * r, cy + (p[1] * size) / 2 * r];
  });
}

async function penUps(browser, url) {
  const context = await browser.newContext({ viewport: { width: 1100, height: 760 }, deviceScaleFactor: 2 });
  await context.addInitScript(HOOK);
  const page = await context.newPage();
  await page.goto(url);
  await page.waitForFunction(() => window.__bench && window.__bench.readyAt !== undefined, null, { timeout: 30000 });
  const box = await page.locator('#canvas').boundingBox();
  const kinds = ['circle', 'square', 'diamond'];
  const rows = [];
  for (let k = 0; k < PENS + 2; ++k) {
    const pts = penStroke(kinds[k % kinds.length], k, box.width / 2, box.height / 2, Math.min(260, box.height * 0.6));
    const before = await page.evaluate(() => window.__bench.latencies.length);
    await page.mouse.move(box.x + pts[0][0], box.y + pts[0][1]);
    await page.mouse.down();
    for (const p of pts.slice(1)) await page.mouse.move(box.x + p[0], box.y + p[1]);
    await page.mouse.up();
    const ok = await page
      .waitForFunction((n) => window.__bench.latencies.length > n, before, { timeout: 3000 })
      .then(() => true, () => false);
    const row = await page.evaluate(() => {
      const B = window.__bench;
      const l = B.latencies[B.latencies.length - 1], up = B.ups[B.ups.length - 1];
      const items = window.app.state.items;
      return {
        latencyMs: l ? l.value : null,
        // From the pointerup event's own timestamp to the moment the app wrote the latency
        // (after the frame with the shape was drawn): includes event dispatch.
        eventToFrameMs: l && up ? l.at - up.timeStamp : null,
        kind: items.length ? items[items.length - 1].kind : null,
        shape: items.length ? items[items.length - 1].shape : null,
      };
    });
    row.corrected = ok && row.kind === 'shape';
    if (k >= 2) rows.push(row); // the first two warm the JIT up
    await page.evaluate(() => window.app.clear());
  }
  await context.close();
  const good = rows.filter((r) => r.corrected);
  return {
    strokes: rows.length,
    corrected: good.length,
    latencyMs: stats(good.map((r) => r.latencyMs)),
    eventToFrameMs: stats(good.map((r) => r.eventToFrameMs)),
    shapes: good.map((r) => r.shape),
  };
}

// ---------------------------------------------------------------- main

const f3 = (x) => (x === null || x === undefined || Number.isNaN(x) ? 'n/a' : x.toFixed(3));
const f1 = (x) => (x === null || x === undefined || Number.isNaN(x) ? 'n/a' : x.toFixed(1));

const server = await startServer();
const { browser, close } = await launch();
let result;
try {
  const t0 = Date.now();
  const bench = await benchPage(browser, server.url);
  const loads = await pageLoads(browser, server.url);
  const pen = await penUps(browser, server.url);
  const L = bench.latency;
  result = {
    when: new Date().toISOString(),
    machine: { cpus: os.cpus().length, cpu: os.cpus()[0] && os.cpus()[0].model, loadavg: os.loadavg(), node: process.version },
    browser: { executable: CHROMIUM, version: browser.version(), userAgent: bench.setup.userAgent },
    wasm: { dir: path.relative(ROOT, WASM_DIR) || WASM_DIR, wasmBytes: fs.statSync(path.join(WASM_DIR, 'gancnmp_wasm.wasm')).size, jsBytes: fs.statSync(path.join(WASM_DIR, 'gancnmp_wasm.js')).size, buildInfo: bench.setup.buildInfo },
    options: { runs: RUNS, pageLoads: LOADS, penStrokes: PENS, crossOriginIsolated: bench.setup.crossOriginIsolated, tfThreads: TF_THREADS },
    correct: {
      what: 'model.correct(Float64Array of a 100-point stroke) through wasm/gancnmp.js, JS in, JS out',
      ...L.wasmCorrect,
      parts: { observationsMs: L.wasmObservations, decodeMs: L.wasmDecode },
    },
    tfjs: {
      what: 'same CNMP network, TF.js ' + bench.setup.tf.version + ' wasm backend, plain formulation, obs [100,3] in, mu and sigma [100,2] out (dataSync)',
      ...L.tfjs,
      backend: bench.setup.tf,
      check: bench.check,
    },
    ratios: {
      tfjsOverWasmCorrect: L.tfjs.median / L.wasmCorrect.median,
      tfjsOverWasmNetwork: L.tfjs.median / L.wasmDecode.median,
    },
    load: {
      createEngineMs: bench.setup.createEngineMs,
      modelBytes: bench.setup.modelBytes,
      loadModelFirstMs: bench.setup.loadModelFirstMs,
      loadModelMs: bench.setup.loadModel,
      loadModelParts: bench.setup.loadProfile,
      jsJsonParseMs: bench.setup.jsJsonParseMs,
      app: { cold: loads.cold, warm: loads.warm },
    },
    penUp: pen,
    timerResolutionMs: bench.setup.timerResolutionMs,
    pageErrors: bench.errors,
    wallSeconds: (Date.now() - t0) / 1000,
    samples: { pageLoads: loads.samples },
  };
} finally {
  await close();
  await server.close();
}

fs.mkdirSync(path.dirname(OUT), { recursive: true });
fs.writeFileSync(OUT, JSON.stringify(result, null, 2) + '\n');

const r = result;
const lp = r.load.loadModelParts;
const line = (label, s) => console.log(`  ${label.padEnd(44)} median ${f3(s.median)} ms  p90 ${f3(s.p90)} ms  (min ${f3(s.min)}, n=${s.n})`);
console.log(`GAN-CNMP browser benchmark — ${r.browser.version}, ${r.machine.cpus} cores (load ${r.machine.loadavg.map((x) => x.toFixed(1)).join(' ')}), timer ${f3(r.timerResolutionMs * 1000)} us`);
console.log(`(a) auto-correct, 100-point stroke, ${r.options.runs} runs after warm-up (JS in, JS out):`);
line('WASM  model.correct(stroke)', r.correct);
line('      of which: canonical observations', r.correct.parts.observationsMs);
line('      of which: the network (model.decode)', r.correct.parts.decodeMs);
console.log(`(b) the same network in TF.js ${r.tfjs.backend.version} (backend ${r.tfjs.backend.backend}, SIMD ${r.tfjs.backend.simd}, threads ${r.tfjs.backend.threads}, ${r.tfjs.backend.wasmFile.join(',')}):`);
line('TF.js network (plain formulation)', r.tfjs);
console.log(`  check vs WASM network on the canonical observations of ${r.tfjs.check.strokes} strokes: max |d mu| ${r.tfjs.check.maxAbsMu.toExponential(2)}, max |d sigma| ${r.tfjs.check.maxAbsSigma.toExponential(2)} ${r.tfjs.check.maxAbsMu <= 1e-3 ? '(OK, <= 1e-3)' : '(FAIL, > 1e-3)'}`);
console.log(`  ratio TF.js / WASM correct(): ${r.ratios.tfjsOverWasmCorrect.toFixed(2)}x   TF.js / WASM network: ${r.ratios.tfjsOverWasmNetwork.toFixed(2)}x`);
console.log('(c) load:');
console.log(`  app page, navigation -> app.ready: cold median ${f1(r.load.app.cold.readyMs.median)} ms (p90 ${f1(r.load.app.cold.readyMs.p90)}, n=${r.load.app.cold.readyMs.n}); reload median ${f1(r.load.app.warm.readyMs.median)} ms`);
console.log(`    cold, medians: DOMContentLoaded ${f1(r.load.app.cold.domContentLoadedMs)}, .wasm fetched ${f1(r.load.app.cold.wasmFetchedAtMs)}, model fetch ${f1(r.load.app.cold.modelFetchStartMs)} -> ${f1(r.load.app.cold.modelFetchedAtMs)}, model fetched -> ready ${f1(r.load.app.cold.afterModelMs)} ms`);
console.log(`  createEngine ${f1(r.load.createEngineMs)} ms; engine.loadModel (${(r.load.modelBytes / 1024).toFixed(0)} KB JSON): first ${f1(r.load.loadModelFirstMs)} ms, then median ${f1(r.load.loadModelMs.median)} ms`);
console.log(`    in WASM: string in ${f1(lp.stringInMs)}, JSON tree ${f1(lp.jsonParseMs)}, json free ${f1(lp.jsonFreeMs)}, model_from_json (all) ${f1(lp.modelFromJsonMs)}, prepare ${f1(lp.prepareMs)} ms; browser JSON.parse of the same text ${f1(r.load.jsJsonParseMs)} ms`);
console.log(`(d) pen-up -> shape on screen (app.lastLatencyMs), ${r.penUp.corrected}/${r.penUp.strokes} strokes corrected: median ${f1(r.penUp.latencyMs.median)} ms, p90 ${f1(r.penUp.latencyMs.p90)} ms, max ${f1(r.penUp.latencyMs.max)} ms; from the event timestamp: median ${f1(r.penUp.eventToFrameMs.median)} ms`);
if (r.pageErrors.length) console.log(`page errors: ${r.pageErrors.join(' | ')}`);
console.log(`wrote ${path.relative(process.cwd(), OUT) || OUT} (${r.wallSeconds.toFixed(0)} s)`);
