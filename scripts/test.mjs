#!/usr/bin/env node
// Runs every test: ctest (GoogleTest, native core), node:test (wasm package, CLI, page modules),
// the browser tests (Playwright on Debian's Chromium) and the short fuzz runs. Assumes
// `node scripts/build.mjs --native` has run (npm test does both).
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const results = [];

function suite(name, cmd, args, env = {}) {
  const t0 = Date.now();
  console.log(`\n=== ${name} ===`);
  const r = spawnSync(cmd, args, { cwd: root, stdio: 'inherit', env: { ...process.env, ...env } });
  const ok = r.status === 0;
  results.push({ name, ok, seconds: (Date.now() - t0) / 1000 });
}

const testFiles = (dir) =>
  existsSync(join(root, dir)) ? readdirSync(join(root, dir)).filter((f) => f.endsWith('.test.mjs')).map((f) => join(dir, f)) : [];

suite('native core (ctest)', 'ctest', ['--test-dir', 'build/native', '--output-on-failure', '-j', '2']);
const nodeTests = testFiles('tests/node');
if (nodeTests.length) suite('wasm package, CLI and page modules (node:test)', process.execPath, ['--test', ...nodeTests]);
const browserTests = testFiles('tests/browser');
// One file at a time: two at a time on this machine's two cores took as long (126 tests in
// 819.8 s against 116 in 785 s one by one, each test twice as slow: Chromium's rendering is the
// work). On more cores APSIS_BROWSER_JOBS=N runs N files at once: each has its own server and
// Chromium (tests/browser/helpers.mjs), and dist/ is brought up to date once, below.
const browserJobs = Math.max(1, Number(process.env.APSIS_BROWSER_JOBS ?? 1) || 1);
// dist/ brought up to date here, once, before the files that would each rebuild a stale one.
if (browserTests.length) await (await import('../tests/browser/helpers.mjs')).ensureDist();
if (browserTests.length)
  suite(`page in Chromium (Playwright)${browserJobs > 1 ? `, ${browserJobs} files at a time` : ''}`, process.execPath, ['--test', `--test-concurrency=${browserJobs}`, ...browserTests]);
if (existsSync(join(root, 'scripts/fuzz.mjs')))
  suite('fuzz targets, short runs', process.execPath, ['scripts/fuzz.mjs', '--seconds', process.env.APSIS_FUZZ_SECONDS ?? '20', '--short']);

console.log('\n=== summary ===');
for (const r of results) console.log(`${r.ok ? 'pass' : 'FAIL'}  ${r.name}  (${r.seconds.toFixed(1)} s)`);
const failed = results.filter((r) => !r.ok).length;
console.log(`${results.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
