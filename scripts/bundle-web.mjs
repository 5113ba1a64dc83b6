#!/usr/bin/env node
// Bundles the page (web/) for dist/, after the wasm build (node scripts/build.mjs runs it):
//   dist/index.html + apsis.js + apsis-wasm.js + apsis.css — static hosting, and from file:// as
//     well: both scripts are classic (apsis.js an esbuild IIFE), because Chromium refuses every
//     module script from a file (opaque origin; the page would stay at "Loading…"), while
//     classic <script src> files load. The CSP the page runs under has no connect-src, so no
//     fetch() of a .wasm is allowed: the bytes ship in a sibling script (base64 of the gzipped
//     wasm, whose compilation it starts at once: web/wasm-early.mjs), loaded in parallel with apsis.js
//     (both defer, so they run in document order), cached on its own, and compiled while
//     DecompressionStream inflates them. That first module (build/wasm/apsis_split) has no
//     solar-system code: apsis-solar.js, a chapter file of the same kind (web/solarwasm.mjs), is
//     the second, loaded when a part that needs it is built (wasm/facade.mjs loadSolar).
//   dist/apsis.html — one self-contained file: inline classic script (esbuild IIFE with the
//     whole wasm module, build/wasm/apsis_whole, inlined) and inline style, for file://, an LMS
//     upload or offline use.
//   dist/apsis-schema.json — the catalogue (calc.problems(), units(), sites(), presets(),
//     orbits(), bodies()) as the core gives it, from the same .wasm run here in Node: for
//     scripts and course pages that check inputs against the catalogue without loading the
//     wasm (tests/node/static-schema.test.mjs checks it equals the core's). The page does not
//     load it: carried in the bundle it cost 15.4 KB gzipped and moved the first result by
//     -12 ms of 500 (within the noise; 9 cold loads of apsis.html each way, Chromium 156):
//     problems() fell from 61 to 9 ms, but the larger script started running 60 ms later.
// Both carry a CSP <meta> (the single file's allows its own inline blocks by sha256 hash).
import { build } from 'esbuild';
import { createHash } from 'node:crypto';
import { mkdir, readFile, rm, stat, writeFile } from 'node:fs/promises';
import { gzipSync } from 'node:zlib';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { relative, resolve, sep } from 'node:path';
import { coastModule } from './coastlines.mjs';
import { prerender } from './prerender.mjs';
import { mathFontSubset } from './mathfont.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const wasmDir = `${root}build/wasm/`;
// dist/apsis-wasm.js leaves the promise of the compiled module here (web/wasm-early.mjs).
export const WASM_MODULE = 'apsisWasmModule';
export const SCHEMA_PARTS = ['problems', 'units', 'sites', 'presets', 'orbits', 'bodies', 'glossary'];
export const CSP = "default-src 'none'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data: blob:; font-src data:";

/** The catalogue as the core gives it (the facade over the split build, in Node), as JSON text. */
export async function schemaText(wasmBytes) {
  const { default: factory } = await import(pathToFileURL(`${wasmDir}apsis_split.mjs`).href);
  const { createApsisFrom } = await import(pathToFileURL(`${root}wasm/facade.mjs`).href);
  const calc = await createApsisFrom(factory, { wasmBinary: wasmBytes });
  return JSON.stringify(Object.fromEntries(SCHEMA_PARTS.map((k) => [k, calc[k]()])));
}

const sha256 = (text) => `'sha256-${createHash('sha256').update(text).digest('base64')}'`;

