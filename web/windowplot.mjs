// canvas[data-plot="window"]: the launch windows of the launch.window panel, one row per day (the
// date and the next three, from its t_asc{k}_s / t_desc{k}_s outputs) over 24 h of UTC, marked with
// their azimuths; a window whose ground azimuth (rotation-corrected, the one flown over the range)
// lies outside the site's allowed range (core/astro/sites.cpp) is greyed out.
import { h } from './dom.mjs';
import { formatNumber } from '../wasm/format.mjs';
import { createPlot, drawAxes, label, labelPlacer, toolbar, tone, INK, MUTED } from './plot.mjs';
import { wrapDegrees } from './angle.mjs';

const C = { north: '#1f5fbf', south: '#c2410c' };
const f = (v) => formatNumber(v, { digits: 2 });

/** "2024-03-20 03:11:45 UTC" for t s after 00:00 UTC of date (calendar arithmetic only). */
export function utcText(date, t) {
  const ms = Date.parse(`${date}T00:00:00Z`) + Math.round(t) * 1000;
  return Number.isFinite(ms) ? `${new Date(ms).toISOString().slice(0, 19).replace('T', ' ')} UTC` : `${formatNumber(t, { digits: 0 })} s after 00:00 UTC`;
}

/** Whether az (deg) lies in the site's allowed range [min, max], which may wrap through north;
 *  true when the site has none. */
export function allowed(site, az) {
  const lo = site?.az_min_deg, hi = site?.az_max_deg;
  if (!Number.isFinite(lo) || !Number.isFinite(hi)) return true;
  const a = wrapDegrees(az);
  return lo <= hi ? a >= lo && a <= hi : a >= lo || a <= hi;
}

/** source(): { error } | { date, site, outputs } | null (outputs: launch.window's). */
export function createWindowPlot(source) {
  let wins = [], info = null, box = { x: 0, y: 0, w: 0, h: 0 };
  const plot = createPlot('window', {
    label: 'Launch windows over the day and the next three days',
    caption: 'Blue: northbound windows, orange: southbound, at the UTC instant the site passes under the orbit plane, with the inertial azimuth. Greyed and struck through: a window whose ground azimuth (rotation-corrected) lies outside the site’s allowed launch azimuths.',
    draw,
  });
  const err = h('p', { class: 'error', role: 'alert', hidden: true });
  plot.el.prepend(h('div', { class: 'plot-controls' }, toolbar('Launch-window timeline', [['Save PNG', () => plot.png('apsis-windows.png')]]), err));
  const sx = (hr) => box.x + (hr / 24) * box.w;
  const sy = (day) => box.y + ((day + 0.5) / 4) * box.h;

  function draw(ctx, w, ht) {
    box = { x: 52, y: 8, w: w - 64, h: ht - 46 };
    drawAxes(ctx, { w, h: ht, box, x0: 0, x1: 24, y0: -0.5, y1: 3.5, sx, sy: () => -99, xUnit: 'UTC, hours of the day', xStep: 3, yStep: 99 });
    if (!info) return;
    for (let d = 0; d < 4; d++) label(ctx, d ? `+${d} d` : info.date.slice(5), box.x - 4, sy(d), INK, 'right');
    // Every window's mark first, then its label beside it where it covers no other mark or label:
    // right of the mark, else left, else without the azimuth (on a phone two windows of a day sit
    // about 100 px apart); the readout on hover has it all.
    const labels = labelPlacer(ctx, box);
    for (const win of wins) labels.reserve({ x: sx(win.hour) - 7, y: sy(win.day) - 14, w: 14, h: 28 });
    for (const win of wins) {
      const x = sx(win.hour), y = sy(win.day), c = win.ok ? tone(C[win.dir]) : MUTED;
      ctx.strokeStyle = ctx.fillStyle = c;
      ctx.lineWidth = win.ok ? 3 : 1.5;
      ctx.setLineDash(win.ok ? [] : [3, 3]);
      ctx.beginPath(); ctx.moveTo(x, y - 14); ctx.lineTo(x, y + 14); ctx.stroke();
      ctx.setLineDash([]);
      if (!win.ok) { ctx.beginPath(); ctx.moveTo(x - 6, y - 6); ctx.lineTo(x + 6, y + 6); ctx.stroke(); }
      const short = `${win.dir === 'north' ? 'N' : 'S'} ${win.time.slice(11, 16)}`, ly = y + (win.dir === 'north' ? -8 : 8);
      const spots = [[x + 9, ly], [x - 9, ly, 'right']], color = win.ok ? C[win.dir] : MUTED;
      if (!labels.place(`${short}  ${f(win.az)}°`, spots, color)) labels.place(short, spots, color);
    }
  }

  plot.canvas.addEventListener('pointermove', (e) => {
    let best = null, d = 900;
    for (const win of wins) {
      const dd = (sx(win.hour) - e.offsetX) ** 2 + ((sy(win.day) - e.offsetY) / 2) ** 2;
      if (dd < d) { d = dd; best = win; }
    }
    plot.readout(best && [`${best.dir}bound, ${best.time}`, `azimuth ${f(best.az)}° inertial, ${f(best.azRot)}° ground`, best.ok ? 'within the site’s range' : 'outside the site’s allowed azimuths'], e.offsetX, e.offsetY);
  });
  plot.canvas.addEventListener('pointerleave', () => plot.readout(null));

  function update() {
    const src = source();
    wins = [];
    info = null;
    const error = src?.error ?? null;
    if (src && !error) {
      const o = src.outputs;
      for (const [dir, az, azRot, key] of [['north', o.az_asc_deg, o.az_asc_rot_deg, 't_asc'], ['south', o.az_desc_deg, o.az_desc_rot_deg, 't_desc']]) {
        if (!Number.isFinite(az)) continue;
        [o[`${key}_s`], o[`${key}1_s`], o[`${key}2_s`], o[`${key}3_s`]].forEach((t) => {
          if (!Number.isFinite(t) || t < 0 || t >= 4 * 86400) return;
          wins.push({ dir, az, azRot, t, day: Math.floor(t / 86400), hour: (t % 86400) / 3600, time: utcText(src.date, t), ok: allowed(src.site, azRot) });
        });
      }
      wins.sort((a, b) => a.t - b.t);
      info = { date: src.date };
    }
    err.textContent = error ?? '';
    err.hidden = !error;
    const range = src?.site && Number.isFinite(src.site.az_min_deg) ? `${src.site.name} allows azimuths ${f(src.site.az_min_deg)}° to ${f(src.site.az_max_deg)}°. ` : 'No allowed azimuth range is known for this site. ';
    plot.describe(h('p', {
      text: info ? `Launch windows from ${info.date}: ${range}` + wins.map((x, k) => `${k ? x.dir : x.dir[0].toUpperCase() + x.dir.slice(1)}bound ${x.time}, azimuth ${f(x.az)}° (ground ${f(x.azRot)}°)${x.ok ? '' : ', forbidden'}`).join('; ') + '.'
        : `No launch windows: ${error ?? 'nothing computed yet'}.`,
    }));
    plot.request();
  }

  return { el: plot.el, plot, update, get windows() { return wins; } };
}
