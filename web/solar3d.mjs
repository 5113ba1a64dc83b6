// canvas[data-plot="solar"]: the planets and five small bodies in 3D (orthographic, heliocentric
// ecliptic J2000), from calc.kernels.solarOrbit / solarPositions / earthDistances
// (core/astro/ephemeris.hpp); the Earth–Halley MOID from calc.solve('orbit.moid'); below it the
// Earth–Halley distance over the 1986 apparition (canvas[data-plot="solar-distance"]).
// Question 4's answer in words, and the real-element rows of the orbit results table.
// The camera is solarcamera.mjs, the paint solarpaint.mjs, the date and playback controls
// solarcontrols.mjs, the pointer pointer.mjs.
import { h } from './dom.mjs';
import { formatNumber } from '../wasm/format.mjs';
import { isoDate as iso } from './dates.mjs';
import { createPlot, toolbar } from './plot.mjs';
import { dataTable } from './table.mjs';
import { createCamera, advance } from './solarcamera.mjs';
import { paintSolar, paintDistance, au } from './solarpaint.mjs';
import { createSolarControls } from './solarcontrols.mjs';
import { pointerInput } from './pointer.mjs';

// The bodies drawn and their colours: Standish's Table 1 planets, then five JPL Small-Body
// Database orbits with their short designations. A planet's name is the catalogue's
// (calc.bodies()); a body the core's ephemeris does not list (orbit.ephemeris' orbit choices) is
// left out.
const DRAWN = [['mercury', '#a16207'], ['venus', '#be185d'], ['earth', '#1f5fbf'], ['mars', '#b91c1c'], ['jupiter', '#c2410c'],
  ['saturn', '#a16207'], ['uranus', '#0e7490'], ['neptune', '#1f5fbf'], ['halley', '#7c3aed', '1P/Halley'], ['encke', '#15803d', '2P/Encke'],
  ['67p', '#0e7490', '67P'], ['apophis', '#b91c1c', 'Apophis'], ['eros', '#be185d', 'Eros']];
const N = 256, TRAIL = 48;
// The slider spans Standish's Table 1, 1800–2050 (kTable1FirstJd/kTable1EndJd, core/astro/ephemeris.hpp).
const JD0 = 2378496.5, JD1 = 2470171.5;

/** The Earth–Halley distance sampled daily over the apparition, its minimum refined on a 0.005-day
 *  grid about the smallest sample: { jds, d, jd, min } (JD TDB, au), all from the core. */
function closestApproach(calc) {
  const jds = Float64Array.from({ length: 430 }, (_, k) => 2446247.5 + k);   // 1985-07-01 …
  const d = calc.kernels.earthDistances('halley', jds);
  let k = 0;
  for (let i = 1; i < d.length; i++) if (d[i] < d[k]) k = i;
  const fine = Float64Array.from({ length: 401 }, (_, i) => jds[k] - 1 + i * 0.005);
  const f = calc.kernels.earthDistances('halley', fine);
  let j = 0;
  for (let i = 1; i < f.length; i++) if (f[i] < f[j]) j = i;
  return { jds, d, jd: fine[j], min: f[j] };
}

