// Where a drawing's labels go: the geometry of text boxes and a placer that tries candidate spots
// around an anchor and keeps the first whose box stays inside the frame and clear of every box
// placed before; further out, the label is joined to its anchor by a leader line; when nothing
// fits, a shorter text is tried, then the label is left out. No canvas here: the text's width
// comes from measure() (ctx.measureText in web/plot.mjs labelPlacer), so tests/node/web-labels
// checks the geometry in Node.
//
// A box is { x, y, w, h } in CSS px (x, y its top-left corner). A spot is [x, y, align, anchor]:
// the text's reference point (its vertical middle), its alignment ('left', 'right' or
// 'center') and, for a spot away from its anchor, the anchor [ax, ay] the leader line starts at.

/** True when boxes a and b overlap by more than `slack` px along both axes. */
export const intersects = (a, b, slack = 0) =>
  a.x + slack < b.x + b.w && b.x + slack < a.x + a.w && a.y + slack < b.y + b.h && b.y + slack < a.y + a.h;

/** True when box a lies inside box f (within `slack` px). */
export const inside = (a, f, slack = 0) =>
  a.x >= f.x - slack && a.y >= f.y - slack && a.x + a.w <= f.x + f.w + slack && a.y + a.h <= f.y + f.h + slack;

/** The box of a text `wd` px wide drawn at (x, y) with `align` and a middle baseline: `ht` px tall
 *  and `pad` px wider on each side. */
export function textBox(x, y, wd, align = 'left', ht = 16, pad = 2) {
  const left = align === 'right' ? x - wd : align === 'center' ? x - wd / 2 : x;
  return { x: left - pad, y: y - ht / 2, w: wd + 2 * pad, h: ht };
}

/** Candidate spots around an anchor (ax, ay), nearest first: right, left, above, below and the
 *  four diagonals at `gap` px, then the same further out at each of `rings` px more (those
 *  carrying the anchor, for a leader line). `first` (a spot) is tried before all of them. */
export function around(ax, ay, { gap = 8, rings = [16, 34], first = null } = {}) {
  const spots = first ? [first] : [];
  const ring = (d, lead) => {
    const anchor = lead ? [ax, ay] : undefined, dy = d + 5;
    spots.push([ax + d, ay, 'left', anchor], [ax - d, ay, 'right', anchor], [ax, ay - dy, 'center', anchor], [ax, ay + dy, 'center', anchor],
      [ax + d * 0.8, ay - dy, 'left', anchor], [ax - d * 0.8, ay - dy, 'right', anchor], [ax + d * 0.8, ay + dy, 'left', anchor], [ax - d * 0.8, ay + dy, 'right', anchor]);
  };
  ring(gap, false);
  for (const r of rings) ring(gap + r, true);
  return spots;
}

/** The point of box b nearest to (x, y): where a leader line from an anchor meets its label. */
export function nearestPoint(b, x, y) {
  return [Math.min(b.x + b.w, Math.max(b.x, x)), Math.min(b.y + b.h, Math.max(b.y, y))];
}

/** A placer: measure(text) → width in px; frame: the box every label stays in (null: anywhere).
 *  boxes: every box placed or reserved, in order, each { text, x, y, w, h }. */
export function createPlacer({ measure, frame = null, height = 16, pad = 2 }) {
  const boxes = [];
  const boxOf = (text, x, y, align) => ({ text, ...textBox(x, y, measure(text), align, height, pad) });
  const fits = (b) => (!frame || inside(b, frame)) && !boxes.some((p) => intersects(b, p));
  return {
    boxes, fits,
    /** Keeps a box clear of labels placed later (a legend, a marker). */
    reserve(box, text = '') { boxes.push({ text, ...box }); },
    /** Records a label at (x, y) whether or not it fits; returns its box. */
    put(text, x, y, align = 'left') {
      const b = boxOf(text, x, y, align);
      boxes.push(b);
      return b;
    },
    /** The first of the texts (a label and its shorter forms) at the first spot that fits:
     *  { text, x, y, align, anchor, box }, recorded; null when none fits anywhere. */
    place(texts, spots) {
      for (const text of [texts].flat()) {
        for (const [x, y, align = 'left', anchor] of spots) {
          const b = boxOf(text, x, y, align);
          if (!fits(b)) continue;
          boxes.push(b);
          return { text, x, y, align, anchor, box: b };
        }
      }
      return null;
    },
  };
}
