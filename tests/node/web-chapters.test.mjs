// Building the page's parts (web/chapters.mjs) in a DOM (linkedom), over a registry of the shape
// the shell walks: a part is built once (two calls share one build), in its slot in its chapter,
// a drawing in a block with its title and "Embed this" (none in an embed), its interface checked
// and the link applied; a chapter's head (its first panel, or the part navigated to) is built
// first, the rest one part per task; every part before print; the place a link names.
import test from 'node:test';
import assert from 'node:assert/strict';
import { useDom } from './helpers.mjs';

await useDom();
const { createBuilder, startAt } = await import('../../web/chapters.mjs');

function rig({ embed = null, bad = false } = {}) {
  const made = [];
  const applied = [];
  const part = (key, chapter, extra = {}) => ({
    key, chapter, title: `Title ${key}`,
    create: async () => {
      made.push(key);
      const el = document.createElement(extra.panel ? 'section' : 'canvas');
      el.id = `el-${key}`;
      if (bad && key === 'plot:b') return { el, update: 'not a function' };
      return { el, applyState: (m) => applied.push([key, m.get('x')]) };
    },
    ...extra,
  });
  const list = [part('plot:a', 'one', { intro: 'Before the panels.' }), part('p.one', 'one', { panel: true }), part('plot:b', 'one'), part('p.two', 'two', { panel: true }), part('table:c', 'two')];
  const descriptors = new Map(list.map((d) => [d.key, d]));
  const sections = new Map();
  const built = new Map();
  const b = createBuilder(descriptors, sections, built, {}, new Map([['x', 'link']]), embed);
  for (const id of ['one', 'two']) {
    const s = document.createElement('section');
    s.id = id;
    sections.set(id, s);
    for (const d of list) if (d.chapter === id) s.append(b.slots.get(d.key));
    document.body.append(s);
  }
  return { b, made, applied, built, sections, descriptors };
}
const kids = (s) => [...s.childNodes].map((n) => (n.nodeType === 8 ? `slot ${n.data}` : n.dataset.part ?? n.id));

test('a part is built once, in its slot: a drawing in a block with its title, intro and Embed this', async () => {
  const { b, made, applied, descriptors, sections } = rig();
  const inst = await b.buildPart(descriptors.get('plot:a'));
  const again = await b.buildPart(descriptors.get('plot:a'));
  assert.equal(again, inst, 'the same instance');
  assert.deepEqual(made, ['plot:a'], 'created once');
  assert.deepEqual(kids(sections.get('one')), ['plot:a', 'slot p.one', 'slot plot:b']);
  const block = sections.get('one').firstChild;
  assert.equal(block.className, 'block');
  assert.equal(block.querySelector('h3').textContent, 'Title plot:a');
  assert.equal(block.querySelector('p.summary').textContent, 'Before the panels.');
  assert.equal(block.children[2], inst.el);
  assert.equal(block.children.length, 4, 'title, intro, the part, Embed this');
  assert.equal(block.lastChild.className, 'embed-this noprint');
  assert.deepEqual(applied, [['plot:a', 'link']], 'the link applied once');
  // A panel is its own element, with no block around it.
  const panel = await b.buildPart(descriptors.get('p.one'));
  assert.equal(sections.get('one').childNodes[1], panel.el);
});

test('two calls at once share one build; an embed has no Embed this; a bad instance is refused', async () => {
  const { b, made, descriptors, sections } = rig({ embed: 'plot:a', bad: true });
  const [p, q] = await Promise.all([b.buildPart(descriptors.get('plot:a')), b.buildPart(descriptors.get('plot:a'))]);
  assert.equal(p, q);
  assert.deepEqual(made, ['plot:a']);
  assert.equal(sections.get('one').firstChild.children.length, 3, 'title, intro, the part: no Embed this');
  await assert.rejects(b.buildPart(descriptors.get('plot:b')), /part plot:b: update is not a function/);
});

