// canvas[data-plot="transfer"]: the Transfers section's drawing. For transfer.hohmann and
// transfer.bielliptic, the circular orbits and the transfer legs (calc.sampleOrbit of the p and e
// orbit.shape gives for each pair of apsides) with each burn's ΔV as an arrow; for orbit.lambert
// and orbit.propagate, the arc flown (calc.kernels.propagate from the start state) in its own
// plane with both velocity vectors. The central body at the focus, to scale.
import { h, selectOf } from './dom.mjs';
import { formatNumber } from '../wasm/format.mjs';
import { inWords } from './words.mjs';
import { createPlot, drawAxes, arrow, label, labelPlacer, toolbar, tone, centralBody, isDark, paper, COLORS, INK, MUTED } from './plot.mjs';
import { polarDegrees } from './angle.mjs';

/** The panels the drawing draws: [problem id, title]. */
export const KINDS = [['transfer.hohmann', 'Hohmann transfer'], ['transfer.bielliptic', 'Bi-elliptic transfer'], ['orbit.lambert', 'Lambert arc'], ['orbit.propagate', 'Propagated arc']];
const N = 361;   // odd: sample 180 is the apoapsis (calc.sampleOrbit steps E evenly from 0 to 2π)
const MARGIN = { l: 62, r: 10, t: 10, b: 24 };
const C_DV = COLORS[4];
const f = (v, sig = 5) => formatNumber(v, { sig });
const dot3 = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit3 = (a) => { const n = Math.hypot(...a); return a.map((x) => x / n); };
const vec = (src, pre, suf) => ['x', 'y', 'z'].map((a) => src[pre + a + suf]);
const polar = (x, y) => formatNumber(polarDegrees(x, y), { digits: 1 });
const phaseText = (deg) => `${formatNumber(deg, { digits: 1 })}°`;
// The central body drawn neutral, so that a low orbit in the first (blue) orbit colour, 300 km
// above the Earth and a pixel or two off its edge, shows against it in both themes.
const BODY = { light: '#c3cad2', dark: '#4a5561' };