/** Builds dist/. Options: out (folder), facade (path to use instead of wasm/facade.mjs). */
export async function bundleWeb({ out = `${root}dist`, facade, quiet = false } = {}) {
  for (const f of ['apsis_split.mjs', 'apsis_split.wasm', 'apsis_solar.mjs', 'apsis_solar.wasm', 'apsis_whole.mjs', 'apsis_whole.wasm']) {
    await stat(wasmDir + f).catch(() => { throw new Error(`bundle-web: build/wasm/${f} is missing; run node scripts/build.mjs first`); });
  }
  const wasmBytes = await readFile(`${wasmDir}apsis_split.wasm`);
  const wasmBase64 = gzipSync(wasmBytes, { level: 9 }).toString('base64');
  const schema = await schemaText(wasmBytes);
  const stringModule = (base64) => `export default "${base64}";\n`;
  const wasmModule = stringModule(wasmBase64);
  const gzBase64 = async (f) => gzipSync(await readFile(`${wasmDir}${f}`), { level: 9 }).toString('base64');

  const facadePlugin = facade ? [{
    name: 'facade',
    setup(b) { b.onResolve({ filter: /wasm\/facade\.mjs$/ }, () => ({ path: facade })); },
  }] : [];
  // dist/index.html's apsis.js reads the module whose compilation apsis-wasm.js started from the
  // global it leaves (web/wasm-early.mjs; apsis.js runs after it, by defer order).
  const globalWasm = virtualModule('./apsis-wasm.js', `export default globalThis.${WASM_MODULE};\n`);
  // dist/apsis-wasm.js: the bytes, and their compilation started as soon as it runs.
  const bytesPlugin = virtualModule('./apsis-wasm-bytes.js', wasmModule);
  // The second module's bytes (web/solarwasm.mjs), in its chapter file, apsis-solar.js.
  const solarBytes = virtualModule('./apsis-solar-wasm.js', stringModule(await gzBase64('apsis_solar.wasm')));
  // dist/apsis.html has every byte inline anyway: one module with everything (apsis_whole), not
  // the site's two, which would repeat the catalogue's machinery (CMakeLists.txt).
  const wholeModule = [
    { name: 'whole-glue', setup(b) { b.onResolve({ filter: /build\/wasm\/apsis_split\.mjs$/ }, () => ({ path: `${wasmDir}apsis_whole.mjs` })); } },
    virtualModule('./solarwasm.mjs', 'export function createSolarModule() { throw new Error("the whole module has the solar code"); }\n'),
    virtualModule('./apsis-wasm.js', stringModule(await gzBase64('apsis_whole.wasm'))),
  ];
  // web/groundtrack.mjs's coastlines, made from world-atlas at build time (scripts/coastlines.mjs).
  const coastPlugin = virtualModule('./coastlines-data.js', coastModule());
  // web/style.css's fallback math font, a subset made at build time (scripts/mathfont.mjs), inlined
  // as a data: URL (the CSP's font-src allows data: only).
  const mathFontPlugin = virtualModule('apsis-math.woff2', await mathFontSubset(), 'dataurl');
  const common = { bundle: true, minify: true, write: false, target: 'chrome111', legalComments: 'none', logLevel: 'warning', absWorkingDir: root };
  // An IIFE has no import.meta; the glue needs no URL here, as instantiateWasm supplies the module.
  const page = { ...common, format: 'iife', define: { 'import.meta.url': '""' } };
  const [site, single, css, early, head] = await Promise.all([
    chunkedSite(page, [...facadePlugin, globalWasm, coastPlugin], [...facadePlugin, coastPlugin, solarBytes]),
    build({ ...page, entryPoints: ['web/entry.mjs'], plugins: [...facadePlugin, ...wholeModule, coastPlugin] }),
    build({ ...common, entryPoints: ['web/style.css'], plugins: [mathFontPlugin] }),
    build({ ...common, entryPoints: ['web/wasm-early.mjs'], format: 'iife', plugins: [bytesPlugin] }),
    // The render-blocking head script: a class on <html> from the link before the first paint.
    build({ ...common, entryPoints: ['web/head.mjs'], format: 'iife' }),
  ]);
  const wasmScript = early.outputFiles[0].text;
  const text = (r) => r.outputFiles[0].text;
  const split = site.main;
  const styleText = text(css);
  // The first view written into the HTML ahead of the scripts (scripts/prerender.mjs).
  const template = await prerender(await readFile(`${root}web/index.html`, 'utf8'), wasmBytes, { facade });
  const LINK = '<link rel="stylesheet" href="apsis.css">';
  const SCRIPT = '<script defer src="apsis.js"></script>';
  const HEAD = '<script src="apsis-head.js"></script>';
  if (!template.includes(LINK) || !template.includes(SCRIPT) || !template.includes(HEAD)) throw new Error('bundle-web: web/index.html lost its apsis-head.js/apsis.css/apsis.js tags');
  const headScript = text(head).trim();
  const meta = (policy) => `<meta http-equiv="Content-Security-Policy" content="${policy}">`;

  await rm(out, { recursive: true, force: true });
  await mkdir(out, { recursive: true });
  const indexHtml = template
    .replace('<meta charset="utf-8">', `<meta charset="utf-8">\n${meta(CSP)}`)
    .replace(LINK, `${LINK}\n<script defer src="apsis-wasm.js"></script>`);
  await Promise.all([
    writeFile(`${out}/index.html`, indexHtml),
    writeFile(`${out}/apsis.js`, text(split)),
    writeFile(`${out}/apsis.css`, styleText),
    writeFile(`${out}/apsis-wasm.js`, wasmScript),
    writeFile(`${out}/apsis-head.js`, `${headScript}\n`),
    writeFile(`${out}/apsis-schema.json`, `${schema}\n`),
    ...Object.entries(site.chunks).map(([name, r]) => writeFile(`${out}/apsis-${name}.js`, text(r))),
  ]);

  // The inline script must not close its own element; esbuild escapes </script in strings.
  const js = text(single).replace(/<\/(script)/gi, '<\\/$1');
  const style = styleText.replace(/<\/(style)/gi, '<\\/$1');
  const policy = CSP.replace("script-src 'self'", `script-src ${sha256(headScript)} ${sha256(js)}`).replace("style-src 'self'", `style-src ${sha256(style)}`).replace("img-src 'self' ", 'img-src ');
  const singleHtml = template
    .replace('<meta charset="utf-8">', `<meta charset="utf-8">\n${meta(policy)}`)
    .replace(/<span class="hint">[^<]*<\/span>/, '')   // the hint (scripts blocked: open apsis.html) is for index.html only
    .replace(LINK, () => `<style>${style}</style>`)
    .replace(HEAD, () => `<script>${headScript}</script>`)
    .replace(SCRIPT, () => `<script>${js}</script>`);
  await writeFile(`${out}/apsis.html`, singleHtml);

  const sizes = {};
  const chunkFiles = Object.keys(site.chunks).map((name) => `apsis-${name}.js`);
  for (const f of ['index.html', 'apsis-head.js', 'apsis.js', ...chunkFiles, 'apsis.css', 'apsis-wasm.js', 'apsis.html']) {
    const b = await readFile(`${out}/${f}`);
    sizes[f] = { bytes: b.length, gzip: gzipSync(b, { level: 9 }).length };
  }
  if (!quiet) {
    const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
    const total = ['index.html', 'apsis-head.js', 'apsis.js', ...chunkFiles, 'apsis.css', 'apsis-wasm.js'].reduce((s, f) => s + sizes[f].gzip, 0);
    console.log(`bundle-web: dist/index.html + assets ${kb(total)} gzipped (page JS+CSS with glue ${kb(sizes['apsis.js'].gzip + sizes['apsis.css'].gzip)}, chapters' files ${chunkFiles.map((f) => `${f} ${kb(sizes[f].gzip)}`).join(', ')}, wasm ${kb(sizes['apsis-wasm.js'].gzip)}); dist/apsis.html ${kb(sizes['apsis.html'].gzip)} gzipped`);
    console.log(`bundle-web: a server's CSP for dist/apsis.html must allow its inline blocks: ${policy}`);
  }
  return { sizes, singleFilePolicy: policy };
}

