// Shared pieces of the browser tests: server, browser, synthetic strokes, pixel checks.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';
import { decodePng } from './png.mjs';

export const WEB = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
export const OUT = path.resolve(WEB, '..', 'build', 'test-output');
export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
// Development aid: a folder whose files are served instead of web/'s (same relative paths),
// e.g. to try the page against an engine build that lives elsewhere. Unset in CI.
const OVERRIDE = process.env.GANCNMP_WEB_OVERRIDE || '';

export async function startServer() {
  const proc = spawn(process.execPath, [path.join(WEB, 'serve.mjs'), '--port', '0', '--host', '127.0.0.1'], {
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  const url = await new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`serve.mjs did not start: ${out}`)), 10000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/\S+\//);
      if (m) {
        clearTimeout(timer);
        resolve(m[0]);
      }
    });
    proc.stderr.on('data', (d) => (out += d));
    proc.on('exit', (code) => reject(new Error(`serve.mjs exited (${code}): ${out}`)));
  });
  return { url, stop: () => proc.kill() };
}

// One browser for the run (playwright gives it a fresh temporary user-data dir of its own);
// one new context per test, so storage and routes never leak from one test into the next.
export async function launch(baseURL) {
  const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'gancnmp-chromium-'));
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
    env: { ...process.env, HOME: userDataDir }, // nothing of the user's profile is read or written
  });
  const origin = new URL(baseURL).origin;
  return {
    browser,
    async newContext() {
      const context = await browser.newContext({
        viewport: { width: 1100, height: 760 },
        deviceScaleFactor: 2, // exercise the high-DPI path
        acceptDownloads: true,
      });
      if (OVERRIDE) {
        await context.route('**/*', (route) => {
          const u = new URL(route.request().url());
          const f = path.join(OVERRIDE, decodeURIComponent(u.pathname));
          if (u.origin === origin && f.startsWith(OVERRIDE) && fs.existsSync(f) && fs.statSync(f).isFile()) return route.fulfill({ path: f });
          return route.fallback();
        });
      }
      return context;
    },
    close: async () => {
      await browser.close();
      fs.rmSync(userDataDir, { recursive: true, force: true });
    },
  };
}

// The server and the browser of a test file, started before its tests and stopped after them;
// a page a failed test left open is closed after each test, so that it cannot disturb the
// next. `needs`: files (paths under web/) the tests cannot run without, checked first with a
// message saying to build them. suite.open(opts) is openApp on this browser and server.
export function browserSuite({ needs = [] } = {}) {
  const suite = {
    server: null,
    browser: null,
    get url() { return suite.server.url; },
    open: (opts) => openApp(suite.browser, suite.server.url, opts),
  };
  before(async () => {
    suite.server = await startServer();
    if (!OVERRIDE) {
      for (const f of needs) {
        const r = await fetch(new URL(f, suite.server.url));
        assert.equal(r.status, 200, `web/${f} is missing: build the wasm target first (it copies the engine into web/wasm/)`);
      }
    }
    suite.browser = await launch(suite.server.url);
  });
  afterEach(async () => {
    for (const page of [...openPages]) await page.close();
  });
  after(async () => {
    if (suite.browser) await suite.browser.close();
    if (suite.server) suite.server.stop();
  });
  return suite;
}

// A page in a fresh context whose engine and model are loaded (or not, if expectReady=false);
// drawable: returned at the page's first frame instead, the engine and model maybe not in yet.
// page.close() closes its context too.
export const openPages = new Set();
export async function openApp(browser, baseURL, { expectReady = true, setup, drawable = false } = {}) {
  const context = await browser.newContext();
  const page = await context.newPage();
  const close = page.close.bind(page);
  page.close = async () => {
    openPages.delete(page);
    await close().catch(() => {});
    await context.close().catch(() => {});
  };
  openPages.add(page);
  page.errors = [];
  page.on('pageerror', (e) => page.errors.push(e.message));
  if (setup) await setup(page);
  await page.goto(baseURL);
  if (drawable) {
    await page.waitForFunction(() => window.app && window.app.drawable instanceof Promise);
    assert.equal(await page.evaluate(() => window.app.drawable), true);
    return page;
  }
  await page.waitForFunction(() => window.app && window.app.ready instanceof Promise);
  const ready = await page.evaluate(() => window.app.ready);
  if (expectReady && ready !== true) {
    const msgs = await page.evaluate(() => window.app.messages);
    throw new Error(`the page did not get ready (engine or model failed): ${msgs.join(' | ')}`);
  }
  return page;
}

