// The only module that talks to the WASM engine. Everything the rest of the page needs goes
// through the small Engine class below, so an API change in wasm/ is fixed here only.
// Strokes come in as [[x, y, t?], ...] (CSS pixels); results go out as plain arrays.

export const MODELS = {
  'gan-cnmp': { file: 'models/gan-cnmp.json', label: 'GAN-CNMP' },
  cnmp: { file: 'models/cnmp.json', label: 'CNMP' },
};

// Packs a stroke as one Float64Array [x0, y0, t0, x1, ...]: a single copy across the boundary.
function pack(stroke) {
  const out = new Float64Array(stroke.length * 3);
  stroke.forEach((p, i) => {
    out[3 * i] = p[0];
    out[3 * i + 1] = p[1];
    out[3 * i + 2] = p.length > 2 && Number.isFinite(p[2]) ? p[2] : NaN; // NaN = time unknown
  });
  return out;
}

const toPairs = (list) => Array.from(list || [], (p) => [Number(p[0]), Number(p[1])]);

// Copies the engine's result into plain data and checks it, so that a bad result is reported
// here instead of becoming NaN on the canvas. closed: the shape's kind; an open mark (line,
// arrow) is a clean path (a line's two ends, an arrow's tail, tip, barb, tip, barb), never a
// loop. angleDeg: its turn, counter-clockwise as seen (a line's or arrow's direction from east).
function normalise(r, what) {
  if (!r || typeof r !== 'object') throw new Error(`${what}: the engine returned no result`);
  const points = toPairs(r.points);
  if (points.length < 2 || !points.every((p) => Number.isFinite(p[0]) && Number.isFinite(p[1]))) {
    throw new Error(`${what}: the engine returned invalid points`);
  }
  let sigma = r.sigma ? toPairs(r.sigma) : null;
  if (sigma && (sigma.length !== points.length || !sigma.every((s) => Number.isFinite(s[0]) && Number.isFinite(s[1])))) {
    sigma = null;
  }
  return {
    points,
    sigma,
    confidence: Number.isFinite(r.confidence) ? r.confidence : 0,
    shape: String(r.shape),
    angleDeg: Number.isFinite(r.angleDeg) ? r.angleDeg : 0,
    fraction: Number.isFinite(r.fraction) ? r.fraction : 1,
    closed: r.closed !== false,
    // A group's result that stands for some of its strokes only (a gem's outline, not its
    // facets): their indices in the group; null for all of them.
    strokes: r.strokes && r.strokes.length ? Array.from(r.strokes, Number) : null,
  };
}

// The shapes of a model as plain data: [{ name, closed, outline: [[x, y], ...], symmetry, turns,
// taught }]. outline: the shape's clean form, y up, about [-1, 1]^2 (for the help's pictures);
// taught: a shape of the person's own (the Teach panel), not a built-in one.
function vocabularyOf(model) {
  if (!model || typeof model.vocabulary !== 'function') return [];
  const list = model.vocabulary();
  if (!Array.isArray(list)) return [];
  return list
    .filter((s) => s && typeof s.name === 'string' && Array.isArray(s.outline))
    .map((s) => ({
      name: s.name,
      closed: s.closed !== false,
      outline: toPairs(s.outline).filter((p) => Number.isFinite(p[0]) && Number.isFinite(p[1])),
      symmetry: Number.isFinite(s.symmetry) ? s.symmetry : 1,
      turns: s.turns !== false,
      taught: s.taught === true,
    }));
}

let prefetched = null;  // { name, text: Promise<string> } from Engine.prefetch

// The ghost's completions in a Web Worker (completion_worker.js) that holds the page's model
// file too: complete() is 8-25 ms of WASM, asked for every 60 ms while the pen moves, and off
// the page's thread it no longer makes long tasks. Until the worker has the model (its own
// load, some hundreds of ms after the page's) or if it cannot run, completions are made on the
// page's thread as before: the ghost is the same either way.
class Completer {
  #worker;
  #gen = 0;        // of the model file last sent
  #readyGen = -1;  // of the model file the worker has loaded
  #next = 1;
  #waiting = new Map(); // id -> resolve
  broken = false;

