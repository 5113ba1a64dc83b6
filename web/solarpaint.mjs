// The solar view's paint (web/solar3d.mjs): the orbits (solid above the ecliptic, dashed below,
// ▲▼ at the nodes), the Sun, the MOID segment, a porkchop transfer's arc, the bodies with their
// trails and names; and the Earth–Halley distance chart. Onto a 2D context from a model, with no
// state of its own. Tested in Node against a recording context (tests/node/web-solarpaint.test.mjs).
import { formatNumber } from '../wasm/format.mjs';
import { isoDate } from './dates.mjs';
import { drawAxes, label, labelPlacer, tone, COLORS, INK, MUTED } from './plot.mjs';

export const au = (v) => `${formatNumber(v, { sig: 4 })} au`;

/** One orbit's paths: `p` its n points [x, y, z, …] (au, a closed loop) through the projection
 *  P (solarcamera.mjs' frame): { above, below, nodes } Path2Ds. A segment wholly beyond one edge
 *  of the w × h canvas is left out (dashing the outer planets' off-screen arcs cost more than
 *  the rest of the frame); a node, where z changes sign (linear between the two samples), is a
 *  triangle pointing up (ascending) or down, unless `flat` (the Earth's orbit is the ecliptic). */
export function orbitPaths(p, n, P, w, h, flat) {
  const { sx, sy } = P;
  const above = new Path2D(), below = new Path2D(), nodes = new Path2D();
  for (let i = 0; i < n; i++) {
    const a = 3 * i, b = 3 * ((i + 1) % n);
    const x0 = sx(p[a], p[a + 1]), y0 = sy(p[a], p[a + 1], p[a + 2]), x1 = sx(p[b], p[b + 1]), y1 = sy(p[b], p[b + 1], p[b + 2]);
    if ((x0 < 0 && x1 < 0) || (x0 > w && x1 > w) || (y0 < 0 && y1 < 0) || (y0 > h && y1 > h)) continue;
    const path = p[a + 2] + p[b + 2] >= 0 ? above : below;
    path.moveTo(x0, y0);
    path.lineTo(x1, y1);
    if (!flat && (p[a + 2] < 0) !== (p[b + 2] < 0)) {
      const f = p[a + 2] / (p[a + 2] - p[b + 2]), x = p[a] + f * (p[b] - p[a]), y = p[a + 1] + f * (p[b + 1] - p[a + 1]);
      const u = sx(x, y), v = sy(x, y, 0), t = p[b + 2] > 0 ? -5 : 5;
      nodes.moveTo(u - 5, v - t / 2); nodes.lineTo(u + 5, v - t / 2); nodes.lineTo(u, v + t); nodes.closePath();
    }
  }
  return { above, below, nodes };
}

/** Paints the view on ctx (w × h CSS px). m: { P (the projection), scale (px per au), jd,
 *  bodies ([id, name, colour, small]), paths (each body's orbit, n points), n, earth (the Earth's
 *  index), pos (each body's [x, y, z] at jd, au), trails (earlier pos), moid (the orbit.moid
 *  result, km), auKm, transfer ({ arc, end, text } or null), bad (no positions: a message) }. */
