// The page's entry, for both builds (scripts/bundle-web.mjs), each a classic script (IIFE) so it
// also runs from file://: in dist/index.html the import of './apsis-wasm.js' reads the module
// whose compilation the sibling classic script apsis-wasm.js started; dist/apsis.html has the
// wasm's text inlined.
// The page's CSP (default-src 'none', so no connect-src) forbids fetch(), so the wasm travels as
// base64 of its gzip and is decompressed and compiled as it streams (web/wasmload.mjs).
import factory from '../build/wasm/apsis_split.mjs';
import { createApsisFrom } from '../wasm/facade.mjs';
import wasm from './apsis-wasm.js';
import { compileWasm, instantiateFrom } from './wasmload.mjs';
import { start } from './app.mjs';
import { keepPristine } from './selfpage.mjs';
import { chunk } from './chunks.mjs';

// The boot marks npm run bench reads as its trace (bench/page.mjs BOOT_MARKS): this bundle
// starts running here; app.mjs marks apsis:calc, apsis:first-result and apsis:ready.
performance.mark('apsis:script');
// The single file keeps its document as parsed, for the SCORM package built in the page.
keepPristine();

// dist/index.html: the compilation apsis-wasm.js started (a promise of the module); dist/apsis.html:
// the bytes' text, compiled from here.
const compiled = typeof wasm === 'string' ? compileWasm(wasm) : wasm;

start(() => {
  if (!compiled) return Promise.reject(new Error('apsis-wasm.js did not load (it belongs next to index.html)'));
  // The solar system's solvers and kernels: a second module, loaded when a part needs it
  // (web/solarwasm.mjs; in dist/index.html its own file, apsis-solar.js).
  const solar = () => chunk('solar', () => import('./solarwasm.mjs')).then((s) => s.createSolarModule());
  return instantiateFrom((o) => createApsisFrom(factory, o, null, { solar }), compiled);
});
