// canvas[data-plot="orbit"]: conics around the central body at the focus, from
// calc.sampleOrbit; periapsis, apoapsis and the position at ν marked from calc.solve outputs.
// Zoom (wheel, pinch, buttons, + and -), pan (drag, arrow keys), fit; hover readout via solve.
import { h } from './dom.mjs';
import { formatNumber } from '../wasm/format.mjs';
import { createPlot, toolbar, COLORS } from './plot.mjs';
import { polarDegrees } from './angle.mjs';
import { createOrbitView } from './orbitview.mjs';
import { orbitPaths, paintOrbits } from './orbitpaint.mjs';
import { pointerInput } from './pointer.mjs';
import { createOrbitControls, orbitSummary } from './orbitcontrols.mjs';

const MARGIN = { l: 62, r: 10, t: 10, b: 24 };
const SAMPLES = 721;

/** app: { calc, preset(), orbits: [{ name, body, def, nu_deg }], lengthUnit(body), lengthChoices(),
 *  catalogueOrbits(body), solveOrbit(o, nu?), changed(), onOrbits() (after every re-solve) } */
export function createOrbitPlot(app) {
  let body = 'earth';
  // The view (web/orbitview.mjs): the world-to-screen map, fit, zoom and pan, without a canvas.
  const V = createOrbitView(MARGIN);
  /** The central body's radius, km: the core's (as solved), else the catalogue's for the body
   *  (calc.bodies()) before any orbit is solved. */
  const bodyRadius = () => data[0]?.res.constants?.radius_km ?? app.body(body).radius_km;
  let data = [];             // [{ orbit, res, pts, color }] for the orbits around `body`
  let pathCache = null;

  const plot = createPlot('orbit', {
    label: 'Orbit drawing',
    caption: 'The central body at the focus, drawn to scale; ● periapsis, ○ apoapsis, ◆ position at the chosen true anomaly, ■ a problem’s given points. Drag to pan, wheel to zoom; on a touch screen one finger scrolls the page and two fingers pan and pinch-zoom the drawing.',
    draw,
    onResize: () => { if (!V.chosen) fit(); },
  });
  const { canvas } = plot;
  const { toScreen, toWorld } = V;
  const layout = () => { const { w, h: ht } = plot.size(); return V.layout(w, ht); };

  /** Fits the view (at the next paint, when the canvas has its size) to every drawn point, or
   *  to a radius (km) about the focus; a radius counts as a chosen view. */
  function fit(radiusKm = 0) {
    V.fit(radiusKm);
    pathCache = null;
    plot.request();
  }
  function moved() {
    pathCache = null;
    plot.request();
    scheduleSave();
  }
  function zoom(factor, px, py) {
    layout();
    if (V.zoom(factor, px, py)) moved();
  }
  function pan(dx, dy) {
    if (V.pan(dx, dy)) moved();
  }
  let saveTimer = 0;
  function scheduleSave() {
    clearTimeout(saveTimer);
    saveTimer = setTimeout(app.changed, 300);
  }

  function draw(ctx, w, ht) {
    layout();
    V.ensure(data.map((d) => d.pts), bodyRadius());
    pathCache ??= orbitPaths(data, toScreen);
    canvas.dataset.labels = JSON.stringify(paintOrbits(ctx, w, ht, { V, body, R: bodyRadius(), unit: app.lengthUnit(body), data, paths: pathCache }));
  }

  // Pointer (web/pointer.mjs): drag pans, two pointers pinch, hover reads out r, ν and altitude.
  const step = 40;
  pointerInput(canvas, {
    drag: pan, zoom, hover, leave: () => plot.readout(null), ready: () => V.view,
    keys: { ArrowLeft: () => pan(step, 0), ArrowRight: () => pan(-step, 0), ArrowUp: () => pan(0, step), ArrowDown: () => pan(0, -step),
      '+': () => zoom(1.25), '=': () => zoom(1.25), '-': () => zoom(0.8), '0': () => { fit(); app.changed(); } },
  });

  function hover(px, py) {
    if (!V.view) return;
    let best = null, bestD = 14 * 14;
    for (const d of data) {
      for (let i = 0; i < d.pts.length; i += 2) {
        const [sx, sy] = toScreen(d.pts[i], d.pts[i + 1]);
        const dd = (sx - px) ** 2 + (sy - py) ** 2;
        if (dd < bestD) { bestD = dd; best = { d, x: d.pts[i], y: d.pts[i + 1] }; }
      }
    }
    if (!best) return plot.readout(null);
    // ν under the cursor: its polar angle about the focus in the perifocal frame (the ray from
    // the focus through the cursor meets the orbit there), not the nearest sample's; r,
    // altitude and v from solve. Past a hyperbola's asymptote, the nearest sample's angle.
    const signed = (nu) => (best.d.res.outputs.e >= 1 && nu > 180 ? nu - 360 : nu);
    const [cx, cy] = toWorld(px, py);
    let nu = polarDegrees(cx, cy);
    let r = app.solveOrbit(best.d.orbit, signed(nu));
    if (!r.ok) { nu = polarDegrees(best.x, best.y); r = app.solveOrbit(best.d.orbit, signed(nu)); }
    if (!r.ok) return plot.readout([best.d.orbit.name, r.error.message], px, py);
    const unit = app.lengthUnit(body);
    const o = r.outputs;
    plot.readout([
      best.d.orbit.name,
      `ν = ${formatNumber(o.nu_deg ?? nu, { digits: 1 })}°`,
      `r = ${formatNumber(o.r_km / unit.factor, { sig: 6 })} ${unit.label}`,
      `altitude = ${formatNumber(o.alt_km / unit.factor, { sig: 6 })} ${unit.label}`,
      `v = ${formatNumber(o.v_kms, { sig: 5 })} km/s`,
    ], px, py);
  }

  // Controls (web/orbitcontrols.mjs): central body, presets, zoom, the orbit list and the add forms.
  const controls = createOrbitControls(app, {
    body: () => body,
    pick: (b) => { setBody(b); app.changed(); },
    add: (o) => { app.orbits.push(o); refresh(); fit(); app.changed(); },
    remove: (o) => { app.orbits.splice(app.orbits.indexOf(o), 1); refresh(); app.changed(); },
    nu: () => refreshSoon(),
  }, toolbar('Orbit drawing', [
    ['Sun: Earth + Halley', () => { showHalley(); app.changed(); }, 'Sun: Earth + Halley (preset: Earth’s orbit and Halley’s comet around the Sun)'],
    ['Zoom in', () => zoom(1.5)], ['Zoom out', () => zoom(1 / 1.5)], ['Fit all', () => { fit(); app.changed(); }],
    ['Save PNG', () => plot.png('apsis-orbits.png')],
  ]));
  plot.el.prepend(controls.el);

  function setBody(b) {
    body = b === 'sun' ? 'sun' : 'earth';
    controls.setBody(body);
    refresh();
    fit();
  }

  /** The Sun preset: the catalogue's Earth and Halley orbits, zoomed to where the comet's path
   *  crosses inside Earth's orbit (the whole of Halley's orbit is one "Fit all" away). */
  function showHalley() {
    for (const o of app.catalogueOrbits('sun')) {
      if (!app.orbits.some((x) => x.body === 'sun' && x.name === o.name)) app.orbits.push(o);
    }
    setBody('sun');
    fit(1.7 * (app.lengthUnit('sun').factor));
  }

  /** Re-solves every orbit (after a change of list, constants or ν) and redraws. */
  function refresh() {
    let k = 0;
    data = [];
    const items = [];
    for (const orbit of app.orbits) {
      if (orbit.body !== body) continue;
      const color = COLORS[k++ % COLORS.length];
      const res = app.solveOrbit(orbit);
      items.push(controls.item(orbit, res, color));
      if (!res.ok) continue;
      const pts = app.calc.sampleOrbit(res.outputs.p_km, res.outputs.e, SAMPLES);
      // Given points (Question 3's two), placed by the core's r at their ν.
      const marks = (orbit.marks ?? []).map((m) => ({ ...m, r: app.solveOrbit(orbit, m.nu_deg).outputs?.r_km })).filter((m) => Number.isFinite(m.r));
      if (pts.length >= 4) data.push({ orbit, res, pts, color, marks });
    }
    controls.items(items);
    pathCache = null;
    describe();
    plot.request();
    app.onOrbits?.();
  }

  let refreshTimer = 0;
  function refreshSoon() {
    cancelAnimationFrame(refreshTimer);
    refreshTimer = requestAnimationFrame(() => { refresh(); app.changed(); });
  }

  function describe() {
    const u = app.lengthUnit(body);
    plot.describe(h('p', { text: `Orbits around the ${body === 'sun' ? 'Sun' : 'Earth'} (lengths in ${u.label}):` }),
      h('ul', null, data.map((d) => h('li', null, `${d.orbit.name}: `, orbitSummary(app, d.orbit, d.res),
        d.marks.map((m) => `; ■ ${m.name} at ν = ${formatNumber(m.nu_deg, { sig: 4 })}°, r = ${formatNumber(m.r / u.factor, { sig: 6 })} ${u.label}`)))));
  }

  return {
    el: plot.el, plot, refresh, fit,
    get body() { return body; },
    setBody, showHalley,
    /** Adds orbits [{ name, def }] around b as "title: name" (title numbered when taken), draws
     *  them and scrolls to the drawing; an error text when b is neither the Earth nor the Sun. */
    addOrbits(title, list, b) {
      if (b !== 'earth' && b !== 'sun') return `The orbit drawing has no ${b}.`;
      let t = title;
      for (let n = 2; app.orbits.some((o) => o.name.startsWith(`${t}:`)); n++) t = `${title} ${n}`;
      app.orbits.push(...list.map((o) => ({ nu_deg: 0, ...o, name: `${t}: ${o.name}`.slice(0, 40), body: b })));
      setBody(b);
      plot.el.scrollIntoView({ behavior: 'smooth', block: 'start' });
      app.changed();
      return '';
    },
    /** Permalink entries: central body and view (centre and scale). */
    stateEntries() {
      const out = body === 'earth' ? [] : [['obody', body]];
      const view = V.view;
      if (view && V.chosen) out.push(['oview', [view.cx, view.cy, view.s].map((v) => formatNumber(v, { sig: 6, shortest: true })).join('~')]);
      return out;
    },
    applyState(map) {
      if (map.has('obody')) setBody(map.get('obody'));
      const v = (map.get('oview') ?? '').split('~').map(Number);
      if (v.length === 3 && V.set(...v)) {
        pathCache = null;
        plot.request();
      }
    },
  };
}
