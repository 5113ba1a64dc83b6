// A panel's results as shown (web/form.mjs): which value each output row shows, the note on what
// a year means, and the "Constants:" line. Pure; tested in Node (tests/node/web-panelresults.test.mjs).
import { formatNumber } from '../wasm/format.mjs';

/** The value each of spec's outputs shows for the core's `outputs` ([key, value] in spec order;
 *  undefined hides the row). A value nine orders below the largest of its dimension is rounding
 *  noise (an altitude of 9.09e-13 km beside radii of 6373 km) and shows as 0; two outputs under
 *  one label with one value (inc_deg and the elements' i_deg) show once. */
export function shownValues(specOutputs, outputs) {
  const scale = new Map();
  for (const o of specOutputs) if (typeof outputs[o.key] === 'number') scale.set(o.dimension, Math.max(scale.get(o.dimension) ?? 0, Math.abs(outputs[o.key])));
  const seen = new Map();
  return specOutputs.map((o) => {
    let v = outputs[o.key];
    if (typeof v === 'number' && o.dimension !== 'none' && Math.abs(v) < 1e-9 * scale.get(o.dimension)) v = 0;
    const label = o.label || o.key;
    const twin = typeof v === 'number' && seen.has(label) && Math.abs(seen.get(label) - v) <= 1e-9 * Math.max(1, Math.abs(v));
    if (typeof v === 'number' && !seen.has(label)) seen.set(label, v);
    return [o.key, twin ? undefined : v];
  });
}

/** Which year a value in years means: the Julian year of the units list (yr, 365.25 d). */
export const yearText = (yr) => `A year here is the Julian year: ${yr.factor / 86400} days of 86400 s. A year of 365 days gives values ${formatNumber((yr.factor / 86400 / 365 - 1) * 100, { sig: 2 })}% larger (the AAE 251 key's Halley period of 75.367 years is one).`;

/** The panel's "Constants:" line: the preset and body its result used, each constant's value
 *  (marked where the panel's own field gave it), and whether the panel's preset is not the
 *  page's (pagePreset; presetLabel(id) names it). */
export function describeConstants(c, pagePreset, presetLabel = (id) => id) {
  if (!c) return '';
  // Ten significant digits: every preset's constant in full (398600.4418, 7.292115e-5), and a
  // radius computed on the ellipsoid without its binary tail (6373.248572, not 6373.2485724701355);
  // rates in e-notation (7.292115054e-5).
  // A value of more than nine integer digits keeps one decimal: the Sun's 132712440018.9 (course).
  const d = (x) => formatNumber(x, { sig: Math.max(10, Math.floor(Math.log10(Math.abs(x) || 1)) + 2), shortest: true, expBelow: 1e-3 });
  const typed = (key) => (c.source?.[key] === 'override' ? ' (typed here)' : '');
  const parts = [`μ = ${d(c.mu_km3s2)} km³/s²${typed('mu_km3s2')}`, `R = ${d(c.radius_km)} km${typed('radius_km')}`];
  if (c.site_radius_km != null) parts.push(`site radius ${d(c.site_radius_km)} km${typed('site_radius_km')}`);
  if (c.omega_rads != null) parts.push(`ω = ${d(c.omega_rads)} rad/s${typed('omega_rads')}`);
  const own = pagePreset && c.preset !== pagePreset ? ` This panel's own choice overrides the page's ${presetLabel(pagePreset)}.` : '';
  return `Constants: ${c.preset} preset, ${c.body}: ${parts.join(', ')}.${own}`;
}

