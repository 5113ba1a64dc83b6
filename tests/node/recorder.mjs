// A 2D canvas context that records what is drawn on it, for the drawings' paint functions in
// Node: every method call as [name, ...args] (a Path2D too), text 6 px per character wide.
export function recordingContext() {
  const calls = [];
  const ctx = new Proxy({ calls }, {
    get(t, k) {
      if (k in t) return t[k];
      if (k === 'measureText') return (text) => ({ width: 6 * String(text).length });
      return (...args) => { calls.push([k, ...args]); };
    },
    set(t, k, v) { t[k] = v; return true; },
  });
  return ctx;
}

/** Path2D as a list of its moveTo/lineTo/… calls (installed as the global). */
export class RecordedPath {
  constructor() { this.calls = []; }
  moveTo(...a) { this.calls.push(['moveTo', ...a]); }
  lineTo(...a) { this.calls.push(['lineTo', ...a]); }
  closePath() { this.calls.push(['closePath']); }
}
