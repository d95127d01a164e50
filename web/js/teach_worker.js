// The Teach panel's Web Worker: teaching (fine-tuning the networks, seconds of work) runs here,
// in the teaching WASM module (gancnmp_teach_wasm, createEngine({ teaching: true })), so that
// the page's own thread stays free for drawing. The page's module has no training in it (it
// stays under its size budget); this one is loaded only when someone teaches.
//
// Messages in (one job at a time; the page waits for its answer before sending the next):
//   { id, type: 'teach', modelText, name, drawings, steps, seed }   drawings: [[stroke, ...], ...]
//   { id, type: 'forget', modelText, name }
// Messages out:
//   { id, type: 'progress', step, steps, rec }                       every 50 steps
//   { id, type: 'done', json, bytes, result, teachMs }               json: the new model file;
//                                                                    bytes: it as UTF-8 (transferred)
//   { id, type: 'error', message }                                   the model is unchanged
// Cancel: the page terminates this worker (teach() runs to its end without looking at
// messages); nothing was changed on the page's side, and the next job starts a new worker.

import { createEngine } from '../wasm/gancnmp.js';

let engine = null;
// The last model loaded, and the text it was loaded from: the page sends the model it uses
// with every job, and after a teaching that is the file this worker made, so it is not parsed again.
let current = { text: null, model: null };

function modelFor(text) {
  if (current.text !== text) {
    if (current.model) current.model.dispose();
    current = { text: null, model: null }; // a file that fails to load leaves no freed model here
    current.model = engine.loadModel(text);
    current.text = text;
  }
  return current.model;
}

async function job(msg) {
  if (!engine) engine = await createEngine({ teaching: true });
  const model = modelFor(msg.modelText);
  if (msg.type === 'teach') {
    const t0 = performance.now();
    const result = model.teach(msg.name, msg.drawings, {
      steps: msg.steps,
      seed: msg.seed,
      onProgress: (p) => { self.postMessage({ id: msg.id, type: 'progress', ...p }); },
    });
    const teachMs = performance.now() - t0;
    const json = model.toJSON();
    current.text = json; // the model is now the taught one: this is its file
    return { json, result, teachMs };
  }
  if (msg.type === 'forget') {
    model.forget(msg.name);
    const json = model.toJSON();
    current.text = json;
    return { json, result: { name: msg.name } };
  }
  throw new Error(`the teaching worker knows no job '${msg.type}'`);
}

self.onmessage = async (e) => {
  const msg = e.data || {};
  try {
    const done = await job(msg);
    // The page loads the file from its UTF-8 bytes: encoded here, not on the page's thread.
    const bytes = new TextEncoder().encode(done.json);
    self.postMessage({ id: msg.id, type: 'done', ...done, bytes }, [bytes.buffer]);
  } catch (err) {
    self.postMessage({ id: msg.id, type: 'error', message: err && err.message ? err.message : String(err) });
  }
};
