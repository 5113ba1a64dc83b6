// The header's page-wide controls (web/app.mjs): the constants preset (with "Mixed" while a
// panel's own menu overrides it) and its description, Copy link, Print handout, the theme,
// exercise mode and its link, Blank start, and the Settings button that folds them on a phone.
// Tested in Node (tests/node/web-pagetools.test.mjs).
import { h, selectOf, copyText, flash } from './dom.mjs';
import { repaintAll } from './plot.mjs';

const THEMES = [['auto', 'Theme: system'], ['light', 'Theme: light'], ['dark', 'Theme: dark']];

/** Sets <html data-theme> (style.css and plot.mjs read it) and repaints the drawings. The choice
 *  lasts for this visit: the page stores nothing, and a link should not force a theme. */
function setTheme(t) {
  if (t === 'auto') delete document.documentElement.dataset.theme;
  else document.documentElement.dataset.theme = t;
  repaintAll();
}

/** header: the page's <header>; presets: calc.presets(); preset, exercise: as the page opens;
 *  on: { preset(id), exercise(on), link() and exerciseLink() (the link to copy, written first),
 *  blank(), handout() (Print handout: its dialog) }. Returns { toggle, tools, info, show(id, own) } (own: how many panels
 *  have their own preset). */
export function createPageTools(header, presets, preset, exercise, on) {
  const presetSel = selectOf(presets.map((p) => [p.id, p.label || p.id]), preset, { id: 'preset', 'data-global': 'constants' });
  // Shown while a panel's own menu overrides the page's preset: choosing any preset (the page's
  // own too, which a menu showing it could not fire) then applies it to every panel.
  // (In the menu only then: a menu is as wide as its longest option, hidden or not.)
  const mixed = h('option', { value: '', disabled: true });
  presetSel.addEventListener('change', () => on.preset(presetSel.value));
  const copier = (text, id, link) => {
    const b = h('button', { type: 'button', class: 'small', id, text, onclick: async () => flash(b, (await copyText(link())) ? 'Link copied' : 'Copy failed') });
    return b;
  };
  const info = h('p', { class: 'preset-info', id: 'preset-info' });
  const themeSel = selectOf(THEMES, 'auto', { id: 'theme', 'aria-label': 'Colour theme' });
  themeSel.addEventListener('change', () => setTheme(themeSel.value));
  const exBox = h('input', { type: 'checkbox', id: 'exercise', checked: exercise, onchange: () => on.exercise(exBox.checked) });
  // On a phone the header's controls sit behind this menu button (web/style.css), so the first
  // screen shows the calculator; on a wider screen the button is hidden and they are shown.
  const toggle = h('button', { type: 'button', class: 'small tools-toggle noprint', 'aria-expanded': 'false', 'aria-controls': 'page-tools', text: 'Settings',
    onclick: () => { const open = header.classList.toggle('tools-open'); toggle.setAttribute('aria-expanded', String(open)); } });
  const tools = h('div', { class: 'page-tools noprint', id: 'page-tools' }, h('label', { for: 'preset', text: 'Constants ' }), presetSel,
    copier('Copy link', null, on.link), h('button', { type: 'button', class: 'small', 'aria-haspopup': 'dialog', text: 'Print handout', onclick: on.handout }), themeSel,
    h('span', { class: 'ex-toggle' }, exBox, h('label', { for: 'exercise', text: ' Exercise mode' })), copier('Copy exercise link', 'exercise-link', on.exerciseLink),
    h('button', { type: 'button', class: 'small', id: 'blank', text: 'Blank start', onclick: on.blank }));
  const describe = (id) => { info.textContent = presets.find((p) => p.id === id)?.description ?? ''; };
  describe(preset);
  return {
    toggle, tools, info,
    /** The menu at preset `id`, or at "Mixed" while `own` panels have their own. */
    show(id, own) {
      mixed.textContent = `Mixed: ${own} panel${own === 1 ? ' has its' : 's have their'} own`;
      if (own && !mixed.parentNode) presetSel.append(mixed);
      if (!own) mixed.remove();
      // By the options' selected (the prerender's DOM, scripts/prerender.mjs, has no value setter).
      [...presetSel.options].find((o) => o.value === (own ? '' : id)).selected = true;
      describe(id);
    },
  };
}
