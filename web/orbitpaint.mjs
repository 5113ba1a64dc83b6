// The orbit drawing's paint (web/orbitplot.mjs): axes, the central body, the conics, their
// markers and labels, and the legend, onto a 2D context from a model, with no state of its own.
// Tested in Node against a recording context (tests/node/web-orbitpaint.test.mjs).
import { formatNumber } from '../wasm/format.mjs';
import { drawAxes, label, labelPlacer, tone, paper, centralBody, INK, MUTED } from './plot.mjs';

const APSIS_WORDS = { earth: ['perigee', 'apogee'], sun: ['perihelion', 'aphelion'] };

/** One Path2D per orbit of `data` ([{ pts: [x, y, x, y, …] km }]), in screen px. */
export function orbitPaths(data, toScreen) {
  return data.map((d) => {
    const p = new Path2D();
    for (let i = 0; i < d.pts.length; i += 2) {
      const [x, y] = toScreen(d.pts[i], d.pts[i + 1]);
      i ? p.lineTo(x, y) : p.moveTo(x, y);
    }
    return p;
  });
}

/** Paints the drawing on ctx (w × ht CSS px). m: { V (web/orbitview.mjs, laid out and fitted),
 *  body ('earth' | 'sun'), R (its radius, km), unit ({ factor, label }: the lengths' unit),
 *  data ([{ orbit, res, pts, color, marks }]), paths (orbitPaths of data) }. Returns the labels'
 *  boxes, rounded ([text, left, top, right, bottom], the legend's with text '', markers' '•'). */
export function paintOrbits(ctx, w, ht, { V, body, R, unit, data, paths }) {
  const { box, view, toScreen, toWorld } = V;
  const f = unit.factor;
  const [wx0, wy0] = toWorld(box.x, box.y + box.h);
  const [wx1, wy1] = toWorld(box.x + box.w, box.y);
  drawAxes(ctx, { w, h: ht, box, x0: wx0 / f, x1: wx1 / f, y0: wy0 / f, y1: wy1 / f,
    sx: (v) => toScreen(v * f, 0)[0], sy: (v) => toScreen(0, v * f)[1], xUnit: `x, ${unit.label}`, yUnit: `y, ${unit.label}` });
  ctx.save();
  ctx.beginPath();
  ctx.rect(box.x, box.y, box.w, box.h);
  ctx.clip();
  // Central body, to scale (at least a dot).
  const [fx, fy] = toScreen(0, 0);
  centralBody(ctx, fx, fy, R * view.s, body === 'sun');
  const words = APSIS_WORDS[body] ?? ['periapsis', 'apoapsis'];
  // Every curve and marker first; then each marker's label at (dx, dy) from it, else mirrored,
  // else further out with a leader line (web/labels.mjs), wherever it stays in the frame and
  // covers no label, no marker and not the legend; else it is left out (the marker stays). A
  // position ν on an apsis shares the apsis's label. The boxes are in the canvas's data-labels
  // (markers named '•', the legend's rows '').
  const labels = labelPlacer(ctx, box);
  const placed = labels.boxes;
  data.forEach((d, k) => labels.reserve({ x: box.x + 6, y: box.y + 6 + 16 * k, w: 24 + ctx.measureText(d.orbit.name).width, h: 16 }));
  // The central body when it is a dot (a disc is pale enough to write on).
  const rb = Math.max(3, R * view.s);
  if (rb < 12) labels.reserve({ x: fx - rb, y: fy - rb, w: 2 * rb, h: 2 * rb }, '•');
  const tags = [];
  const mark = (sx, sy, text, color, dx, dy) => {
    labels.reserve({ x: sx - 5, y: sy - 5, w: 10, h: 10 }, '•');
    if (text) tags.push([text, sx, sy, color, dx, dy]);
  };
  data.forEach((d, k) => {
    ctx.strokeStyle = tone(d.color);
    ctx.lineWidth = 2;
    ctx.stroke(paths[k]);
    const o = d.res.outputs;
    const nuDeg = Number.isFinite(o.r_km) && Number.isFinite(d.orbit.nu_deg) ? d.orbit.nu_deg : NaN;
    const nuText = `ν = ${formatNumber(nuDeg, { sig: 4 })}°`;
    // ν at an apsis (0° or 180°, to a thousandth of a degree) is that apsis's marker.
    const at = (deg) => Math.abs(((((nuDeg - deg) % 360) + 540) % 360) - 180) < 1e-3;
    const dot = (x, y, filled, text, apsis) => {
      const [sx, sy] = toScreen(x, y);
      ctx.beginPath();
      ctx.arc(sx, sy, 4, 0, 2 * Math.PI);
      ctx.fillStyle = filled ? tone(d.color) : paper();
      ctx.fill();
      ctx.strokeStyle = tone(d.color);
      ctx.lineWidth = 1.5;
      ctx.stroke();
      mark(sx, sy, at(apsis) ? [`${text}, ${nuText}`, text] : text, d.color, 7, -8);
    };
    // A circle has no apsides to mark.
    const apsides = o.e > 0, far = apsides && Number.isFinite(o.ra_km) && o.ra_km > 0;
    if (apsides) dot(o.rp_km, 0, true, words[0], 0);
    if (far) dot(-o.ra_km, 0, false, words[1], 180);
    if (Number.isFinite(nuDeg)) {
      const nu = (nuDeg * Math.PI) / 180;
      const [sx, sy] = toScreen(o.r_km * Math.cos(nu), o.r_km * Math.sin(nu));
      ctx.fillStyle = tone(d.color);
      ctx.beginPath();
      ctx.moveTo(sx, sy - 6); ctx.lineTo(sx + 6, sy); ctx.lineTo(sx, sy + 6); ctx.lineTo(sx - 6, sy);
      ctx.closePath();
      ctx.fill();
      mark(sx, sy, (apsides && at(0)) || (far && at(180)) ? '' : nuText, d.color, 8, 10);
    }
    for (const m of d.marks) {
      const nu = (m.nu_deg * Math.PI) / 180;
      const [sx, sy] = toScreen(m.r * Math.cos(nu), m.r * Math.sin(nu));
      ctx.fillStyle = tone(d.color);
      ctx.fillRect(sx - 4, sy - 4, 8, 8);
      mark(sx, sy, m.name, d.color, 8, -10);
    }
  });
  for (const [text, sx, sy, color, dx, dy] of tags) {
    const first = [[sx + dx, sy + dy], [sx + dx, sy - dy], [sx - dx, sy + dy, 'right'], [sx - dx, sy - dy, 'right'], [sx + dx, sy + 2.6 * dy], [sx + dx, sy - 2.6 * dy]];
    for (const t of [text].flat()) if (labels.place(t, first, color) || labels.near(t, sx, sy, color, { gap: 10, rings: [18, 36, 60] })) break;
  }
  ctx.restore();
  // Legend.
  let y = box.y + 14;
  for (const d of data) {
    ctx.fillStyle = tone(d.color);
    ctx.fillRect(box.x + 8, y - 4, 14, 3);
    label(ctx, d.orbit.name, box.x + 28, y, INK);
    y += 16;
  }
  if (R * view.s < 3) label(ctx, `${body === 'sun' ? 'Sun' : 'Earth'} enlarged to be seen`, box.x + box.w - 6, box.y + box.h - 10, MUTED, 'right');
  return placed.map((b) => [b.text, ...[b.x, b.y, b.x + b.w, b.y + b.h].map(Math.round)]);
}