export function paintSolar(ctx, w, h, { P, scale, jd, bodies, paths, n, earth, pos, trails, moid, auKm, transfer, bad }) {
  const { sx, sy, cx, cy } = P;
  ctx.lineWidth = 1.2;
  bodies.forEach(([, , color], k) => {
    const { above, below, nodes } = orbitPaths(paths[k], n, P, w, h, k === earth);
    ctx.strokeStyle = tone(color);
    ctx.stroke(above);
    ctx.setLineDash([4, 4]);
    ctx.stroke(below);
    ctx.setLineDash([]);
    ctx.fillStyle = ctx.strokeStyle;
    ctx.fill(nodes);
  });
  ctx.fillStyle = tone('#f59e0b');
  ctx.beginPath(); ctx.arc(cx, cy, 6, 0, 7); ctx.fill();
  // The scale's, the Sun's and the MOID's labels first, so no body's name is written over them;
  // every body's dot is kept clear of labels; a label pushed away from its anchor has a leader
  // line, and one that finds no room is left out (web/labels.mjs).
  const labels = labelPlacer(ctx, { x: 0, y: 0, w, h });
  const at = bad ? [] : bodies.map((b, k) => [sx(pos[3 * k], pos[3 * k + 1]), sy(pos[3 * k], pos[3 * k + 1], pos[3 * k + 2])]);
  for (const [x, y] of at) labels.reserve({ x: x - 4, y: y - 4, w: 8, h: 8 });
  labels.reserve({ x: cx - 6, y: cy - 6, w: 12, h: 12 });
  const scaleText = `${formatNumber(1 / scale * 100, { sig: 2 })} au per 100 px`;
  labels.place([`${isoDate(jd)} · sizes not to scale · ${scaleText}`, `${isoDate(jd)} · not to scale · ${scaleText}`], [[8, h - 12]], MUTED);
  labels.near('Sun', cx, cy, MUTED, { gap: 10, first: [cx + 8, cy + 10] });
  if (moid.ok) {
    const o = moid.outputs, q = [o.x1_km, o.y1_km, o.z1_km, o.x2_km, o.y2_km, o.z2_km].map((v) => v / auKm);
    ctx.strokeStyle = INK; ctx.lineWidth = 2.5;
    ctx.beginPath(); ctx.moveTo(sx(q[0], q[1]), sy(...q)); ctx.lineTo(sx(q[3], q[4]), sy(q[3], q[4], q[5])); ctx.stroke();
    // The label outward from the Sun, clear of the crowded middle, with a leader line to the
    // segment; nearer or shorter where that leaves the canvas.
    const px = sx(q[3], q[4]), py = sy(q[3], q[4], q[5]), d = Math.hypot(px - cx, py - cy) || 1, ux = (px - cx) / d, uy = (py - cy) / d;
    const side = ux < 0 ? 'right' : 'left', spots = [];
    for (const r of [40, 60, 24, 84]) for (const tilt of [0, 0.5, -0.5]) {
      const a = Math.atan2(uy, ux) + tilt;
      spots.push([px + r * Math.cos(a), py + r * Math.sin(a), side, [px, py]]);
    }
    const text = `MOID ${au(o.moid_au)}`;
    labels.place(text, spots, INK) || labels.near(text, px, py, INK, { gap: 12, rings: [20, 40, 64] }) || labels.place('MOID', spots, INK);
  }
  if (transfer) {
    const a = transfer.arc;
    ctx.strokeStyle = INK; ctx.lineWidth = 2.5;
    ctx.beginPath();
    for (let i = 0; i < a.length; i += 3) ctx[i ? 'lineTo' : 'moveTo'](sx(a[i], a[i + 1]), sy(a[i], a[i + 1], a[i + 2]));
    ctx.stroke();
    const [x, y, z] = transfer.end;
    ctx.beginPath(); ctx.arc(sx(x, y), sy(x, y, z), 6, 0, 7); ctx.stroke();
    labels.place(transfer.text, [[sx(x, y) + 9, sy(x, y, z) + 12], [sx(x, y) - 9, sy(x, y, z) + 12, 'right']], INK) || labels.near(transfer.text, sx(x, y), sy(x, y, z), INK);
  }
  if (!bad) {
    ctx.lineWidth = 1;
    bodies.forEach(([, , color, small], k) => {
      ctx.strokeStyle = ctx.fillStyle = tone(color);
      ctx.globalAlpha = 0.5;
      ctx.beginPath();
      trails.forEach((t, i) => ctx[i ? 'lineTo' : 'moveTo'](sx(t[3 * k], t[3 * k + 1]), sy(t[3 * k], t[3 * k + 1], t[3 * k + 2])));
      ctx.stroke();
      ctx.globalAlpha = 1;
      const [x, y] = at[k];
      ctx.beginPath(); ctx.arc(x, y, small ? 3 : 4.5, 0, 7); ctx.fill();
    });
    // The Earth's and Halley's names first (Question 4's pair), further out with a leader line
    // where need be; then the others', beside their dots or not at all.
    const pair = (k) => bodies[k][0] === 'earth' || bodies[k][0] === 'halley';
    for (const k of bodies.map((_, i) => i).sort((a, b) => pair(b) - pair(a))) {
      const [, name, color] = bodies[k], [x, y] = at[k];
      labels.place(name, [[x + 6, y - 7], [x + 6, y + 8], [x - 6, y - 7, 'right'], [x - 6, y + 8, 'right']], color) || (pair(k) && labels.near(name, x, y, color, { gap: 10, rings: [16, 30] }));
    }
  }
}

/** The Earth–Halley distance chart: ca ({ jds, d, jd, min }, solar3d.mjs' closestApproach), the
 *  view's date jd as a line when it falls inside. */
export function paintDistance(ctx, w, h, ca, jd) {
  const box = { x: 52, y: 8, w: w - 62, h: h - 40 };
  const x0 = ca.jds[0], x1 = ca.jds[ca.jds.length - 1], y1 = Math.max(...ca.d) * 1.05;
  const X = (t) => box.x + ((t - x0) / (x1 - x0)) * box.w, Y = (d) => box.y + box.h - (d / y1) * box.h;
  drawAxes(ctx, { w, h, x0: 0, x1: x1 - x0, y0: 0, y1, sx: (v) => X(x0 + v), sy: Y, xUnit: 'days from 1985-07-01', yUnit: 'au', box, yStep: 1 });
  ctx.strokeStyle = tone(COLORS[3]); ctx.lineWidth = 1.5;
  ctx.beginPath();
  ca.d.forEach((d, i) => ctx[i ? 'lineTo' : 'moveTo'](X(ca.jds[i]), Y(d)));
  ctx.stroke();
  ctx.fillStyle = tone(COLORS[4]);
  ctx.beginPath(); ctx.arc(X(ca.jd), Y(ca.min), 4, 0, 7); ctx.fill();
  const right = X(ca.jd) > w - 170;
  label(ctx, `closest ${au(ca.min)}, ${isoDate(ca.jd)}`, X(ca.jd) + (right ? -6 : 6), Y(ca.min) - 10, COLORS[4], right ? 'right' : 'left');
  if (jd >= x0 && jd <= x1) { ctx.fillStyle = MUTED; ctx.fillRect(X(jd), box.y, 1, box.h); }
}
