// Long numbers in the page's number cells read in groups of three digits, parted by a small space
// rather than a comma or a point (ISO 80000-1:2009, 7.3.1; the SI Brochure, 9th ed., 5.4.4), and
// only from five digits on (a four-digit number stands alone there too). The gap is a margin of
// a span (web/style.css .num .g), not a character: the cell's text, what Copy gives and what a
// screen reader reads stay the plain number ("11163473").
import { h, replaceKids } from './dom.mjs';

/** The integer digits of a decimal text in groups of three, or null when nothing is grouped:
 *  "-103917683" → ["-103", "917", "683"]; "11163473.25" → ["11", "163", "473.25"]. */
export function digitGroups(text) {
  const m = /^([-−]?)(\d{5,})(\.\d*)?$/.exec(String(text));
  if (!m) return null;
  const d = m[2], first = d.length % 3 || 3, out = [m[1] + d.slice(0, first)];
  for (let k = first; k < d.length; k += 3) out.push(d.slice(k, k + 3));
  out[out.length - 1] += m[3] ?? '';
  return out;
}

/** Puts the number text into `el`, its digit groups apart (group false: as it is). */
export function putNumber(el, text, group = true) {
  const g = group ? digitGroups(text) : null;
  if (!g) { el.textContent = text; return el; }
  replaceKids(el, g[0], ...g.slice(1).map((t) => h('span', { class: 'g', text: t })));
  return el;
}
