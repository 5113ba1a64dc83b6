// The page's permalink (web/app.mjs): which keys a link may carry, the entries the page writes
// (only what differs from the page as it opens; a part not built yet keeps what the link said for
// it), and the writer that puts them in the hash a moment after the last change. Tested in Node
// (tests/node/web-pagestate.test.mjs).
import { parseHash, serializeHash } from './state.mjs';

// The page's own permalink keys; each part declares its own (parts.mjs stateKeys).
export const PAGE_KEYS = new Set(['exercise', 'c', 'embed', 'student', 'at']);

/** The permalink, read once from `hash`: only keys this page knows (see state.mjs for the
 *  defences): the page's own, each problem's inputs ("id:key") and output units ("id:o.key"),
 *  and each part's (parts' stateKeys). */
export function readState(hash, problems, parts) {
  const known = new Set(PAGE_KEYS);
  for (const p of problems) {
    for (const i of p.inputs) known.add(`${p.id}:${i.key}`);
    for (const o of p.outputs) known.add(`${p.id}:o.${o.key}`);
  }
  return parseHash(hash, (k) => known.has(k) || parts.some((p) => p.stateKeys?.(k)));
}

/** The page's entries, in page order: page = { embed, exercise (to be written), preset (when not
 *  the default), at }; descriptors: key → part descriptor (panel: true for a problem's);
 *  built: key → instance; state: the link's Map. */
export function pageEntries({ embed, exercise, preset, at }, descriptors, built, state) {
  const out = embed ? [['embed', embed]] : [];
  if (exercise) out.push(['exercise', '1']);
  if (preset) out.push(['c', preset]);
  if (at) out.push(['at', at]);
  for (const d of descriptors.values()) {
    const inst = built.get(d.key);
    if (inst) out.push(...(inst.stateEntries?.() ?? []));
    else for (const [k, v] of state) if (d.panel ? k.startsWith(`${d.key}:`) : d.stateKeys?.(k)) out.push([k, v]);
  }
  return out;
}

/** Writes entries() into the hash (history.replaceState, so no history entry and no
 *  hashchange): schedule() 120 ms after the last call, write() now. written() is the hash text
 *  last written (a hash the page did not write is a pasted link). */
export function hashWriter(entries) {
  let timer = 0;
  let written = location.hash.slice(1);
  function write() {
    clearTimeout(timer);
    const s = serializeHash(entries());
    written = s;
    if (s === location.hash.slice(1)) return;
    try {
      history.replaceState(null, '', s ? `#${s}` : location.pathname + location.search);
    } catch { /* a sandboxed frame may refuse: the state just stays unwritten */ }
  }
  return {
    write,
    schedule() {
      clearTimeout(timer);
      timer = setTimeout(write, 120);
    },
    written: () => written,
  };
}
