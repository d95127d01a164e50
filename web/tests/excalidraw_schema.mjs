// Excalidraw's file format as documented (docs.excalidraw.com, "JSON schema"; the element
// types of Excalidraw's element/types.ts), written out as a checker: the @excalidraw/excalidraw
// package needs a DOM and cannot run in node. checkExcalidraw(file) -> list of problems.
const near = (a, b, eps) => Math.abs(a - b) < eps;
const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
const isInt = (v) => Number.isInteger(v);
const oneOf = (...vals) => (v) => vals.includes(v);
const ELEMENT = {
  id: (v) => typeof v === 'string' && v.length > 0,
  type: oneOf('rectangle', 'ellipse', 'diamond', 'line', 'arrow', 'freedraw', 'text', 'image', 'frame', 'embeddable'),
  x: isNum, y: isNum, width: (v) => isNum(v) && v >= 0, height: (v) => isNum(v) && v >= 0,
  angle: (v) => isNum(v) && v >= 0 && v < 2 * Math.PI,
  strokeColor: (v) => typeof v === 'string' && /^(#[0-9a-f]{6}|transparent)$/i.test(v),
  backgroundColor: (v) => typeof v === 'string' && /^(#[0-9a-f]{6}|transparent)$/i.test(v),
  fillStyle: oneOf('hachure', 'cross-hatch', 'solid', 'zigzag'),
  strokeWidth: (v) => isNum(v) && v > 0,
  strokeStyle: oneOf('solid', 'dashed', 'dotted'),
  roughness: oneOf(0, 1, 2),
  opacity: (v) => isNum(v) && v >= 0 && v <= 100,
  groupIds: (v) => Array.isArray(v) && v.every((g) => typeof g === 'string'),
  frameId: (v) => v === null || typeof v === 'string',
  roundness: (v) => v === null || (v && isInt(v.type)),
  seed: isInt, version: isInt, versionNonce: isInt,
  isDeleted: (v) => typeof v === 'boolean',
  boundElements: (v) => v === null || Array.isArray(v),
  updated: isNum,
  link: (v) => v === null || typeof v === 'string',
  locked: (v) => typeof v === 'boolean',
};
const isPoints = (v) => Array.isArray(v) && v.length >= 2 && v.every((p) => Array.isArray(p) && p.length === 2 && p.every(isNum));
const LINEAR = {
  points: (v) => isPoints(v) && v[0][0] === 0 && v[0][1] === 0,
  lastCommittedPoint: (v) => v === null || isPoints([[0, 0], v]),
  startBinding: (v) => v === null || typeof v === 'object',
  endBinding: (v) => v === null || typeof v === 'object',
  startArrowhead: oneOf(null, 'arrow', 'bar', 'dot', 'triangle'),
  endArrowhead: oneOf(null, 'arrow', 'bar', 'dot', 'triangle'),
};
const FREEDRAW = {
  points: LINEAR.points,
  pressures: (v) => Array.isArray(v) && v.every((p) => isNum(p) && p >= 0 && p <= 1),
  simulatePressure: (v) => typeof v === 'boolean',
  lastCommittedPoint: LINEAR.lastCommittedPoint,
};
export function checkExcalidraw(file) {
  const problems = [];
  const check = (obj, schema, where) => {
    for (const [k, ok] of Object.entries(schema)) if (!(k in obj) || !ok(obj[k])) problems.push(`${where}.${k} = ${JSON.stringify(obj[k])}`);
  };
  check(file, {
    type: oneOf('excalidraw'), version: oneOf(2), source: (v) => typeof v === 'string',
    elements: Array.isArray, appState: (v) => v && typeof v === 'object', files: (v) => v && typeof v === 'object' && !Array.isArray(v),
  }, 'file');
  (file.elements || []).forEach((el, i) => {
    check(el, ELEMENT, `elements[${i}]`);
    if (el.type === 'line' || el.type === 'arrow') check(el, LINEAR, `elements[${i}]`);
    if (el.type === 'freedraw') {
      check(el, FREEDRAW, `elements[${i}]`);
      if (el.pressures.length !== el.points.length) problems.push(`elements[${i}]: ${el.pressures.length} pressures for ${el.points.length} points`);
    }
    if (el.points) {
      // A linear element's box is its points' extent.
      const xs = el.points.map((p) => p[0]), ys = el.points.map((p) => p[1]);
      if (!near(el.width, Math.max(...xs) - Math.min(...xs), 0.02) || !near(el.height, Math.max(...ys) - Math.min(...ys), 0.02)) problems.push(`elements[${i}]: box is not the points' extent`);
    }
  });
  if (new Set((file.elements || []).map((e) => e.id)).size !== (file.elements || []).length) problems.push('element ids are not unique');
  return problems;
}

