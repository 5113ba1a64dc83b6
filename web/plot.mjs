// Canvas plumbing shared by the drawings: layout in CSS pixels, a backing store of
// devicePixelRatio × that size (crisp on HiDPI), at most one redraw per animation frame, a DOM
// overlay for hover readouts, a text alternative and PNG export.
import { h, download } from './dom.mjs';
import { ticks, tickLabel } from './ticks.mjs';
import { createPlacer, around, nearestPoint } from './labels.mjs';

export const COLORS = ['#1f5fbf', '#c2410c', '#15803d', '#7c3aed', '#b91c1c', '#0e7490', '#a16207', '#be185d'];
// The drawings follow the page's theme (style.css): each light colour has a dark-theme tone
// with at least 4.5:1 contrast on the dark background #161b22 (WCAG 2.2 1.4.3).
const DARK_TONES = {
  '#1f5fbf': '#79b0ff', '#c2410c': '#ff9b5e', '#15803d': '#4ac776', '#7c3aed': '#b99cff', '#b91c1c': '#ff8d85',
  '#0e7490': '#3fc7e6', '#a16207': '#e0b13d', '#be185d': '#ff7ab3', '#f59e0b': '#f59e0b', '#3b82f6': '#4f8ff7',
};
const LIGHT = { ink: '#1b1f24', muted: '#5b6570', grid: '#e3e7ec', bg: '#fff', halo: 'rgba(255,255,255,0.9)' };
const DARK = { ink: '#e6edf3', muted: '#9da9b5', grid: '#2f3842', bg: '#161b22', halo: 'rgba(22,27,34,0.9)' };
export let INK = LIGHT.ink;
export let MUTED = LIGHT.muted;
export let GRID = LIGHT.grid;
let theme = LIGHT;
const darkQuery = typeof matchMedia === 'function' ? matchMedia('(prefers-color-scheme: dark)') : null;

/** True when the page is dark: the Theme menu's choice on <html data-theme>, else the system's. */
export function isDark() {
  const t = document.documentElement.dataset.theme;
  return t === 'dark' || (t !== 'light' && !!darkQuery?.matches && !matchMedia('print').matches);
}
/** The drawings' background in the current theme. */
export const paper = () => theme.bg;
/** `color` (one of the light palette's) in the current theme. */
export const tone = (color) => (theme === DARK ? DARK_TONES[color] ?? color : color);
function applyTheme() {
  theme = isDark() ? DARK : LIGHT;
  ({ ink: INK, muted: MUTED, grid: GRID } = theme);
}
const painters = new Set();
/** Repaints every drawing now (after the theme changes). */
export function repaintAll() { for (const p of painters) p(); }   // (one off screen paints when it comes into view)
darkQuery?.addEventListener?.('change', repaintAll);
export const FONT = '12px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

// Every text a drawing writes goes through text() (label() and the axes' ticks too), which
// records its box, { text, x, y, w, h } in CSS px from the canvas's top-left corner (the ink's
// extent, ctx.measureText, through the current transform), in the canvas's labelBoxes for the
// paint that drew it: tests/browser/labels.test.mjs checks that none overlap or leave the canvas.
let written = null, writtenDpr = 1;
/** ctx.fillText(text, x, y), recorded in the canvas's labelBoxes. */
export function text(ctx, str, x, y) {
  ctx.fillText(str, x, y);
  if (!written || !str) return;
  const m = ctx.measureText(str), t = ctx.getTransform();
  const l = x - m.actualBoundingBoxLeft, r = x + m.actualBoundingBoxRight, tp = y - m.actualBoundingBoxAscent, bt = y + m.actualBoundingBoxDescent;
  const xs = [], ys = [];
  for (const [px, py] of [[l, tp], [r, tp], [l, bt], [r, bt]]) { xs.push((t.a * px + t.c * py + t.e) / writtenDpr); ys.push((t.b * px + t.d * py + t.f) / writtenDpr); }
  const bx = Math.min(...xs), by = Math.min(...ys);
  written.push({ text: str, x: bx, y: by, w: Math.max(...xs) - bx, h: Math.max(...ys) - by });
}

/** A drawing: { el (figure), canvas, overlay, request(), size(), png(name), describe(nodes) }.
 *  draw(ctx, w, h) paints in CSS pixels. */
