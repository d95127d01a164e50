// GAN-CNMP in the browser: the public ES module of the WebAssembly build.
// Served as web/wasm/gancnmp.js next to gancnmp_wasm.js / gancnmp_wasm.wasm (copied there by
// the wasm build). The page uses only this file; the embind names behind it are internal.
//
//   const engine = await createEngine();            // opts.wasmBinary: the .wasm bytes (optional)
//   const model = engine.loadModel(jsonText);       // or its UTF-8 bytes; throws Error(message) on a bad file
//   const r = model.correct([[x, y, t], ...]);      // or a Float64Array [x, y, t, x, y, t, ...]
//   // r = { points: [[x, y], ...], sigma: [[sx, sy], ...], confidence, shape, angleDeg,
//   //       fraction, closed, fitError, strokes? }
//   //   closed: the shape's kind. true: an outline of M points, the last repeating the first,
//   //   from where the pen started; false (line, arrow): the clean open PATH (a line's two ends
//   //   from where the pen started; an arrow's tail, tip, barb, tip, barb).
//   //   angleDeg: the turn from the shape's reference pose, counter-clockwise as seen on
//   //   screen, in (-180, 180]; a line's or arrow's direction from east.
//   model.complete(stroke); model.correctGroup([stroke, ...]); model.completeGroup([...]);
//   model.latent(stroke) -> Float32Array;  model.info -> the file's architecture/training
//   model.vocabulary() -> [{ name, closed, outline: [[x, y], ...], symmetry, turns, taught }, ...]:
//     the shapes of the loaded model (its first clean outline, y up, about [-1, 1]^2)
//   model.teach(name, drawings, { seed, steps, onProgress }) -> { name, closed, symmetry, drawings }:
//     the model learns a shape of one's own (drawings: [[stroke, ...], ...], one array of strokes
//     each); model.forget(name): only in an engine made by createEngine({ teaching: true }),
//     which loads the teaching module gancnmp_teach_wasm (training is most of a module's size:
//     the page's own module is without it; teach in a Web Worker)
//   model.toJSON() -> the model file's text, taught shapes and all (the teaching module too)
//   model.observations(stroke) / model.decode(obs): diagnostics, the halves of correct()
//   engine.continuesGroup(groupStrokes, stroke) -> bool;  engine.groupIsClosed(strokes) -> bool
//   engine.crossedLines([[end, end], ...]) -> [bool, ...]: which lines cross another in their
//     middles or join two others there (writing in strokes: an x, a plus, a hash, an H; to be
//     left as drawn)
//   engine.lineOnDrawings(lineStroke, [end, end], drawnStrokes) -> bool: whether the line (as
//     drawn, and its path) has an end on the ink of one of the strokes left as drawn just
//     before it (an F's bar on its stem: part of that writing, to be left as drawn)
//   model.dispose()
//
// A point is [x, y], [x, y, t] or {x, y, t?}; a missing (or null) t is NaN ("unknown").
// Options (last argument of the model calls): { yDown: true } - input y axis points down
// (screen coordinates, the default); false for a y-up maths frame.
// Every error is an Error whose message is the core's message (the native CLI prints the
// same text), e.g. "stroke has only one point: it needs at least 2".

import createGanCnmpModule from './gancnmp_wasm.js';

function describe(e) {
  if (e instanceof Error) return e.message;
  return String(e);
}

// {error: message} from the adapters -> Error(message); anything else is returned as is.
function unwrap(r) {
  if (r !== null && typeof r === 'object' && typeof r.error === 'string') throw new Error(r.error);
  return r;
}

function pointValue(p, k, i, what) {
  const v = p[k];
  if (typeof v !== 'number') throw new Error(`${what} point ${i} has a value that is not a number`);
  return v;
}

