// Pointer input on the canvas, the toolbar and the keyboard. This module knows nothing about
// shapes: it turns events into calls on the `actions` object that app.js passes in, and pan
// and zoom gestures into calls on the view.

export const HOLD_MS = 500;     // resting this long before lifting = "snap this" in hold mode
const HOLD_RADIUS = 5;          // CSS px of jitter still counted as resting
const MIN_STEP = 0.75;          // CSS px; closer samples add nothing but noise

// Pointer input of the drawing tools plus the view's own gestures: Space+drag or the middle
// button pans, two fingers pan and pinch, Ctrl+wheel (a trackpad pinch too) zooms about the
// pointer, the wheel pans. Points given to the handlers are world coordinates (view.toWorld);
// a pen's points carry its pressure as a fourth value.
// handlers: { begin(point, { pointerType, shiftKey }) -> bool, move(points, { shiftKey }),
//             end(points, { heldStill, upTime, shiftKey }), cancel(), holdChanged(armed),
//             hover(point): the pointer moving with no button down }
export function attachPointer(canvas, handlers, view) {
  let active = null; // { id, type, points, t0, anchor, last, holdTimer, held }
  let penSeen = false;
  let pan = null;    // { id, last }: a pan by Space+drag or the middle button
  const touches = new Map(); // touch pointers down: id -> screen point
  let pinch = null;  // { mid, dist }: two fingers
  let space = false;

  const screen = (e) => {
    const r = canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  const point = (e, sp, t) => {
    const [x, y] = view.toWorld(sp);
    const p = [x, y, t];
    if (active && active.type === 'pen' && Number.isFinite(e.pressure)) p.push(Math.round(e.pressure * 1000) / 1000);
    return p;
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

  // Distances that decide what a sample adds (MIN_STEP, HOLD_RADIUS) are on screen.
  const push = (e) => {
    const sp = screen(e);
    if (Math.hypot(sp[0] - active.last[0], sp[1] - active.last[1]) < MIN_STEP) return false;
    active.last = sp;
    active.points.push(point(e, sp, Math.max(0, e.timeStamp - active.t0)));
    if (Math.hypot(sp[0] - active.anchor[0], sp[1] - active.anchor[1]) > HOLD_RADIUS) {
      active.anchor = sp;
      armHold();
    }
    return true;
  };

  const capture = (id) => { try { canvas.setPointerCapture(id); } catch { /* synthetic events may lack capture */ } };
  const release = (id) => { try { canvas.releasePointerCapture(id); } catch { /* already released */ } };

  const finish = () => {
    clearTimeout(active.holdTimer);
    release(active.id);
    active = null;
  };

  const pinchOf = () => {
    const [a, b] = [...touches.values()];
    return { mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], dist: Math.max(1, Math.hypot(b[0] - a[0], b[1] - a[1])) };
  };

  canvas.addEventListener('pointerdown', (e) => {
    if (e.pointerType === 'touch') {
      touches.set(e.pointerId, screen(e));
      if (touches.size === 2) {
        // A second finger: a pan/pinch, and the first finger's stroke was not a stroke.
        if (active && active.type === 'touch') {
          finish();
          handlers.cancel();
        }
        pinch = pinchOf();
        e.preventDefault();
        return;
      }
      if (touches.size > 2 || pinch) return;
    }
    if (active || pan) return; // a second pointer while drawing is ignored, not a new stroke
    const sp = screen(e);
    if (e.pointerType === 'mouse' && (e.button === 1 || (space && e.button === 0))) {
      e.preventDefault();
      pan = { id: e.pointerId, last: sp };
      capture(e.pointerId);
      return;
    }
    if (e.pointerType === 'mouse' && e.button !== 0) return;
    if (e.pointerType === 'pen') penSeen = true;
    else if (e.pointerType === 'touch' && penSeen) return; // palm rejection once a pen is in use
    e.preventDefault();
    active = { id: e.pointerId, type: e.pointerType, points: [], t0: e.timeStamp, anchor: sp, last: sp, holdTimer: null, held: false };
    const p0 = point(e, sp, 0);
    if (!handlers.begin(p0, { pointerType: e.pointerType, shiftKey: e.shiftKey })) {
      active = null;
      return;
    }
    active.points.push(p0);
    capture(e.pointerId);
    armHold();
  });

  canvas.addEventListener('pointermove', (e) => {
    if (touches.has(e.pointerId)) {
      touches.set(e.pointerId, screen(e));
      if (pinch && touches.size === 2) {
        const now = pinchOf();
        view.zoomAt(now.dist / pinch.dist, now.mid);
        view.panBy(now.mid[0] - pinch.mid[0], now.mid[1] - pinch.mid[1]);
        pinch = now;
        e.preventDefault();
        return;
      }
    }
    if (pan && e.pointerId === pan.id) {
      const sp = screen(e);
      view.panBy(sp[0] - pan.last[0], sp[1] - pan.last[1]);
      pan.last = sp;
      return;
    }
    if (!active && !pan && e.pointerType !== 'touch') {
      handlers.hover && handlers.hover(view.toWorld(screen(e)));
      return;
    }
    if (!active || e.pointerId !== active.id) return;
    e.preventDefault();
    // Coalesced events carry the samples the browser merged into this frame: without them
    // fast pen strokes turn into polygons.
    const list = typeof e.getCoalescedEvents === 'function' ? e.getCoalescedEvents() : [];
    let added = false;
    for (const ce of list.length ? list : [e]) added = push(ce) || added;
    if (added) handlers.move(active.points, { shiftKey: e.shiftKey });
  });

  const lifted = (e) => {
    touches.delete(e.pointerId);
    if (pinch && touches.size < 2) pinch = null;
    if (pan && e.pointerId === pan.id) {
      release(pan.id);
      pan = null;
    }
  };
  canvas.addEventListener('pointerup', (e) => {
    lifted(e);
    if (!active || e.pointerId !== active.id) return;
    push(e);
    const { points, held } = active;
    finish();
    handlers.end(points, { heldStill: held, upTime: performance.now(), shiftKey: e.shiftKey });
  });
  canvas.addEventListener('pointercancel', (e) => {
    lifted(e);
    if (!active || e.pointerId !== active.id) return;
    finish();
    handlers.cancel();
  });
  canvas.addEventListener('pointerleave', () => handlers.hover && handlers.hover(null));
  // Long-press menus and selection would fight with drawing on touch screens.
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());

  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const unit = e.deltaMode === 1 ? 16 : e.deltaMode === 2 ? 400 : 1;
    const dx = e.deltaX * unit, dy = e.deltaY * unit;
    if (e.ctrlKey || e.metaKey) view.zoomAt(Math.exp(-dy * 0.0015), screen(e));
    else if (e.shiftKey && !dx) view.panBy(-dy, 0);
    else view.panBy(-dx, -dy);
  }, { passive: false });

  // Space held: the next drag pans (the cursor says so).
  window.addEventListener('keydown', (e) => {
    if (e.key !== ' ' || isTyping(e.target)) return;
    e.preventDefault(); // a focused button would take it as a click
    space = true;
    canvas.classList.add('grab');
  });
  window.addEventListener('keyup', (e) => {
    if (e.key !== ' ') return;
    if (!isTyping(e.target)) e.preventDefault();
    space = false;
    canvas.classList.remove('grab');
  });
  window.addEventListener('blur', () => {
    space = false;
    canvas.classList.remove('grab');
  });

  return {
    get drawing() { return !!active; },
    get panning() { return !!(pan || pinch); },
    // Ends the stroke in progress without an `end` call (e.g. Tab accepted the ghost).
    abort() {
      if (!active) return null;
      const pts = active.points;
      finish();
      return pts;
    },
  };
}