// The test strokes (rng, ideal, sloppy, pieces, dims, checkMark) live in strokes.mjs, shared with
// the WASM tests: one stroke generator for both test folders.
export { rng, pieces, dims, ideal, sloppy, checkMark } from './strokes.mjs';

// Where an element (the page's canvas unless told) is, in CSS px: [x, y, width, height].
export async function canvasOrigin(page, selector = '#canvas') {
  const r = await page.locator(selector).boundingBox();
  return [r.x, r.y, r.width, r.height];
}

// Draws through real input (mouse -> pointer events), one move per point; `target`: the
// element whose top left the points are relative to (the Teach panel's pad: '#teach-pad').
export async function drawStroke(page, pts, { holdMs = 0, release = true, target = '#canvas' } = {}) {
  const [ox, oy] = await canvasOrigin(page, target);
  await page.mouse.move(ox + pts[0][0], oy + pts[0][1]);
  await page.mouse.down();
  for (const p of pts.slice(1)) await page.mouse.move(ox + p[0], oy + p[1]);
  if (holdMs) await page.waitForTimeout(holdMs);
  if (release) await page.mouse.up();
}

// Waits until no shape is in progress and returns the items.
export async function settled(page, { timeout = 3000 } = {}) {
  await page.waitForFunction(() => !window.app.state.drawing && window.app.state.group.length === 0, null, { timeout });
  await page.waitForTimeout(50); // one frame for the renderer
  return page.evaluate(() => window.app.state.items);
}

export function bboxOf(pts) {
  const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
  const minX = Math.min(...xs), maxX = Math.max(...xs), minY = Math.min(...ys), maxY = Math.max(...ys);
  return { cx: (minX + maxX) / 2, cy: (minY + maxY) / 2, w: maxX - minX, h: maxY - minY };
}

// Fraction of the given canvas points (CSS px) that have strong ink within `radius` CSS px.
// "Strong" excludes the faint original and the background, so it checks what is really drawn.
// minDiff: summed RGB difference from the background that counts (300: ink, ~200: the ghost).
export async function inkNear(page, pts, radius, minDiff = 300) {
  return page.evaluate(({ pts, radius, minDiff }) => {
    const c = document.getElementById('canvas');
    const dpr = c.width / c.getBoundingClientRect().width;
    const img = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const bg = [img[0], img[1], img[2]];
    const ink = (x, y) => {
      if (x < 0 || y < 0 || x >= c.width || y >= c.height) return false;
      const i = 4 * (y * c.width + x);
      return Math.abs(img[i] - bg[0]) + Math.abs(img[i + 1] - bg[1]) + Math.abs(img[i + 2] - bg[2]) > minDiff;
    };
    const R = Math.ceil(radius * dpr);
    let hits = 0;
    for (const [px, py] of pts) {
      const x0 = Math.round(px * dpr), y0 = Math.round(py * dpr);
      let hit = false;
      for (let dy = -R; dy <= R && !hit; dy++) for (let dx = -R; dx <= R && !hit; dx++) if (dx * dx + dy * dy <= R * R && ink(x0 + dx, y0 + dy)) hit = true;
      if (hit) hits++;
    }
    return hits / pts.length;
  }, { pts, radius, minDiff });
}

export function distToPolyline(p, pts) {
  let best = Infinity;
  for (let i = 1; i < pts.length; i++) {
    const a = pts[i - 1], b = pts[i];
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const l2 = dx * dx + dy * dy || 1;
    const u = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2));
    best = Math.min(best, Math.hypot(a[0] + u * dx - p[0], a[1] + u * dy - p[1]));
  }
  return best;
}