// A stroke as one Float64Array [x0, y0, t0, x1, ...]: what crosses into WASM in one copy.
function packStroke(stroke, what = 'stroke') {
  if (stroke instanceof Float64Array) {
    if (stroke.length % 3 !== 0) throw new Error(`${what} data must be (x, y, t) triples`);
    return stroke;
  }
  if (ArrayBuffer.isView(stroke) && !(stroke instanceof DataView)) {
    if (stroke.length % 3 !== 0) throw new Error(`${what} data must be (x, y, t) triples`);
    return Float64Array.from(stroke);
  }
  if (!Array.isArray(stroke)) throw new Error(`${what} must be an array of [x, y] or [x, y, t] points`);
  const n = stroke.length;
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; ++i) {
    const p = stroke[i];
    let x, y, t;
    if (Array.isArray(p) || (ArrayBuffer.isView(p) && !(p instanceof DataView))) {
      if (p.length < 2 || p.length > 3) throw new Error(`${what} point ${i} must be [x, y] or [x, y, t]`);
      x = pointValue(p, 0, i, what);
      y = pointValue(p, 1, i, what);
      t = p.length > 2 && p[2] !== null && p[2] !== undefined ? pointValue(p, 2, i, what) : NaN;
    } else if (p !== null && typeof p === 'object') {
      x = pointValue(p, 'x', i, what);
      y = pointValue(p, 'y', i, what);
      t = p.t !== null && p.t !== undefined ? pointValue(p, 't', i, what) : NaN;
    } else {
      throw new Error(`${what} point ${i} must be [x, y] or [x, y, t]`);
    }
    out[3 * i] = x;
    out[3 * i + 1] = y;
    out[3 * i + 2] = t;
  }
  return out;
}

// A group as one Float64Array of all its points and an Int32Array of points per stroke.
function packGroup(strokes, what = 'group') {
  if (!Array.isArray(strokes)) throw new Error(`${what} must be an array of strokes`);
  const packed = strokes.map((s, i) => packStroke(s, `stroke ${i} of the group`));
  const counts = new Int32Array(packed.length);
  let total = 0;
  packed.forEach((p, i) => {
    counts[i] = p.length / 3;
    total += p.length;
  });
  const flat = new Float64Array(total);
  let offset = 0;
  for (const p of packed) {
    flat.set(p, offset);
    offset += p.length;
  }
  return { flat, counts };
}

const pairs = (flat) => {
  const out = new Array(flat.length / 2);
  for (let i = 0; i < out.length; ++i) out[i] = [flat[2 * i], flat[2 * i + 1]];
  return out;
};

// The adapters hand back views on WASM memory, valid until the next call: copy at once.
function shapeResult(r) {
  unwrap(r);
  const points = r.points.slice();
  const sigma = r.sigma.slice();
  return {
    points: pairs(points),
    sigma: pairs(sigma),
    confidence: r.confidence,
    shape: r.shape,
    angleDeg: r.angleDeg,
    fraction: r.fraction,
    closed: r.closed,
    fitError: r.fitError,
    // A group's result for some of its strokes only (the outline of a shape drawn with marks
    // inside it): their indices in the group. Absent: all of them.
    ...(r.strokes ? { strokes: Array.from(r.strokes) } : {}),
  };
}

// A model file as the UTF-8 bytes that cross into WASM in one copy (a string is encoded by the
// browser's own TextEncoder).
function utf8Of(file) {
  if (typeof file === 'string') return new TextEncoder().encode(file);
  if (file instanceof Uint8Array) return file;
  if (file instanceof ArrayBuffer) return new Uint8Array(file);
  throw new Error('model file: must be JSON text (a string) or its UTF-8 bytes (a Uint8Array)');
}

const yDown = (opts) => (opts && opts.yDown === false ? false : true);

