// The contents and the search box: every part of the page, grouped by chapter, with the
// homework's question labels (a sidebar on a wide screen, a menu on a phone, web/style.css), and a
// search over each problem's name, id, question label and words (its summary, its inputs' and
// outputs' labels), by keyboard alone: "/" focuses it, arrows choose, Enter goes.
// renderContents builds the DOM from data only (no listeners), so it can be built ahead of the
// script (scripts/prerender.mjs); bindContents gives it its behaviour in the page.
import { h } from './dom.mjs';

/** entries: [{ key, chapter, title, question?, words? }] in page order; chapters: [{ id, title }]. */
export function renderContents(chapters, entries) {
  return h('nav', { class: 'toc noprint', id: 'contents', 'aria-label': 'Contents' },
    h('div', { class: 'toc-bar' },
      h('button', { type: 'button', class: 'small toc-toggle', 'aria-expanded': 'false', 'aria-controls': 'toc-list', text: 'Contents' }),
      h('div', { class: 'search' },
        h('label', { for: 'search', class: 'offscreen', text: 'Search the problems' }),
        h('input', { type: 'search', id: 'search', role: 'combobox', 'aria-expanded': 'false', 'aria-controls': 'search-list', 'aria-autocomplete': 'list',
          'aria-describedby': 'search-hint', placeholder: 'Search (press /)', autocomplete: 'off', spellcheck: 'false', maxlength: 60 }),
        h('span', { id: 'search-hint', class: 'offscreen', text: 'Type a name, an id or a question; arrows choose, Enter goes.' }),
        h('ul', { id: 'search-list', role: 'listbox', 'aria-label': 'Matching problems', hidden: true }))),
    h('div', { class: 'toc-list', id: 'toc-list' }, chapters.map((c) => h('div', { class: 'toc-chapter' },
      h('a', { class: 'toc-head', href: `#at=${c.id}`, 'data-go': c.id, text: c.title }),
      h('ol', null, entries.filter((e) => e.chapter === c.id).map((e) => h('li', null,
        h('a', { href: `#at=${e.key}`, 'data-go': e.key }, e.question ? h('span', { class: 'qnum', text: `${e.question} · ` }) : null, e.title))))))));
}

/** The words a problem is found by: its title, id, question label, summary and labels. */
export function searchText(e) {
  return [e.title, e.key, e.question, ...(e.words ?? [])].filter(Boolean).join(' ').toLowerCase();
}

/** The entries matching `query`: every word of it in the entry's text; an exact id or a title
 *  that starts with the query first. At most `max`. */
export function search(entries, query, max = 8) {
  const words = query.toLowerCase().split(/\s+/).filter(Boolean);
  if (!words.length) return [];
  const q = query.trim().toLowerCase();
  const rank = (e) => (e.key.toLowerCase() === q || e.question?.toLowerCase() === q ? 0 : e.title.toLowerCase().startsWith(q) ? 1 : e.question?.toLowerCase().includes(q) ? 2 : 3);
  return entries.map((e, i) => [e, i, searchText(e)]).filter(([, , t]) => words.every((w) => t.includes(w)))
    .sort(([a, i], [b, j]) => rank(a) - rank(b) || i - j).slice(0, max).map(([e]) => e);
}

/** Gives the contents their behaviour: go(key) is the shell's navigation (build, scroll, focus). */
export function bindContents(nav, entries, go) {
  const list = nav.querySelector('#toc-list'), toggle = nav.querySelector('.toc-toggle');
  const box = nav.querySelector('#search'), results = nav.querySelector('#search-list');
  const close = () => { results.hidden = true; box.setAttribute('aria-expanded', 'false'); box.removeAttribute('aria-activedescendant'); };
  const setOpen = (on) => { nav.classList.toggle('open', on); toggle.setAttribute('aria-expanded', String(on)); };
  toggle.addEventListener('click', () => setOpen(!nav.classList.contains('open')));
  nav.addEventListener('click', (e) => {
    const a = e.target.closest('a[data-go]');
    if (!a) return;
    e.preventDefault();
    setOpen(false);
    go(a.dataset.go);
  });
  let found = [], chosen = -1, closing = 0;
  const choose = (i) => {
    chosen = i;
    [...results.children].forEach((li, k) => li.setAttribute('aria-selected', String(k === i)));
    if (i >= 0) box.setAttribute('aria-activedescendant', results.children[i].id);
    else box.removeAttribute('aria-activedescendant');
  };
  const show = () => {
    clearTimeout(closing);
    found = search(entries, box.value);
    results.replaceChildren(...(found.length ? found.map((e, k) => h('li', { role: 'option', id: `found-${k}`, 'data-go': e.key, 'aria-selected': 'false' },
      e.question ? h('span', { class: 'qnum', text: `${e.question} · ` }) : null, e.title, ' ', h('code', { class: 'pid', text: e.key })))
      : [h('li', { class: 'muted', role: 'option', 'aria-disabled': 'true', text: box.value.trim() ? 'Nothing matches.' : 'Type a name, an id or a question.' })]));
    results.hidden = false;
    box.setAttribute('aria-expanded', 'true');
    choose(found.length ? 0 : -1);
  };
  const goTo = (e) => { close(); setOpen(false); box.value = ''; go(e.key); };
  // An empty box (Escape clears a search field) closes the list.
  box.addEventListener('input', () => (box.value.trim() ? show() : close()));
  box.addEventListener('keydown', (e) => {
    if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
      e.preventDefault();
      if (results.hidden) show();
      if (found.length) choose((chosen + (e.key === 'ArrowDown' ? 1 : found.length - 1)) % found.length);
    } else if (e.key === 'Enter') {
      e.preventDefault();
      if (found[chosen]) goTo(found[chosen]);
    } else if (e.key === 'Escape') close();
  });
  // Leaving the box closes the list a moment later (a click on a choice lands first); coming
  // back to it before then keeps it open, so an old blur cannot close the list of a new search.
  box.addEventListener('blur', () => { closing = setTimeout(close, 150); });
  box.addEventListener('focus', () => clearTimeout(closing));
  results.addEventListener('mousedown', (e) => e.preventDefault());   // keep the focus in the box
  results.addEventListener('click', (e) => { const li = e.target.closest('li[data-go]'); if (li) goTo(entries.find((x) => x.key === li.dataset.go)); });
  // "/" anywhere but in a field focuses the search.
  addEventListener('keydown', (e) => {
    if (e.key !== '/' || e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    if (t instanceof HTMLElement && (t.isContentEditable || /^(INPUT|SELECT|TEXTAREA)$/.test(t.tagName))) return;
    e.preventDefault();
    box.focus();
  });
  return { list, box, setOpen };
}
