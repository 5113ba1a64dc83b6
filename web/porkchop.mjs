// canvas[data-plot="porkchop"]: C3, total ΔV or arrival v∞ over windows of departure and
// arrival dates (calc.kernels.porkchop), as filled and labelled contours in a colour-blind-safe
// sequential map (web/contour.mjs), lines of equal time of flight, calendar-date axes, the least
// C3 and least ΔV (transfer.porkchop's refined minima) marked, a hover readout and a click that
// shows the transfer: its arc in the solar view and its departure hyperbola (onPick).
import { h, selectOf } from './dom.mjs';
import { formatNumber } from '../wasm/format.mjs';
import { band, contour, levels, viridis } from './contour.mjs';
import { dateTicks, isoDate, jdOf } from './dates.mjs';
import { createPlot, label, labelPlacer, text, toolbar, GRID, INK, MUTED } from './plot.mjs';

const PLANETS = ['mercury', 'venus', 'earth', 'mars', 'jupiter', 'saturn', 'uranus', 'neptune', 'pluto'];
const NAME = (id) => id.charAt(0).toUpperCase() + id.slice(1);
// [id, label, from, to, departure window, arrival window, a mission flown in it]
export const PRESETS = [
  ['mars2005', 'Mars 2005 (MRO)', 'earth', 'mars', ['2005-06-20', '2005-11-07'], ['2005-12-01', '2006-12-31'],
    { name: 'MRO', dep: '2005-08-12', arr: '2006-03-10', text: 'The Mars Reconnaissance Orbiter left on 2005-08-12 and arrived on 2006-03-10.' }],
  ['mars2020', 'Mars 2020', 'earth', 'mars', ['2020-05-01', '2020-09-30'], ['2020-12-01', '2021-09-30'],
    { name: 'Perseverance', dep: '2020-07-30', arr: '2021-02-18', text: 'Perseverance (Mars 2020) left on 2020-07-30 and landed on 2021-02-18.' }],
  ['venus2026', 'Venus 2026', 'earth', 'venus', ['2026-05-01', '2026-11-30'], ['2026-09-01', '2027-06-30'], null],
];
// [key, label, unit, the span of the contours above the least value]
const QUANTITIES = [['c3', 'C3 at departure', 'km²/s²', 30], ['dv', 'Total ΔV', 'km/s', 3], ['vinf_arr', 'Arrival v∞', 'km/s', 4]];
const GRIDS = [50, 100, 200, 300];
const M = { l: 86, r: 12, t: 12, b: 40 };
const DEFAULTS = { from: 'earth', to: 'mars', d0: PRESETS[0][4][0], d1: PRESETS[0][4][1], a0: PRESETS[0][5][0], a1: PRESETS[0][5][1], n: '200', z: 'c3' };
const KEYS = { from: 'pkfrom', to: 'pkto', d0: 'pkd0', d1: 'pkd1', a0: 'pka0', a1: 'pka1', n: 'pkn', z: 'pkz' };
const f = (v, sig = 4) => formatNumber(v, { sig });

