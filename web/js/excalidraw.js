// Export to Excalidraw's file format (.excalidraw, JSON), so that a drawing can go on there.
// Corrected shapes become Excalidraw's own elements: square -> rectangle, circle -> ellipse,
// diamond -> diamond (each the box of the shape's frame, turned), line -> line, arrow -> arrow
// (tail to tip, Excalidraw draws its head). Every other shape and every raw stroke is a
// freedraw of its points. Pure: no DOM, so the file is checked in node.
import { itemFrame, openEnds, widthOf } from './edit.js';
import { isClosedItem } from './render.js';

export const EXCALIDRAW_MIME = 'application/vnd.excalidraw+json';
const BOXES = { square: 'rectangle', rectangle: 'rectangle', circle: 'ellipse', ellipse: 'ellipse', diamond: 'diamond' };
const INK = '#1e1e1e'; // Excalidraw's own default ink: it inverts it in its dark mode

// Excalidraw's three stroke widths (thin, bold, extra bold) for ours.
const strokeWidth = (w) => (w < 2 ? 1 : w < 4 ? 2 : 4);
// Excalidraw turns clockwise on screen, in radians in [0, 2 pi); ours turn counter-clockwise.
const radians = (deg) => {
  const a = (-deg * Math.PI) / 180;
  return ((a % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI);
};
const round = (v) => Math.round(v * 100) / 100;

// rand: () => [0, 1), for seeds and nonces (Math.random by default; tests pass their own).
export function toExcalidraw(items, { rand = Math.random, now = Date.now() } = {}) {
  const int = () => Math.floor(rand() * 2 ** 31);
  const base = (it, type, x, y, width, height, angle) => ({
    id: `tidy-${it.id}-${int().toString(36)}`,
    type,
    x: round(x),
    y: round(y),
    width: round(width),
    height: round(height),
    angle,
    strokeColor: it.color || INK,
    backgroundColor: 'transparent',
    fillStyle: 'solid',
    strokeWidth: strokeWidth(widthOf(it)),
    strokeStyle: 'solid',
    roughness: 0, // corrected shapes are clean: Excalidraw's "architect" style
    opacity: 100,
    groupIds: [],
    frameId: null,
    roundness: null,
    seed: int(),
    version: 1,
    versionNonce: int(),
    isDeleted: false,
    boundElements: null,
    updated: now,
    link: null,
    locked: false,
  });
  // Linear elements and freedraw: x, y is the first point; points are relative to it.
  const pointsFrom = (pts) => {
    const [x0, y0] = pts[0];
    const rel = pts.map((p) => [round(p[0] - x0), round(p[1] - y0)]);
    const xs = rel.map((p) => p[0]), ys = rel.map((p) => p[1]);
    return { x: x0, y: y0, points: rel, width: Math.max(...xs) - Math.min(...xs), height: Math.max(...ys) - Math.min(...ys) };
  };
  const elements = items.map((it) => {
    if (it.kind === 'shape' && isClosedItem(it) && BOXES[it.shape]) {
      const f = itemFrame(it);
      return base(it, BOXES[it.shape], f.cx - f.hw, f.cy - f.hh, 2 * f.hw, 2 * f.hh, radians(f.angle));
    }
    const ends = it.kind === 'shape' ? openEnds(it) : null;
    if (ends) {
      const p = pointsFrom([ends.tail, ends.tip]);
      const arrow = it.shape === 'arrow';
      return {
        ...base(it, arrow ? 'arrow' : 'line', p.x, p.y, p.width, p.height, 0),
        points: p.points,
        lastCommittedPoint: null,
        startBinding: null,
        endBinding: null,
        startArrowhead: null,
        endArrowhead: arrow ? 'arrow' : null,
        ...(arrow ? { elbowed: false } : {}),
      };
    }
    // A closed outline's points end where they start, so its freedraw is closed too.
    const pts = it.points;
    const p = pointsFrom(pts);
    const pressured = it.kind === 'raw' && pts.every((q) => Number.isFinite(q[3]));
    return {
      ...base(it, 'freedraw', p.x, p.y, p.width, p.height, 0),
      points: p.points,
      pressures: pts.map((q) => (pressured ? q[3] : 0.5)),
      simulatePressure: false,
      lastCommittedPoint: null,
    };
  });
  return {
    type: 'excalidraw',
    version: 2,
    source: 'tidy-shapes',
    elements,
    appState: { viewBackgroundColor: '#ffffff', gridSize: null },
    files: {},
  };
}
