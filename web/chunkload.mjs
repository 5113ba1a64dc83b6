// dist/index.html's stand-in for web/chunks.mjs (scripts/bundle-web.mjs swaps it in): a chapter's
// code is the classic script dist/apsis-<name>.js beside the page, added to the document when one
// of its parts is first built. Classic, not an ES module, so it loads from file:// as apsis.js
// does; the CSP's script-src 'self' allows it. The file sets globalThis.apsisChunks[name] to its
// modules' exports, and reads the modules it shares with apsis.js from globalThis.apsisShared.
// Once the opening chapter is built and the page is idle, the rest are fetched too, so that
// printing (Ctrl+P builds every chapter in the beforeprint event, which cannot wait for a
// script) has them.
import { CHUNK_NAMES } from 'apsis:chunk-names';

const loading = new Map();

/** The exports of chapter `name`'s file, once it has run (load is the single file's import). */
export function chunk(name) {
  if (!loading.has(name)) {
    loading.set(name, new Promise((resolve, reject) => {
      const done = () => (globalThis.apsisChunks?.[name] ? resolve(globalThis.apsisChunks[name]) : reject(new Error(`apsis-${name}.js ran but gave no code`)));
      if (globalThis.apsisChunks?.[name]) return done();
      const s = scriptFor(name);
      s.onload = done;
      s.onerror = () => { loading.delete(name); reject(new Error(`apsis-${name}.js did not load (it belongs next to index.html)`)); };
      document.head.append(s);
    }));
  }
  return loading.get(name);
}

/** The script element of chapter `name`'s file: a name of the build's list only. */
function scriptFor(name) {
  if (!CHUNK_NAMES.includes(name)) throw new Error(`no chapter file called ${name}`);
  const s = document.createElement('script');
  s.src = `apsis-${name}.js`;
  return s;
}

function prefetch() {
  for (const name of CHUNK_NAMES) chunk(name).catch(() => {});
}
// After the opening chapter is built (web/app.mjs marks apsis:ready), at the first idle moment.
if (typeof PerformanceObserver === 'function') {
  // Not for an embed (?embed=), which builds only its part (web/app.mjs marks body.embed).
  const embed = () => document.body?.classList.contains('embed') || document.documentElement.classList.contains('pre-embed');
  const later = () => embed() || (globalThis.requestIdleCallback ?? setTimeout)(prefetch, { timeout: 1000 });
  if (performance.getEntriesByName('apsis:ready').length) later();
  else {
    const seen = new PerformanceObserver((list) => {
      if (list.getEntriesByName('apsis:ready').length) { seen.disconnect(); later(); }
    });
    seen.observe({ type: 'mark' });
  }
}
