// Shared by the node:test files: the repository root, the CLI runner, the calculator, and the
// seed/textbook tolerance rule.
import { spawn } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createApsis } from '../../wasm/apsis.mjs';

export const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const cli = join(root, 'wasm', 'cli.mjs');

/** Runs `node wasm/cli.mjs ...args` with `input` on standard input. */
export function runCli(args, input) {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [cli, ...args], { cwd: root, stdio: ['pipe', 'pipe', 'pipe'] });
    let stdout = '', stderr = '';
    child.stdout.setEncoding('utf8').on('data', (d) => { stdout += d; });
    child.stderr.setEncoding('utf8').on('data', (d) => { stderr += d; });
    child.on('error', reject);
    child.on('close', (status, signal) => resolve({ status, signal, stdout, stderr }));
    child.stdin.on('error', () => {});
    child.stdin.end(input ?? '');
  });
}

/** The calculator (the single-file wasm build). */
export const loadCalc = () => createApsis();

/** A conformance case's tolerance for one key: max(abs_by_key[k] ?? abs, rel·|expected|). */
export const tolerance = (tol, key, expected) =>
  Math.max(tol.abs_by_key?.[key] ?? tol.abs ?? 0, (tol.rel ?? 0) * Math.abs(expected));

/** A DOM for the page's modules (linkedom): document, window, Event and requestAnimationFrame
 *  as globals, as a browser gives them. Returns the window. */
export async function useDom() {
  const { parseHTML } = await import('linkedom');
  const w = parseHTML('<!doctype html><html><head></head><body></body></html>');
  Object.assign(globalThis, { window: w, document: w.document, Event: w.Event, HTMLElement: w.HTMLElement });
  // linkedom's <select> has a value getter only: a browser's setter chooses the option.
  let proto = Object.getPrototypeOf(w.document.createElement('select'));
  while (proto && !Object.getOwnPropertyDescriptor(proto, 'value')) proto = Object.getPrototypeOf(proto);
  const { get } = Object.getOwnPropertyDescriptor(proto, 'value');
  Object.defineProperty(proto, 'value', { configurable: true, get, set(v) { for (const o of this.options) o.toggleAttribute('selected', o.value === String(v)); } });
  globalThis.requestAnimationFrame ??= (f) => setTimeout(f, 0);
  globalThis.cancelAnimationFrame ??= (t) => clearTimeout(t);
  return w;
}
