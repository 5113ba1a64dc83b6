// The page's words for the core's messages: the core names inputs by key ("rp_km") and by
// "Label (key)"; the page says the schema's labels (web/README.md, "Exercises, blank start, print").
// Used by the panels (form.mjs) and the transfer drawing (transferplot.mjs).

/** A core message as the page speaks it: the core names inputs "Label (key)" and sometimes by
 *  key alone; the page drops the "(key)" and puts the schema's label for a bare key, and starts
 *  the sentence with a capital ("needs exactly two of rp_km, ra_km" reads "… periapsis radius
 *  r_p, apoapsis radius r_a"). The CLI keeps the keys (wasm/cli.mjs). */
export function inWords(message, spec, rule = false, capital = true) {
  const names = new Map();
  for (const r of [...(spec?.inputs ?? []), ...(spec?.outputs ?? [])]) if (r.label && !names.has(r.key)) names.set(r.key, r.label);
  let s = String(message ?? '').replace(/\s*\(([A-Za-z][A-Za-z0-9_]*)\)/g, (m, k) => (names.has(k) ? '' : m));
  // A rule line (spec.rule) names inputs by bare keys only, also those without "_" (e, F, revs),
  // and a key inside a label (M0_deg's "… at epoch_jd") becomes that key's label too.
  // Two keys of one label ("a1_au|a1_km", one quantity in two units) read as that label once
  // (done on the keys: a backreference over the labels backtracked differently in Chromium's V8).
  if (rule) s = s.replace(/\b([A-Za-z][A-Za-z0-9_]*)\|([A-Za-z][A-Za-z0-9_]*)\b/g, (m, a, b) => (names.has(a) && names.get(a) === names.get(b) ? a : m));
  const word = rule ? /`?\b([A-Za-z][A-Za-z0-9_]*)\b`?/g : /`?\b([A-Za-z][A-Za-z0-9]*_[A-Za-z0-9_]+)\b`?/g;
  const say = (k) => mid(rule ? names.get(k).replace(/\b[A-Za-z][A-Za-z0-9]*_[A-Za-z0-9_]+\b/g, (j) => (j !== k && names.has(j) ? mid(names.get(j)) : j)) : names.get(k));
  s = s.replace(word, (m, k) => (names.has(k) ? say(k) : m));
  // "r1_km|alt1_km" reads "radius r₁ or altitude of point 1"; "a|a" and "x (x)" once.
  if (rule) s = s.replace(/([^|,;]+)\|\1(?![^|,;])/g, '$1').replace(/\|/g, ' or ').replace(/([^,;()]+) \(\1\)/g, '$1');
  return capital ? s.charAt(0).toUpperCase() + s.slice(1) : s;
}

// Mid-sentence a label starts in lower case, unless it starts with a name (Earth, Julian).
export const mid = (label) => (/^[A-Z][a-z]/.test(label) && !/^(Earth|Greenwich|Julian|Sun|Moon)\b/.test(label) ? label[0].toLowerCase() + label.slice(1) : label);