  constructor(module) {
    this.#worker = new Worker(new URL('./completion_worker.js', import.meta.url), { type: 'module' });
    this.#worker.onmessage = (e) => this.#reply(e.data || {});
    this.#worker.onerror = () => this.#fail();
    if (module) this.#worker.postMessage({ type: 'module', module });
  }

  get ready() {
    return !this.broken && this.#readyGen === this.#gen;
  }

  load(text) {
    if (this.broken) return;
    this.#gen++;
    this.#worker.postMessage({ type: 'model', gen: this.#gen, text });
  }

  // -> Promise of the raw result of model.complete(), or null (no result: an odd stroke, a
  // model changed meanwhile, a broken worker).
  complete(stroke) {
    const id = this.#next++;
    return new Promise((resolve) => {
      this.#waiting.set(id, resolve);
      this.#worker.postMessage({ type: 'complete', id, gen: this.#gen, stroke });
    });
  }

  #reply(msg) {
    if (msg.type === 'model') {
      if (msg.error) this.#fail();
      else if (msg.gen === this.#gen) this.#readyGen = msg.gen;
    } else if (msg.type === 'complete') {
      const resolve = this.#waiting.get(msg.id);
      this.#waiting.delete(msg.id);
      if (resolve) resolve(msg.result && msg.gen === this.#gen ? msg.result : null);
    } else if (msg.type === 'failed') {
      this.#fail();
    }
  }

  #fail() {
    this.broken = true;
    this.#worker.terminate();
    for (const resolve of this.#waiting.values()) resolve(null);
    this.#waiting.clear();
  }
}

async function fetchText(fetchFn, file) {
  const res = await fetchFn(file, { cache: 'no-cache' });
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  return res.text();
}

export class Engine {
  constructor(wasm, module = null) {
    this.wasm = wasm;
    this.module = module; // the compiled .wasm, for the completion worker
    this.completer = null;
    this.ghosts = { worker: 0, page: 0 }; // where completeLater's completions were made (tests)
    this.model = null;
    this.modelName = null;
    this.modelText = null; // the loaded model file's text
    this.shapes = [];
  }

  // Loads the module; rejects with an Error saying why (missing build, bad WASM, ...).
  static async create() {
    let mod;
    try {
      mod = await import('../wasm/gancnmp.js');
    } catch (e) {
      throw new Error(`the engine (wasm/gancnmp.js) could not be loaded: ${e.message}`);
    }
    if (typeof mod.createEngine !== 'function') throw new Error('wasm/gancnmp.js has no createEngine()');
    performance.mark?.('gancnmp:glue-imported');
    // index.html starts compiling the .wasm before the page's scripts load (gancnmpCompile):
    // then only the instance is made here.
    const compiling = globalThis.gancnmpCompile;
    const wasm = await mod.createEngine(compiling ? { module: compiling } : {});
    return new Engine(wasm, compiling ? await compiling : null);
  }

  // Starts downloading a model before the engine exists, so that the two load side by side
  // (the text is decoded as it arrives, while the module compiles); the next loadModel(name)
  // uses it.
  static prefetch(name) {
    const spec = MODELS[name];
    if (!spec) return;
    const text = fetchText(fetch, spec.file);
    text.catch(() => {}); // told by the loadModel that uses it
    prefetched = { name, text };
  }

  // Fetches and loads a model; the previous model stays active if this fails.
  async loadModel(name, fetchFn = fetch) {
    const spec = MODELS[name];
    if (!spec) throw new Error(`unknown model "${name}"`);
    let text;
    try {
      const early = prefetched && prefetched.name === name && fetchFn === fetch ? prefetched.text : null;
      prefetched = null;
      text = await (early || fetchText(fetchFn, spec.file));
      performance.mark?.('gancnmp:model-text');
    } catch (e) {
      throw new Error(`model ${spec.label} (${spec.file}) could not be fetched: ${e.message}`);
    }
    this.loadModelText(name, text, { what: `model ${spec.label} (${spec.file})` });
    return this.info();
  }

