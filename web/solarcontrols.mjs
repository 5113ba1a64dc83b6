// The solar view's playback and date controls (web/solar3d.mjs): the date field (text the core
// reads), the slider, Play/Pause, the speed, the view's toolbar, an error line and a note.
// Tested in Node (tests/node/web-solarcontrols.test.mjs).
import { h } from './dom.mjs';
import { isoDate } from './dates.mjs';

export const SPEEDS = [1, 10, 30, 100, 365];   // days per second

/** jd: the date shown first; range: [JD0, JD1] the slider's; on: { date(text) (typed),
 *  jd(t) (slid), play() (the button) }; toolbar: an element. Returns { el, speed() (days per
 *  second), playing(on), error(message | null), note(text), show(jd) }. */
export function createSolarControls(jd, [jd0, jd1], on, toolbar) {
  const err = h('p', { class: 'error', role: 'alert', hidden: true });
  const note = h('p', { class: 'note' });
  const date = h('input', { type: 'text', id: 'solar-date', class: 'short', size: 10, inputmode: 'numeric', maxlength: 30, value: isoDate(jd), onchange: () => on.date(date.value) });
  const slider = h('input', { type: 'range', min: jd0, max: jd1, step: 1, value: jd, 'aria-label': 'Date slider', oninput: () => on.jd(+slider.value) });
  const speed = h('select', { id: 'solar-speed' }, SPEEDS.map((s) => h('option', { value: s, text: `${s} days per second`, selected: s === 30 })));
  const play = h('button', { type: 'button', class: 'small', text: 'Play', 'aria-pressed': 'false', onclick: () => on.play() });
  return {
    el: h('div', { class: 'plot-controls noprint' },
      h('label', { for: 'solar-date', text: 'Date (UTC) ' }), date, slider, play, h('label', { for: 'solar-speed', text: 'Speed ' }), speed, toolbar, err, note),
    speed: () => +speed.value,
    playing(yes) {
      play.textContent = yes ? 'Pause' : 'Play';
      play.setAttribute('aria-pressed', String(yes));
    },
    error(message) {
      if (message) err.textContent = message;
      err.hidden = !message;
    },
    note(text) { note.textContent = text; },
    /** The field (unless the reader is typing in it) and the slider at jd. */
    show(t) {
      if (document.activeElement !== date) date.value = isoDate(t);
      slider.value = t;
    },
  };
}
