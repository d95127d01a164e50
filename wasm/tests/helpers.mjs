// Shared by the WASM node tests and the benchmark: paths, module loading, test strokes,
// and the native CLI.
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath, pathToFileURL } from 'node:url';
// The deterministic PRNG and the check mark come from the JS tests' one stroke module.
import { rng, checkMark, sharpestStepTurnDeg } from '../../web/tests/strokes.mjs';

export { rng, checkMark, sharpestStepTurnDeg };

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
// The wasm build directory (gancnmp.js + gancnmp_wasm.js + gancnmp_wasm.wasm).
export const WASM_DIR = path.resolve(process.env.GANCNMP_WASM_DIR || path.join(ROOT, 'build/wasm'));
// The shipped model; GANCNMP_TEST_MODEL overrides it (e.g. a quick model while developing).
export const MODEL_FILE = path.resolve(process.env.GANCNMP_TEST_MODEL || path.join(ROOT, 'web/models/gan-cnmp.json'));
export const NATIVE_CLI = path.resolve(process.env.GANCNMP_NATIVE_CLI || path.join(ROOT, 'build/native/tools/gancnmp'));

// The paper's four shapes (what every model knows, version 1 files included) and the built-in
// vocabulary of the shipped models (core/vocabulary.cpp), in its order.
export const SHAPES = ['circle', 'square', 'triangle', 'diamond'];
export const BUILTIN = ['circle', 'square', 'triangle', 'diamond', 'hexagon', 'star', 'heart', 'line', 'arrow'];
export const OPEN_SHAPES = ['line', 'arrow'];

export function wasmBuilt() {
  return ['gancnmp.js', 'gancnmp_wasm.js', 'gancnmp_wasm.wasm', 'gancnmp_teach_wasm.js', 'gancnmp_teach_wasm.wasm'].every((f) =>
    fs.existsSync(path.join(WASM_DIR, f)));
}

// The page's engine, or with { teaching: true } the teaching one (gancnmp_teach_wasm).
export async function loadEngine({ teaching = false } = {}) {
  const { createEngine } = await import(pathToFileURL(path.join(WASM_DIR, 'gancnmp.js')).href);
  const wasmBinary = fs.readFileSync(path.join(WASM_DIR, teaching ? 'gancnmp_teach_wasm.wasm' : 'gancnmp_wasm.wasm'));
  return { createEngine, engine: await createEngine({ wasmBinary, teaching }) };
}

export const readModel = () => fs.readFileSync(MODEL_FILE, 'utf8');

// The outline of a unit shape (y up, apex/top first, clockwise) as corner points, or null
// for the circle. The new ones follow the core's clean forms (core/vocabulary.cpp): a hexagon
// with a corner east, the star's ten-corner outline, the pentagram people draw, the heart
// curve from its notch; open paths (line, arrow: tail, tip, barb, tip, barb) along +x.
const polar = (deg, r = 1) => [r * Math.cos((deg * Math.PI) / 180), r * Math.sin((deg * Math.PI) / 180)];
const CORNERS = {
  square: [[-1, 1], [1, 1], [1, -1], [-1, -1]],
  triangle: [[0, 1], [Math.sqrt(3) / 2, -0.5], [-Math.sqrt(3) / 2, -0.5]],
  diamond: [[0, 1], [0.7, 0], [0, -1], [-0.7, 0]],  // diagonals unequal: a right-angled rhombus is a square turned 45 degrees
  hexagon: Array.from({ length: 6 }, (_, k) => polar(-60 * k)),
  star: Array.from({ length: 10 }, (_, k) => polar(90 - 36 * k, k % 2 ? 0.381966 : 1)),
  pentagram: Array.from({ length: 5 }, (_, k) => polar(90 - 144 * k)),
  heart: Array.from({ length: 96 }, (_, k) => {
    const t = (2 * Math.PI * k) / 96, s = Math.sin(t);
    return [s * s * s, (13 * Math.cos(t) - 5 * Math.cos(2 * t) - 2 * Math.cos(3 * t) - Math.cos(4 * t) + 6) / 11.5];
  }),
};
const OPEN = {
  line: [[-1, 0], [1, 0]],
  arrow: [[-1, 0], [1, 0], [0.55, 0.25], [1, 0], [0.55, -0.25]],
};