  // Loads a model file's text (a taught model from the browser's storage, an imported file) as
  // the model `name`; the previous model stays active if this fails. `check(shapes)` may refuse
  // a valid file by returning a message (then nothing changes either). bytes: the same file as
  // UTF-8, when a worker made it so: encoding 1 MB of text here is 25-45 ms of this thread.
  // The model's info() is not read here: it is a JSON.parse of the whole file (10-35 ms), which
  // a caller keeping its tasks short does in a task of its own.
  loadModelText(name, text, { what = 'the model file', check, bytes } = {}) {
    if (!(name in MODELS)) throw new Error(`unknown model "${name}"`);
    let model;
    try {
      performance.mark?.('gancnmp:wasm-load-start');
      model = this.wasm.loadModel(bytes || text);
      performance.mark?.('gancnmp:wasm-load-end');
    } catch (e) {
      throw new Error(`${what} is not valid: ${e.message}`);
    }
    let shapes;
    try {
      shapes = vocabularyOf(model);
    } catch {
      shapes = []; // an engine without vocabulary() still corrects; the help just lists nothing
    }
    const refusal = check ? check(shapes) : null;
    if (refusal) {
      model.dispose();
      throw new Error(refusal);
    }
    if (this.model) {
      try { this.model.dispose(); } catch { /* an old model failing to free is not the user's problem */ }
    }
    this.model = model;
    this.modelName = name;
    this.modelText = text; // the Teach panel's worker starts from it
    this.shapes = shapes;
    this.#startCompleter(text);
  }

  // The loaded model's shapes (see vocabularyOf); [] before a model is loaded.
  vocabulary() {
    return this.shapes || [];
  }

  info() {
    try {
      if (!this.model) return null;
      const info = { ...this.model.info };
      // The file keeps the training mode under training.mode; the page shows it as info.mode.
      if (info.mode === undefined && info.training && typeof info.training.mode === 'string') info.mode = info.training.mode;
      return info;
    } catch {
      return null;
    }
  }

  get ready() {
    return !!this.model;
  }

  // One stroke or several strokes of one shape -> the clean shape.
  correct(strokes) {
    const r = strokes.length === 1 ? this.model.correct(pack(strokes[0])) : this.model.correctGroup(strokes.map(pack));
    return normalise(r, strokes.length === 1 ? 'correct' : 'correctGroup');
  }

  complete(stroke) {
    return normalise(this.model.complete(pack(stroke)), 'complete');
  }

  // The same as complete(), off the page's thread once the completion worker has the model:
  // -> Promise of the result, or of null if there is none (an odd stroke, the model changed
  // meanwhile). On the page's thread (a promise all the same) until then, or without workers.
  completeLater(stroke) {
    const c = this.completer;
    if (!c || !c.ready) {
      this.ghosts.page++;
      try {
        return Promise.resolve(this.complete(stroke));
      } catch (e) {
        return Promise.resolve(null);
      }
    }
    this.ghosts.worker++;
    return c.complete(pack(stroke)).then((r) => {
      try {
        return r ? normalise(r, 'complete') : null;
      } catch {
        return null;
      }
    });
  }

  #startCompleter(text) {
    if (typeof Worker !== 'function') return;
    try {
      if (!this.completer || this.completer.broken) this.completer = new Completer(this.module);
      this.completer.load(text);
    } catch {
      this.completer = null; // no module workers here: completions stay on the page's thread
    }
  }

  continuesGroup(groupStrokes, stroke) {
    return !!this.wasm.continuesGroup(groupStrokes.map(pack), pack(stroke));
  }

  groupIsClosed(groupStrokes) {
    return !!this.wasm.groupIsClosed(groupStrokes.map(pack));
  }

  // Which lines (each [end, end]) cross another in their middles or join two others there:
  // writing in strokes (an x, an H).
  crossedLines(lines) {
    return Array.from(this.wasm.crossedLines(lines.map(pack)), Boolean);
  }

  // Whether a line (its stroke, its path [end, end]) has an end on the ink of one of the
  // strokes left as drawn just before it: part of that writing (an F's bar on its stem).
  lineOnDrawings(lineStroke, ends, drawnStrokes) {
    return !!this.wasm.lineOnDrawings(pack(lineStroke), pack(ends), drawnStrokes.map(pack));
  }
}
