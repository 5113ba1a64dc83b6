// The takeover of the first view the HTML holds (scripts/prerender.mjs; web/app.mjs): the page's
// own build is put in its place in one task, after checking they are the same DOM, and what a
// reader typed before the script ran is carried over. Tested in Node (tests/node/web-takeover.test.mjs).

/** Puts the first view built here in place of the one the HTML holds ([old, new] pairs; live:
 *  the HTML's <main>; panels: problem id → panel), in one task, so nothing moves:
 *  <html data-takeover> says "same" when every pair was equal (tests/browser/prerender.test.mjs),
 *  else which one was not. What a reader typed into the
 *  HTML's fields before the script ran is carried over, and the focus stays where it was. */
export function takeOver(live, panels, pairs) {
  // The HTML parser joins adjacent text nodes ("Hohmann transfer", " "): so does normalize().
  for (const [, b] of pairs) b.normalize();
  const differ = pairs.filter(([a, b]) => !a || !a.isEqualNode(b)).map(([a, b]) => `${(a ?? b).id || (a ?? b).className || (a ?? b).tagName} (${a ? firstDifference(a, b) : 'missing'})`);
  document.documentElement.dataset.takeover = differ.length ? `differs: ${differ.join(', ')}` : 'same';
  const typed = [];
  for (const el of live.querySelectorAll('[data-problem] [data-input]')) {
    const moved = el.type === 'checkbox' ? el.checked !== el.defaultChecked : el.tagName === 'SELECT' ? [...el.options].some((o) => o.selected !== o.defaultSelected) : el.value !== el.defaultValue;
    if (moved) typed.push([el.closest('[data-problem]').dataset.problem, el.dataset.input, el.type === 'checkbox' ? String(el.checked) : el.value]);
  }
  const focused = document.activeElement?.id;
  for (const [a, b] of pairs) if (a) a.replaceWith(b); else if (b.classList.contains('skip')) document.body.prepend(b);
  if (focused) document.getElementById(focused)?.focus({ preventScroll: true });
  const touched = new Set();
  for (const [pid, key, v] of typed) { panels.get(pid)?.fields.get(key)?.set(v); touched.add(pid); }
  for (const pid of touched) panels.get(pid)?.solve();
}

/** Where two trees first differ, as a path of tag names, for <html data-takeover>. */
export function firstDifference(a, b, path = '') {
  const here = `${path}/${a.nodeName.toLowerCase()}${a.id ? `#${a.id}` : ''}`;
  if (a.nodeType !== b.nodeType || a.nodeName !== b.nodeName) return `${here}: ${a.nodeName} vs ${b.nodeName}`;
  if (a.nodeType !== 1) return a.isEqualNode(b) ? null : `${here}: “${String(a.nodeValue).slice(0, 40)}” vs “${String(b.nodeValue).slice(0, 40)}”`;
  const names = new Set([...a.getAttributeNames(), ...b.getAttributeNames()]);
  for (const n of names) if (a.getAttribute(n) !== b.getAttribute(n)) return `${here}[${n}]: ${a.getAttribute(n)} vs ${b.getAttribute(n)}`;
  if (a.childNodes.length !== b.childNodes.length) return `${here}: ${a.childNodes.length} vs ${b.childNodes.length} children`;
  for (let i = 0; i < a.childNodes.length; i++) {
    const d = firstDifference(a.childNodes[i], b.childNodes[i], here);
    if (d) return d;
  }
  return null;
}