// The plain-data sections of a model file (everything but the weights and checkpoint).
function modelInfo(text) {
  let j;
  try {
    j = JSON.parse(text);
  } catch {
    return Object.freeze({});
  }
  const info = {};
  for (const k of ['format', 'version', 'architecture', 'normalisation', 'training']) {
    if (j[k] !== undefined) info[k] = j[k];
  }
  info.checkpoint = j.checkpoint !== undefined;
  return Object.freeze(info);
}

// The vocabulary as plain frozen data (it changes only by teach() and forget()).
function frozenVocabulary(list) {
  return Object.freeze(list.map((s) => Object.freeze({
    name: s.name,
    closed: s.closed,
    outline: Object.freeze(s.outline.map((p) => Object.freeze([p[0], p[1]]))),
    symmetry: s.symmetry,
    turns: s.turns,
    taught: s.taught,
  })));
}

class Model {
  #native;
  #info = null;
  #text; // the file's text (or bytes) until info is first read
  #vocabulary = null;

  constructor(native, text) {
    this.#native = native;
    this.#text = text;
  }

  // Parsed from the file when first read: a second parse of the whole 1 MB file, paid only by
  // those who read it (the page's workers never do).
  get info() {
    if (!this.#info) {
      const t = this.#text;
      this.#info = modelInfo(typeof t === 'string' ? t : new TextDecoder().decode(t));
      this.#text = null;
    }
    return this.#info;
  }

  #handle() {
    if (!this.#native) throw new Error('the model has been disposed');
    return this.#native;
  }

  #teaching() {
    if (typeof this.#handle().teach !== 'function')
      throw new Error('this engine cannot teach: create it with createEngine({ teaching: true }) (the teaching module)');
  }

