// The Web Worker that completes the stroke being drawn (the dashed ghost): complete() costs
// 8-25 ms of WASM a call, every 60 ms while the pen moves, which on the page's own thread made
// tasks of 80-180 ms on a loaded machine (the more so while a shape is taught in another
// worker). Here it holds its own instance of the page's module with the same model file as
// the page (so its results are the page's), and the page's thread only draws them.
//
// Messages in (answered in order):
//   { type: 'model', gen, text }                   the page's model file (the page loaded it)
//   { type: 'complete', id, gen, stroke }           stroke: Float64Array [x, y, t, ...]
// Messages out:
//   { type: 'model', gen, error? }                  the model is in (or why not)
//   { type: 'complete', id, gen, result?, error? }  result: as model.complete() gives it
// The first message may instead be { type: 'module', module }: the page's compiled .wasm
// (a WebAssembly.Module), so that it is not compiled twice.

import { createEngine } from '../wasm/gancnmp.js';

let engine = null;
let model = null;
let modelGen = -1;
let compiled = null;

const messageOf = (e) => (e && e.message ? e.message : String(e));

async function handle(msg) {
  if (msg.type === 'module') {
    compiled = msg.module;
    return null;
  }
  if (!engine) engine = await createEngine(compiled ? { module: compiled } : {});
  if (msg.type === 'model') {
    if (model) model.dispose();
    model = null;
    modelGen = msg.gen;
    try {
      model = engine.loadModel(msg.text);
      return { type: 'model', gen: msg.gen };
    } catch (e) {
      return { type: 'model', gen: msg.gen, error: messageOf(e) };
    }
  }
  if (msg.type === 'complete') {
    if (!model || msg.gen !== modelGen) return { type: 'complete', id: msg.id, gen: msg.gen, error: 'no model' };
    try {
      return { type: 'complete', id: msg.id, gen: msg.gen, result: model.complete(msg.stroke) };
    } catch (e) {
      return { type: 'complete', id: msg.id, gen: msg.gen, error: messageOf(e) };
    }
  }
  throw new Error(`the completion worker knows no message '${msg.type}'`);
}

// One message at a time, in order (the engine is created by the first one that needs it).
let queue = Promise.resolve();
self.onmessage = (e) => {
  const msg = e.data || {};
  queue = queue.then(() => handle(msg)).then(
    (reply) => { if (reply) self.postMessage(reply); },
    (err) => { self.postMessage({ type: 'failed', message: messageOf(err) }); },
  );
};