export function createPlot(kind, { label, caption, draw, onResize }) {
  const canvas = h('canvas', { 'data-plot': kind, role: 'img', 'aria-label': label, tabindex: '0' });
  const overlay = h('div', { class: 'readout', 'aria-live': 'polite', hidden: true });
  const alt = h('div', { class: 'alt' });
  const altId = 'alt-' + kind;
  alt.id = altId;
  canvas.setAttribute('aria-describedby', altId);
  const stage = h('div', { class: 'stage' }, canvas, overlay);
  const el = h('figure', { class: 'plot plot-' + kind }, stage, h('figcaption', null, caption ? h('p', { text: caption }) : null, alt));
  let w = 0, hgt = 0, dpr = 1, frame = 0;
  // A drawing off screen does no work: a paint asked for then waits until it comes into view
  // (flush() paints at once, for printing and PNG export).
  let onScreen = false, owed = true;

  function paint() {
    cancelAnimationFrame(frame);   // a paint now replaces the one requested for this frame
    frame = 0;
    if (!onScreen) { owed = true; return; }
    owed = false;
    if (!w || !hgt) return;
    const ctx = canvas.getContext('2d');
    applyTheme();
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, hgt);
    ctx.fillStyle = theme.bg;
    ctx.fillRect(0, 0, w, hgt);
    ctx.font = FONT;
    written = [];
    writtenDpr = dpr;
    try { draw(ctx, w, hgt); } finally { canvas.labelBoxes = written; written = null; }
  }
  /** Marks the drawing dirty: it is painted once, at the next animation frame on screen. */
  function request() {
    if (!onScreen) { owed = true; return; }
    if (!frame) frame = requestAnimationFrame(paint);
  }
  new IntersectionObserver(([e]) => {
    onScreen = e.isIntersecting;
    if (onScreen && owed) request();
  }, { rootMargin: '200px 0px' }).observe(canvas);
  function resize() {
    const r = canvas.getBoundingClientRect();
    const nw = Math.round(r.width), nh = Math.round(r.height);
    const nd = window.devicePixelRatio || 1;
    if (nw === w && nh === hgt && nd === dpr) return;
    w = nw; hgt = nh; dpr = nd;
    canvas.width = Math.max(1, Math.round(w * dpr));
    canvas.height = Math.max(1, Math.round(hgt * dpr));
    onResize?.();
    paint();   // resizing clears the canvas: repaint now, not a frame later
  }
  new ResizeObserver(resize).observe(canvas);
  painters.add(paint);
  matchMedia?.('print').addEventListener?.('change', resize);

  return {
    el, canvas, overlay, stage,
    request,
    /** Paints now, on screen or not (before printing or exporting). */
    flush() { const was = onScreen; onScreen = true; resize(); paint(); onScreen = was; },
    size: () => ({ w, h: hgt }),
    describe(...nodes) { alt.replaceChildren(...nodes.flat().filter(Boolean)); },
    png(name) {
      this.flush();
      canvas.toBlob((b) => b && download(b, name), 'image/png');
    },
    /** Shows the readout lines near (x, y) in CSS pixels, or hides it with null. */
    readout(lines, x, y) {
      if (!lines) { overlay.hidden = true; return; }
      overlay.replaceChildren(...lines.map((t) => h('div', { text: t })));
      overlay.hidden = false;
      const left = Math.min(x + 14, Math.max(0, w - overlay.offsetWidth - 4));
      const top = y + 14 + overlay.offsetHeight > hgt ? Math.max(0, y - overlay.offsetHeight - 10) : y + 14;
      overlay.style.left = `${left}px`;
      overlay.style.top = `${top}px`;
    },
  };
}

/** Draws x and y axes with nice ticks for a linear map. sx/sy map data → CSS px. */
export function drawAxes(ctx, { w, h, x0, x1, y0, y1, sx, sy, xUnit, yUnit, box, xStep, yStep }) {
  const xt = xStep ? stepTicks(x0, x1, xStep) : ticks(x0, x1, box.w, 70);
  const yt = yStep ? stepTicks(y0, y1, yStep) : ticks(y0, y1, box.h, 45);
  ctx.save();
  ctx.lineWidth = 1;
  ctx.strokeStyle = GRID;
  ctx.fillStyle = MUTED;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  // Grid lines at every tick; tick labels thinned to every k-th where neighbours would touch
  // (a phone's narrow axis), shifted inside the canvas at its edges, none written off it.
  const xs = xt.values.map((v) => [Math.round(sx(v)) + 0.5, tickLabel(v, xt.step)]);
  const ys = yt.values.map((v) => [Math.round(sy(v)) + 0.5, tickLabel(v, yt.step)]);
  for (const [x] of xs) { ctx.beginPath(); ctx.moveTo(x, box.y); ctx.lineTo(x, box.y + box.h); ctx.stroke(); }
  for (const [y] of ys) { ctx.beginPath(); ctx.moveTo(box.x, y); ctx.lineTo(box.x + box.w, y); ctx.stroke(); }
  const xw = (t) => ctx.measureText(t).width;
  for (const [x, t] of thinned(xs, xw, 6)) {
    const half = xw(t) / 2, at = Math.min(w - 1 - half, Math.max(1 + half, x));
    if (x >= 0 && x <= w) text(ctx, t, at, box.y + box.h + 4);
  }
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const [y, t] of thinned(ys, () => 12, 2)) if (y >= 0 && y <= h) text(ctx, t, box.x - 5, Math.min(h - 7, Math.max(7, y)));
  ctx.strokeStyle = MUTED;
  ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
  // Axis titles: centred under the tick labels when the margin has room, else in the corner.
  ctx.fillStyle = INK;
  ctx.textBaseline = 'bottom';
  const roomBelow = h - (box.y + box.h) >= 34;
  ctx.textAlign = roomBelow ? 'center' : 'left';
  if (xUnit) text(ctx, xUnit, roomBelow ? box.x + box.w / 2 : 2, h - 2);
  if (yUnit) {
    ctx.save();
    ctx.translate(11, box.y + box.h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    text(ctx, yUnit, 0, 0);
    ctx.restore();
  }
  ctx.restore();
}

