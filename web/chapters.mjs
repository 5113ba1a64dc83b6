// The page's parts built when they are wanted (web/app.mjs): each part once, in its place in its
// chapter's section; a chapter when it is opened (its first part now, the rest one per task);
// every part before printing; the place a link names. Tested in Node (tests/node/web-chapters.test.mjs).
import { h } from './dom.mjs';
import { assertPart } from './parts.mjs';
import { embedControl } from './embedthis.mjs';

const nextTask = () => new Promise((resolve) => setTimeout(resolve, 0));

/** descriptors: key → part descriptor (parts.mjs; panel: true for a problem's), in page order;
 *  sections: chapter id → its <section> (filled by the caller, with each part's slot); built: key
 *  → instance (filled here); page: what create(page) gets; state: the link's Map; embed: the
 *  embed key, if any (no "Embed this" then). */
export function createBuilder(descriptors, sections, built, page, state, embed) {
  // Each part's place in its section, until it is built.
  const slots = new Map([...descriptors.keys()].map((k) => [k, document.createComment(k)]));
  const building = new Map();
  const opened = new Map(), wholes = new Map();   // chapter id → its first part built, all of it built

  /** Builds a part (once): creates it, checks its interface, applies the permalink to it and
   *  puts it in its chapter's section (a part that is not a panel in a block with its title). */
  function buildPart(d) {
    if (built.has(d.key)) return Promise.resolve(built.get(d.key));
    if (building.has(d.key)) return building.get(d.key);
    const slot = slots.get(d.key);
    // A part of the solar system's waits for its module (wasm/facade.mjs loadSolar); if that
    // cannot load, the part's place says so instead.
    const calc = page.calc;
    const solar = calc?.loadSolar && (d.solar || (d.panel && calc.needsSolar(d.key)));
    const made = solar ? calc.loadSolar().then(() => d.create(page), (e) => failedPart(d, e)) : Promise.resolve(d.create(page));
    const done = made.then((inst) => {
      assertPart(d.key, inst);
      inst.applyState?.(state);
      const el = d.panel ? inst.el : h('div', { class: 'block', 'data-part': d.key }, h('h3', { text: d.title }), d.intro ? h('p', { class: 'summary', text: d.intro }) : null, inst.el,
        embed ? null : embedControl(d.embeds ?? [d.key], `Apsis: ${d.title}`));
      if (slot.parentNode) slot.replaceWith(el);
      else sections.get(d.chapter)?.append(el);
      built.set(d.key, inst);
      building.delete(d.key);
      // The trace of what was built (tests/browser/contents.test.mjs; npm run bench).
      performance.mark(`apsis:part:${d.key}`);
      return inst;
    });
    building.set(d.key, done);
    return done;
  }

  /** What stands for a part whose code did not load: its title and why, in its place. */
  function failedPart(d, e) {
    return { el: h('p', { class: 'error', role: 'alert', text: `${d.title}: ${e?.message ?? e}` }) };
  }

  /** Builds a chapter (once): `first` (a part of it, or its first part) now, the rest one part
   *  per task so the page stays responsive; firstDone() runs once that first part is on screen.
   *  Resolves when the first part is built; the section gets data-built when all are. */
  function openChapter(id, first = null, firstDone = null) {
    if (opened.has(id)) return opened.get(id);
    const mine = [...descriptors.values()].filter((d) => d.chapter === id);
    // The part navigated to first, else the chapter's first panel (a reader opening "Launch"
    // meets a panel first), else its first part.
    const head = (first && descriptors.get(first)) || mine.find((d) => d.panel) || mine[0];
    const section = sections.get(id);
    let whole;
    const ready = (head ? buildPart(head) : Promise.resolve()).then(() => {
      firstDone?.();
      performance.mark(`apsis:chapter:${id}`);
      whole = (async () => {
        for (const d of mine) {
          await nextTask();
          await buildPart(d);
        }
        section.dataset.built = '';
      })();
    });
    opened.set(id, ready);
    wholes.set(id, ready.then(() => whole));
    return ready;
  }

  return {
    slots, opened, wholes, buildPart, openChapter,
    /** Every chapter, every part (before printing the handout). */
    async buildAll() {
      // Without waiting a task between parts: the print dialog waits for this, the reader asked.
      for (const d of descriptors.values()) await buildPart(d);
      for (const s of sections.values()) s.dataset.built = '';
    },
    chapterOf(key) {
      if (!key) return null;
      return sections.has(key) ? key : descriptors.get(key)?.chapter ?? null;
    },
    /** The element a key names: a part's (its block or panel), or a chapter's section. */
    placeOf(key) {
      if (sections.has(key)) return sections.get(key);
      const inst = built.get(key);
      return inst ? (descriptors.get(key).panel ? inst.el : inst.el.closest('.block') ?? inst.el) : null;
    },
  };
}

/** The place a link names: at=<part or chapter> (state, the link's Map), or an old anchor in
 *  `hash` (#launch, #p-orbit.kepler); null for none. */
export function startAt(state, hash, descriptors, sections) {
  const at = state.get('at');
  if (at && (descriptors.has(at) || sections.has(at))) return at;
  let old = '';
  try { old = decodeURIComponent(hash.slice(1)); } catch { /* a malformed %-escape names no anchor */ }
  if (sections.has(old)) return old;
  if (old.startsWith('p-') && descriptors.has(old.slice(2))) return old.slice(2);
  return null;
}