/** app: { calc, units }. Returns { el, answer, table, plot, state } */
export function createSolarView(app) {
  const { calc } = app;
  const auKm = app.units.length.find((u) => /^au$/i.test(u.id)).factor;
  const planets = new Map(calc.bodies().map((b) => [b.id, b.name]));
  const known = new Set(calc.problems().find((p) => p.id === 'orbit.ephemeris')?.inputs.find((i) => i.key === 'orbit')?.choices ?? []);
  // [id, label, colour, small]: small bodies get a smaller dot; the Earth's orbit lies in the ecliptic (no nodes).
  const BODIES = DRAWN.filter(([id]) => known.has(id)).map(([id, color, short]) => [id, short ?? planets.get(id) ?? id, color, !planets.has(id)]);
  const IDS = BODIES.map((b) => b[0]);
  const EARTH = IDS.indexOf('earth');
  const ca = closestApproach(calc);
  const halley = calc.kernels.solarElements('halley', ca.jd);
  // The Earth's elements at the epoch of Halley's solution (tests/fixtures/moid.csv, halley-earth).
  const moid = calc.solve('orbit.moid', { orbit1: 'earth', orbit2: 'halley', jd: halley[6] });
  let jd = 2446531.5, paths = null, pathJd = NaN, pos = null, trails = [], bad = null;
  let playing = false, visible = true, last = 0, frames = 0, altAt = 0;
  let transfer = null;   // a porkchop cell's arc (showTransfer): { arc (au, xyz), end, text }
  const cam = createCamera();

  const plot = createPlot('solar', {
    label: 'The solar system in 3D: planets, five small bodies and the Earth–Halley MOID',
    caption: 'Heliocentric ecliptic J2000, orthographic. Solid above the ecliptic, dashed below; ▲ ascending and ▼ descending node. Drag to rotate, wheel to zoom, arrow keys and + − too; on a touch screen one finger scrolls the page and two fingers rotate and pinch-zoom.',
    draw, onResize: () => { cam.scale = 0; },
  });
  const chart = createPlot('solar-distance', { label: 'Distance from the Earth to 1P/Halley, 1985–1986', draw: (ctx, w, hh) => paintDistance(ctx, w, hh, ca, jd) });
  const { canvas } = plot;

  // Controls: the date (text, read by the core), a slider, play/pause and the speed.
  const controls = createSolarControls(jd, [JD0, JD1], { date: setDate, jd: (t) => setJd(t), play: () => setPlaying(!playing) },
    toolbar('Solar view', [['View from the ecliptic pole', () => view(0, 0)], ['Edge-on', () => view(cam.yaw, Math.PI / 2)],
      ['+', () => zoom(1.25), 'Zoom the solar view in'], ['−', () => zoom(0.8), 'Zoom the solar view out'], ['PNG', () => plot.png('apsis-solar.png'), 'Save the solar view as PNG']]));
  plot.el.prepend(controls.el);

  function setDate(text) {
    const r = calc.solve('orbit.ephemeris', { orbit: 'earth', utc: text.trim() });
    if (!r.ok) return fail(`Date (UTC): ${r.error.message}`);
    setJd(r.outputs.jd, r.warnings);
  }
  function fail(message) {
    bad = message;
    controls.error(message);
    setPlaying(false);
    plot.describe(h('p', { text: `No positions are drawn: ${message}` }));
    plot.request();
  }
  function setJd(t, warnings = []) {
    bad = null;
    controls.error(null);
    controls.note(warnings.map((w) => w.message ?? w).join(' '));
    trails = [];
    jd = t;
    update(true);
  }
  function update(describe) {
    if (!(Math.abs(jd - pathJd) < 365)) {
      paths = IDS.map((id) => calc.kernels.solarOrbit(id, jd, N));
      pathJd = jd;
    }
    pos = calc.kernels.solarPositions(IDS, jd);
    trails.push(pos);
    if (trails.length > TRAIL) trails.shift();
    canvas.dataset.jd = jd;
    plot.request();
    // The text alternative, the date field and the chart's date line follow every 30th frame while
    // playing: writing the form controls each frame halved the frame rate (bench/solar.mjs).
    if (describe) sync();
  }
  function sync() {
    controls.show(jd);
    alt();
    chart.request();
  }
  function alt() {
    plot.describe(h('p', { text: `Positions on ${iso(jd)} (JD ${formatNumber(jd, { digits: 2 })}), x, y, z in au, heliocentric ecliptic J2000; sizes not to scale:` }),
      h('ul', null, BODIES.map(([, name], k) => h('li', { text: `${name}: ${[0, 1, 2].map((j) => formatNumber(pos[3 * k + j], { digits: 3 })).join(', ')} au` }))),
      moid.ok ? h('p', { text: `MOID Earth–Halley: ${au(moid.outputs.moid_au)}, drawn as a segment.` }) : null);
  }

  // Animation: advanced in the paint itself, so each frame costs one paint and one core call.
  const running = () => playing && visible && !document.hidden && !bad;
  function setPlaying(on) {
    playing = on;
    controls.playing(on);
    last = 0;
    if (!on && pos) sync();
    plot.request();
  }
  addEventListener('beforeprint', () => { plot.flush(); chart.flush(); });
  new IntersectionObserver(([e]) => { visible = e.isIntersecting; last = 0; plot.request(); }).observe(canvas);
  document.addEventListener('visibilitychange', () => { last = 0; plot.request(); });

  function draw(ctx, w, hh) {
    if (running()) {
      const now = performance.now();
      if (last) {
        const next = advance(jd, controls.speed(), now - last, JD1);
        jd = next.jd;
        if (next.ended) setPlaying(false);
        update(++altAt % 30 === 0);
      }
      last = now;
      canvas.dataset.frames = ++frames;
    }
    paintSolar(ctx, w, hh, { P: cam.frame(w, hh), scale: cam.scale, jd, bodies: BODIES, paths, n: N, earth: EARTH, pos, trails, moid, auKm, transfer, bad });
    if (running()) plot.request();
  }
  chart.describe(h('p', { text: `Distance from the Earth to 1P/Halley, ${iso(ca.jds[0])} to ${iso(ca.jds[ca.jds.length - 1])}: closest ${au(ca.min)} on ${iso(ca.jd)}.` }));

  // Drag rotates (mouse); two fingers rotate and pinch-zoom; one finger is the page's (pointer.mjs).
  const turn = (dy, dp) => view(cam.yaw + dy, cam.pitch + dp);
  pointerInput(canvas, {
    drag: (dx, dy) => turn(-dx * 0.01, -dy * 0.01), zoom: (f) => zoom(f),
    keys: { ArrowLeft: () => turn(-0.1, 0), ArrowRight: () => turn(0.1, 0), ArrowUp: () => turn(0, -0.1), ArrowDown: () => turn(0, 0.1),
      '+': () => zoom(1.25), '=': () => zoom(1.25), '-': () => zoom(0.8) },
  });
  function view(y, p) { cam.turn(y, p); plot.request(); }
  function zoom(f) { cam.zoom(f); plot.request(); }

  // Question 4 in words: the ascending or descending node is the one nearer Halley's closest point
  // (argument of latitude ω + ν, Curtis 4th ed. §4.4).
  let answer = 'The orbits’ closest approach could not be computed: ' + (moid.ok ? '' : moid.error.message);
  if (moid.ok && halley.length) {
    const o = moid.outputs, u = ((halley[4] + o.nu2_deg) * Math.PI) / 180;
    answer = `In 3D, with JPL’s elements, the orbits come within ${au(o.moid_au)} (${formatNumber(o.moid_km / 1e6, { sig: 4 })} million km) near Halley’s ${Math.cos(u) > 0 ? 'ascending' : 'descending'} node; in 1986 the comet itself passed no closer than ${au(ca.min)} to the Earth (on ${iso(ca.jd)}).`;
  }

  // The switch between the homework's planar picture (the orbit drawing, moved here) and this view.
  const real = h('div', null, plot.el, chart.el), spot = document.createComment('orbit drawing');
  const planar = h('div', { hidden: true });
  const swap = h('button', { type: 'button', class: 'small noprint', text: 'Show the homework’s planar picture', 'aria-pressed': 'false', onclick: () => {
    const on = planar.hidden;
    if (on) { app.planar.el.replaceWith(spot); planar.append(app.planar.el); app.planar.setBody('sun'); setPlaying(false); } else spot.replaceWith(app.planar.el);
    planar.hidden = !on; real.hidden = on;
    swap.textContent = on ? 'Show the real geometry (3D)' : 'Show the homework’s planar picture';
    swap.setAttribute('aria-pressed', String(on));
  } });
  /** A transfer from planet `from` at JD dep to `to` at JD arr (a porkchop cell): the date moves
   *  to the departure and the arc is drawn (the prograde Lambert arc, calc.kernels.lambert, flown
   *  by calc.kernels.propagate), ending at the target's place on the arrival date. */
  function showTransfer({ from, to, dep, arr }) {
    const mu = calc.presets()[0].constants.mu_sun_km3s2, tof = (arr - dep) * 86400;
    const r1 = calc.kernels.solarPositions([from], dep).map((x) => x * auKm), r2 = calc.kernels.solarPositions([to], arr).map((x) => x * auKm);
    const v = calc.kernels.lambert(r1, r2, [tof], mu);
    const n = 120, st = new Float64Array(6 * n), dts = new Float64Array(n);
    for (let k = 0; k < n; k++) { st.set([...r1, ...v.subarray(0, 3)], 6 * k); dts[k] = (k * tof) / (n - 1); }
    const out = calc.kernels.propagate(st, dts, mu), arc = new Float64Array(3 * n);
    for (let k = 0; k < n; k++) for (let j = 0; j < 3; j++) arc[3 * k + j] = out[6 * k + j] / auKm;
    transfer = { arc, end: r2.map((x) => x / auKm), text: `arrives ${iso(arr)}` };
    canvas.dataset.transfer = `${from} ${iso(dep)} → ${to} ${iso(arr)}`;
    setPlaying(false);
    setJd(dep);
  }
  update(true);
  return { el: h('div', null, h('p', { class: 'q4-answer', text: answer }), swap, real, planar), view: real, answer, plot, chart, setDate, setPlaying, showTransfer, table: () => realElementsTable(calc, moid) };
}