/** Every k-th of the ticks [[px, text], …] (k = 1, 2, 3, …; the first kept) for the least k at which
 *  kept neighbours, size(text) px long along the axis, stand `gap` px apart. */
export function thinned(ticks, size, gap) {
  const room = (a, b) => Math.abs(b[0] - a[0]) >= (size(a[1]) + size(b[1])) / 2 + gap;
  for (let k = 1; k < ticks.length; k++) {
    const kept = ticks.filter((_, i) => i % k === 0);
    if (kept.every((t, i) => i === 0 || room(kept[i - 1], t))) return kept;
  }
  return ticks.slice(0, 1);
}

function stepTicks(lo, hi, step) {
  const values = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9; v += step) values.push(v);
  return { step, values };
}

/** The central body, to scale (at least a dot of 3 px), at (x, y) with radius r in CSS px: the
 *  Sun amber, any other body blue. A disc is pale (40% opaque) so that an orbit hugging it, a low
 *  orbit around the Earth drawn in the first orbit colour, shows against it; a dot is solid. */
export function centralBody(ctx, x, y, r, sun) {
  ctx.save();
  ctx.globalAlpha = r > 6 ? 0.4 : 1;
  ctx.fillStyle = tone(sun ? '#f59e0b' : '#3b82f6');
  ctx.beginPath();
  ctx.arc(x, y, Math.max(3, r), 0, 2 * Math.PI);
  ctx.fill();
  ctx.restore();
}

/** An arrow from (x0, y0) to (x1, y1) in CSS px. */
export function arrow(ctx, x0, y0, x1, y1, color, width = 2) {
  const a = Math.atan2(y1 - y0, x1 - x0);
  const len = Math.hypot(x1 - x0, y1 - y0);
  const head = Math.min(10, len * 0.4);
  ctx.save();
  ctx.strokeStyle = ctx.fillStyle = tone(color);
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1 - Math.cos(a) * head * 0.7, y1 - Math.sin(a) * head * 0.7);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - head * Math.cos(a - 0.4), y1 - head * Math.sin(a - 0.4));
  ctx.lineTo(x1 - head * Math.cos(a + 0.4), y1 - head * Math.sin(a + 0.4));
  ctx.closePath();
  ctx.fill();
  ctx.restore();
}

/** Text with a halo of the background colour so it stays legible over lines. */
export function label(ctx, str, x, y, color = INK, align = 'left', baseline = 'middle') {
  ctx.save();
  ctx.textAlign = align;
  ctx.textBaseline = baseline;
  ctx.lineWidth = 3;
  ctx.strokeStyle = theme.halo;
  ctx.strokeText(str, x, y);
  ctx.fillStyle = tone(color);
  text(ctx, str, x, y);
  ctx.restore();
}

/** Labels that do not overlap (web/labels.mjs createPlacer) drawn on ctx: place(texts, spots,
 *  color) draws the first of the texts (a label, then its shorter forms) at the first spot
 *  [x, y, align = 'left', anchor] whose box stays inside `frame` ({ x, y, w, h }; none: anywhere)
 *  and overlaps no box placed before, with a leader line from a spot's anchor, and returns false
 *  when none fits; near(texts, ax, ay, color, opts) places around an anchor (labels.mjs around);
 *  put() draws and records one regardless; reserve(box) keeps a box clear. */
export function labelPlacer(ctx, frame = null) {
  const p = createPlacer({ measure: (t) => ctx.measureText(t).width, frame });
  const place = (texts, spots, color) => {
    const at = p.place(texts, spots);
    if (!at) return false;
    if (at.anchor) {
      const [ax, ay] = at.anchor, [bx, by] = nearestPoint(at.box, ax, ay);
      ctx.save();
      ctx.strokeStyle = tone(color);
      ctx.globalAlpha = 0.7;
      ctx.lineWidth = 1;
      ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
      ctx.restore();
    }
    label(ctx, at.text, at.x, at.y, color, at.align);
    return true;
  };
  return {
    boxes: p.boxes, reserve: p.reserve, fits: p.fits,
    put(str, x, y, color, align = 'left') {
      p.put(str, x, y, align);
      label(ctx, str, x, y, color, align);
    },
    place,
    near: (texts, ax, ay, color, opts) => place(texts, around(ax, ay, opts), color),
  };
}

/** A toolbar of buttons: [[text, onclick, ariaLabel?], …]. */
export function toolbar(label, buttons) {
  return h('div', { class: 'toolbar noprint', role: 'toolbar', 'aria-label': label },
    buttons.map(([text, onclick, aria]) => h('button', { type: 'button', class: 'small', text, onclick, 'aria-label': aria ?? null })));
}
