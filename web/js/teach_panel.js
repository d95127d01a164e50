// The "Teach a shape" panel: the person draws a shape of their own a few times (on the panel's
// pad, or picks strokes already on the page with the select tool), names it and presses Learn.
// The model learns it in a Web Worker (teach_worker.js, the teaching WASM module) while the
// page goes on drawing; the worker hands back the new model file, which the page's engine
// loads, so that the shape snaps and completes like the built-in ones from then on. The taught
// model file is kept in IndexedDB (taught_store.js) and comes back on a reload; taught shapes
// are listed with their pictures, can be forgotten, exported and imported as a model file.
//
// The host (app.js) gives: engine() (the page's Engine), selection() (the selected items),
// drawing() (a stroke is being drawn on the page),
// modelLoaded(info) (after the page's model changed: the help, the status bar), flash(text)
// (a passing note in the status bar), warn(text) (a message on the page that stays).
import { shapePicture } from './render.js';
import { loadTaught, saveTaught, removeTaught } from './taught_store.js';
import { download, stamp } from './storage.js';

export const MIN_DRAWINGS = 3;    // fewer say too little about how the shape varies
export const MAX_DRAWINGS = 10;   // per teaching (the core keeps at most 32 over all of them)
const DRAWING_PAUSE_MS = 800;     // a pause this long after a stroke on the pad ends the drawing
const MAX_IMPORT_BYTES = 50 * 1024 * 1024;
const PAD_MIN_STEP = 0.75;        // CSS px, as the page's pen: closer samples add only noise

const $ = (id) => document.getElementById(id);
const NS = 'http://www.w3.org/2000/svg';

// A point that is not a point of a drawing of a shape: fewer than two distinct points.
const isSinglePoint = (stroke) => !stroke.some((p) => p[0] !== stroke[0][0] || p[1] !== stroke[0][1]);

// A small picture of a drawing as drawn (its strokes fitted into size x size, y down).
function drawingPicture(strokes, size = 40) {
  const svg = document.createElementNS(NS, 'svg');
  svg.setAttribute('viewBox', `0 0 ${size} ${size}`);
  svg.setAttribute('width', String(size));
  svg.setAttribute('height', String(size));
  svg.setAttribute('aria-hidden', 'true');
  const all = strokes.flat();
  const xs = all.map((p) => p[0]), ys = all.map((p) => p[1]);
  const minX = Math.min(...xs), minY = Math.min(...ys);
  const span = Math.max(Math.max(...xs) - minX, Math.max(...ys) - minY, 1e-9);
  const k = (size - 8) / span;
  const ox = (size - k * (Math.max(...xs) - minX)) / 2, oy = (size - k * (Math.max(...ys) - minY)) / 2;
  for (const s of strokes) {
    const el = document.createElementNS(NS, s.length > 1 && !isSinglePoint(s) ? 'polyline' : 'circle');
    if (el.tagName === 'circle') {
      el.setAttribute('cx', (ox + k * (s[0][0] - minX)).toFixed(1));
      el.setAttribute('cy', (oy + k * (s[0][1] - minY)).toFixed(1));
      el.setAttribute('r', '2');
      el.setAttribute('fill', 'currentColor');
    } else {
      el.setAttribute('points', s.map((p) => `${(ox + k * (p[0] - minX)).toFixed(1)},${(oy + k * (p[1] - minY)).toFixed(1)}`).join(' '));
      el.setAttribute('fill', 'none');
      el.setAttribute('stroke', 'currentColor');
      el.setAttribute('stroke-width', '1.5');
      el.setAttribute('stroke-linecap', 'round');
      el.setAttribute('stroke-linejoin', 'round');
    }
    svg.append(el);
  }
  return svg;
}

// What a selected page item gives as a drawing: a corrected shape the strokes it was drawn
// with, a raw stroke itself.
function drawingOf(item) {
  if (item.kind === 'shape' && Array.isArray(item.source) && item.source.length) return item.source.map((s) => s.map((p) => [p[0], p[1], p[2]]));
  if (Array.isArray(item.points) && item.points.length) return [item.points.map((p) => [p[0], p[1], p[2]])];
  return null;
}