// What a screenshot shows on the canvas: the pixels of the theme's ink colour (within 40 of it
// in each channel summed over three; the selection's accent, the faint stroke under a shape and
// the page's chrome around the canvas are not counted, nor the boxes of its elements over the
// canvas, such as the revert button). Takes the screenshot (to `file` as
// well, when given) and decodes the PNG itself: what was on the screen, not what the page or
// its canvas says. Returns { count, box: { minX, minY, maxX, maxY } (canvas CSS px) or null,
// has(x, y) (device px of the canvas) , dpr }.
export async function screenInk(page, file) {
  const img = decodePng(await page.screenshot(file ? { path: file } : {}));
  const [ox, oy, w, h] = await canvasOrigin(page);
  const dpr = img.width / page.viewportSize().width;
  const hex = (await page.evaluate(() => getComputedStyle(document.documentElement).getPropertyValue('--ink'))).trim();
  // The page's own elements shown over the canvas (the revert button's label is in the ink's
  // colour): their boxes are not the drawing, and are left out.
  const over = await page.evaluate(() => {
    const canvas = document.getElementById('canvas');
    return [...document.querySelectorAll('body *')].filter((el) => !el.contains(canvas) && el.checkVisibility && el.checkVisibility())
      .map((el) => el.getBoundingClientRect()).filter((r) => r.width > 0 && r.height > 0).map((r) => [r.left, r.top, r.right, r.bottom]);
  });
  const ink = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
  assert.ok(/^#[0-9a-f]{6}$/i.test(hex), `the theme's ink is a colour: ${hex}`);
  const x0 = Math.round(ox * dpr), y0 = Math.round(oy * dpr), W = Math.round(w * dpr), H = Math.round(h * dpr);
  const mask = new Uint8Array(W * H);
  let count = 0, minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const hidden = new Uint8Array(W * H);
  for (const [l, t, r, b] of over) {
    for (let y = Math.max(0, Math.floor(t * dpr) - y0); y < Math.min(H, Math.ceil(b * dpr) - y0); y++) {
      for (let x = Math.max(0, Math.floor(l * dpr) - x0); x < Math.min(W, Math.ceil(r * dpr) - x0); x++) hidden[y * W + x] = 1;
    }
  }
  for (let y = 0; y < H; y++) {
    for (let x = 0; x < W; x++) {
      if (hidden[y * W + x]) continue;
      const i = ((y0 + y) * img.width + x0 + x) * img.channels;
      const d = Math.abs(img.data[i] - ink[0]) + Math.abs(img.data[i + 1] - ink[1]) + Math.abs(img.data[i + 2] - ink[2]);
      if (d > 40) continue;
      mask[y * W + x] = 1;
      count++;
      minX = Math.min(minX, x), maxX = Math.max(maxX, x), minY = Math.min(minY, y), maxY = Math.max(maxY, y);
    }
  }
  return {
    count, dpr,
    box: count ? { minX: minX / dpr, minY: minY / dpr, maxX: (maxX + 1) / dpr, maxY: (maxY + 1) / dpr } : null,
    has: (x, y) => x >= 0 && y >= 0 && x < W && y < H && mask[y * W + x] === 1,
    each(f) { for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) if (mask[y * W + x]) f(x, y); },
  };
}

// The fraction of a's ink pixels that b has within 1 device px once shifted by (dx, dy) CSS px:
// 1 when b shows a's picture moved by (dx, dy).
export function inkMatch(a, b, dx = 0, dy = 0) {
  const sx = Math.round(dx * a.dpr), sy = Math.round(dy * a.dpr);
  let n = 0, hit = 0;
  a.each((x, y) => {
    n++;
    for (let e = -1; e <= 1; e++) for (let f = -1; f <= 1; f++) if (b.has(x + sx + e, y + sy + f)) { hit++; return; }
  });
  return n ? hit / n : 0;
}