/** An esbuild plugin that gives the import `spec` (exactly that text) the module `contents`,
 *  with esbuild's `loader` ('js', or 'dataurl' for bytes). */
function virtualModule(spec, contents, loader = 'js') {
  const filter = new RegExp(`^${spec.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&')}$`);
  return {
    name: `virtual ${spec}`,
    setup(b) {
      b.onResolve({ filter }, () => ({ path: spec, namespace: `virtual ${spec}` }));
      b.onLoad({ filter: /.*/, namespace: `virtual ${spec}` }, () => ({ contents, loader }));
    },
  };
}

/** The chapters' files of dist/index.html (web/chunkload.mjs): { name: [modules] } as web/parts.mjs
 *  wraps them, chunk('<name>', () => import('./<module>')). */
export async function chunkMap() {
  // web/entry.mjs wraps the solar-system module's (web/solarwasm.mjs) the same way.
  const parts = (await Promise.all(['parts.mjs', 'entry.mjs'].map((f) => readFile(`${root}web/${f}`, 'utf8')))).join('\n');
  const map = {};
  for (const [, name, file] of parts.matchAll(/chunk\('([a-z]+)', \(\) => import\('\.\/([a-z0-9-]+\.mjs)'\)\)/g)) map[name] = [...new Set([...(map[name] ?? []), file])];
  return map;
}

/** dist/index.html's scripts: { main: apsis.js, chunks: { name: apsis-<name>.js } }. apsis.js has
 *  web/chunkload.mjs for web/chunks.mjs and no chapter module; each chapter's file has its
 *  modules and reads every module it shares with apsis.js from globalThis.apsisShared, which
 *  apsis.js fills, so a module runs once, with one state (dom.mjs' ids, plot.mjs' drawings). */
