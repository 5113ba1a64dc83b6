// The header's controls (web/pagetools.mjs) in a DOM (linkedom), with the core's presets: the
// preset menu reports a choice and shows the preset chosen with its description, or "Mixed"
// while panels have their own; the copy buttons copy the link they are given; Settings folds
// the controls; the theme menu sets <html data-theme>; the other buttons report to the page
// (Print handout opens a dialog: aria-haspopup).
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadCalc, useDom } from './helpers.mjs';

await useDom();
const { createPageTools } = await import('../../web/pagetools.mjs');
const calc = await loadCalc();
const presets = calc.presets();
let clip = null;
Object.defineProperty(globalThis, 'navigator', { configurable: true, value: { clipboard: { writeText: async (t) => { clip = t; } } } });

function rig() {
  const log = [];
  const header = document.createElement('header');
  const t = createPageTools(header, presets, 'course', false, {
    preset: (v) => log.push(['preset', v]), exercise: (on) => log.push(['exercise', on]),
    link: () => 'https://example.org/apsis.html#c=precise', exerciseLink: () => 'https://example.org/apsis.html?exercise#',
    blank: () => log.push(['blank']), handout: () => log.push(['handout']),
  });
  header.append(t.toggle, t.tools, t.info);
  const q = (s) => header.querySelector(s);
  return { t, log, q, header };
}
const fire = (el, type) => el.dispatchEvent(new Event(type));

test('the preset menu: the page’s presets, a choice reported, the preset shown with its description, or Mixed', () => {
  const { t, log, q } = rig();
  const sel = q('#preset');
  assert.deepEqual([...sel.options].map((o) => o.value), presets.map((p) => p.id));
  assert.equal(sel.value, 'course');
  assert.equal(q('#preset-info').textContent, presets.find((p) => p.id === 'course').description);
  sel.value = 'precise';
  fire(sel, 'change');
  assert.deepEqual(log, [['preset', 'precise']]);
  t.show('precise', 0);
  assert.equal(q('#preset-info').textContent, presets.find((p) => p.id === 'precise').description);
  t.show('precise', 2);
  assert.equal(sel.value, '', 'the Mixed entry is chosen');
  assert.equal(sel.options[sel.options.length - 1].textContent, 'Mixed: 2 panels have their own');
  t.show('precise', 1);
  assert.equal(sel.options[sel.options.length - 1].textContent, 'Mixed: 1 panel has its own');
  t.show('course', 0);
  assert.equal(sel.options.length, presets.length, 'Mixed leaves the menu');
  assert.equal(sel.value, 'course');
});

test('the copy buttons copy their link; Settings folds the controls; theme, exercise, blank and print', async () => {
  const { log, q, header } = rig();
  const [link, exLink] = [...header.querySelectorAll('button')].filter((b) => /^Copy/.test(b.textContent));
  fire(link, 'click');
  await new Promise((r) => setTimeout(r, 0));
  assert.equal(clip, 'https://example.org/apsis.html#c=precise');
  assert.equal(link.textContent, 'Link copied');
  assert.equal(exLink.id, 'exercise-link');
  fire(exLink, 'click');
  await new Promise((r) => setTimeout(r, 0));
  assert.equal(clip, 'https://example.org/apsis.html?exercise#');
  const toggle = q('.tools-toggle');
  fire(toggle, 'click');
  assert.equal(toggle.getAttribute('aria-expanded'), 'true');
  assert.ok(header.classList.contains('tools-open'));
  fire(toggle, 'click');
  assert.equal(toggle.getAttribute('aria-expanded'), 'false');
  const theme = q('#theme');
  theme.value = 'dark';
  fire(theme, 'change');
  assert.equal(document.documentElement.dataset.theme, 'dark');
  theme.value = 'auto';
  fire(theme, 'change');
  assert.equal(document.documentElement.dataset.theme, undefined);
  const ex = q('#exercise');
  ex.checked = true;
  fire(ex, 'change');
  fire(q('#blank'), 'click');
  const print = [...header.querySelectorAll('button')].find((b) => b.textContent === 'Print handout');
  assert.equal(print.getAttribute('aria-haspopup'), 'dialog');
  fire(print, 'click');
  assert.deepEqual(log, [['exercise', true], ['blank'], ['handout']]);
});
