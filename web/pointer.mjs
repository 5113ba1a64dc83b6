// The drawings' pointer, wheel and keyboard input (the orbit drawing, web/orbitplot.mjs, and the
// solar view, web/solar3d.mjs), turned into view operations: a mouse drag moves by the pointer's
// (dx, dy) CSS px, two fingers move by their midpoint's and zoom by the change of their spread
// about that midpoint, the wheel zooms about the cursor. One finger is the page's (touch-action:
// pan-x pan-y in style.css): it scrolls, not drags. Tested in Node (tests/node/web-pointer.test.mjs).

/** The wheel's zoom factor: a line (deltaMode 1) counts as 33 px. */
export const wheelFactor = (e) => Math.exp(-e.deltaY * (e.deltaMode ? 0.05 : 0.0015));

/** el: the canvas. ops: { drag(dx, dy), zoom(factor, px, py), hover?(px, py) (a move with no
 *  button down), leave?(), keys: { [e.key]: () => … } (only while ready() is true) }. */
export function pointerInput(el, { drag, zoom, hover, leave, keys = {}, ready = () => true }) {
  const pointers = new Map();
  // Two or more pointers: their midpoint and the spread of the first two.
  const pinch = () => {
    const v = [...pointers.values()];
    return v.length < 2 ? null : [(v[0][0] + v[1][0]) / 2, (v[0][1] + v[1][1]) / 2, Math.hypot(v[0][0] - v[1][0], v[0][1] - v[1][1])];
  };
  let last = null;
  el.addEventListener('pointerdown', (e) => {
    el.setPointerCapture?.(e.pointerId);
    pointers.set(e.pointerId, [e.offsetX, e.offsetY]);
    last = pinch();
  });
  el.addEventListener('pointermove', (e) => {
    const prev = pointers.get(e.pointerId);
    if (!prev) return hover?.(e.offsetX, e.offsetY);
    pointers.set(e.pointerId, [e.offsetX, e.offsetY]);
    const now = pinch();
    if (now && last) {
      drag(now[0] - last[0], now[1] - last[1]);
      if (now[2] > 0 && last[2] > 0) zoom(now[2] / last[2], now[0], now[1]);
      last = now;
    } else if (pointers.size === 1 && e.pointerType !== 'touch') drag(e.offsetX - prev[0], e.offsetY - prev[1]);
  });
  const release = (e) => {
    pointers.delete(e.pointerId);
    last = pinch();
  };
  el.addEventListener('pointerup', release);
  el.addEventListener('pointercancel', release);
  if (leave) el.addEventListener('pointerleave', leave);
  el.addEventListener('wheel', (e) => {
    e.preventDefault();
    zoom(wheelFactor(e), e.offsetX, e.offsetY);
  }, { passive: false });
  el.addEventListener('keydown', (e) => {
    if (keys[e.key] && ready()) { e.preventDefault(); keys[e.key](); }
  });
}
