// The browser benchmark's page (web/bench/) is not timed here (speed is the benchmark's job,
// `node web/bench/browser_bench.mjs`), but it must keep working: its TF.js network reads the
// shipped model file itself, so a change of the file's format breaks it silently (version 3's
// base64 weights did, for months). This runs the page's setup in Debian's Chromium, checks
// that TF.js's network and the WASM network give the same mu and sigma on every stroke's
// canonical observations (as the benchmark checks before it reports), and that one short round
// of every timed case runs.
//   cd web && node --test tests/bench_page.test.mjs      (needs web/wasm/, web/models/, web/node_modules/)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { browserSuite, openPages } from './helpers.mjs';

const suite = browserSuite({
  needs: ['wasm/gancnmp.js', 'models/gan-cnmp.json', 'node_modules/@tensorflow/tfjs-core/dist/tf-core.es2017.min.js'],
});

test('the benchmark page loads the shipped model into TF.js and WASM alike, and its timed cases run', async () => {
  const context = await suite.browser.newContext();
  const page = await context.newPage();
  openPages.add(page);
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(new URL('bench/index.html', suite.url).href);
  await page.waitForFunction(() => window.benchReady === true, null, { timeout: 30000 }).catch(() => {
    throw new Error(`the bench page did not start: ${errors.join(' | ')}`);
  });
  const setup = await page.evaluate(() => window.bench.setup({ strokes: 4, loads: 2 }));
  assert.equal(setup.tf.backend, 'wasm', 'TF.js runs on its wasm backend');
  const check = await page.evaluate(() => window.bench.check());
  assert.equal(check.strokes, 4);
  assert.ok(check.rows > 0, 'the networks decoded rows');
  // The benchmark's own limit (browser_bench.mjs reports FAIL above it): float32 against float32.
  assert.ok(check.maxAbsMu <= 1e-3, `TF.js and WASM mu differ by ${check.maxAbsMu}`);
  assert.ok(check.maxAbsSigma <= 1e-3, `TF.js and WASM sigma differ by ${check.maxAbsSigma}`);
  const latency = await page.evaluate(() => window.bench.latency({ runs: 8, warmup: 1, rounds: 2 }));
  for (const k of ['wasmCorrect', 'wasmObservations', 'wasmDecode', 'tfjs']) {
    assert.equal(latency[k].n, 8, `${k} ran every time`);
    assert.ok(Number.isFinite(latency[k].median) && latency[k].median >= 0, `${k}: ${JSON.stringify(latency[k])}`);
  }
  assert.deepEqual(errors, [], 'no page errors');
  await context.close();
  openPages.delete(page);
});