/** The orbit results' real-element rows: the Earth (Table 1 at J2000) and 1P/Halley (JPL#75 at its epoch). */
function realElementsTable(calc, moid) {
  const columns = [{ key: 'name', label: 'Orbit' }, ...[['a', 'au'], ['e', ''], ['i', 'deg'], ['Ω', 'deg'], ['ω', 'deg'], ['Epoch', 'JD (TDB)'], ['MOID with Earth', 'au']]
    .map(([label, unit]) => ({ key: label, label, unit, numeric: true, jd: label === 'Epoch' }))];
  const t = dataTable({ name: 'orbits-real', caption: 'Real elements (heliocentric ecliptic J2000)', columns });
  t.setRows([['earth', 'Earth (JPL Table 1)', '—'], ['halley', '1P/Halley (JPL#75)', moid.ok ? formatNumber(moid.outputs.moid_au, { digits: 7 }) : '—']].map(([id, name, m]) => {
    const el = calc.kernels.solarElements(id, 2451545);
    const ep = calc.kernels.solarElements(id, el[6]);
    return { cells: [name, ...[...ep.slice(0, 5)].map((v, i) => formatNumber(v, { digits: i === 1 ? 7 : 5 })), formatNumber(el[6], { digits: 1 }), m] };
  }));
  return t;
}