test('opening a chapter builds its first panel first, then the rest one part per task, then marks it built', async () => {
  const { b, made, sections } = rig();
  let first = null;
  await b.openChapter('one', null, () => { first = [...made]; });
  assert.deepEqual(first, ['p.one'], 'the panel before the drawing above it');
  assert.deepEqual(made, ['p.one'], 'the rest waits for the next tasks');
  assert.equal(b.openChapter('one'), b.opened.get('one'), 'once');
  await b.wholes.get('one');
  assert.deepEqual(made, ['p.one', 'plot:a', 'plot:b']);
  assert.deepEqual(kids(sections.get('one')), ['plot:a', 'el-p.one', 'plot:b'], 'each in its place');
  assert.equal(sections.get('one').dataset.built, '');
  assert.equal(sections.get('two').dataset.built, undefined, 'the other chapter untouched');
  // Navigating to a part opens its chapter at it.
  await b.openChapter('two', 'table:c');
  assert.equal(made[3], 'table:c');
  assert.equal(b.chapterOf('table:c'), 'two');
  assert.equal(b.chapterOf('two'), 'two');
  assert.equal(b.placeOf('table:c').className, 'block');
  assert.equal(b.placeOf('two'), sections.get('two'));
  await b.buildAll();
  assert.deepEqual([...made].sort(), ['p.one', 'p.two', 'plot:a', 'plot:b', 'table:c']);
});

test('the place a link names: at= a part or a chapter, or an old anchor; nothing else', () => {
  const { descriptors, sections } = rig();
  const at = (hash, state = new Map()) => startAt(state, hash, descriptors, sections);
  assert.equal(at('#at=plot:b', new Map([['at', 'plot:b']])), 'plot:b');
  assert.equal(at('', new Map([['at', 'two']])), 'two');
  assert.equal(at('', new Map([['at', 'nowhere']])), null);
  assert.equal(at('#two'), 'two');
  assert.equal(at('#p-p.two'), 'p.two');
  assert.equal(at('#p-nowhere'), null);
  assert.equal(at('#%E0%A4%A'), null, 'a malformed escape');
});

test('a part of the solar system\'s is made once its module is loaded; if it cannot load, its place says why', async () => {
  const order = [];
  let fail = false;
  const calc = {
    loadSolar: () => { order.push('load'); return fail ? Promise.reject(new Error('apsis-solar.js did not load')) : Promise.resolve(); },
    needsSolar: (id) => id === 'p.sun',
  };
  const mk = (key, extra = {}) => ({ key, chapter: 'one', title: `Title ${key}`, create: () => { order.push(key); return { el: document.createElement('canvas') }; }, ...extra });
  const list = [mk('plot:sun', { solar: true }), mk('p.sun', { panel: true }), mk('p.plain', { panel: true })];
  const build = () => {
    const descriptors = new Map(list.map((d) => [d.key, d]));
    const s = document.createElement('section');
    const b = createBuilder(descriptors, new Map([['one', s]]), new Map(), { calc }, new Map(), null);
    for (const d of list) s.append(b.slots.get(d.key));
    return { b, s, descriptors };
  };
  const { b, descriptors } = build();
  for (const k of ['plot:sun', 'p.sun', 'p.plain']) await b.buildPart(descriptors.get(k));
  // The drawing marked solar and the panel whose problem needs it wait for the module; the other does not.
  assert.deepEqual(order, ['load', 'plot:sun', 'load', 'p.sun', 'p.plain']);
  order.length = 0;
  fail = true;
  const broken = build();
  const inst = await broken.b.buildPart(broken.descriptors.get('plot:sun'));
  assert.deepEqual(order, ['load'], 'not created');
  assert.equal(inst.el.getAttribute('role'), 'alert');
  assert.equal(broken.s.querySelector('[data-part="plot:sun"] p.error').textContent, 'Title plot:sun: apsis-solar.js did not load');
  await broken.b.buildPart(broken.descriptors.get('p.plain'));
  assert.deepEqual(order, ['load', 'p.plain'], 'the rest is built');
});
