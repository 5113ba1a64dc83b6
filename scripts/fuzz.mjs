#!/usr/bin/env node
// Builds and runs the libFuzzer targets (clang 14, -fsanitize=fuzzer,address,undefined).
//   node scripts/fuzz.mjs                 each target 600 s (npm run fuzz)
//   node scripts/fuzz.mjs --seconds 20 --short   20 s each, the contract only (npm test)
// Without --short the solve target also fails on the overflow safety net (APSIS_FUZZ_STRICT).
//   node scripts/fuzz.mjs --target solve  one target
// Each run starts from the checked-in seed corpus (tests/fuzz/corpus/<target>), copied to a
// scratch folder so the discoveries are not committed. libFuzzer's output goes to
// build/fuzz/<target>.log (never into memory: scripts/fuzz-runner.mjs). A crash, sanitizer
// report, timeout or out-of-memory fails the run and names its input in build/fuzz/findings/:
// turn it into a named regression test (tests/core/regression_test.cpp) and add it to the seed
// corpus. A fuzzer that could not run, or died without a report, is a runner error, not a finding.
import { spawn } from 'node:child_process';
import { closeSync, cpSync, existsSync, mkdirSync, openSync, readFileSync, readdirSync, renameSync, rmSync, statSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runFuzzer } from './fuzz-runner.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const seconds = Number(opt('--seconds', process.env.APSIS_FUZZ_SECONDS ?? '600'));
const only = opt('--target', null);
const targets = ['solve', 'date'].filter((t) => !only || t === only);
if (!(seconds > 0) || targets.length === 0) {
  console.error(`fuzz: bad arguments: --seconds ${seconds}${only ? `, --target ${only} (solve, date)` : ''}`);
  process.exit(2);
}
const out = join(root, 'build/fuzz');
const findings = join(out, 'findings');
mkdirSync(findings, { recursive: true });

// The same sources as the CMake globs (core/astro/*.cpp, core/catalog/*.cpp,
// core/catalog/problems/*.cpp), and the wire format (wasm/wire.cpp) that the solve target
// reads its inputs through.
const dirs = ['core/astro', 'core/catalog', 'core/catalog/problems'];
const sourcesIn = (dir, ext) => (existsSync(join(root, dir)) ? readdirSync(join(root, dir)).filter((f) => f.endsWith(ext)).map((f) => join(root, dir, f)) : []);
const core = [...dirs.flatMap((d) => sourcesIn(d, '.cpp')), join(root, 'wasm/wire.cpp')];
const headers = [...dirs.flatMap((d) => sourcesIn(d, '.hpp')), join(root, 'wasm/wire.hpp')];
const newest = (files) => Math.max(...files.map((f) => statSync(f).mtimeMs));
const rel = (p) => relative(root, p);
const count = (n) => (n == null ? '?' : n.toLocaleString('en-US'));

const FLAGS = ['-std=c++17', '-O1', '-g', '-fsanitize=fuzzer-no-link,address,undefined', '-fno-sanitize-recover=undefined',
  '-DEIGEN_MPL2_ONLY', `-I${join(root, 'core/astro')}`, `-I${join(root, 'core/catalog')}`, `-I${join(root, 'wasm')}`, '-I/usr/include/eigen3'];
const logTail = (log) => readFileSync(log, 'utf8').split('\n').slice(0, 40).join('\n') + '\n';

/** Runs clang++-14 with args, its output to log: resolves to the exit status (or an error). */
function clang(args, log) {
  return new Promise((resolve) => {
    const fd = openSync(log, 'w');
    const c = spawn('clang++-14', args, { stdio: ['ignore', fd, fd] });
    c.on('error', (e) => { closeSync(fd); resolve(e); });
    c.on('close', (status) => { closeSync(fd); resolve(status); });
  });
}

/** The core's objects, each compiled once for every target, as many at a time as there are
 *  cores (one clang++ for all the sources compiled them one after another, once per target: two
 *  minutes of a clean run's fuzz step). A source is compiled again when it or a header is newer. */