async function chunkedSite(options, mainPlugins, chunkPlugins) {
  const map = await chunkMap();
  const names = Object.keys(map);
  if (!names.length) throw new Error('bundle-web: web/parts.mjs wraps no import in chunk()');
  const web = `${root}web/`;
  const inChunk = new Set(Object.values(map).flat().map((f) => web + f));
  const rel = (abs) => relative(root, abs).split(sep).join('/');
  const chunked = (exposed) => ({
    name: 'chunked',
    setup(b) {
      b.onResolve({ filter: /^\.\/chunks\.mjs$/ }, () => ({ path: `${web}chunkload.mjs` }));
      b.onResolve({ filter: /^apsis:chunk-names$/ }, () => ({ path: 'names', namespace: 'chunk-names' }));
      b.onLoad({ filter: /.*/, namespace: 'chunk-names' }, () => ({ contents: `export const CHUNK_NAMES = ${JSON.stringify(names)};\n`, loader: 'js' }));
      // The chapter modules' imports (in the load functions chunkload.mjs never calls) stay out.
      b.onResolve({ filter: /\.mjs$/ }, (a) => (a.kind === 'dynamic-import' && inChunk.has(resolve(a.resolveDir, a.path)) ? { path: a.path, namespace: 'chunk-stub' } : undefined));
      b.onLoad({ filter: /.*/, namespace: 'chunk-stub' }, () => ({ contents: 'export {};\n', loader: 'js' }));
    },
  });
  const mainEntry = (exposed) => ({
    contents: `import './entry.mjs';\n${exposed.map((f, k) => `import * as s${k} from ${JSON.stringify(`./${relative(web, f).split(sep).join('/')}`)};`).join('\n')}\n` +
      `globalThis.apsisShared = { ${exposed.map((f, k) => `${JSON.stringify(rel(f))}: s${k}`).join(', ')} };\n`,
    resolveDir: web, sourcefile: 'apsis-main.mjs', loader: 'js',
  });
  const chunkEntry = (name) => ({
    contents: `${map[name].map((f, k) => `import * as m${k} from './${f}';`).join('\n')}\n(globalThis.apsisChunks ??= {})[${JSON.stringify(name)}] = { ${map[name].map((f, k) => `...m${k}`).join(', ')} };\n`,
    resolveDir: web, sourcefile: `apsis-${name}.mjs`, loader: 'js',
  });
  const inputs = (r) => new Set(Object.keys(r.metafile.inputs).filter((k) => !k.includes(':')).map((k) => resolve(root, k)));
  // Pass 1: what apsis.js holds, and what each chapter's modules import.
  const [main0, ...chunks0] = await Promise.all([
    build({ ...options, metafile: true, stdin: mainEntry([]), plugins: [chunked(), ...mainPlugins] }),
    ...names.map((n) => build({ ...options, metafile: true, stdin: chunkEntry(n), plugins: chunkPlugins })),
  ]);
  // A chapter's file merges its modules' exports into one object: no name may be exported twice.
  for (const name of names) {
    const seen = new Map();
    for (const f of map[name]) {
      const r = await build({ ...options, format: 'esm', metafile: true, entryPoints: [`${web}${f}`], plugins: chunkPlugins, minify: false });
      for (const e of Object.values(r.metafile.outputs)[0].exports) {
        if (seen.has(e)) throw new Error(`bundle-web: ${e} is exported by both web/${seen.get(e)} and web/${f}, which share apsis-${name}.js`);
        seen.set(e, f);
      }
    }
  }
  const inMain = inputs(main0);
  for (const f of inChunk) if (inMain.has(f)) throw new Error(`bundle-web: ${rel(f)} is in a chapter's file and also imported by apsis.js`);
  const shared = [...new Set(chunks0.flatMap((r) => [...inputs(r)].filter((f) => inMain.has(f))))].sort();
  const sharedSet = new Set(shared);
  const fromPage = {
    name: 'from-page',
    setup(b) {
      b.onResolve({ filter: /^\.\.?\// }, (a) => {
        const abs = resolve(a.resolveDir, a.path);
        // A .cjs path: esbuild takes a .mjs file for an ES module, whatever its text.
        return sharedSet.has(abs) ? { path: `${abs}.cjs`, namespace: 'shared' } : undefined;
      });
      b.onLoad({ filter: /.*/, namespace: 'shared' }, (a) => ({ contents: `module.exports = globalThis.apsisShared[${JSON.stringify(rel(a.path.slice(0, -4)))}];\n`, loader: 'js' }));
    },
  };
  // Pass 2: apsis.js exposes the shared modules; the chapters' files take them from it.
  const [main, ...chunks] = await Promise.all([
    build({ ...options, stdin: mainEntry(shared), plugins: [chunked(), ...mainPlugins] }),
    ...names.map((n) => build({ ...options, stdin: chunkEntry(n), plugins: [fromPage, ...chunkPlugins] })),
  ]);
  return { main, chunks: Object.fromEntries(names.map((n, k) => [n, chunks[k]])) };
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  bundleWeb().catch((e) => {
    console.error(e.message);
    process.exit(1);
  });
}
