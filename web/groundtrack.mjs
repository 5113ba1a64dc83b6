// canvas[data-plot="groundtrack"]: the ground track (calc.groundTrack, core/astro/groundtrack.hpp) of the
// orbit the launch.initial_conditions panel gives, 1–3 revolutions over the turning Earth, on an
// equirectangular map with Natural Earth 1:110m coastlines (scripts/coastlines.mjs, made at build
// time), ticks every 10 minutes and the launch sites.
import { h } from './dom.mjs';
import { formatNumber } from '../wasm/format.mjs';
import { createPlot, drawAxes, label, toolbar, tone, INK, MUTED } from './plot.mjs';
import COAST from './coastlines-data.js';
import { wrapDegrees } from './angle.mjs';

const D = 180 / Math.PI, PER_REV = 720, C_TRACK = '#1f5fbf', C_SITE = '#c2410c';
const f = (v, d = 2) => formatNumber(v, { digits: d });
export const latText = (v) => `${f(Math.abs(v))}° ${v < 0 ? 'S' : 'N'}`;
export const lonText = (v) => `${f(Math.abs(v))}° ${v < 0 ? 'W' : 'E'}`;
const minText = (t) => `${formatNumber(t / 60, { digits: 1 })} min`;

let rings = null;   // [[lon, lat, lon, lat, …], …] in degrees, decoded once
const coast = () => rings ??= COAST.split(' ').map((r) => {
  let x = 0, y = 0;
  return r.split(',').map((s, k) => (k % 2 ? (y += parseInt(s, 36)) : (x += parseInt(s, 36))) / 4);   // steps of Q = 0.25°
});