// Point at arc fraction s of the unit outline of `shape`: closed ones wrap (period 1), open
// ones run from their first point (s = 0) to their last (s = 1).
function outlinePoint(shape, s) {
  if (shape === 'circle') {
    const a = Math.PI / 2 - 2 * Math.PI * s;
    return [Math.cos(a), Math.sin(a)];
  }
  const open = shape in OPEN;
  const c = open ? OPEN[shape] : CORNERS[shape];
  const n = open ? c.length - 1 : c.length;
  const seg = Array.from({ length: n }, (_, i) => Math.hypot(c[(i + 1) % c.length][0] - c[i][0], c[(i + 1) % c.length][1] - c[i][1]));
  const total = seg.reduce((a, b) => a + b, 0);
  let d = (open ? Math.min(1, Math.max(0, s)) : ((s % 1) + 1) % 1) * total;
  for (let i = 0; i < n; ++i) {
    if (d <= seg[i] || i === n - 1) {
      const a = Math.min(d / seg[i], 1);
      const p = c[i];
      const q = c[(i + 1) % c.length];
      return [p[0] + a * (q[0] - p[0]), p[1] + a * (q[1] - p[1])];
    }
    d -= seg[i];
  }
  return c[0];
}

// A hand-drawn-like stroke of `shape` in screen coordinates (y down, pixels, t in ms):
// random place, size, start point and direction, a little wobble. `fraction` < 1 draws only
// the first part of the outline (for auto-complete). Open shapes are drawn from their first
// point to their last. `angle`: turned by that many degrees counter-clockwise as seen (then
// `aspect` is 1: a turned stretched shape is another shape). Returns [[x, y, t], ...].
export function makeStroke(shape, seed, { n = 100, fraction = 1, noise = 0.015, angle = null } = {}) {
  const r = rng(seed);
  const cx = 200 + 300 * r();
  const cy = 200 + 200 * r();
  const size = 40 + 100 * r();
  const aspect = angle === null ? 0.85 + 0.3 * r() : (r(), 1);
  const open = shape in OPEN;
  const start = open ? (r(), 0) : r();
  const dir = open ? (r(), 1) : r() < 0.5 ? 1 : -1;
  const a = ((angle || 0) * Math.PI) / 180, ca = Math.cos(a), sa = Math.sin(a);
  const out = [];
  let t = 1000 * r();
  for (let i = 0; i < n; ++i) {
    const s = start + dir * fraction * (i / (n - 1));
    const [u0, v0] = outlinePoint(shape, s);
    const u = u0 * ca - v0 * sa, v = u0 * sa + v0 * ca; // y up: counter-clockwise
    const wx = noise * (r() - 0.5) * 2;
    const wy = noise * (r() - 0.5) * 2;
    out.push([cx + size * aspect * (u + wx), cy - size * (v + wy), t]);
    t += 4 + 8 * r();
  }
  return out;
}

// The smallest difference of two angles (degrees) when the shape is itself turned by
// 360 / symmetry degrees.
export function angleDiff(a, b, symmetry = 1) {
  const period = 360 / symmetry;
  const d = (((a - b) % period) + period) % period;
  return Math.min(d, period - d);
}

// The largest side of a stroke's bounding box.
export function extent(points) {
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const p of points) {
    x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]);
    y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]);
  }
  return Math.max(x1 - x0, y1 - y0);
}

export function nativeAvailable() {
  return fs.existsSync(NATIVE_CLI);
}

// Runs `gancnmp <command> --model FILE` on JSON Lines; returns one parsed object per line.
export function runNative(command, requests, extraArgs = []) {
  const input = requests.map((r) => JSON.stringify(r)).join('\n') + '\n';
  const p = spawnSync(NATIVE_CLI, [command, '--model', MODEL_FILE, ...extraArgs], {
    input,
    encoding: 'utf8',
    maxBuffer: 256 << 20,
  });
  if (p.error) throw p.error;
  const lines = p.stdout.split('\n').filter((l) => l.trim() !== '');
  if (lines.length !== requests.length) {
    throw new Error(`native ${command}: ${lines.length} answers for ${requests.length} requests; stderr: ${p.stderr}`);
  }
  return { answers: lines.map((l) => JSON.parse(l)), status: p.status, stderr: p.stderr };
}

// Runs the native CLI with a model file that may be broken; returns {status, stderr}.
export function runNativeWithModel(command, modelFile) {
  const p = spawnSync(NATIVE_CLI, [command, '--model', modelFile], { input: '', encoding: 'utf8' });
  if (p.error) throw p.error;
  return { status: p.status, stderr: p.stderr };
}