  correct(stroke, opts) {
    const s = packStroke(stroke);
    return shapeResult(this.#handle().correct(s, yDown(opts)));
  }

  complete(stroke, opts) {
    const s = packStroke(stroke);
    return shapeResult(this.#handle().complete(s, yDown(opts)));
  }

  correctGroup(strokes, opts) {
    const g = packGroup(strokes);
    return shapeResult(this.#handle().correctGroup(g.flat, g.counts, yDown(opts)));
  }

  completeGroup(strokes, opts) {
    const g = packGroup(strokes);
    return shapeResult(this.#handle().completeGroup(g.flat, g.counts, yDown(opts)));
  }

  latent(stroke, opts) {
    const s = packStroke(stroke);
    return unwrap(this.#handle().latent(s, yDown(opts))).latent.slice();
  }

  // The shapes this model knows, in the file's order: [{ name, closed, outline: [[x, y], ...],
  // symmetry, turns }] (outline: the first clean form, y up, reference pose, about [-1, 1]^2;
  // closed ones are loops, open ones paths from tail to head along +x). Frozen; read again after teach() or forget().
  vocabulary() {
    const native = this.#handle();
    if (!this.#vocabulary) this.#vocabulary = frozenVocabulary(unwrap(native.vocabulary()));
    return this.#vocabulary;
  }

  // Diagnostics (benchmarks, cross-checks with other runtimes; web/bench/): the two halves
  // of correct(). observations(stroke) -> Float64Array [t0, u0, v0, ...]: the canonical
  // observations correct() gives the network (the stroke in the frame of its best pose, the
  // shape and turn that fit it best, snapped as correct() snaps it; observationsPose(stroke)
  // says which: { shape, turnDeg }); decode(obs) -> { mu, sigma }, each a
  // Float64Array [x0, y0, ...] in the model frame: the CNMP alone at all M query times
  // (correct() then makes the loop's two ends meet).
  observations(stroke, opts) {
    const s = packStroke(stroke);
    return unwrap(this.#handle().observations(s, yDown(opts))).obs.slice();
  }

  observationsPose(stroke, opts) {
    const s = packStroke(stroke);
    const r = unwrap(this.#handle().observations(s, yDown(opts)));
    return { shape: r.shape, turnDeg: r.turnDeg };
  }

  decode(obs) {
    const o = obs instanceof Float64Array ? obs : Float64Array.from(obs);
    const r = unwrap(this.#handle().decode(o));
    return { mu: r.mu.slice(), sigma: r.sigma.slice() };
  }

  // Teaching (core/teach.hpp): this model learns a shape of one's own from a few drawings of
  // it (1 to 32; 3 to 10 is best), then corrects, completes and rejects it like the others; a
  // name taught before is taught more. drawings: [[stroke, ...], ...], each drawing an array of
  // its strokes. opts: { seed (default 1), steps (fine-tuning, default 3000), yDown,
  // onProgress({ step, steps, rec }) }; onProgress returning false cancels (teach throws, the
  // model is unchanged). Runs to the end before it returns: call it in a Web Worker.
  // Returns { name, closed, symmetry, drawings } (drawings: how many it was taught from).
  teach(name, drawings, opts = {}) {
    this.#teaching();
    if (typeof name !== 'string') throw new Error('a shape needs a name (a string)');
    if (!Array.isArray(drawings)) throw new Error('drawings must be an array of drawings, each an array of strokes');
    const strokes = [];
    const perDrawing = new Int32Array(drawings.length);
    drawings.forEach((d, i) => {
      if (!Array.isArray(d)) throw new Error(`drawing ${i + 1} must be an array of strokes`);
      perDrawing[i] = d.length;
      strokes.push(...d);
    });
    const g = packGroup(strokes, 'drawings');
    const seed = opts.seed === undefined ? 1 : opts.seed;
    const steps = opts.steps === undefined ? 3000 : opts.steps;
    const cb = typeof opts.onProgress === 'function'
      ? (step, total, rec) => opts.onProgress({ step, steps: total, rec }) !== false
      : undefined;
    const r = unwrap(this.#handle().teach(name, g.flat, g.counts, perDrawing, seed, steps, cb, yDown(opts)));
    this.#vocabulary = null;
    return { name: r.name, closed: r.closed, symmetry: r.symmetry, drawings: r.drawings };
  }

  // Takes the taught shape `name` out of this model (a built-in shape cannot be forgotten).
  forget(name) {
    this.#teaching();
    if (typeof name !== 'string') throw new Error('a shape needs a name (a string)');
    unwrap(this.#handle().forget(name));
    this.#vocabulary = null;
  }

  // The model as a model file (JSON text): what loadModel reads back, taught shapes and all.
  toJSON() {
    this.#teaching();
    return unwrap(this.#handle().toJson()).json;
  }

  get disposed() {
    return !this.#native;
  }

  // Frees the WASM memory of the model. Calls after this throw; a second dispose is a no-op.
  dispose() {
    if (this.#native) {
      this.#native.delete();
      this.#native = null;
    }
  }
}

class Engine {
  #mod;

  constructor(mod) {
    this.#mod = mod;
  }

  // { eigenSimd, wasmSimd, exceptions, emscripten, eigenVersion, modelFormatVersion }
  get buildInfo() {
    return this.#mod.buildInfo();
  }

  // file: the model file's JSON text (a string), or its UTF-8 bytes (a Uint8Array or an
  // ArrayBuffer, e.g. a fetch's arrayBuffer(): no text to decode and encode again).
  loadModel(file) {
    const bytes = utf8Of(file);
    const native = new this.#mod.WasmModel();
    let err;
    try {
      err = native.load(bytes);
    } catch (e) {
      native.delete();
      throw new Error(`model file: could not be loaded (${describe(e)})`);
    }
    if (err !== null) {
      native.delete();
      throw new Error(err);
    }
    return new Model(native, typeof file === 'string' ? file : bytes.slice());
  }

  // Diagnostics (web/bench/): where loadModel's time goes, in ms. stringInMs: the text
  // crossing into WASM (UTF-8 copy); jsonParseMs: the JSON tree alone (core/json_tree.hpp); modelFromJsonMs: the
  // core's whole reader (parse + checks + prepare); prepareMs: prepare() alone.
  loadProfile(file) {
    const t0 = performance.now();
    const r = unwrap(this.#mod.loadProfile(utf8Of(file)));
    const totalMs = performance.now() - t0;
    return {
      stringInMs: r.entry - t0,
      jsonParseMs: r.jsonParseMs,
      jsonFreeMs: r.jsonFreeMs,
      modelFromJsonMs: r.modelFromJsonMs,
      prepareMs: r.prepareMs,
      totalMs,
    };
  }

  continuesGroup(groupStrokes, newStroke) {
    const g = packGroup(groupStrokes);
    const s = packStroke(newStroke, 'new stroke');
    return unwrap(this.#mod.continuesGroup(g.flat, g.counts, s)).value;
  }

  groupIsClosed(groupStrokes) {
    const g = packGroup(groupStrokes);
    return unwrap(this.#mod.groupIsClosed(g.flat, g.counts)).value;
  }

  crossedLines(lines) {
    const g = packGroup(lines, 'lines');
    return unwrap(this.#mod.crossedLines(g.flat, g.counts)).value;
  }

  lineOnDrawings(lineStroke, ends, drawnStrokes) {
    const line = packStroke(lineStroke, 'line');
    const path = packStroke(ends, 'line path');
    const g = packGroup(drawnStrokes, 'drawn strokes');
    return unwrap(this.#mod.lineOnDrawings(line, path, g.flat, g.counts)).value;
  }
}

// Loads and instantiates the WASM module. Rejects with Error(message) if it cannot (missing
// or corrupt .wasm, no WebAssembly SIMD in this browser, ...).
//   opts.teaching:   load the teaching module (gancnmp_teach_wasm: model.teach and forget)
//   opts.wasmBinary: the .wasm bytes (ArrayBuffer / Uint8Array); in node, without it, the
//                    module's .wasm beside this file is read with fs
//   opts.locateFile: (name, prefix) => URL of a module file, if not next to this one
//   opts.module:     the .wasm compiled already (a WebAssembly.Module, or a promise of one, e.g.
//                    WebAssembly.compileStreaming started by the page before its scripts
//                    load): only instantiated here
export async function createEngine(opts = {}) {
  if (typeof WebAssembly !== 'object') throw new Error('WebAssembly is not supported here');
  const args = {
    // The module's own messages would go to the console; errors reach the caller instead.
    print: () => {},
    printErr: () => {},
  };
  if (opts.wasmBinary) args.wasmBinary = opts.wasmBinary;
  if (opts.locateFile) args.locateFile = opts.locateFile;
  let fail = () => {};
  const failed = new Promise((_, reject) => { fail = reject; });
  failed.catch(() => {});
  if (opts.module) {
    // Emscripten's hook: instantiate with its imports, hand the instance back, {} = later.
    // A failure rejects createEngine, as a failed fetch would.
    args.instantiateWasm = (imports, receive) => {
      Promise.resolve(opts.module)
        .then((m) => WebAssembly.instantiate(m, imports))
        .then((instance) => receive(instance), (e) => fail(e));
      return {};
    };
  }
  let mod;
  try {
    // node: the module is built for the web (fetch), so read the .wasm beside this file.
    if (!args.wasmBinary && !args.locateFile && !opts.module && typeof process === 'object' && process.versions?.node) {
      const { readFile } = await import('node:fs/promises');
      args.wasmBinary = await readFile(new URL(opts.teaching ? './gancnmp_teach_wasm.wasm' : './gancnmp_wasm.wasm', import.meta.url));
    }
    const create = opts.teaching ? (await import('./gancnmp_teach_wasm.js')).default : createGanCnmpModule;
    mod = await Promise.race([create(args), failed]);
  } catch (e) {
    throw new Error(`the GAN-CNMP WebAssembly module could not be loaded: ${describe(e)}`);
  }
  return new Engine(mod);
}