/** app: { calc, spec(id), addOrbits(title, [{ name, def }], body) → error text or '' }. */
export function createTransferPlot(app) {
  const solved = new Map();   // problem id → { result, inputs } as its panel last solved
  let shown = KINDS[0][0];
  let live = false;           // follows the panel last computed once the page is built
  let scene = null;
  let view = null;            // { s, cx, cy, box }

  const plot = createPlot('transfer', {
    label: 'Transfer drawing',
    caption: 'The body to scale at the focus; ● burns, each ΔV an arrow. Lambert and propagated arcs lie in their own plane, x toward the start. Hover for r, angle and speed.',
    draw,
  });
  const pick = selectOf(KINDS, shown, { 'aria-label': 'Transfer shown' });
  pick.addEventListener('change', () => show(pick.value));
  const note = h('p', { class: 'error', role: 'alert', hidden: true });
  plot.el.prepend(h('div', { class: 'plot-controls noprint' }, h('label', null, 'Showing ', pick),
    toolbar('Transfer drawing', [['Show in the orbit drawing', () => {
      const sc = current();
      // The orbit drawing may be in a chapter not built yet: addOrbits may answer later.
      Promise.resolve(sc.orbits ? app.addOrbits(sc.title, sc.orbits, sc.id) : sc.error).then((text) => {
        note.textContent = text;
        note.hidden = !text;
      });
    }], ['Save PNG', () => plot.png('apsis-transfer.png')]]), note));

  // orbit.shape with the panel's body, μ and radius: the speeds on the drawing are the panel's.
  const shape = (c, rp, ra, nu) => app.calc.solve('orbit.shape', { rp_km: rp, ra_km: ra, body: c.body, mu_km3s2: c.mu_km3s2, radius_km: c.radius_km, ...(nu == null ? {} : { nu_deg: nu }) });

  /** One conic (apsides rp ≤ ra) as a curve; half: 0 the whole, 1 the ν 0–180° leg, 2 the 180–360° leg. */
  function conic(c, name, rp, ra, color, half) {
    const r = shape(c, rp, ra);
    if (!r.ok) return null;
    const all = app.calc.sampleOrbit(r.outputs.p_km, r.outputs.e, N);
    const pts = half === 1 ? all.slice(0, N + 1) : half === 2 ? all.slice(N - 1) : all;
    // The readout: r and v from orbit.shape at the true anomaly of the point under the pointer.
    const at = (k) => {
      const nu = polar(pts[2 * k], pts[2 * k + 1]);
      const o = shape(c, rp, ra, +nu).outputs ?? {};
      return [`θ = ${nu}°`, `r = ${f(o.r_km, 6)} km`, `v = ${f(o.v_kms)} km/s`];
    };
    return { name, color, pts, at, def: { rp_km: rp, ra_km: ra } };
  }

  function build() {
    const s = solved.get(shown);
    const title = KINDS.find(([k]) => k === shown)[1];
    const { result: r, inputs } = s ?? {};
    if (!r?.ok) return { title, error: `${title}: ${r?.error ? inWords(r.error.message, app.spec(shown)) : 'the panel is empty.'}` };
    const c = r.constants;
    const o = r.outputs;
    const body = (c.body ?? 'earth').replace(/^./, (x) => x.toUpperCase());
    const sc = { title, body, id: c.body ?? 'earth', R: c.radius_km, curves: [], burns: [], vectors: [] };
    if (shown === 'transfer.hohmann' || shown === 'transfer.bielliptic') {
      const bi = shown === 'transfer.bielliptic';
      const { r1_km: r1, r2_km: r2 } = o;
      const up = r2 > r1;
      sc.curves.push(conic(c, 'Orbit 1', r1, r1, COLORS[0], 0), conic(c, 'Orbit 2', r2, r2, COLORS[2], 0));
      if (bi) {
        // Leg 1 from r1 (periapsis, ν = 0) out to r_b; leg 2 from r_b (apoapsis) down to r2.
        sc.curves.push(conic(c, 'Leg 1', r1, o.rb_km, COLORS[1], 1), conic(c, 'Leg 2', r2, o.rb_km, COLORS[3], 2));
        sc.burns.push([r1, 1, o.dv1_kms, 'ΔV₁'], [-o.rb_km, r2 > r1 ? 1 : -1, o.dv2_kms, 'ΔV₂'], [r2, -1, o.dv3_kms, 'ΔV₃']);
      } else {
        // Raising: periapsis at r1 to apoapsis at r2 (ν 0–180°); lowering: apoapsis r1 to periapsis r2.
        sc.curves.push(conic(c, 'Transfer', Math.min(r1, r2), Math.max(r1, r2), COLORS[1], up ? 1 : 2));
        // A plane change (di_deg) is made with the burn at the larger radius.
        const di = inputs.di_deg ? ` with Δi = ${f(inputs.di_deg, 4)}°` : '';
        sc.burns.push([up ? r1 : -r1, up ? 1 : -1, o.dv1_kms, 'ΔV₁', up ? '' : di], [up ? -r2 : r2, up ? 1 : -1, o.dv2_kms, 'ΔV₂', up ? di : '']);
        // The phase angle θ_ph: how far the target on orbit 2 leads the chaser at departure
        // (prograde, counter-clockwise here), so that both reach the apse opposite the departure
        // together: phase_deg = 180° − n₂·t₁₂ (tests/core/test_problems_transfer.cpp). The chaser
        // departs at 0° when raising, at 180° when lowering.
        if (Number.isFinite(o.phase_deg)) sc.phase = { from: up ? 0 : Math.PI, deg: o.phase_deg, r1, r2 };
      }
      // Prograde at (x, 0) on a conic about the focus is +y for x > 0 and −y for x < 0.
      sc.burns = sc.burns.map(([x, sign, dv, name, more = '']) => ({ x, y: 0, d: [0, Math.sign(x) * sign], len: dv, name, text: `${name} = ${f(dv, 4)} km/s${more}` }));
      sc.text = `${title} around ${body} (radius ${f(c.radius_km)} km): circular orbits r₁ = ${f(r1, 6)} km and r₂ = ${f(r2, 6)} km${bi ? `, via r_b = ${f(o.rb_km, 6)} km` : ''}; ${sc.burns.map((b) => b.text).join(', ')}; total ΔV = ${f(o.dv_kms, 4)} km/s; time of flight ${f(o.tof_s, 6)} s${sc.phase ? `; phase angle at departure θ_ph = ${phaseText(sc.phase.deg)} (the target's lead on orbit 2)` : ''}.`;
    } else {
      const lam = shown === 'orbit.lambert';
      const r0 = vec(inputs, lam ? 'r1' : 'r', '_km'), v0 = lam ? vec(o, 'v1', '_kms') : vec(inputs, 'v', '_kms');
      const r1 = lam ? vec(inputs, 'r2', '_km') : vec(o, 'r', '_t_km'), v1 = vec(o, lam ? 'v2' : 'v', lam ? '_kms' : '_t_kms');
      const T = lam ? inputs.tof_s : inputs.dt_s;
      const states = new Float64Array(6 * N), dts = new Float64Array(N);
      for (let k = 0; k < N; k++) { states.set([...r0, ...v0], 6 * k); dts[k] = (T * k) / (N - 1); }
      const out = app.calc.kernels.propagate(states, dts, c.mu_km3s2);
      // The plane's axes: x along r₀, z along r₀ × v₀ (the angular momentum), y = z × x.
      const ex = unit3(r0), ey = cross(unit3(cross(r0, v0)), ex);
      const P = (a) => [dot3(a, ex), dot3(a, ey)];
      const pts = new Float64Array(2 * N);
      for (let k = 0; k < N; k++) pts.set(P(out.subarray(6 * k, 6 * k + 3)), 2 * k);
      const at = (k) => [`t = ${f(dts[k], 6)} s`, `θ = ${polar(pts[2 * k], pts[2 * k + 1])}° from the start`,
        `r = ${f(Math.hypot(...out.subarray(6 * k, 6 * k + 3)), 6)} km`, `v = ${f(Math.hypot(...out.subarray(6 * k + 3, 6 * k + 6)))} km/s`];
      sc.curves.push({ name: lam ? 'Lambert arc' : 'Arc flown', color: COLORS[1], pts, at });
      const ends = lam ? [[r0, v0, 'r₁', 'v₁'], [r1, v1, 'r₂', 'v₂']] : [[r0, v0, 'r(t₀)', 'v(t₀)'], [r1, v1, 'r(t₀+Δt)', 'v(t₀+Δt)']];
      sc.vectors = ends.map(([rr, vv, rn, vn], i) => {
        const [x, y] = P(rr), d = P(vv), sp = Math.hypot(...vv);
        return { x, y, d: [d[0] / sp, d[1] / sp], len: sp, name: rn, text: `${vn} = ${f(sp)} km/s`, color: i ? COLORS[2] : COLORS[0] };
      });
      const el = app.calc.kernels.elements(r0, v0, c.mu_km3s2);
      sc.orbits = [{ name: 'orbit', def: { p_km: el.p, e: el.e } }];
      sc.text = `${title} around ${body} (radius ${f(c.radius_km)} km), drawn in its own plane with x toward the start: from ${ends[0][2]} = ${f(Math.hypot(...r0), 6)} km to ${ends[1][2]} = ${f(Math.hypot(...r1), 6)} km in ${f(T, 6)} s; ${sc.vectors.map((b) => b.text).join(', ')}.`;
    }
    sc.curves = sc.curves.filter(Boolean);
    sc.orbits ??= sc.curves.map((k) => ({ name: k.name, def: k.def }));
    return sc;
  }

  /** The scene of the panel shown, built at most once per change (in the paint, so a preset
   *  change that solves every panel builds one scene, not one per panel). */
  function current() {
    if (!scene) {
      scene = build();
      plot.describe(h('p', { text: scene.error ?? scene.text }));
    }
    return scene;
  }

  function draw(ctx, w, ht) {
    current();
    view = null;
    if (scene.error) return label(ctx, scene.error.slice(0, 120), 12, ht / 2, MUTED);
    const box = { x: MARGIN.l, y: MARGIN.t, w: w - MARGIN.l - MARGIN.r, h: ht - MARGIN.t - MARGIN.b };
    let x0 = -scene.R, x1 = scene.R, y0 = -scene.R, y1 = scene.R;
    for (const k of scene.curves) for (let i = 0; i < k.pts.length; i += 2) {
      x0 = Math.min(x0, k.pts[i]); x1 = Math.max(x1, k.pts[i]); y0 = Math.min(y0, k.pts[i + 1]); y1 = Math.max(y1, k.pts[i + 1]);
    }
    const s = 0.86 * Math.min(box.w / (x1 - x0), box.h / (y1 - y0));
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    view = { s, cx, cy, box };
    const X = (x) => box.x + box.w / 2 + (x - cx) * s, Y = (y) => box.y + box.h / 2 - (y - cy) * s;
    drawAxes(ctx, { w, h: ht, box, x0: cx - box.w / 2 / s, x1: cx + box.w / 2 / s, y0: cy - box.h / 2 / s, y1: cy + box.h / 2 / s, sx: X, sy: Y, xUnit: 'x, km', yUnit: 'y, km' });
    ctx.save();
    ctx.beginPath(); ctx.rect(box.x, box.y, box.w, box.h); ctx.clip();
    if (scene.body === 'Sun') centralBody(ctx, X(0), Y(0), scene.R * s, true);
    else {
      ctx.fillStyle = isDark() ? BODY.dark : BODY.light;
      ctx.beginPath(); ctx.arc(X(0), Y(0), Math.max(3, scene.R * s), 0, 2 * Math.PI); ctx.fill();
    }
    plot.canvas.dataset.body = [X(0), Y(0), Math.max(3, scene.R * s)].map((v) => v.toFixed(1)).join(',');
    // The curves over a halo of the background, which parts them from the body's disc.
    const paths = scene.curves.map((k) => {
      const p = new Path2D();
      for (let i = 0; i < k.pts.length; i += 2) p[i ? 'lineTo' : 'moveTo'](X(k.pts[i]), Y(k.pts[i + 1]));
      return p;
    });
    ctx.strokeStyle = paper();
    ctx.lineWidth = 5;
    for (const p of paths) ctx.stroke(p);
    ctx.lineWidth = 2;
    scene.curves.forEach((k, i) => { ctx.strokeStyle = tone(k.color); ctx.stroke(paths[i]); });
    ctx.restore();
    // The legend first, then the labels around it (web/labels.mjs), inside the box.
    const labels = labelPlacer(ctx, box);
    let y = box.y + 14;
    labels.put(`${scene.title} around ${scene.body}`, box.x + 8, y, INK);
    for (const k of scene.curves) {
      y += 16;
      ctx.fillStyle = tone(k.color);
      ctx.fillRect(box.x + 8, y - 1, 14, 3);
      labels.put(k.name, box.x + 28, y, INK);
    }
    if (scene.R * s < 3) labels.put('Body enlarged to be seen', box.x + box.w - 6, box.y + box.h - 10, MUTED, 'right');
    ctx.save();
    ctx.beginPath(); ctx.rect(box.x, box.y, box.w, box.h); ctx.clip();
    if (scene.phase) drawPhase(ctx, scene.phase, X, Y, s, labels);
    // Arrow lengths: in proportion to the largest magnitude shown, at most a fifth of the box.
    const arrows = [...scene.burns.map((b) => ({ ...b, color: C_DV })), ...scene.vectors];
    const big = Math.max(...arrows.map((a) => a.len), 1e-9);
    const tips = arrows.map((a) => {
      const px = X(a.x), py = Y(a.y), L = Math.max(16, (0.2 * Math.min(box.w, box.h) * a.len) / big);
      const tx = px + a.d[0] * L, ty = py - a.d[1] * L;
      ctx.fillStyle = tone(a.color);
      ctx.beginPath(); ctx.arc(px, py, 4, 0, 2 * Math.PI); ctx.fill();
      arrow(ctx, px, py, tx, ty, a.color, 2.5);
      return [a, px, py, tx, ty];
    });
    for (const [a, px, py, tx, ty] of tips) {
      const side = tx < px ? 'right' : 'left', dx = tx < px ? -6 : 6, dy = ty < py ? -8 : 8;
      // At the arrow's tip, else across it or beside its base; the value alone where the whole does not fit.
      const spots = [[tx + dx, ty + dy, side], [tx - dx, ty + dy, side === 'left' ? 'right' : 'left'], [px + dx, py - dy, side], [px - dx, py - dy, side === 'left' ? 'right' : 'left']];
      if (!labels.place(a.text, spots, a.color)) labels.near([a.text, a.text.replace(/ with .*/, '')], tx, ty, a.color);
      if (scene.vectors.includes(a)) labels.place(a.name, [[px - 6, py + 12, 'right'], [px + 6, py + 12], [px - 6, py - 12, 'right']], a.color);
    }
    ctx.restore();
  }

  /** The phase angle at departure: the chaser's and the target's radii and the arc between them. */
  function drawPhase(ctx, { from, deg, r1, r2 }, X, Y, s, labels) {
    const to = from + (deg * Math.PI) / 180, ox = X(0), oy = Y(0);
    const rt = Math.max(r1, r2), ra = Math.max(18, 0.3 * rt * s);
    const color = COLORS[3];
    ctx.save();
    ctx.strokeStyle = tone(color);
    ctx.lineWidth = 1.2;
    ctx.setLineDash([4, 3]);
    ctx.beginPath();
    ctx.moveTo(ox, oy); ctx.lineTo(X(r1 * Math.cos(from)), Y(r1 * Math.sin(from)));
    ctx.moveTo(ox, oy); ctx.lineTo(X(r2 * Math.cos(to)), Y(r2 * Math.sin(to)));
    ctx.stroke();
    ctx.setLineDash([]);
    // Canvas angles run clockwise (y down): the counter-clockwise arc from `from` to `to`.
    ctx.beginPath(); ctx.arc(ox, oy, ra, -from, -to, deg > 0); ctx.stroke();
    // The target at departure, on orbit 2.
    const tx = X(r2 * Math.cos(to)), ty = Y(r2 * Math.sin(to));
    ctx.fillStyle = tone(COLORS[2]);
    ctx.beginPath(); ctx.arc(tx, ty, 4.5, 0, 2 * Math.PI); ctx.fill();
    ctx.restore();
    const mid = (from + to) / 2, lx = ox + (ra + 6) * Math.cos(mid), ly = oy - (ra + 6) * Math.sin(mid);
    const text = `θ_ph = ${phaseText(deg)}`;
    labels.near(text, lx, ly, color, { gap: 4, first: [lx + (Math.cos(mid) < 0 ? -2 : 2), ly - 6, Math.cos(mid) < 0 ? 'right' : 'left'] });
    labels.near('target at departure', tx, ty, COLORS[2]);
  }

  plot.canvas.addEventListener('pointermove', (e) => {
    if (!view || !scene?.curves) return;
    const { s, cx, cy, box } = view;
    const wx = cx + (e.offsetX - box.x - box.w / 2) / s, wy = cy - (e.offsetY - box.y - box.h / 2) / s;
    let best = null, bd = (14 / s) ** 2;
    for (const k of scene.curves) for (let i = 0; i < k.pts.length; i += 2) {
      const d = (k.pts[i] - wx) ** 2 + (k.pts[i + 1] - wy) ** 2;
      if (d < bd) { bd = d; best = [k, i / 2]; }
    }
    plot.readout(best && [best[0].name, ...best[0].at(best[1])], e.offsetX, e.offsetY);
  });
  plot.canvas.addEventListener('pointerleave', () => plot.readout(null));

  function show(id) {
    shown = id;
    pick.value = id;
    scene = null;
    note.hidden = true;
    plot.readout(null);
    // The scene and its text alternative now, on screen or not (the canvas paints when seen).
    current();
    plot.request();
  }

  return {
    el: plot.el, plot,
    /** A panel's solve (or clear, result null): recorded; drawn when it is the one shown. */
    solved(id, result, inputs) {
      if (!KINDS.some(([k]) => k === id)) return;
      solved.set(id, { result, inputs });
      if (live || id === shown) show(live ? id : shown);
    },
    /** The inputs of a panel's last successful solve, or null. */
    inputsOf: (id) => (solved.get(id)?.result?.ok ? solved.get(id).inputs : null),
    start() { live = true; show(shown); },
  };
}
