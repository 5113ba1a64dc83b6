// The solar view's date and playback controls (web/solarcontrols.mjs) in a DOM (linkedom): the
// field shows the date of a Julian date and reports what is typed, the slider reports its JD,
// Play reports a press and shows the state it is given, the error line shows and hides, the
// field is not overwritten while the reader types in it.
import test from 'node:test';
import assert from 'node:assert/strict';
import { useDom } from './helpers.mjs';

await useDom();
const { createSolarControls, SPEEDS } = await import('../../web/solarcontrols.mjs');

function rig() {
  const log = [];
  const c = createSolarControls(2446531.5, [2378496.5, 2470171.5], { date: (t) => log.push(['date', t]), jd: (t) => log.push(['jd', t]), play: () => log.push(['play']) }, document.createElement('div'));
  document.body.replaceChildren(c.el);
  const q = (s) => c.el.querySelector(s);
  return { c, log, q };
}

test('the date field, the slider and Play report to the view; the view’s state shows on them', () => {
  const { c, log, q } = rig();
  const date = q('#solar-date'), slider = q('[aria-label="Date slider"]'), play = q('button');
  assert.equal(date.value, '1986-04-11');
  assert.equal(slider.getAttribute('min'), '2378496.5');
  assert.equal(c.speed(), 30, 'thirty days per second at first');
  assert.deepEqual([...q('#solar-speed').options].map((o) => +o.value), SPEEDS);
  date.value = '2061-07-28';
  date.dispatchEvent(new Event('change'));
  slider.value = '2451545';
  slider.dispatchEvent(new Event('input'));
  play.dispatchEvent(new Event('click'));
  assert.deepEqual(log, [['date', '2061-07-28'], ['jd', 2451545], ['play']]);
  c.playing(true);
  assert.equal(play.textContent, 'Pause');
  assert.equal(play.getAttribute('aria-pressed'), 'true');
  c.playing(false);
  assert.equal(play.textContent, 'Play');
  c.show(2451545);
  assert.equal(date.value, '2000-01-01');
  assert.equal(String(slider.value), '2451545');
});

test('the error line shows a message and hides again; the note shows the core’s warnings', () => {
  const { c, q } = rig();
  const err = q('.error');
  assert.equal(err.hidden, true);
  c.error('Date (UTC): not a date');
  assert.equal(err.hidden, false);
  assert.equal(err.textContent, 'Date (UTC): not a date');
  c.error(null);
  assert.equal(err.hidden, true);
  c.note('outside Table 1');
  assert.equal(q('.note').textContent, 'outside Table 1');
});

test('while the reader types in the date field, the playing view does not overwrite it', () => {
  const { c, q } = rig();
  const date = q('#solar-date');
  date.value = '1986-0';
  // linkedom keeps no focus: the field is made the active element as a browser would on focus.
  Object.defineProperty(document, 'activeElement', { value: date, configurable: true });
  c.show(2451545);
  assert.equal(date.value, '1986-0');
  assert.equal(String(q('[aria-label="Date slider"]').value), '2451545', 'the slider still follows');
  delete document.activeElement;
});
