// The taught shapes kept across reloads: for each of the page's models (gan-cnmp, cnmp) the
// model file with the person's shapes taught into it, in IndexedDB (a taught model is about
// 1 MB, too large for localStorage's few MB shared with the drawing). The model file is the
// whole truth: it holds the taught shapes' names, outlines and the drawings they were taught
// from, so that listing, exporting and teaching more all start from it.
//
// Each save is one put in one transaction: IndexedDB commits it whole or not at all, so a
// reload never finds half a model. A record: { model: 'gan-cnmp', json: <model file text>,
// savedAt: ISO date }.

const DB_NAME = 'gancnmp.taught';
const DB_VERSION = 1;
const STORE = 'models';

function failure(e, doing) {
  const err = e && (e.error || e.target?.error || e);
  const full = err && err.name === 'QuotaExceededError';
  return new Error(full ? 'browser storage is full' : `browser storage could not ${doing} (${err && err.message ? err.message : 'no reason given'})`);
}

let opening = null;
function open() {
  if (!opening) {
    opening = new Promise((resolve, reject) => {
      let req;
      try {
        if (typeof indexedDB === 'undefined' || !indexedDB) throw new Error('IndexedDB is not available');
        req = indexedDB.open(DB_NAME, DB_VERSION);
      } catch (e) {
        reject(new Error(`browser storage is not available (${e.message})`));
        return;
      }
      req.onupgradeneeded = () => {
        if (!req.result.objectStoreNames.contains(STORE)) req.result.createObjectStore(STORE, { keyPath: 'model' });
      };
      req.onsuccess = () => resolve(req.result);
      req.onerror = (e) => reject(failure(e, 'be opened'));
      req.onblocked = () => reject(new Error('browser storage is held by another tab of this page: close it and reload'));
    });
    // A failed open may succeed later (another tab closed): try again next time.
    opening.catch(() => { opening = null; });
  }
  return opening;
}

// Starts opening the database now (the page calls it first thing, so that the open goes on
// while the engine loads, not after it); a failure here is met again, and told, at first use.
export function openEarly() {
  open().catch(() => {});
}

// Runs fn(store) in one transaction; resolves with the request's result once the transaction
// has committed (not merely when the request succeeded).
async function run(mode, doing, fn) {
  const db = await open();
  return new Promise((resolve, reject) => {
    let tx, req;
    try {
      tx = db.transaction(STORE, mode);
      req = fn(tx.objectStore(STORE));
    } catch (e) {
      reject(failure(e, doing));
      return;
    }
    tx.oncomplete = () => resolve(req.result);
    tx.onerror = (e) => reject(failure(e, doing));
    tx.onabort = (e) => reject(failure(e, doing));
  });
}

// The taught model file of the page's model `model`, or null if nothing was taught to it.
export async function loadTaught(model) {
  const rec = await run('readonly', 'be read', (s) => s.get(model));
  return rec && typeof rec.json === 'string' ? rec.json : null;
}

export function saveTaught(model, json) {
  return run('readwrite', 'save the taught shapes', (s) => s.put({ model, json, savedAt: new Date().toISOString() }));
}

// Back to the shipped model: nothing taught is kept for `model`.
export function removeTaught(model) {
  return run('readwrite', 'remove the taught shapes', (s) => s.delete(model));
}