/** app: { calc, sites() }; source(): { error } | { state, thetaG, mu, omega, period, site } | null */
export function createGroundTrack(app, source) {
  let pts = null, ticks = null, info = null, box = { x: 0, y: 0, w: 0, h: 0 };
  const plot = createPlot('groundtrack', {
    label: 'Ground track of the launched orbit on a map of the Earth',
    caption: 'Equirectangular map, geocentric latitude; coastlines from Natural Earth 1:110m (public domain). Dots every 10 minutes; orange: the launch site of the initial-conditions panel, grey: the other sites. The Earth turns at the panel’s ω from θ_g of that panel.',
    draw,
  });
  const revSel = h('select', { 'aria-label': 'Ground track revolutions' }, [1, 2, 3].map((n) => h('option', { value: n, text: String(n) })));
  revSel.value = '2';
  revSel.addEventListener('change', () => update());
  const err = h('p', { class: 'error', role: 'alert', hidden: true });
  plot.el.prepend(h('div', { class: 'plot-controls' }, h('label', null, 'Revolutions ', revSel),
    toolbar('Ground track', [['Save PNG', () => plot.png('apsis-groundtrack.png')]]), err));

  const sx = (lon) => box.x + ((lon + 180) / 360) * box.w;
  const sy = (lat) => box.y + ((90 - lat) / 180) * box.h;

  function line(ctx, lonLat, step = 2) {
    ctx.beginPath();
    for (let k = 0; k < lonLat.length; k += step) {
      const x = sx(lonLat[k]), y = sy(lonLat[k + 1]);
      const prev = k ? lonLat[k - step] : null;
      // The ±180° seam: run to the edge at the crossing's latitude and go on from the other edge.
      if (prev !== null && Math.abs(lonLat[k] - prev) > 180) {
        const e = prev > 0 ? 180 : -180, lon2 = lonLat[k] + 2 * e;
        const lat = lonLat[k - step + 1] + ((lonLat[k + 1] - lonLat[k - step + 1]) * (e - prev)) / (lon2 - prev);
        ctx.lineTo(sx(e), sy(lat));
        ctx.moveTo(sx(-e), sy(lat));
      }
      k ? ctx.lineTo(x, y) : ctx.moveTo(x, y);
    }
    ctx.stroke();
  }

  function draw(ctx, w, ht) {
    const bw = Math.min(w - 58, (ht - 44) * 2);
    box = { x: 46, y: 8, w: bw, h: bw / 2 };
    ctx.save();
    ctx.beginPath();
    ctx.rect(box.x, box.y, box.w, box.h);
    ctx.clip();
    ctx.fillStyle = 'rgba(120,150,110,0.28)';
    ctx.beginPath();
    for (const r of coast()) r.forEach((v, k) => k % 2 || (k ? ctx.lineTo(sx(v), sy(r[k + 1])) : ctx.moveTo(sx(v), sy(r[1]))));
    ctx.fill('evenodd');
    ctx.restore();
    drawAxes(ctx, { w, h: box.y + box.h + 34, box, x0: -180, x1: 180, y0: -90, y1: 90, sx, sy, xUnit: 'longitude, ° (east +)', yUnit: 'latitude, °', xStep: 60, yStep: 30 });
    for (const s of app.sites()) {
      ctx.fillStyle = MUTED;
      ctx.beginPath(); ctx.arc(sx(s.lon_deg > 180 ? s.lon_deg - 360 : s.lon_deg), sy(s.lat_deg), 2.5, 0, 7); ctx.fill();
    }
    if (!pts) return;
    ctx.strokeStyle = tone(C_TRACK);
    ctx.lineWidth = 1.6;
    line(ctx, pts.flatMap((p) => [p.lon, p.lat]));
    ctx.fillStyle = tone(C_TRACK);
    for (const t of ticks) { ctx.beginPath(); ctx.arc(sx(t.lon), sy(t.lat), 2.2, 0, 7); ctx.fill(); }
    const s = pts[0];
    ctx.strokeStyle = ctx.fillStyle = tone(C_SITE);
    ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(sx(s.lon), sy(s.lat), 6, 0, 7); ctx.stroke();
    label(ctx, info.siteName, sx(s.lon) + (s.lon > 90 ? -9 : 9), sy(s.lat) - 10, C_SITE, s.lon > 90 ? 'right' : 'left');
    label(ctx, `${info.revs} rev., T = ${minText(info.period)}${info.launched ? `, launched ${info.launched.utc.slice(11, 16)} UTC` : ''}`, box.x + 6, box.y + box.h - 10, INK);
  }

  plot.canvas.addEventListener('pointermove', (e) => {
    if (!pts) return plot.readout(null);
    let best = null, d = 400;
    for (const p of pts) {
      const dd = (sx(p.lon) - e.offsetX) ** 2 + (sy(p.lat) - e.offsetY) ** 2;
      if (dd < d) { d = dd; best = p; }
    }
    plot.readout(best && [`t = ${minText(best.t)}`, `latitude ${latText(best.lat)}`, `longitude ${lonText(best.lon)}`], e.offsetX, e.offsetY);
  });
  plot.canvas.addEventListener('pointerleave', () => plot.readout(null));

  function update() {
    const src = source();
    pts = ticks = info = null;
    let error = src?.error ?? null;
    if (src && !error) {
      const revs = +revSel.value, n = PER_REV * revs + 1;
      const g = app.calc.groundTrack(src.state, src.thetaG / D, revs * src.period, n, { mu: src.mu, omega: src.omega });
      if (!g.ok) error = g.error.message;
      else {
        const at = (a, k) => ({ t: a[4 * k], lat: a[4 * k + 1] * D, lon: a[4 * k + 2] * D });
        pts = Array.from({ length: n }, (_, k) => at(g.points, k));
        ticks = Array.from({ length: g.ticks.length / 4 }, (_, k) => at(g.ticks, k));
        // The westward shift per revolution, read off the core's points one period apart.
        const shift = wrapDegrees(pts[0].lon - pts[PER_REV].lon, -180);
        info = { revs, period: src.period, siteName: src.site ?? 'launch site', shift, thetaG: src.thetaG, launched: src.launched ?? null };
      }
    }
    err.textContent = error ?? '';
    err.hidden = !error;
    plot.describe(h('p', {
      text: info ? `Ground track, ${info.revs} revolution${info.revs > 1 ? 's' : ''} of ${minText(info.period)} from ${info.siteName} (${latText(pts[0].lat)}, ${lonText(pts[0].lon)}), ` +
        `${info.launched ? `launched ${info.launched.utc}${info.launched.window ? ` (the ${info.launched.window} window)` : ''}, ` : ''}θ_g = ${f(info.thetaG, 3)}° at launch, heading ${pts[1].lat >= pts[0].lat ? 'north' : 'south'}. ` +
        `It reaches latitudes up to ${f(Math.max(...pts.map((p) => Math.abs(p.lat))))}°, and each revolution lands ${f(info.shift)}° ${info.shift >= 0 ? 'west' : 'east'} of the one before; ${ticks.length} dots at 10-minute intervals.`
        : `No ground track: ${error ?? 'no orbit yet'}.`,
    }));
    plot.request();
  }

  return { el: plot.el, plot, update, get points() { return pts; } };
}
