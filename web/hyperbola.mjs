// canvas[data-plot="hyperbola"]: the hyperbola of the interplanetary panel last computed (or of a
// porkchop cell picked) around its planet, in the hyperbola's plane with the periapsis toward +x:
// the planet to scale, the parking or capture orbit, the branch flown (calc.sampleOrbit of the
// solution's p and e), the asymptote(s) through the hyperbola's centre, and β (departure,
// capture) or the turn angle δ and the aiming radius Δ (flyby), all from the solution's outputs.
import { formatNumber } from '../wasm/format.mjs';
import { arrow, centralBody, createPlot, label, labelPlacer, tone, COLORS, INK, MUTED } from './plot.mjs';

const KIND = { 'transfer.departure': 'departure', 'transfer.capture': 'capture', 'maneuver.flyby': 'flyby' };
const f = (v, sig = 4) => formatNumber(v, { sig });

export function createHyperbolaPlot(calc) {
  let scene = null;
  const plot = createPlot('hyperbola', {
    label: 'Departure, capture or flyby hyperbola around the planet',
    caption: 'The planet to scale at the focus, the hyperbola in its plane (periapsis to the right), its asymptotes through the centre ○, the parking or capture orbit dashed; β is measured at the centre from the apse line, δ between the asymptotes.',
    draw,
  });

  /** Shows a solution r of one of the three problems (id; inputs as solved, for a capture's e). */
  function show(id, r, inputs = {}) {
    const kind = KIND[id];
    if (!kind || !r?.ok) return;
    const o = r.outputs, cap = kind === 'capture';
    const e = cap ? o.e_hyp : o.e, rp = o.rp_km ?? o.r_km, a = Math.abs(cap ? o.a_hyp_km : o.a_km), p = cap ? o.p_hyp_km : o.p_km;
    const R = r.constants?.radius_km ?? 0;
    const xy = calc.sampleOrbit(p, e, 721, 4 * Math.max(rp, a, R));
    const keep = (y) => (kind === 'departure' ? y >= 0 : cap ? y <= 0 : true);
    const pts = [];
    for (let k = 0; k < xy.length; k += 2) if (keep(xy[k + 1])) pts.push(xy[k], xy[k + 1]);
    // The parking circle, or the capture ellipse (its periapsis at the hyperbola's).
    const orbit = kind === 'flyby' ? null : cap ? { a: o.a_km, e: +(inputs.e ?? 0) } : { a: rp, e: 0 };
    // The asymptote's direction from the solution's β (ν∞ = 180° − β) and the hyperbola's centre,
    // |a| beyond the periapsis.
    scene = { kind, e, rp, a, R, pts, orbit, o, nuInf: Math.PI - (o.beta_deg * Math.PI) / 180, c: rp + a };
    plot.canvas.dataset.kind = kind;
    const words = kind === 'flyby' ? `turn angle δ ${f(o.delta_deg)}°, aiming radius Δ ${f(o.b_km)} km` : `β ${f(o.beta_deg)}°, burn ${f(o.dv_kms)} km/s`;
    plot.describe(h2(`${kind[0].toUpperCase()}${kind.slice(1)} hyperbola: e ${f(e, 5)}, periapsis ${f(rp, 6)} km from the centre (radius ${f(R, 6)} km), ${words}.`));
    plot.request();
  }
  const h2 = (text) => Object.assign(document.createElement('p'), { textContent: text });

  function draw(ctx, w, hh) {
    if (!scene) { label(ctx, 'Solve a departure, capture or flyby panel, or pick a porkchop cell.', 12, 20, MUTED); return; }
    const { kind, pts, rp, R, c, nuInf, orbit, o } = scene;
    // Fit: the curve, the planet and the centre of the hyperbola.
    let x0 = -R, x1 = Math.max(R, c), y0 = -R, y1 = R;
    for (let k = 0; k < pts.length; k += 2) { x0 = Math.min(x0, pts[k]); x1 = Math.max(x1, pts[k]); y0 = Math.min(y0, pts[k + 1]); y1 = Math.max(y1, pts[k + 1]); }
    const s = Math.min((w - 40) / (x1 - x0), (hh - 40) / (y1 - y0)), ox = 20 + (w - 40 - s * (x1 - x0)) / 2 - s * x0, oy = 20 + (hh - 40 - s * (y1 - y0)) / 2 + s * y1;
    if (!(s > 0)) return;   // no room yet (a canvas still being laid out)
    const X = (x) => ox + s * x, Y = (y) => oy - s * y;
    const labels = labelPlacer(ctx, { x: 0, y: 0, w, h: hh });
    centralBody(ctx, X(0), Y(0), s * R, false);
    ctx.lineWidth = 1;
    ctx.strokeStyle = MUTED;
    ctx.setLineDash([2, 4]);
    ctx.beginPath(); ctx.moveTo(X(x0), Y(0)); ctx.lineTo(X(x1), Y(0)); ctx.stroke();   // the apse line
    if (orbit) {
      // The parking circle (departure) or the capture ellipse (focus at the planet, periapsis at rp).
      ctx.setLineDash([6, 4]); ctx.strokeStyle = tone(COLORS[2]);
      ctx.beginPath();
      ctx.ellipse(X(rp - orbit.a), Y(0), s * orbit.a, s * orbit.a * Math.sqrt(1 - orbit.e * orbit.e), 0, 0, 2 * Math.PI);
      ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.strokeStyle = tone(COLORS[0]); ctx.lineWidth = 2;
    ctx.beginPath();
    for (let k = 0; k < pts.length; k += 2) ctx[k ? 'lineTo' : 'moveTo'](X(pts[k]), Y(pts[k + 1]));
    ctx.stroke();
    // Asymptotes through the centre (c, 0): outgoing along ν∞, incoming along −ν∞.
    const L = 3 * Math.max(rp, scene.a, R);
    const dir = [[Math.cos(nuInf), Math.sin(nuInf)], [Math.cos(nuInf), -Math.sin(nuInf)]];
    const shown = kind === 'flyby' ? [0, 1] : kind === 'departure' ? [0] : [1];
    ctx.lineWidth = 1; ctx.strokeStyle = INK; ctx.setLineDash([8, 4]);
    // (A flyby's incoming asymptote is produced past the centre: δ is measured from it.)
    for (const k of shown) {
      const back = kind === 'flyby' && k === 1 ? -0.4 * L : 0;
      ctx.beginPath(); ctx.moveTo(X(c + back * dir[k][0]), Y(back * dir[k][1])); ctx.lineTo(X(c + L * dir[k][0]), Y(L * dir[k][1])); ctx.stroke();
    }
    ctx.setLineDash([]);
    ctx.beginPath(); ctx.arc(X(c), Y(0), 3, 0, 7); ctx.stroke();
    // The angle: β from the apse line (toward the planet) to the asymptote, or δ between the two
    // v∞ directions (the incoming one produced through the centre).
    const r = Math.min(60, 0.3 * L * s);
    ctx.strokeStyle = tone(COLORS[4]); ctx.lineWidth = 1.5;
    ctx.beginPath();
    if (kind === 'flyby') ctx.arc(X(c), Y(0), r, -(Math.PI - nuInf), -nuInf, true);
    else if (kind === 'departure') ctx.arc(X(c), Y(0), r, -Math.PI, -nuInf);
    else ctx.arc(X(c), Y(0), r, nuInf, Math.PI);
    ctx.stroke();
    const mid = kind === 'flyby' ? Math.PI / 2 : kind === 'departure' ? (Math.PI + nuInf) / 2 : -(Math.PI + nuInf) / 2;
    labels.put(kind === 'flyby' ? `δ = ${f(o.delta_deg)}°` : `β = ${f(o.beta_deg)}°`, X(c) + (r + 8) * Math.cos(mid), Y(0) - (r + 8) * Math.sin(mid), COLORS[4], Math.cos(mid) < 0 ? 'right' : 'left');
    if (kind === 'flyby') {
      // The aiming radius: from the planet, square to the incoming asymptote.
      const d = dir[1], t = -c * d[0], fx = c + t * d[0], fy = t * d[1];
      ctx.strokeStyle = tone(COLORS[3]); ctx.beginPath(); ctx.moveTo(X(0), Y(0)); ctx.lineTo(X(fx), Y(fy)); ctx.stroke();
      labels.put(`Δ = ${f(o.b_km)} km`, X(fx / 2) + 6, Y(fy / 2), COLORS[3]);
    }
    // v∞ along the asymptote flown out (departure, flyby) or in (capture).
    const k = kind === 'capture' ? 1 : 0, sign = kind === 'capture' ? -1 : 1;
    const ax = c + 0.8 * L * dir[k][0], ay = 0.8 * L * dir[k][1];
    arrow(ctx, X(ax), Y(ay), X(ax + sign * 0.15 * L * dir[k][0]), Y(ay + sign * 0.15 * L * dir[k][1]), COLORS[1]);
    labels.place('v∞', [[X(ax) + 8, Y(ay) - 8], [X(ax) - 8, Y(ay) - 8, 'right']], COLORS[1]);
    // Beside the periapsis, else further out with a leader line (a flyby's Δ label may sit there).
    const peri = `periapsis ${f(rp, 5)} km`;
    labels.place(peri, [[X(rp) + 6, Y(0) + 12], [X(rp) + 6, Y(0) - 12]], INK) || labels.near([peri, 'periapsis'], X(rp), Y(0), INK, { gap: 10, rings: [16, 34, 56] });
  }

  return { el: plot.el, plot, show, solved: (id, r, inputs) => { if (KIND[id]) show(id, r, inputs); } };
}
