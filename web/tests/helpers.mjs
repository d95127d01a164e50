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

// The test strokes' shapes, on screen (y down), unit half-size. The first four as before; the
// others follow the engine's built-in clean forms (core/vocabulary.cpp, y flipped): a regular
// hexagon with a corner east, the pentagram's ten-corner outline (and the pentagram itself,
// as people draw it), the classic heart curve from its notch, a line and an arrow (tail, tip,
// barb, tip, barb) along +x, and a handwritten word (cursive loops along a line).
const VERTS = {
  square: [[-1, -1], [1, -1], [1, 1], [-1, 1]],
  diamond: [[0, -1], [1, 0], [0, 1], [-1, 0]],
  // Equilateral, apex up, like the engine's prototype: bbox 2 wide, sqrt(3) high.
  triangle: [[0, -Math.sqrt(3) / 2], [1, Math.sqrt(3) / 2], [-1, Math.sqrt(3) / 2]],
};
const polar = (deg, r = 1) => [r * Math.cos((deg * Math.PI) / 180), -r * Math.sin((deg * Math.PI) / 180)];
VERTS.hexagon = Array.from({ length: 6 }, (_, k) => polar(60 * k));
VERTS.star = Array.from({ length: 10 }, (_, k) => polar(90 + 36 * k, k % 2 ? 0.381966 : 1));
VERTS.pentagram = Array.from({ length: 5 }, (_, k) => polar(90 + 144 * k));
VERTS.heart = Array.from({ length: 96 }, (_, k) => {
  const t = (2 * Math.PI * k) / 96, sn = Math.sin(t);
  const y = 13 * Math.cos(t) - 5 * Math.cos(2 * t) - 2 * Math.cos(3 * t) - Math.cos(4 * t);
  return [sn * sn * sn, -(y + 6) / 11.5];
});
// Open paths: drawn from their first point to their last, never wrapped round.
const OPEN = {
  line: [[-1, 0], [1, 0]],
  arrow: [[-1, 0], [1, 0], [0.55, -0.25], [1, 0], [0.55, 0.25]],
  // Cursive-like handwriting ("elle"...): six loops of varied heights along a baseline, each
  // crossing itself near its top (a prolate trochoid).
  word: Array.from({ length: 241 }, (_, k) => {
    const u = k / 240, t = 2 * Math.PI * 6 * u;
    const height = 0.28 + 0.1 * Math.sin(5.3 * u * Math.PI) + (Math.floor(6 * u) % 3 === 1 ? 0.2 : 0);
    return [-1 + 2 * u + 0.1 * Math.sin(t), -height * (1 - Math.cos(t)) / 2];
  }),
};
const isOpen = (kind) => kind in OPEN;

// The segments' cumulative arc length of a polyline (closed: back to its first point).
function arcTable(v, closed) {
  const n = closed ? v.length : v.length - 1;
  const seg = Array.from({ length: n }, (_, i) => Math.hypot(v[(i + 1) % v.length][0] - v[i][0], v[(i + 1) % v.length][1] - v[i][1]));
  return { seg, total: seg.reduce((a, b) => a + b, 0) };
}
const tables = new Map();

// Point at perimeter parameter u of the ideal shape, unit half-size: any real, period 1, for
// closed shapes; clamped to [0, 1] (first to last point) for open ones.
function unitAt(kind, u) {
  const open = isOpen(kind);
  u = open ? Math.min(1, Math.max(0, u)) : ((u % 1) + 1) % 1;
  if (kind === 'circle') return [Math.cos(2 * Math.PI * u), Math.sin(2 * Math.PI * u)];
  const v = open ? OPEN[kind] : VERTS[kind];
  if (!v) throw new Error(`no test outline for "${kind}"`);
  if (!tables.has(kind)) tables.set(kind, arcTable(v, !open));
  const { seg, total } = tables.get(kind);
  let t = u * total;
  let i = 0;
  while (t > seg[i] && i < seg.length - 1) t -= seg[i++];
  const a = v[i], b = v[(i + 1) % v.length], f = Math.min(1, t / seg[i]);
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f];
}

// Where the pieces of an open path start and end, as perimeter parameters: [[0, u1], [u1, u2],
// ...], one per segment (an arrow: shaft, tip to barb, barb to tip, tip to barb). A piece drawn
// the other way round is sloppy(..., { from: u2, to: u1 }).
export function pieces(kind) {
  const v = OPEN[kind];
  if (!v) throw new Error(`"${kind}" is not an open path`);
  const { seg, total } = arcTable(v, false);
  let acc = 0;
  return seg.map((l) => [acc / total, (acc += l) / total]);
}

// Bounding box of the ideal shape of the given size (the width is `size`).
export const dims = (kind, size) => ({ w: size, h: kind === 'triangle' ? (size * Math.sqrt(3)) / 2 : size });

// A point of the unit shape turned by `angle` degrees counter-clockwise as seen on screen.
function turned([x, y], angle) {
  if (!angle) return [x, y];
  const a = (angle * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return [x * c + y * s, -x * s + y * c];
}

export function ideal(kind, cx, cy, size, n = 80, { angle = 0 } = {}) {
  const h = size / 2;
  return Array.from({ length: n }, (_, k) => {
    const p = turned(unitAt(kind, isOpen(kind) ? k / (n - 1) : k / n), angle);
    return [cx + p[0] * h, cy + p[1] * h];
  });
}

// A hand-drawn-looking stroke, the one generator of the tests' strokes. Closed shapes: wobbly
// (low-frequency radial noise), jittery, starting anywhere on the outline, in either direction,
// overshooting the start a little. Open ones (line, arrow, word): from their first point to
// their last (or the part from..to, either way), wavering a little across the path. `angle`
// turns the shape counter-clockwise as seen (degrees).
export function sloppy(kind, cx, cy, size, { rand, start, dir = 1, n = 110, from = 0, to, wobble = 0.025, angle = 0 } = {}) {
  const open = isOpen(kind);
  if (start === undefined) start = open ? 0 : rand();
  if (to === undefined) to = open ? 1 : 1.04;
  const h = size / 2;
  const phases = [rand() * 6.28, rand() * 6.28];
  const pts = [];
  for (let k = 0; k <= n; k++) {
    const s = from + (to - from) * (k / n);
    let p = unitAt(kind, start + dir * s);
    const w = wobble * (Math.sin(2 * Math.PI * 2 * s + phases[0]) + 0.5 * Math.sin(2 * Math.PI * 5 * s + phases[1]));
    p = open ? [p[0], p[1] + 0.5 * w] : [p[0] * (1 + w), p[1] * (1 + w)];
    p = turned(p, angle);
    pts.push([cx + p[0] * h + (rand() - 0.5) * 1.2, cy + p[1] * h + (rand() - 0.5) * 1.2]);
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