const isTyping = (t) => !!t && ((t.tagName === 'INPUT' && t.type !== 'range' && t.type !== 'checkbox') || t.tagName === 'TEXTAREA' || t.isContentEditable);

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
  ['P', 'Pen (draw; shapes snap)'],
  ['V', 'Select: click, Shift-click adds, drag a box; drag to move, corners resize (Shift keeps the aspect), the knob turns (Shift: 15°)'],
  ['E', 'Eraser: drag across what to remove'],
  ['Ctrl/⌘ A', 'Select all'],
  ['Ctrl/⌘ D', 'Duplicate the selection'],
  ['←↑→↓', 'Nudge the selection 1 px (Shift: 10 px)'],
  ['Delete, Backspace', 'Delete the selection (the page is cleared by Clear in the toolbar)'],
  ['Space drag, middle button, two fingers', 'Pan'],
  ['Ctrl/⌘ wheel, pinch, + / -', 'Zoom (10%–800%)'],
  ['0', 'Reset the view to 100%'],
  ['Ctrl/⌘ Z', 'Undo'],
  ['Ctrl/⌘ Shift Z, Ctrl Y', 'Redo'],
  ['Tab', 'Accept the dashed completion'],
  ['R', 'Revert the last correction to the stroke as drawn'],
  ['A / H / O', 'Snap: auto / hold to snap / off'],
  ['M', 'Switch model (GAN-CNMP / CNMP)'],
  ['B', 'Show the uncertainty band'],
  ['Ctrl/⌘ S', 'Export JSON'],
  ['Ctrl/⌘ O', 'Import JSON'],
  ['?', 'This help'],
  ['Esc', 'Clear the selection, close popovers'],
];

const ARROWS = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

export function attachKeys(actions) {
  window.addEventListener('keydown', (e) => {
    if (isTyping(e.target)) return;
    const mod = e.ctrlKey || e.metaKey;
    const k = e.key.toLowerCase();
    let handled = true;
    if (mod && k === 'z' && !e.shiftKey) actions.undo();
    else if ((mod && k === 'z' && e.shiftKey) || (mod && k === 'y')) actions.redo();
    else if (mod && k === 's') actions.exportJSON();
    else if (mod && k === 'o') actions.importJSON();
    else if (mod && k === 'a') actions.selectAll();
    else if (mod && k === 'd') actions.duplicate();
    else if (mod || e.altKey) handled = false;
    else if (e.key === 'Tab') handled = actions.accept();
    else if (e.key in ARROWS) {
      const step = e.shiftKey ? 10 : 1;
      handled = actions.nudge(ARROWS[e.key][0] * step, ARROWS[e.key][1] * step);
    } else if (k === 'p') actions.tool('pen');
    else if (k === 'v') actions.tool('select');
    else if (k === 'e') actions.tool('eraser');
    else if (e.key === '0') actions.resetView();
    else if (e.key === '+' || e.key === '=') actions.zoom(1.25);
    else if (e.key === '-') actions.zoom(0.8);
    else if (k === 'r') actions.revert();
    else if (k === 'a') actions.setting('snap', 'auto');
    else if (k === 'h') actions.setting('snap', 'hold');
    else if (k === 'o') actions.setting('snap', 'off');
    else if (k === 'm') actions.toggleModel();
    else if (k === 'b') actions.toggleSigma();
    else if (e.key === 'Delete' || e.key === 'Backspace') handled = actions.deleteKey();
    else if (e.key === '?') actions.help();
    else if (e.key === 'Escape') actions.escape();
    else handled = false;
    if (handled) e.preventDefault();
  });
}