async function coreObjects() {
  const dir = join(out, 'obj');
  mkdirSync(dir, { recursive: true });
  const hdr = newest(headers);
  const jobs = core.map((src) => ({ src, obj: join(dir, `${rel(src).replace(/[\\/]/g, '_')}.o`) }));
  const todo = jobs.filter(({ src, obj }) => !existsSync(obj) || statSync(obj).mtimeMs < Math.max(hdr, statSync(src).mtimeMs));
  if (todo.length) process.stdout.write(`fuzz: compiling ${todo.length} core sources, ${availableParallelism()} at a time … `);
  let bad = null;
  const worker = async () => {
    for (let j; !bad && (j = todo.shift());) {
      const log = `${j.obj}.log`;
      const r = await clang([...FLAGS, '-c', j.src, '-o', `${j.obj}.tmp`], log);
      if (r !== 0) { bad = { src: j.src, log, r }; rmSync(`${j.obj}.tmp`, { force: true }); }
      else renameSync(`${j.obj}.tmp`, j.obj);
    }
  };
  const n = todo.length;
  await Promise.all(Array.from({ length: availableParallelism() }, worker));
  if (bad) {
    console.log(bad.r instanceof Error ? `failed: ${bad.r.message}` : `${rel(bad.src)} failed (status ${bad.r}), see ${rel(bad.log)}`);
    if (!(bad.r instanceof Error)) process.stderr.write(logTail(bad.log));
    return null;
  }
  if (n) console.log('done');
  return jobs.map((j) => j.obj);
}

/** Target t linked from its source and the core's objects (null if either does not build). */
async function build(t, objects) {
  const src = join(root, `tests/fuzz/fuzz_${t}.cpp`);
  const bin = join(out, `fuzz_${t}`);
  if (!objects) return null;
  if (existsSync(bin) && statSync(bin).mtimeMs >= newest([src, ...objects, ...headers])) return bin;
  process.stdout.write(`fuzz: building fuzz_${t} … `);
  const log = join(out, `build-${t}.log`);
  const r = await clang([...FLAGS, '-fsanitize=fuzzer', src, ...objects, '-o', bin], log);
  if (r !== 0) {
    console.log(r instanceof Error ? `failed: ${r.message}` : `failed (status ${r}), see ${rel(log)}`);
    if (!(r instanceof Error)) process.stderr.write(logTail(log));
    return null;
  }
  console.log('done');
  return bin;
}

let failed = 0;
const objects = await coreObjects();
for (const t of targets) {
  const bin = await build(t, objects);
  if (!bin) {
    failed++;
    console.log(`fuzz: ${t}: RUNNER ERROR: the target did not build`);
    continue;
  }
  const work = join(out, `corpus-${t}`);
  rmSync(work, { recursive: true, force: true });
  cpSync(join(root, `tests/fuzz/corpus/${t}`), work, { recursive: true });
  const r = await runFuzzer({
    bin,
    args: [work, '-timeout=10', '-rss_limit_mb=2048', '-max_len=4096'],
    log: join(out, `${t}.log`),
    artifactDir: findings,
    artifactPrefix: `${t}-`,
    seconds,
    cwd: out,
    env: { ...process.env, ...(args.includes('--short') ? {} : { APSIS_FUZZ_STRICT: '1' }) },
  });
  const cov = r.coverage ? `cov ${r.coverage.cov}, ft ${r.coverage.ft}, corpus ${r.coverage.corp ?? '?'}` : 'no coverage line';
  const head = `fuzz: ${t}: ${r.wallSeconds.toFixed(0)} s, ${count(r.units)} inputs, ${cov}, log ${rel(r.log)} (${count(r.logBytes)} bytes)`;
  if (r.kind === 'clean') {
    console.log(`${head}: no finding`);
    continue;
  }
  failed++;
  if (r.kind === 'runner-error') {
    console.log(`${head}: RUNNER ERROR: ${r.error}`);
    if (r.reportLines.length) console.log(`fuzz: ${t}: its last lines:\n  ${r.reportLines.join('\n  ')}`);
    continue;
  }
  const what = { crash: 'A CRASH OR SANITIZER REPORT', timeout: 'A TIMEOUT (an input ran past -timeout=10)', oom: 'AN OUT-OF-MEMORY (-rss_limit_mb=2048)' }[r.kind];
  console.log(`${head}: FOUND ${what}`);
  if (r.artifact) console.log(`fuzz: ${t}: the input is ${rel(r.artifact)} (${statSync(r.artifact).size} bytes)`);
  else console.log(`fuzz: ${t}: NO ARTIFACT: ${r.artifactMissing}`);
  console.log(`fuzz: ${t}: the report begins:\n  ${r.reportLines.join('\n  ')}`);
}
console.log(`${targets.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
