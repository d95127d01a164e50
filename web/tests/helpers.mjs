// Shared pieces of the browser tests: server, browser, synthetic strokes, pixel checks.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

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

// A page in a fresh context whose engine and model are loaded (or not, if expectReady=false).
// page.close() closes its context too.
export const openPages = new Set();
export async function openApp(browser, baseURL, { expectReady = true, setup } = {}) {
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
  await page.waitForFunction(() => window.app && window.app.ready instanceof Promise);
  const ready = await page.evaluate(() => window.app.ready);
  if (expectReady && ready !== true) {
    const msgs = await page.evaluate(() => window.app.messages);
    throw new Error(`the page did not get ready (engine or model failed): ${msgs.join(' | ')}`);
  }
  return page;
}

export function rng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const VERTS = {
  square: [[-1, -1], [1, -1], [1, 1], [-1, 1]],
  diamond: [[0, -1], [1, 0], [0, 1], [-1, 0]],
  // Equilateral, apex up, like the engine's prototype: bbox 2 wide, sqrt(3) high.
  triangle: [[0, -Math.sqrt(3) / 2], [1, Math.sqrt(3) / 2], [-1, Math.sqrt(3) / 2]],
};

// Point at perimeter parameter u (any real, period 1) of the ideal shape, unit half-size.
function unitAt(kind, u) {
  u = ((u % 1) + 1) % 1;
  if (kind === 'circle') return [Math.cos(2 * Math.PI * u), Math.sin(2 * Math.PI * u)];
  const v = VERTS[kind];
  const seg = v.map((p, i) => Math.hypot(v[(i + 1) % v.length][0] - p[0], v[(i + 1) % v.length][1] - p[1]));
  let t = u * seg.reduce((a, b) => a + b, 0);
  let i = 0;
  while (t > seg[i] && i < v.length - 1) t -= seg[i++];
  const a = v[i], b = v[(i + 1) % v.length], f = Math.min(1, t / seg[i]);
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f];
}

// Bounding box of the ideal shape of the given size (the width is `size`).
export const dims = (kind, size) => ({ w: size, h: kind === 'triangle' ? (size * Math.sqrt(3)) / 2 : size });

export function ideal(kind, cx, cy, size, n = 80) {
  const h = size / 2;
  return Array.from({ length: n }, (_, k) => {
    const p = unitAt(kind, k / n);
    return [cx + p[0] * h, cy + p[1] * h];
  });
}

// A hand-drawn-looking closed stroke: wobbly (low-frequency radial noise), jittery, starting
// anywhere on the outline, in either direction, overshooting the start a little.
export function sloppy(kind, cx, cy, size, { rand, start = rand(), dir = 1, n = 110, from = 0, to = 1.04, wobble = 0.025 } = {}) {
  const h = size / 2;
  const phases = [rand() * 6.28, rand() * 6.28];
  const pts = [];
  for (let k = 0; k <= n; k++) {
    const s = from + (to - from) * (k / n);
    const p = unitAt(kind, start + dir * s);
    const r = 1 + wobble * (Math.sin(2 * Math.PI * 2 * s + phases[0]) + 0.5 * Math.sin(2 * Math.PI * 5 * s + phases[1]));
    pts.push([cx + p[0] * h * r + (rand() - 0.5) * 1.2, cy + p[1] * h * r + (rand() - 0.5) * 1.2]);
  }
  return pts;
}

export async function canvasOrigin(page) {
  const r = await page.locator('#canvas').boundingBox();
  return [r.x, r.y, r.width, r.height];
}

// Draws through real input (mouse -> pointer events), one move per point.
export async function drawStroke(page, pts, { holdMs = 0, release = true } = {}) {
  const [ox, oy] = await canvasOrigin(page);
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
