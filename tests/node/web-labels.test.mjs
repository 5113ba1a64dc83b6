// The label placer's geometry (web/labels.mjs) and the axes' tick thinning (web/plot.mjs thinned),
// without a canvas: a text is 7 px per character wide here (measure), as a 12 px sans face about is.
import test from 'node:test';
import assert from 'node:assert/strict';
import { intersects, inside, textBox, around, nearestPoint, createPlacer } from '../../web/labels.mjs';

const measure = (t) => 7 * t.length;

test('boxes: overlap needs more than the slack on both axes; inside is within the frame', () => {
  const a = { x: 0, y: 0, w: 10, h: 10 };
  assert.equal(intersects(a, { x: 9, y: 9, w: 5, h: 5 }), true);
  assert.equal(intersects(a, { x: 10, y: 0, w: 5, h: 5 }), false, 'touching edges do not overlap');
  assert.equal(intersects(a, { x: 9, y: 0, w: 5, h: 5 }, 1), false, 'a pixel of slack');
  assert.equal(intersects(a, { x: 2, y: 12, w: 5, h: 5 }), false, 'apart vertically');
  assert.equal(inside({ x: 1, y: 1, w: 8, h: 8 }, a), true);
  assert.equal(inside({ x: 5, y: 1, w: 8, h: 8 }, a), false);
});

test('textBox: left, right and centre alignment about a middle baseline, padded', () => {
  assert.deepEqual(textBox(100, 50, 40, 'left'), { x: 98, y: 42, w: 44, h: 16 });
  assert.deepEqual(textBox(100, 50, 40, 'right'), { x: 58, y: 42, w: 44, h: 16 });
  assert.deepEqual(textBox(100, 50, 40, 'center', 12, 0), { x: 80, y: 44, w: 40, h: 12 });
});

test('around: the eight spots at the gap first, without a leader; the rings further out carry the anchor', () => {
  const s = around(100, 100, { gap: 8, rings: [16] });
  assert.equal(s.length, 16);
  assert.deepEqual(s[0], [108, 100, 'left', undefined]);
  assert.deepEqual(s[1], [92, 100, 'right', undefined]);
  assert.deepEqual(s[8], [124, 100, 'left', [100, 100]]);
  // Each spot is at least the gap from the anchor along one axis, the rings further than the first.
  for (const [x, y] of s.slice(0, 8)) assert.ok(Math.max(Math.abs(x - 100), Math.abs(y - 100)) >= 6.4);
  for (const [x, y] of s.slice(8)) assert.ok(Math.max(Math.abs(x - 100), Math.abs(y - 100)) >= 19);
  assert.deepEqual(around(0, 0, { first: [1, 2, 'right'] })[0], [1, 2, 'right']);
});

test('nearestPoint: where a leader from the anchor meets the box', () => {
  const b = { x: 10, y: 10, w: 20, h: 10 };
  assert.deepEqual(nearestPoint(b, 0, 15), [10, 15]);
  assert.deepEqual(nearestPoint(b, 40, 0), [30, 10]);
  assert.deepEqual(nearestPoint(b, 15, 12), [15, 12]);
});

test('the placer keeps the first spot clear of earlier boxes and of the frame, then a shorter text, else none', () => {
  const frame = { x: 0, y: 0, w: 200, h: 100 };
  const p = createPlacer({ measure, frame });
  const a = p.place('perihelion', [[100, 50]]);
  assert.deepEqual(a.box, { text: 'perihelion', x: 98, y: 42, w: 74, h: 16 });
  // The same spot is taken: the next one, mirrored left, is used.
  const b = p.place('nu = 0', [[100, 50], [96, 50, 'right']]);
  assert.equal(b.x, 96);
  assert.equal(b.align, 'right');
  assert.ok(!intersects(a.box, b.box));
  // A spot whose box leaves the frame is skipped (the right edge at 200).
  const c = p.place('aphelion', [[170, 80], [100, 80]]);
  assert.equal(c.x, 100);
  // Nothing fits a long text: its short form does.
  const d = p.place(['a long label here', 'short'], [[150, 20]]);
  assert.equal(d.text, 'short');
  assert.equal(p.place('anything', [[100, 50], [96, 50, 'right']]), null, 'both spots taken: left out');
  assert.deepEqual(p.boxes.map((x) => x.text), ['perihelion', 'nu = 0', 'aphelion', 'short']);
  for (let i = 0; i < p.boxes.length; i++) {
    assert.ok(inside(p.boxes[i], frame));
    for (let j = 0; j < i; j++) assert.ok(!intersects(p.boxes[i], p.boxes[j]), `${p.boxes[i].text} / ${p.boxes[j].text}`);
  }
});

test('reserved boxes and put labels are avoided; put records even where it overlaps', () => {
  const p = createPlacer({ measure });
  p.reserve({ x: 0, y: 0, w: 50, h: 20 }, 'legend');
  const put = p.put('title', 10, 10);
  assert.ok(intersects(put, p.boxes[0]), 'put does not move');
  const at = p.place('x', around(10, 10, { gap: 8, rings: [16, 34, 60] }));
  assert.ok(at.anchor, 'moved beyond the first ring: a leader line from the anchor');
  assert.ok(!p.boxes.slice(0, -1).some((b) => intersects(b, at.box)));
});

test('the axes thin their tick labels to every k-th where neighbours would touch', async () => {
  const { thinned } = await import('../../web/plot.mjs');
  const ticks = [0, 1, 2, 3, 4, 5, 6].map((k) => [40 * k, String(10000 * k)]);   // 35 px labels, 40 px apart
  assert.deepEqual(thinned(ticks, measure, 6).map((t) => t[1]), ['0', '20000', '40000', '60000']);
  assert.equal(thinned(ticks, measure, 0).length, 7, 'no gap needed: all kept');
  assert.deepEqual(thinned([[0, 'a'], [1, 'b']], measure, 6), [[0, 'a']]);
});
