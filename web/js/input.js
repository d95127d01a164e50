// Pointer input on the canvas, the toolbar and the keyboard. This module knows nothing about
// shapes: it turns events into calls on the `actions` object that app.js passes in.

export const HOLD_MS = 500;     // resting this long before lifting = "snap this" in hold mode
const HOLD_RADIUS = 5;          // CSS px of jitter still counted as resting
const MIN_STEP = 0.75;          // CSS px; closer samples add nothing but noise

// handlers: { begin(point, pointerType) -> bool, move(points), end(points, { heldStill, upTime }),
//             cancel(), holdChanged(armed) }
export function attachPointer(canvas, handlers) {
  let active = null; // { id, points, t0, anchor, holdTimer, held }
  let penSeen = false;

  const local = (e) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };

  const armHold = () => {
    clearTimeout(active.holdTimer);
    active.held = false;
    handlers.holdChanged && handlers.holdChanged(false);
    const a = active;
    a.holdTimer = setTimeout(() => {
      if (active !== a) return;
      a.held = true;
      handlers.holdChanged && handlers.holdChanged(true);
    }, HOLD_MS);
  };

  const push = (e) => {
    const [x, y] = local(e);
    const pts = active.points;
    const last = pts[pts.length - 1];
    if (last && Math.hypot(x - last[0], y - last[1]) < MIN_STEP) return false;
    pts.push([x, y, Math.max(0, e.timeStamp - active.t0)]);
    if (Math.hypot(x - active.anchor[0], y - active.anchor[1]) > HOLD_RADIUS) {
      active.anchor = [x, y];
      armHold();
    }
    return true;
  };

  const finish = () => {
    clearTimeout(active.holdTimer);
    try { canvas.releasePointerCapture(active.id); } catch { /* already released */ }
    active = null;
  };

  canvas.addEventListener('pointerdown', (e) => {
    if (active) return; // a second finger while drawing is ignored, not a new stroke
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    if (e.pointerType === 'pen') penSeen = true;
    else if (e.pointerType === 'touch' && penSeen) return; // palm rejection once a pen is in use
    e.preventDefault();
    const [x, y] = local(e);
    if (!handlers.begin([x, y, 0], e.pointerType)) return;
    try { canvas.setPointerCapture(e.pointerId); } catch { /* synthetic events may lack capture */ }
    active = { id: e.pointerId, points: [[x, y, 0]], t0: e.timeStamp, anchor: [x, y], holdTimer: null, held: false };
    armHold();
  });

  canvas.addEventListener('pointermove', (e) => {
    if (!active || e.pointerId !== active.id) return;
    e.preventDefault();
    // Coalesced events carry the samples the browser merged into this frame: without them
    // fast pen strokes turn into polygons.
    const list = typeof e.getCoalescedEvents === 'function' ? e.getCoalescedEvents() : [];
    let added = false;
    for (const ce of list.length ? list : [e]) added = push(ce) || added;
    if (added) handlers.move(active.points);
  });

  const up = (e) => {
    if (!active || e.pointerId !== active.id) return;
    push(e);
    const { points, held } = active;
    finish();
    handlers.end(points, { heldStill: held, upTime: performance.now() });
  };
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', (e) => {
    if (!active || e.pointerId !== active.id) return;
    finish();
    handlers.cancel();
  });
  // Long-press menus and selection would fight with drawing on touch screens.
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());

  return {
    get drawing() { return !!active; },
    // Ends the stroke in progress without an `end` call (e.g. Tab accepted the ghost).
    abort() {
      if (!active) return null;
      const pts = active.points;
      finish();
      return pts;
    },
  };
}

// Buttons carry data-action="name" (and optionally data-value); inputs carry data-setting.
export function attachToolbar(root, actions) {
  root.addEventListener('click', (e) => {
    const btn = e.target.closest('[data-action]');
    if (!btn || btn.disabled) return;
    const fn = actions[btn.dataset.action];
    if (fn) fn(btn.dataset.value, btn);
  });
  root.querySelectorAll('[data-setting]').forEach((el) => {
    const ev = el.tagName === 'SELECT' || el.type === 'checkbox' ? 'change' : 'input';
    el.addEventListener(ev, () => {
      const value = el.type === 'checkbox' ? el.checked : el.type === 'range' ? Number(el.value) : el.value;
      actions.setting && actions.setting(el.dataset.setting, value);
    });
  });
}

export const SHORTCUTS = [
  ['Ctrl/⌘ Z', 'Undo'],
  ['Ctrl/⌘ Shift Z, Ctrl Y', 'Redo'],
  ['Tab', 'Accept the dashed completion'],
  ['R', 'Revert the last correction to the stroke as drawn'],
  ['A / H / O', 'Snap: auto / hold to snap / off'],
  ['M', 'Switch model (GAN-CNMP / CNMP)'],
  ['B', 'Show the uncertainty band'],
  ['Ctrl/⌘ S', 'Export JSON'],
  ['Ctrl/⌘ O', 'Import JSON'],
  ['Delete', 'Clear (undoable)'],
  ['?', 'This help'],
  ['Esc', 'Close popovers'],
];

export function attachKeys(actions) {
  window.addEventListener('keydown', (e) => {
    const t = e.target;
    const typing = t && (t.tagName === 'INPUT' && t.type !== 'range' && t.type !== 'checkbox' || t.tagName === 'TEXTAREA' || t.isContentEditable);
    if (typing) return;
    const mod = e.ctrlKey || e.metaKey;
    const k = e.key.toLowerCase();
    let handled = true;
    if (mod && k === 'z' && !e.shiftKey) actions.undo();
    else if ((mod && k === 'z' && e.shiftKey) || (mod && k === 'y')) actions.redo();
    else if (mod && k === 's') actions.exportJSON();
    else if (mod && k === 'o') actions.importJSON();
    else if (mod || e.altKey) handled = false;
    else if (e.key === 'Tab') handled = actions.accept();
    else if (k === 'r') actions.revert();
    else if (k === 'a') actions.setting('snap', 'auto');
    else if (k === 'h') actions.setting('snap', 'hold');
    else if (k === 'o') actions.setting('snap', 'off');
    else if (k === 'm') actions.toggleModel();
    else if (k === 'b') actions.toggleSigma();
    else if (e.key === 'Delete') actions.clear();
    else if (e.key === '?') actions.help();
    else if (e.key === 'Escape') actions.escape();
    else handled = false;
    if (handled) e.preventDefault();
  });
}