export class TeachPanel {
  constructor(host) {
    this.host = host;
    this.drawings = [];     // [[stroke, ...], ...]: the drawings to learn from
    this.current = null;    // the strokes of the drawing in progress on the pad
    this.stroke = null;     // the stroke being drawn on the pad
    this.pauseTimer = null;
    this.worker = null;
    this.job = null;        // the worker's job: { id, kind, name, resolve, reject, losses, steps }
    this.busy = false;      // a teaching, forgetting or import is under way (see #exclusive)
    this.nextId = 1;
    this.storageError = null;
    // For tests and the console: the last teaching's time in the worker and on the whole.
    this.lastTeach = null;  // { name, teachMs, totalMs, steps, startedAt, doneAt, loadMs }
    this.lastLoadMs = null;
    this.el = {
      panel: $('teach-panel'), pad: $('teach-pad'), drawings: $('teach-drawings'), count: $('teach-count'),
      name: $('teach-name'), learn: $('teach-learn'), message: $('teach-message'), progress: $('teach-progress'),
      bar: $('teach-bar'), progressText: $('teach-progress-text'), loss: $('teach-loss'), list: $('teach-list'),
      none: $('teach-none'), exportBtn: $('teach-export'), importBtn: $('teach-import'), importFile: $('teach-import-file'),
    };
    this.#attachPad();
    this.el.panel.addEventListener('click', (e) => {
      const b = e.target.closest('button[data-teach]');
      if (!b || b.disabled) return;
      const act = b.dataset.teach;
      if (act === 'close') this.close();
      else if (act === 'learn') this.learn();
      else if (act === 'cancel') this.cancel();
      else if (act === 'selection') this.useSelection();
      else if (act === 'clear') this.clearDrawings();
      else if (act === 'remove') this.removeDrawing(Number(b.dataset.index));
      else if (act === 'forget') this.forget(b.dataset.name);
      else if (act === 'export') this.exportModel();
      else if (act === 'import') this.el.importFile.click();
    });
    this.el.name.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.learn();
      e.stopPropagation(); // the page's shortcuts are not for the name being typed
    });
    this.el.name.addEventListener('input', () => this.#syncButtons());
    this.el.importFile.addEventListener('change', (e) => {
      const file = e.target.files && e.target.files[0];
      e.target.value = '';
      if (file) this.importModel(file);
    });
    this.#renderDrawings();
  }

  get isOpen() {
    return !this.el.panel.hidden;
  }

  toggle() {
    if (this.isOpen) this.close();
    else this.open();
  }

  open() {
    this.el.panel.hidden = false;
    document.getElementById('teach-btn')?.setAttribute('aria-expanded', 'true');
    this.#resizePad();
    this.refresh();
    // No focus taken: the page's canvas keeps the keyboard shortcuts (a pen-down on it does
    // not move the focus away from an input).
  }

  close() {
    document.getElementById('teach-btn')?.setAttribute('aria-expanded', 'false');
    this.el.panel.hidden = true; // a teaching in progress goes on; its progress is shown on reopening
  }

  // ------------------------------------------------------------ the pad

  #attachPad() {
    const pad = this.el.pad;
    const at = (e) => {
      const r = pad.getBoundingClientRect();
      return [e.clientX - r.left, e.clientY - r.top, Math.round(e.timeStamp)];
    };
    pad.addEventListener('pointerdown', (e) => {
      if (this.stroke || (e.pointerType === 'mouse' && e.button !== 0)) return;
      e.preventDefault();
      clearTimeout(this.pauseTimer);
      try { pad.setPointerCapture(e.pointerId); } catch { /* synthetic events may lack capture */ }
      this.stroke = { id: e.pointerId, points: [at(e)] };
      if (!this.current) this.current = [];
      this.#renderPad();
    });
    pad.addEventListener('pointermove', (e) => {
      if (!this.stroke || e.pointerId !== this.stroke.id) return;
      const p = at(e), last = this.stroke.points[this.stroke.points.length - 1];
      if (Math.hypot(p[0] - last[0], p[1] - last[1]) < PAD_MIN_STEP) return;
      this.stroke.points.push(p);
      this.#renderPad();
    });
    const end = (e) => {
      if (!this.stroke || e.pointerId !== this.stroke.id) return;
      this.current.push(this.stroke.points);
      this.stroke = null;
      this.#renderPad();
      // Another stroke soon after belongs to the same drawing (an x, a shape of two strokes).
      this.pauseTimer = setTimeout(() => this.#commitDrawing(), DRAWING_PAUSE_MS);
    };
    pad.addEventListener('pointerup', end);
    pad.addEventListener('pointercancel', end);
  }

  #resizePad() {
    const pad = this.el.pad, dpr = window.devicePixelRatio || 1;
    const r = pad.getBoundingClientRect();
    pad.width = Math.max(1, Math.round(r.width * dpr));
    pad.height = Math.max(1, Math.round(r.height * dpr));
    this.#renderPad();
  }

  #renderPad() {
    const pad = this.el.pad, ctx = pad.getContext('2d');
    const dpr = pad.width / Math.max(1, pad.getBoundingClientRect().width || 1);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, pad.width, pad.height);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.strokeStyle = getComputedStyle(pad).color;
    ctx.fillStyle = ctx.strokeStyle;
    ctx.lineWidth = 2.5;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    for (const s of [...(this.current || []), ...(this.stroke ? [this.stroke.points] : [])]) {
      ctx.beginPath();
      ctx.moveTo(s[0][0], s[0][1]);
      if (s.length === 1) ctx.arc(s[0][0], s[0][1], 1.5, 0, 2 * Math.PI);
      for (const p of s.slice(1)) ctx.lineTo(p[0], p[1]);
      if (s.length === 1) ctx.fill();
      else ctx.stroke();
    }
  }

  #commitDrawing() {
    clearTimeout(this.pauseTimer);
    if (this.current && this.current.length) this.drawings.push(this.current);
    this.current = null;
    this.#renderPad();
    this.#renderDrawings();
  }

  removeDrawing(i) {
    if (i >= 0 && i < this.drawings.length) this.drawings.splice(i, 1);
    this.#renderDrawings();
  }

  clearDrawings() {
    clearTimeout(this.pauseTimer);
    this.drawings = [];
    this.current = null;
    this.#renderPad();
    this.#renderDrawings();
  }

  useSelection() {
    const items = this.host.selection();
    if (!items.length) {
      this.#say('Select the drawings on the page first (the select tool, V; Shift-click for more), then press Use selection.', 'error');
      return;
    }
    const got = items.map(drawingOf).filter(Boolean);
    this.drawings.push(...got);
    this.#renderDrawings();
    this.#say(`Added ${got.length} drawing${got.length === 1 ? '' : 's'} from the page (each selected item is one drawing).`, 'info');
  }

  #renderDrawings() {
    const n = this.drawings.length;
    this.el.drawings.replaceChildren(...this.drawings.map((d, i) => {
      const li = document.createElement('li');
      li.dataset.index = String(i);
      if (d.some(isSinglePoint)) li.dataset.bad = 'point';
      const rm = document.createElement('button');
      Object.assign(rm.dataset, { teach: 'remove', index: String(i) });
      rm.title = `Remove drawing ${i + 1}`;
      rm.setAttribute('aria-label', `Remove drawing ${i + 1}`);
      rm.textContent = '×';
      li.append(drawingPicture(d), rm);
      return li;
    }));
    this.el.count.textContent = n ? `${n} drawing${n === 1 ? '' : 's'}${n < MIN_DRAWINGS ? ` (at least ${MIN_DRAWINGS})` : ''}` : `Draw it ${MIN_DRAWINGS} to ${MAX_DRAWINGS} times`;
    this.#syncButtons();
  }

  // ------------------------------------------------------------ teaching

  // Why these drawings and this name cannot be taught, or null. The core checks again (and more:
  // drawings too unlike each other, NaN, ...); these are the refusals a person meets most.
  refusal(name) {
    const engine = this.host.engine();
    if (!engine || !engine.ready) return 'The engine or its model is not loaded, so nothing can be taught.';
    if (!name) return 'Give the shape a name first.';
    if (name.length > 64) return 'A name is at most 64 characters.';
    if (/[\u0000-\u001f\u007f]/.test(name)) return 'A name must not hold control characters.';
    const known = engine.vocabulary().find((s) => s.name === name);
    if (known && !known.taught) return `'${name}' is a built-in shape: give yours a name of its own.`;
    const n = this.drawings.length;
    if (n < MIN_DRAWINGS) return `Draw the shape at least ${MIN_DRAWINGS} times (${n ? `${n} so far` : 'none yet'}): a few drawings tell how it varies.`;
    if (n > MAX_DRAWINGS) return `At most ${MAX_DRAWINGS} drawings at a time (${n} now): remove some.`;
    const bad = this.drawings.findIndex((d) => d.some(isSinglePoint));
    if (bad >= 0) return `Drawing ${bad + 1} is a single point, not a drawing of the shape: remove it (×).`;
    return null;
  }

  // One change of the model at a time: a teaching, a forgetting or an import runs to its end
  // (the new model loaded on the page and stored) before the next may begin.
  async #exclusive(fn) {
    if (this.busy) return;
    this.busy = true;
    this.#syncButtons();
    try {
      await fn();
    } finally {
      this.busy = false;
      this.#syncButtons();
    }
  }

  learn() {
    return this.#exclusive(() => this.#learn());
  }

  forget(name) {
    return this.#exclusive(() => this.#forget(name));
  }

  importModel(file) {
    return this.#exclusive(() => this.#importModel(file));
  }

  async #learn() {
    if (this.current && this.current.length && !this.stroke) this.#commitDrawing();
    const name = this.el.name.value.trim();
    const why = this.refusal(name);
    if (why) {
      this.#say(why, 'error');
      return;
    }
    const engine = this.host.engine();
    const model = engine.modelName;
    const drawings = this.drawings.map((d) => d.map((s) => s.map((p) => [p[0], p[1], Number.isFinite(p[2]) ? p[2] : null])));
    const more = engine.vocabulary().some((s) => s.name === name && s.taught);
    this.#showProgress(true);
    this.#say(`${more ? 'Teaching more of' : 'Learning'} '${name}' from ${drawings.length} drawings… (keep drawing on the page meanwhile)`, 'info');
    const t0 = performance.now();
    const running = this.#run({ type: 'teach', modelText: engine.modelText, name, drawings });
    const job = this.job;
    let answer;
    try {
      answer = await running;
    } catch (e) {
      this.#showProgress(false);
      if (!e.cancelled) this.#say(`Could not learn '${name}': ${e.message}. Nothing was changed.`, 'error');
      return;
    }
    const totalMs = performance.now() - t0;
    this.#showProgress(false);
    const saved = await this.#adopt(model, answer.json, `the model with '${name}'`, answer.bytes);
    // startedAt / doneAt: performance.now() at Learn and when the worker's model arrived;
    // loadMs: the page's engine loading it (one task on this thread, after the teaching).
    this.lastTeach = { name, teachMs: answer.teachMs, totalMs, steps: job.steps, startedAt: t0, doneAt: answer.receivedAt, loadMs: this.lastLoadMs };
    if (saved === null) return;
    this.el.name.value = '';
    this.clearDrawings();
    const secs = (totalMs / 1000).toFixed(1);
    this.#say(`Learned '${name}' from ${answer.result.drawings} drawing${answer.result.drawings === 1 ? '' : 's'} in ${secs} s: draw it on the page and it snaps.${saved}`, 'ok');
  }

  cancel() {
    if (!this.job) return;
    // teach() does not look at messages while it runs: stopping the worker is the way to stop it.
    const job = this.job;
    this.#stopWorker();
    const e = new Error('cancelled');
    e.cancelled = true;
    job.reject(e);
    this.#say(`Teaching '${job.name}' was cancelled: nothing was changed.`, 'info');
  }

  async #forget(name) {
    const engine = this.host.engine();
    if (!engine || !engine.ready) return;
    const model = engine.modelName;
    const left = engine.vocabulary().filter((s) => s.taught && s.name !== name);
    try {
      if (!left.length) {
        // The last one: back to the shipped model itself, and nothing kept in storage.
        const info = await engine.loadModel(model);
        this.host.modelLoaded(info);
        await removeTaught(model).catch((e) => { throw new Error(`it is forgotten until the next reload only: ${e.message}`); });
        this.refresh();
        this.#say(`Forgot '${name}'.`, 'ok');
        return;
      }
      const answer = await this.#run({ type: 'forget', modelText: engine.modelText, name });
      const saved = await this.#adopt(model, answer.json, `the model without '${name}'`, answer.bytes);
      if (saved !== null) this.#say(`Forgot '${name}'.${saved}`, 'ok');
    } catch (e) {
      if (!e.cancelled) this.#say(`Could not forget '${name}': ${e.message}.`, 'error');
    }
  }

  // The page's engine takes the model file the worker made, and storage keeps it. Returns ''
  // when both went well, a note when only storage failed, null when the page refused the file.
  // bytes: the file as UTF-8 (the worker encoded it), so that the page's thread does not.
  async #adopt(model, json, what, bytes) {
    const engine = this.host.engine();
    // Loading a model file is the page's longest task of a teaching: never in the middle of a
    // stroke, and in pieces, each its own task (the worker's message, the WASM load, then the
    // file's info and the page's lists), so that drawing can go on between them.
    do await new Promise((resolve) => setTimeout(resolve, this.host.drawing() ? 50 : 0));
    while (this.host.drawing());
    if (engine.modelName === model) {
      try {
        const t0 = performance.now();
        engine.loadModelText(model, json, { what, bytes });
        this.lastLoadMs = performance.now() - t0;
      } catch (e) {
        this.#say(`${e.message}. Nothing was changed.`, 'error');
        return null;
      }
      await new Promise((resolve) => setTimeout(resolve, 0));
      this.host.modelLoaded(engine.info());
    }
    let note = '';
    try {
      await saveTaught(model, json);
      this.storageError = null;
    } catch (e) {
      this.storageError = e.message;
      note = ` It could not be kept for the next visit (${e.message}): export it to keep it.`;
    }
    if (engine.modelName !== model) note += ` (Taught to the ${model} model: switch back to it to use it.)`;
    this.refresh();
    return note;
  }

  // One job in the worker: resolves with its 'done' message, rejects with its error.
  #run(msg) {
    if (!this.worker) {
      this.worker = new Worker(new URL('./teach_worker.js', import.meta.url), { type: 'module' });
      this.worker.onmessage = (e) => this.#onWorkerMessage(e.data);
      this.worker.onerror = (e) => {
        e.preventDefault();
        const job = this.job;
        this.#stopWorker();
        // A module worker that fails to load says little; this is what it usually means.
        if (job) job.reject(new Error(`the teaching module could not be started${e.message ? ` (${e.message})` : ''}: is wasm/gancnmp_teach_wasm.js built and served?`));
      };
    }
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.job = { id, kind: msg.type, name: msg.name, resolve, reject, losses: [], steps: 0 };
      this.#syncButtons();
      this.worker.postMessage({ id, ...msg });
    }).finally(() => {
      if (this.job && this.job.id === id) this.job = null;
      this.#syncButtons();
    });
  }

  #onWorkerMessage(m) {
    const job = this.job;
    if (!job || !m || m.id !== job.id) return; // from a job cancelled before
    if (m.type === 'progress') {
      job.steps = m.steps;
      if (Number.isFinite(m.rec)) job.losses.push([m.step, m.rec]);
      this.#drawProgress(job, m.step, m.steps);
    } else if (m.type === 'done') {
      job.resolve({ ...m, receivedAt: performance.now() });
    } else if (m.type === 'error') {
      job.reject(new Error(m.message));
    }
  }

  #stopWorker() {
    if (this.worker) this.worker.terminate();
    this.worker = null;
    this.job = null;
    this.#showProgress(false);
    this.#syncButtons();
  }

  #showProgress(on) {
    this.el.progress.hidden = !on;
    if (on) {
      this.el.bar.value = 0;
      this.el.progressText.textContent = 'Starting…';
      this.el.loss.replaceChildren();
    }
  }

  // The progress bar and the live loss curve (the reconstruction loss, scaled to its range).
  #drawProgress(job, step, steps) {
    this.el.bar.max = steps;
    this.el.bar.value = step;
    this.el.progressText.textContent = `${step} / ${steps} steps`;
    const pts = job.losses;
    if (pts.length < 2) return;
    const W = 200, H = 48;
    const lo = Math.min(...pts.map((p) => p[1])), hi = Math.max(...pts.map((p) => p[1]));
    const y = (v) => (H - 3 - ((v - lo) / (hi - lo || 1)) * (H - 6)).toFixed(1);
    const line = document.createElementNS(NS, 'polyline');
    line.setAttribute('points', pts.map(([s, v]) => `${((s / steps) * W).toFixed(1)},${y(v)}`).join(' '));
    this.el.loss.replaceChildren(line);
    this.el.loss.setAttribute('aria-label', `Loss ${pts[pts.length - 1][1].toFixed(3)} at step ${step}`);
  }

  // ------------------------------------------------------------ the list, export, import

  // The taught shapes of the page's model, each with its picture and a Forget button.
  refresh() {
    const engine = this.host.engine();
    const taught = engine && engine.ready ? engine.vocabulary().filter((s) => s.taught) : [];
    this.el.list.replaceChildren(...taught.map((s) => {
      const li = document.createElement('li');
      li.dataset.shape = s.name;
      const name = document.createElement('span');
      name.textContent = s.name;
      const b = document.createElement('button');
      Object.assign(b.dataset, { teach: 'forget', name: s.name });
      b.title = `Forget '${s.name}' (the page no longer corrects it)`;
      b.textContent = 'Forget';
      li.append(shapePicture(s, 28), name, b);
      return li;
    }));
    this.el.none.hidden = taught.length > 0;
    this.#syncButtons();
  }

  exportModel() {
    const engine = this.host.engine();
    if (!engine || !engine.ready || !engine.vocabulary().some((s) => s.taught)) {
      this.#say('Nothing is taught yet: there is nothing to export.', 'error');
      return;
    }
    download(`taught-${engine.modelName}-${stamp()}.json`, engine.modelText, 'application/json');
    this.#say('Exported the model with your shapes: import it here (or give it to gancnmp --model).', 'ok');
  }

  // A model file with taught shapes (exported here, or made by `gancnmp teach`) becomes the
  // page's model. Anything else is refused with the reason, and nothing changes.
  async #importModel(file) {
    const engine = this.host.engine();
    const refuse = (why) => this.#say(`Could not import ${file.name}: ${why}. Nothing was changed.`, 'error');
    if (!engine || !engine.ready) return refuse('the engine is not loaded');
    if (file.size > MAX_IMPORT_BYTES) return refuse('it is larger than 50 MB');
    let text;
    try {
      text = await file.text();
      JSON.parse(text);
    } catch (e) {
      return refuse(`it is not a model file (not JSON: ${e.message})`);
    }
    const model = engine.modelName;
    try {
      engine.loadModelText(model, text, {
        what: 'it',
        check: (shapes) => (shapes.some((s) => s.taught) ? null : 'it has no taught shapes'),
      });
      this.host.modelLoaded(engine.info());
    } catch (e) {
      return refuse(e.message.replace(/^it is not valid: /, 'it is not a model file this page can use: '));
    }
    const names = engine.vocabulary().filter((s) => s.taught).map((s) => `'${s.name}'`);
    let note = '';
    try {
      await saveTaught(model, text);
    } catch (e) {
      note = ` They could not be kept for the next visit (${e.message}).`;
    }
    this.refresh();
    this.#say(`Imported ${names.join(', ')} from ${file.name}.${note}`, 'ok');
  }

  // The model the page starts with: the taught one kept in storage if there is one (and it
  // loads), else the shipped file. Used by app.js for every model the page loads.
  async loadInto(engine, model) {
    let text = null;
    try {
      text = await loadTaught(model);
      this.storageError = null;
    } catch (e) {
      this.storageError = e.message;
      this.#say(`${e.message[0].toUpperCase()}${e.message.slice(1)}: shapes taught now last until the page is closed (export them to keep them).`, 'error');
    }
    if (text !== null) {
      try {
        engine.loadModelText(model, text, { what: 'the taught shapes kept in this browser' });
        this.refresh();
        return engine.info();
      } catch (e) {
        // Kept as it is (an export of it is still possible from the storage by a newer page);
        // the page works on with the shipped model.
        this.#say(`${e.message}. Using the built-in shapes only.`, 'error');
        this.host.warn(`Your taught shapes could not be loaded (${e.message}); using the built-in shapes only`);
      }
    }
    const info = await engine.loadModel(model);
    this.refresh();
    return info;
  }

  // ------------------------------------------------------------ state of the controls

  #syncButtons() {
    const busy = this.busy;
    const engine = this.host.engine();
    const taught = engine && engine.ready && engine.vocabulary().some((s) => s.taught);
    this.el.learn.disabled = busy;
    const name = this.el.name.value.trim();
    const more = engine && engine.ready && engine.vocabulary().some((s) => s.name === name && s.taught);
    this.el.learn.textContent = more ? 'Teach more' : 'Learn';
    this.el.importBtn.disabled = busy;
    this.el.exportBtn.disabled = busy || !taught;
    this.el.list.querySelectorAll('button').forEach((b) => { b.disabled = busy; });
    this.el.panel.dataset.busy = String(busy);
  }

  #say(text, kind) {
    this.el.message.textContent = text;
    this.el.message.dataset.kind = kind;
    this.el.message.hidden = false;
    if (kind === 'error' && !this.isOpen) this.host.flash(text);
  }
}
