// Boxes that scroll sideways (wide tables, long formulas): while their content overflows they
// take keyboard focus, so arrow keys can scroll them (WCAG 2.2 2.1.1; axe-core's
// scrollable-region-focusable), and get the class "overflows", which style.css turns into a
// visible "scroll sideways" cue.

const SCROLLERS = '.table-wrap .scroll, .formula, .substituted, .results';

/** Watches every scroller under `root`, now and as the page adds more (worked solutions are
 *  built when opened). */
export function watchScrollers(root) {
  const seen = new WeakSet();
  const check = (el) => {
    const over = el.scrollWidth > el.clientWidth + 1;
    el.classList.toggle('overflows', over);
    // Focusable only when it scrolls and holds nothing focusable of its own.
    if (over && !el.querySelector('button, input, select, a[href], [tabindex]')) el.tabIndex = 0;
    else if (el.getAttribute('tabindex') === '0') el.removeAttribute('tabindex');
  };
  // A scroller's children are watched for their size too: a child that grows is checked as the
  // scroller it is in (checked as itself, a formula's unseen whole <math>, 1 px wide, took focus).
  const sizes = new ResizeObserver((entries) => { for (const e of entries) { const el = e.target.closest(SCROLLERS); if (el) check(el); } });
  const scan = (node) => {
    if (!(node instanceof Element)) return;
    const found = node.matches(SCROLLERS) ? [node] : [];
    for (const el of [...found, ...node.querySelectorAll(SCROLLERS)]) {
      if (seen.has(el)) continue;
      seen.add(el);
      sizes.observe(el);
      for (const kid of el.children) sizes.observe(kid);
    }
  };
  scan(root);
  // Each added element's own subtree (rescanning its parent's, as before, went over every
  // panel's earlier nodes again for each node added while the page is built); one added to a
  // scroller already watched is watched as its other children are.
  new MutationObserver((records) => {
    for (const r of records) {
      for (const n of r.addedNodes) {
        if (!(n instanceof Element)) continue;
        scan(n);
        if (seen.has(r.target)) sizes.observe(n);
      }
    }
  }).observe(root, { childList: true, subtree: true });
}