/** page: the shell's context (web/parts.mjs); onPick({ from, to, dep, arr, c3, alt1 }) shows a transfer. */
export function createPorkchop(page, onPick) {
  const { calc } = page;
  const s = { ...DEFAULTS };
  let grid = null, out = null, view = null, best = null, pick = null, flown = null, error = '', dirty = true, refine = true;

  const plot = createPlot('porkchop', {
    label: 'Porkchop plot: the chosen quantity over departure and arrival dates',
    caption: 'x: departure date, y: arrival date; contours of the quantity chosen (darker is less), dashed lines of equal time of flight, ★ the least C3 and ◆ the least ΔV. Hover for a cell; click one to see its transfer.',
    draw,
  });
  const { canvas } = plot;
  const menu = (key, options, label) => {
    const el = selectOf(options, s[key], { 'aria-label': label });
    el.addEventListener('change', () => set(key, el.value, true));
    return el;
  };
  const planets = PLANETS.map((p) => [p, NAME(p)]);
  const fields = {
    from: menu('from', planets, 'Departure planet'), to: menu('to', planets, 'Target planet'),
    n: menu('n', GRIDS.map((g) => [String(g), `${g} × ${g}`]), 'Grid size'), z: menu('z', QUANTITIES.map((q) => [q[0], q[1]]), 'Quantity drawn'),
  };
  for (const k of ['d0', 'd1', 'a0', 'a1']) {
    const what = { d0: 'Departure window opens', d1: 'Departure window closes', a0: 'Arrival window opens', a1: 'Arrival window closes' }[k];
    fields[k] = h('input', { type: 'date', value: s[k], 'aria-label': what, required: true });
    fields[k].addEventListener('input', () => set(k, fields[k].value, false));
    fields[k].addEventListener('change', () => set(k, fields[k].value, true));
  }
  // Sliders that move a whole window by days while dragged (the grid redraws as they move).
  const slide = (lo, hi, what) => {
    const el = h('input', { type: 'range', min: -365, max: 365, step: 1, value: 0, 'aria-label': `Move the ${what} window (days)` });
    let from = null;
    el.addEventListener('pointerdown', () => { from = null; });
    el.addEventListener('input', () => {
      from ??= [jdOf(s[lo]), jdOf(s[hi])];
      if (!Number.isFinite(from[0] + from[1])) return;
      setDates(lo, hi, from[0] + +el.value, from[1] + +el.value, false);
    });
    el.addEventListener('change', () => { from = null; el.value = 0; set(lo, s[lo], true); });
    return el;
  };
  const err = h('p', { class: 'error', role: 'alert', hidden: true });
  const mission = h('p', { class: 'note' });
  const presetButtons = PRESETS.map(([id, text]) => [text, () => preset(id), `Preset: ${text}`]);
  plot.el.prepend(h('div', { class: 'plot-controls noprint' },
    h('div', null, h('span', { text: 'From ' }), fields.from, h('span', { text: ' to ' }), fields.to, ' ', fields.z, ' ', fields.n),
    h('div', null, h('span', { text: 'Departure ' }), fields.d0, ' – ', fields.d1, ' ', slide('d0', 'd1', 'departure')),
    h('div', null, h('span', { text: 'Arrival ' }), fields.a0, ' – ', fields.a1, ' ', slide('a0', 'a1', 'arrival')),
    toolbar('Porkchop presets', [...presetButtons, ['PNG', () => plot.png('apsis-porkchop.png'), 'Save the porkchop plot as PNG']]), err, mission));

  function setDates(lo, hi, j0, j1, commit) {
    s[lo] = fields[lo].value = isoDate(j0);
    s[hi] = fields[hi].value = isoDate(j1);
    changed(commit);
  }
  function set(key, value, commit) {
    s[key] = value;
    if (fields[key].value !== value) fields[key].value = value;
    changed(commit);
  }
  function changed(commit) {
    dirty = true;
    refine = refine || commit;
    pick = null;
    plot.request();
    if (commit) page.changed?.();
  }
  function preset(id) {
    const p = PRESETS.find((x) => x[0] === id);
    Object.assign(s, { from: p[2], to: p[3], d0: p[4][0], d1: p[4][1], a0: p[5][0], a1: p[5][1] });
    for (const k of ['from', 'to', 'd0', 'd1', 'a0', 'a1']) fields[k].value = s[k];
    changed(true);
  }
  const inputs = () => ({ from: s.from, to: s.to, dep_start: s.d0, dep_end: s.d1, arr_start: s.a0, arr_end: s.a1, steps: +s.n });

  /** The grid of the current inputs (at most once a frame); an error is the core's message. */
  function compute() {
    dirty = false;
    const j = [s.d0, s.d1, s.a0, s.a1].map(jdOf);
    // A mission flown in the window (ISO dates compare as text).
    flown = PRESETS.map((x) => x[6] && x[2] === s.from && x[3] === s.to && s.d0 <= x[6].dep && x[6].dep <= s.d1 && s.a0 <= x[6].arr && x[6].arr <= s.a1 ? x[6] : null).find(Boolean) ?? null;
    mission.textContent = flown?.text ?? '';
    // The core's checks (dates, windows, planets) on a 2 × 2 grid: its message, as text, on failure.
    const check = !j.every(Number.isFinite) || j[1] < j[0] || j[3] < j[2] || j[3] <= j[0] || s.from === s.to;
    if (check) {
      const r = calc.solve('transfer.porkchop', { ...inputs(), steps: 2 });
      if (!r.ok) return fail(r.error.message);
    }
    const n = +s.n, nodes = (a, b) => Float64Array.from({ length: n }, (_, k) => (k === n - 1 ? b : a + (k * (b - a)) / (n - 1)));
    const g = calc.kernels.porkchop({ from: s.from, to: s.to, dep_jd: nodes(j[0], j[1]), arr_jd: nodes(j[2], j[3]), alt1_km: 300 }, out);
    if (!g.ok) return fail(g.error.message);
    out = g;
    error = '';
    err.hidden = true;
    grid = { n, j, g };
    // The least C3 and ΔV: transfer.porkchop's, refined between the nodes, once the inputs are
    // set; while a slider moves, the grid's best nodes.
    best = null;
    if (refine) {
      refine = false;
      const r = calc.solve('transfer.porkchop', inputs());
      if (r.ok) best = r.outputs;
    }
    if (!best) {
      const at = (v) => { let k = -1; for (let q = 0; q < v.length; q++) if (v[q] < (v[k] ?? Infinity)) k = q; return k; };
      const node = (k) => [j[0] + (Math.floor(k / n) * (j[1] - j[0])) / (n - 1), j[2] + ((k % n) * (j[3] - j[2])) / (n - 1)];
      const c = at(g.c3), d = at(g.dv), [cd, ca] = node(c), [dd, da] = node(d);
      best = { c3_min_km2s2: g.c3[c], c3_dep_jd: cd, c3_arr_jd: ca, c3_tof_days: ca - cd, dv_min_kms: g.dv[d], dv_dep_jd: dd, dv_arr_jd: da, grid: true };
    }
    view = layer();
  }
  function fail(message) {
    error = message;
    err.textContent = message;
    err.hidden = false;
    grid = view = null;
    plot.describe(h('p', { text: `No porkchop is drawn: ${message}` }));
  }

  /** The quantity drawn, arrival along the rows (z[row · n + col], col the departure), its
   *  levels and the banded image (one pixel a cell). */
  function layer() {
    const { n, g } = grid, q = QUANTITIES.find((x) => x[0] === s.z), src = g[s.z];
    const z = new Float64Array(n * n);
    let lo = Infinity;
    for (let i = 0; i < n; i++) for (let k = 0; k < n; k++) { const v = src[i * n + k]; z[k * n + i] = v; if (v < lo) lo = v; }
    const lv = levels(lo, lo + q[3], 10);
    const img = new ImageData(n, n), px = img.data;
    for (let r = 0; r < n; r++) {
      for (let c = 0; c < n; c++) {
        const v = z[r * n + c], b = Number.isNaN(v) ? lv.length : band(v, lv), o = 4 * ((n - 1 - r) * n + c);
        if (b >= lv.length) continue;   // above the last level, or no transfer: left clear
        const [R, G, B] = viridis(b / Math.max(1, lv.length - 1));
        px[o] = R; px[o + 1] = G; px[o + 2] = B; px[o + 3] = 255;
      }
    }
    const off = document.createElement('canvas');
    off.width = off.height = n;
    off.getContext('2d').putImageData(img, 0, 0);
    const lines = lv.map((v) => [v, contour(z, n, n, v)]);
    describe(q, lo);
    return { q, z, lv, off, lines, lo };
  }
  function describe(q, lo) {
    const c = best, at = (d, a) => `departing ${isoDate(d)}, arriving ${isoDate(a)}`;
    plot.describe(h('p', { text: `${q[1]} (${q[2]}) from ${NAME(s.from)} to ${NAME(s.to)}, departures ${s.d0} to ${s.d1}, arrivals ${s.a0} to ${s.a1}, on a ${grid.n} × ${grid.n} grid; least on the grid ${f(lo)} ${q[2]}.` }),
      c ? h('p', { text: `Least C3 ${f(c.c3_min_km2s2)} km²/s² ${at(c.c3_dep_jd, c.c3_arr_jd)} (${f(c.c3_tof_days, 3)} days); least total ΔV ${f(c.dv_min_kms)} km/s ${at(c.dv_dep_jd, c.dv_arr_jd)}.` }) : null);
  }

  let box, X, Y;
  function draw(ctx, w, hh) {
    if (dirty) compute();
    canvas.dataset.state = error ? 'error' : grid ? 'drawn' : 'empty';
    if (!view) { label(ctx, error ? 'No transfer drawn: see the message above.' : '…', 12, 20, MUTED); return; }
    const { j } = grid;
    box = { x: M.l, y: M.t, w: Math.max(40, w - M.l - M.r), h: Math.max(40, hh - M.t - M.b) };
    X = (d) => box.x + ((d - j[0]) / (j[1] - j[0] || 1)) * box.w;
    Y = (a) => box.y + box.h - ((a - j[2]) / (j[3] - j[2] || 1)) * box.h;
    ctx.imageSmoothingEnabled = true;   // each cell a pixel: drawn up smooth, the bands' edges soft under the contour lines
    ctx.drawImage(view.off, box.x, box.y, box.w, box.h);
    // Contour lines, every level labelled once where it has room; cells are grid steps.
    const cx = (i) => box.x + (i / (grid.n - 1)) * box.w, cy = (r) => box.y + box.h - (r / (grid.n - 1)) * box.h;
    const labels = labelPlacer(ctx, box);
    labels.reserve(legendBox(ctx));   // drawn last, over the lines; no label under it
    ctx.lineWidth = 1;
    ctx.strokeStyle = INK;
    ctx.globalAlpha = 0.55;
    const spots = [];
    for (const [v, seg] of view.lines) {
      ctx.beginPath();
      for (let k = 0; k < seg.length; k += 4) { ctx.moveTo(cx(seg[k]), cy(seg[k + 1])); ctx.lineTo(cx(seg[k + 2]), cy(seg[k + 3])); }
      ctx.stroke();
      if (seg.length) spots.push([v, seg]);
    }
    ctx.globalAlpha = 1;
    // Time of flight: arrival = departure + T, straight lines across the box.
    const span = j[3] - j[0], step = [20, 50, 100, 200, 500].find((t) => span / t <= 8) ?? 1000;
    ctx.save();
    ctx.beginPath(); ctx.rect(box.x, box.y, box.w, box.h); ctx.clip();
    ctx.setLineDash([5, 4]); ctx.strokeStyle = MUTED;
    for (let t = step; t <= span; t += step) {
      ctx.beginPath(); ctx.moveTo(X(j[0]), Y(j[0] + t)); ctx.lineTo(X(j[1]), Y(j[1] + t)); ctx.stroke();
    }
    ctx.restore();
    for (let t = step; t <= span; t += step) {
      const d = Math.min(j[1], Math.max(j[0], j[3] - t)), a = d + t;   // on the top edge, or the right one
      if (a >= j[2] && a <= j[3]) labels.place(`${t} d`, [[X(d) + 3, Y(a) + 9], [X(d) - 3, Y(a) + 9, 'right']], MUTED);
    }
    for (const [v, seg] of spots) {
      const k = 4 * Math.floor(seg.length / 8);
      labels.place(f(v, 3), [[cx(seg[k]) + 2, cy(seg[k + 1])], [cx(seg[k]) - 2, cy(seg[k + 1]), 'right']], INK);
    }
    axes(ctx);
    // The least C3 and least ΔV (refined), the mission flown, the cell picked.
    const mark = (d, a, glyph, text) => {
      if (!(d >= j[0] && d <= j[1] && a >= j[2] && a <= j[3])) return;
      label(ctx, glyph, X(d), Y(a), INK, 'center');
      labels.place(text, [[X(d) + 9, Y(a) - 10], [X(d) - 9, Y(a) - 10, 'right'], [X(d) + 9, Y(a) + 12]], INK);
    };
    if (best) {
      const on = best.grid ? ' (grid)' : '', c3 = `least C3 ${f(best.c3_min_km2s2)}`, dv = `least ΔV ${f(best.dv_min_kms)}`;
      // Without a capture burn the least ΔV is the least C3's transfer: one mark, one label.
      const same = Math.hypot(X(best.c3_dep_jd) - X(best.dv_dep_jd), Y(best.c3_arr_jd) - Y(best.dv_arr_jd)) < 6;
      mark(best.c3_dep_jd, best.c3_arr_jd, '★', same ? `${c3}, ${dv}${on}` : c3 + on);
      if (!same) mark(best.dv_dep_jd, best.dv_arr_jd, '◆', dv + on);
    }
    if (flown) mark(jdOf(flown.dep), jdOf(flown.arr), '✕', flown.name);
    if (pick) { ctx.strokeStyle = INK; ctx.lineWidth = 2; ctx.beginPath(); ctx.arc(X(pick.dep), Y(pick.arr), 7, 0, 7); ctx.stroke(); }
    legend(ctx);
  }
  function axes(ctx) {
    ctx.save();
    ctx.strokeStyle = GRID; ctx.fillStyle = MUTED; ctx.lineWidth = 1;
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    for (const [d, t] of dateTicks(grid.j[0], grid.j[1], Math.max(2, box.w / 80))) {
      const x = Math.round(X(d)) + 0.5;
      ctx.beginPath(); ctx.moveTo(x, box.y + box.h); ctx.lineTo(x, box.y + box.h + 4); ctx.stroke();
      text(ctx, t, x, box.y + box.h + 6);
    }
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    for (const [a, t] of dateTicks(grid.j[2], grid.j[3], Math.max(2, box.h / 40))) {
      const y = Math.round(Y(a)) + 0.5;
      ctx.beginPath(); ctx.moveTo(box.x - 4, y); ctx.lineTo(box.x, y); ctx.stroke();
      text(ctx, t, box.x - 6, y);
    }
    ctx.strokeStyle = MUTED;
    ctx.strokeRect(box.x + 0.5, box.y + 0.5, box.w, box.h);
    ctx.fillStyle = INK; ctx.textAlign = 'center'; ctx.textBaseline = 'bottom';
    text(ctx, `departure from ${NAME(s.from)}`, box.x + box.w / 2, box.y + box.h + 38);
    ctx.translate(12, box.y + box.h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    text(ctx, `arrival at ${NAME(s.to)}`, 0, 0);
    ctx.restore();
  }
  const legendText = () => `${view.q[1]}, ${view.q[2]}: ${f(view.lv[0], 3)} … ${f(view.lv.at(-1), 3)}`;
  /** The legend's box: its colour bar and the text under it, right-aligned at the bar's end. */
  function legendBox(ctx) {
    const wd = Math.min(180, box.w / 3), tw = ctx.measureText(legendText()).width, right = box.x + box.w - 6;
    return { x: Math.min(right - wd, right - tw) - 2, y: box.y + 4, w: Math.max(wd, tw) + 4, h: 28 };
  }
  function legend(ctx) {
    const { lv } = view, wd = Math.min(180, box.w / 3), x0 = box.x + box.w - wd - 6, y0 = box.y + 6;
    lv.forEach((v, k) => {
      const [R, G, B] = viridis(k / Math.max(1, lv.length - 1));
      ctx.fillStyle = `rgb(${R},${G},${B})`;
      ctx.fillRect(x0 + (k * wd) / lv.length, y0, wd / lv.length + 0.5, 8);
    });
    label(ctx, legendText(), x0 + wd, y0 + 18, INK, 'right');
  }

  // Hover: the nearest node's values; click: that transfer.
  const nodeAt = (e) => {
    if (!view || !box) return null;
    const n = grid.n, i = Math.round(((e.offsetX - box.x) / box.w) * (n - 1)), r = Math.round(((box.y + box.h - e.offsetY) / box.h) * (n - 1));
    if (i < 0 || r < 0 || i >= n || r >= n) return null;
    const k = i * n + r, g = grid.g, lerp = (a, b, t) => a + ((b - a) * t) / (n - 1);
    return { k, dep: lerp(grid.j[0], grid.j[1], i), arr: lerp(grid.j[2], grid.j[3], r), c3: g.c3[k], vinf: g.vinf_arr[k], dv: g.dv[k], tof: g.tof_days[k] };
  };
  canvas.addEventListener('pointermove', (e) => {
    const c = nodeAt(e);
    if (!c) return plot.readout(null);
    plot.readout([`Depart ${isoDate(c.dep)}, arrive ${isoDate(c.arr)}`, `Time of flight ${f(c.tof, 4)} days`,
      Number.isNaN(c.c3) ? 'No transfer: arrival before departure' : `C3 ${f(c.c3)} km²/s², v∞ at arrival ${f(c.vinf)} km/s, ΔV ${f(c.dv)} km/s`], e.offsetX, e.offsetY);
  });
  canvas.addEventListener('pointerleave', () => plot.readout(null));
  canvas.addEventListener('click', (e) => {
    const c = nodeAt(e);
    if (!c || Number.isNaN(c.c3)) return;
    pick = c;
    canvas.dataset.picked = `${isoDate(c.dep)} ${isoDate(c.arr)}`;
    plot.request();
    onPick?.({ from: s.from, to: s.to, dep: c.dep, arr: c.arr, c3: c.c3, alt1: 300 });
  });

  return {
    el: plot.el, plot,
    stateEntries: () => Object.entries(KEYS).filter(([k]) => s[k] !== DEFAULTS[k]).map(([k, key]) => [key, s[k]]),
    applyState(map) {
      for (const [k, key] of Object.entries(KEYS)) if (map.has(key)) { s[k] = String(map.get(key)); fields[k].value = s[k]; }
      changed(false);
    },
    print: () => plot.flush(),
  };
}
