// The wasm, from base64 of its gzip (the page's CSP has no connect-src, so no fetch of a .wasm:
// scripts/bundle-web.mjs), decompressed and compiled as it streams, all in memory. dist/apsis-wasm.js
// starts this as soon as it runs (before apsis.js has loaded); dist/apsis.html at its start.

function bytesOf(base64) {
  if (Uint8Array.fromBase64) return Uint8Array.fromBase64(base64);
  const bin = atob(base64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

/** A promise of the compiled WebAssembly.Module. */
export function compileWasm(gzipBase64) {
  const wasm = new Blob([bytesOf(gzipBase64)]).stream().pipeThrough(new DecompressionStream('gzip'));
  return WebAssembly.compileStreaming(new Response(wasm, { headers: { 'Content-Type': 'application/wasm' } }));
}

/** An Emscripten module from its factory (MODULARIZE=1) over `compiled` (a promise of the
 *  WebAssembly.Module): instantiated when the glue asks, no .wasm URL resolved (there is none in
 *  an IIFE), and any failure a rejection. */
export function instantiateFrom(factory, compiled, options = {}) {
  return new Promise((resolve, reject) => {
    const instantiateWasm = (imports, receiveInstance) => {
      compiled.then((module) => WebAssembly.instantiate(module, imports).then((instance) => receiveInstance(instance, module))).catch(reject);
      return {};
    };
    factory({ ...options, instantiateWasm, locateFile: (f) => f }).then(resolve, reject);
  });
}
