#!/usr/bin/env node
// npm run bench: speed and size of Apsis, in one run of a few minutes.
//   1. wasm against native: the core's batched kernels (Kepler E and F, rv2coe, coe2rv,
//      sampleOrbit) over the same 10^5 inputs, ns per item, interleaved rounds;
//   1b. the porkchop: a 200 x 200 grid in wasm and natively beside poliastro's izzo in a numba
//      loop and its PorkchopPlotter (bench/porkchop.mjs);
//   2. the boundary: one calc.solve, one small kernel call, calc.problems() first and cached;
//   3. poliastro 0.17 (numba): the same inputs, its speed, JIT warm-up and how far it differs;
//   4. the page in headless Chromium: first result against a blank page, input latency, frame
//      time while panning the orbit plot;
//   5. size of dist/ and of dist/apsis.html, gzip -9, by kind;
//   6. the CLI over 10^2, 10^4, 10^5 cases: cases per second and peak memory;
//   7. node wasm/cli.mjs assign on the seed template and 30 students, beside solve of the same
//      180 variants, and each file's share of it in-process.
// Each figure is printed as median [min–max] over the rounds, with its budget and PASS/MISS
// where README.md ("Benchmarks") sets one. Writes bench/RESULTS.md. The last line of stdout is one JSON object
// of every figure; progress goes to stderr.
//   node scripts/bench.mjs [--rounds N] [--only kernels,porkchop,page,size,cli,assign] [--quick] [--no-results] [--keep]
// Assumes `node scripts/build.mjs --native` has run (npm run bench does both). Never part of
// npm test: it asserts nothing and its exit status is 0 unless it could not measure at all.
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { cpus, loadavg, tmpdir, totalmem } from 'node:os';
import { dirname, join } from 'node:path';
import { createInterface } from 'node:readline';
import { fileURLToPath } from 'node:url';
import { N_TRAJ, generate, writeInputs } from '../bench/inputs.mjs';
import { compareDirs, identicalFraction } from '../bench/compare.mjs';
import { makeCases, writeCases } from '../bench/cases.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const argv = process.argv.slice(2);
const flag = (name) => argv.includes(name);
const option = (name, dflt) => {
  const i = argv.indexOf(name);
  return i >= 0 && i + 1 < argv.length ? argv[i + 1] : dflt;
};
const QUICK = flag('--quick');
const ROUNDS = Number(option('--rounds', QUICK ? 3 : 5));
const SECTIONS = 'kernels,porkchop,page,size,cli,assign';
const ONLY = new Set(option('--only', SECTIONS).split(','));
const N_ITEMS = 100000;
const BUDGET_CLI_SPEEDUP = 10;  // per case, 10^5 cases against 10^2
const LINEAR_TOLERANCE = 1.25;  // marginal cost per case, 10^4→10^5 against 10^2→10^4
const BUDGET_ASSIGN_S = 1;  // node wasm/cli.mjs assign, seed template × 30 students, every file

const note = (...a) => process.stderr.write(`bench: ${a.join(' ')}\n`);
const t00 = Date.now();

// ---------------------------------------------------------------------------------------------
// Statistics and printing

const sorted = (xs) => xs.filter(Number.isFinite).sort((a, b) => a - b);
function quantile(xs, q) {
  const s = sorted(xs);
  if (!s.length) return NaN;
  const i = (s.length - 1) * q, lo = Math.floor(i), hi = Math.ceil(i);
  return s[lo] + (s[hi] - s[lo]) * (i - lo);
}
/** { median, min, max, n } of the rounds' values. */
function stat(xs) {
  const s = sorted(xs);
  return { median: quantile(s, 0.5), min: s[0] ?? NaN, max: s[s.length - 1] ?? NaN, n: s.length };
}
function num(x, digits = 3) {
  if (x === null || x === undefined || Number.isNaN(x)) return 'n/a';
  if (!Number.isFinite(x)) return String(x);
  const a = Math.abs(x);
  if (a !== 0 && (a >= 1e6 || a < 1e-3)) return x.toExponential(2);
  if (a >= 100) return x.toFixed(0);
  if (a >= 10) return x.toFixed(1);
  return x.toFixed(Math.max(0, digits - 1));
}
const spread = (s, d) => (s && Number.isFinite(s.median) ? `${num(s.median, d)} [${num(s.min, d)}–${num(s.max, d)}]` : 'n/a');
const verdict = (ok) => (ok === null || ok === undefined ? '—' : ok ? 'PASS' : 'MISS');

/** A section: printed as a text table now, kept for bench/RESULTS.md. */
const sections = [];
function table(title, headers, rows, notes = []) {
  sections.push({ title, headers, rows, notes });
  const cells = [headers, ...rows].map((r) => r.map((c) => String(c)));
  const widths = headers.map((_, j) => Math.max(...cells.map((r) => (r[j] ?? '').length)));
  const line = (r) => r.map((c, j) => (j === 0 ? c.padEnd(widths[j]) : c.padStart(widths[j]))).join('  ');
  console.log(`\n== ${title}`);
  console.log(line(cells[0]));
  console.log(widths.map((w) => '-'.repeat(w)).join('  '));
  for (const r of cells.slice(1)) console.log(line(r));
  for (const n of notes) console.log(`   ${n}`);
}

// ---------------------------------------------------------------------------------------------
// Build outputs (the lead may be rebuilding: wait for a missing file rather than fail)

async function waitFor(paths, seconds = 180) {
  const t0 = Date.now();
  let warned = false;
  for (;;) {
    const missing = paths.filter((p) => !existsSync(join(root, p)));
    if (!missing.length) return true;
    if ((Date.now() - t0) / 1000 > seconds) {
      note(`still missing after ${seconds} s: ${missing.join(', ')}`);
      return false;
    }
    if (!warned) note(`waiting for ${missing.join(', ')} (a build may be running)`);
    warned = true;
    await new Promise((r) => setTimeout(r, 2000));
  }
}

/** build/native/apsis_bench: build.mjs makes it when CMake found Google Benchmark at configure
 *  time; a build folder configured before libbenchmark-dev was installed needs a re-configure. */
function nativeBench() {
  const bin = join(root, 'build/native/apsis_bench');
  if (existsSync(bin)) return bin;
  if (!existsSync(join(root, 'build/native/CMakeCache.txt'))) return null;
  note('build/native/apsis_bench is missing: re-configuring build/native to find Google Benchmark');
  const c = spawnSync('cmake', ['-S', '.', '-B', 'build/native'], { cwd: root, encoding: 'utf8' });
  const b = c.status === 0 && spawnSync('cmake', ['--build', 'build/native', '--target', 'apsis_bench', '-j', '2'], { cwd: root, encoding: 'utf8' });
  if (!b || b.status !== 0) {
    note('could not build apsis_bench (is libbenchmark-dev installed? bash scripts/setup.sh bench)');
    process.stderr.write((b || c).stderr ?? '');
    return null;
  }
  return existsSync(bin) ? bin : null;
}

// ---------------------------------------------------------------------------------------------
// Machine

function firstLine(cmd, args) {
  const r = spawnSync(cmd, args, { encoding: 'utf8' });
  return r.status === 0 ? (r.stdout || r.stderr).split('\n').find((l) => l.trim())?.trim() ?? '' : 'n/a';
}
function machine() {
  const cpuinfo = existsSync('/proc/cpuinfo') ? readFileSync('/proc/cpuinfo', 'utf8') : '';
  const model = cpuinfo.match(/^model name\s*:\s*(.*)$/m)?.[1] ?? cpus()[0]?.model ?? 'n/a';
  const mhz = cpuinfo.match(/^cpu MHz\s*:\s*(.*)$/m)?.[1];
  const pkg = (p) => firstLine('dpkg-query', ['-W', '-f=${Version}', p]);
  return {
    nproc: Number(firstLine('nproc', [])) || cpus().length,
    cpu: model + (mhz ? ` (${Number(mhz).toFixed(0)} MHz)` : ''),
    memory_gb: Number((totalmem() / 2 ** 30).toFixed(1)),
    node: process.version,
    emcc: `emcc ${firstLine('emcc', ['--version']).match(/\d+\.\d+\.\d+/)?.[0] ?? 'n/a'}`,
    gxx: firstLine('g++', ['--version']),
    chromium: firstLine('/usr/bin/chromium', ['--version']).replace(/\s+built on.*$/, ''),
    google_benchmark: pkg('libbenchmark-dev'),
    poliastro: pkg('python3-poliastro'),
    numba: pkg('python3-numba'),
    load_average_start: loadavg().map((x) => Number(x.toFixed(2))),
  };
}

// ---------------------------------------------------------------------------------------------
// Workers

/** A long-lived child speaking one JSON line per command. */
function worker(cmd, args, env = {}) {
  const child = spawn(cmd, args, { cwd: root, stdio: ['pipe', 'pipe', 'inherit'], env: { ...process.env, ...env } });
  const lines = createInterface({ input: child.stdout });
  const waiting = [];
  const early = [];
  lines.on('line', (l) => {
    let v;
    try { v = JSON.parse(l); } catch { return note(`${cmd}: ${l}`); }
    (waiting.shift() ?? ((x) => early.push(x)))(v);
  });
  let exited = null;
  child.on('exit', (code) => {
    exited = code;
    for (const w of waiting.splice(0)) w({ error: `${cmd} exited (${code})` });
  });
  const next = () => new Promise((r) => (early.length ? r(early.shift()) : exited !== null ? r({ error: `${cmd} exited (${exited})` }) : waiting.push(r)));
  return {
    ready: next(),
    async ask(command) {
      if (exited !== null) return { error: `${cmd} exited (${exited})` };
      child.stdin.write(JSON.stringify(command) + '\n');
      return next();
    },
    quit() {
      if (exited === null) child.stdin.end(JSON.stringify({ cmd: 'quit' }) + '\n');
      return new Promise((r) => (exited !== null ? r() : child.on('exit', r)));
    },
  };
}

const NATIVE_NAMES = {
  'BM_keplerE/0': ['keplerE', N_ITEMS], 'BM_keplerE/1': ['keplerE_1', 1], 'BM_keplerE/100': ['keplerE_100', 100],
  'BM_keplerF/0': ['keplerF', N_ITEMS], 'BM_rv2coe/0': ['rv2coe', N_ITEMS], 'BM_coe2rv/0': ['coe2rv', N_ITEMS],
  BM_propagate: ['propagate', N_TRAJ], BM_lambert: ['lambert', N_TRAJ],
  'BM_sampleOrbit/0': ['sampleOrbit_ellipse', 10000], 'BM_sampleOrbit/1': ['sampleOrbit_hyperbola', 10000],
  BM_solve_orbit_shape: ['solve_orbit_shape', 1], BM_solve_launch_inclination: ['solve_launch_inclination', 1],
  BM_problemsJson: ['problems_json', 1],
};
const UNIT_NS = { ns: 1, us: 1e3, ms: 1e6, s: 1e9 };

/** One run of the Google Benchmark binary: ns per item (wall and CPU) for each benchmark. */
function runNative(bin, dataDir, outDir, minTime) {
  const env = { ...process.env, APSIS_BENCH_DATA: dataDir };
  if (outDir) env.APSIS_BENCH_OUT = outDir;
  const r = spawnSync(bin, ['--benchmark_format=json', `--benchmark_min_time=${minTime}`], { cwd: root, env, encoding: 'utf8', maxBuffer: 1 << 26 });
  if (r.status !== 0) return { error: `apsis_bench exited ${r.status}: ${r.stderr?.slice(-400)}` };
  const out = {};
  let context = {};
  try {
    const j = JSON.parse(r.stdout);
    context = j.context ?? {};
    for (const b of j.benchmarks ?? []) {
      const m = NATIVE_NAMES[b.name];
      if (!m) continue;
      const [name, items] = m;
      const f = UNIT_NS[b.time_unit] ?? 1;
      out[name] = (b.real_time * f) / items;
      out[`${name}_cpu`] = (b.cpu_time * f) / items;
    }
  } catch (e) {
    return { error: `apsis_bench output is not JSON: ${e.message}` };
  }
  return { figures: out, context };
}

// ---------------------------------------------------------------------------------------------
// Sections 1–3: kernels, boundary, poliastro (interleaved rounds)

const KERNELS = ['keplerE', 'keplerF', 'rv2coe', 'coe2rv', 'propagate', 'lambert', 'sampleOrbit_ellipse', 'sampleOrbit_hyperbola'];
const KERNEL_LABEL = {
  keplerE: 'Kepler E (ellipse, e∈[0,0.99])', keplerF: 'Kepler F (hyperbola, e∈(1,10], |Mh|≤1e3)',
  rv2coe: 'rv2coe (state → elements)', coe2rv: 'coe2rv (elements → state)',
  propagate: 'propagate (universal variables, ±2 periods)', lambert: 'Lambert (Izzo, 0 rev, prograde)',
  sampleOrbit_ellipse: 'sampleOrbit 10,000 pts, ellipse e=0.967', sampleOrbit_hyperbola: 'sampleOrbit 10,000 pts, hyperbola e=1.8',
};
// [poliastro function, our kernel, the comparison's key (bench/compare.mjs)]
const POLI = [['rv2coe', 'rv2coe'], ['coe2rv', 'coe2rv'], ['M_to_E', 'keplerE'], ['M_to_F', 'keplerF'],
  ['izzo', 'lambert'], ['farnocchia', 'propagate'], ['vallado', 'propagate', 'propagate_vallado']];
const BUDGET_LAMBERT_VS_POLIASTRO = 5;  // native Lambert ns per call, at least 5× below poliastro's numba loop
// A budget's figure is the median over the rounds; this says how the rounds themselves fell, so a
// reader sees when a machine's noise puts the rounds on both sides of it.
const roundsText = (list, ok) => (list?.length > 1 ? ` (rounds ${num(Math.min(...list))}–${num(Math.max(...list))}, ${list.filter(ok).length} of ${list.length} pass)` : '');

async function kernelsSections(tmp, results) {
  const dataDir = join(tmp, 'data');
  note(`inputs: ${N_ITEMS} items per kernel (seeded), written to ${dataDir}`);
  writeInputs(dataDir, generate(N_ITEMS));
  const bin = nativeBench();
  if (!bin) note('native benchmark unavailable: native figures are n/a');
  const wasm = worker(process.execPath, ['bench/wasm_worker.mjs', dataDir]);
  const wReady = await wasm.ready;
  if (wReady.error) throw new Error(`wasm worker: ${wReady.error}`);
  let poli = null, jit = null;
  if (existsSync('/usr/bin/python3')) {
    poli = worker('/usr/bin/python3', ['bench/poliastro_bench.py', dataDir]);
    const ready = await poli.ready;
    if (ready.error) { note(`poliastro: ${ready.error}`); poli = null; }
    else {
      note('poliastro: numba warm-up (JIT compilation) …');
      jit = await poli.ask({ cmd: 'warmup' });
      if (jit.error) { note(`poliastro: ${jit.error}`); poli = null; jit = null; }
    }
  }

  const rounds = { native: [], wasm: [], boundary: [], poliastro: [] };
  const minTime = QUICK ? 0.1 : 0.2;
  for (let r = 0; r < ROUNDS; r++) {
    const steps = [
      ['native', () => (bin ? runNative(bin, dataDir, null, minTime) : null)],
      ['wasm', async () => ({ kernels: await wasm.ask({ cmd: 'kernels', minMs: minTime * 1000 }), boundary: await wasm.ask({ cmd: 'boundary', minMs: minTime * 600 }) })],
      ['poliastro', async () => (poli ? poli.ask({ cmd: 'round' }) : null)],
    ];
    // Rotate the order each round, so no side always runs right after another.
    const order = steps.slice(r % 3).concat(steps.slice(0, r % 3));
    for (const [name, run] of order) {
      const v = await run();
      if (!v) continue;
      if (name === 'native') { if (v.error) note(v.error); else rounds.native.push(v.figures); }
      else if (name === 'wasm') {
        if (v.kernels.error || v.boundary.error) note(`wasm: ${v.kernels.error ?? v.boundary.error}`);
        else { rounds.wasm.push(v.kernels); rounds.boundary.push(v.boundary); }
      } else if (v.error) note(`poliastro: ${v.error}`);
      else rounds.poliastro.push(v);
    }
    note(`kernels: round ${r + 1}/${ROUNDS} done`);
  }

  // Results of each side, for the accuracy comparison.
  const dirs = { native: join(tmp, 'out-native'), wasm: join(tmp, 'out-wasm'), poliastro: join(tmp, 'out-poliastro') };
  for (const d of Object.values(dirs)) mkdirSync(d, { recursive: true });
  if (bin) spawnSync(bin, ['--benchmark_filter=^$'], { cwd: root, env: { ...process.env, APSIS_BENCH_DATA: dataDir, APSIS_BENCH_OUT: dirs.native } });
  await wasm.ask({ cmd: 'dump', dir: dirs.wasm });
  const poliDump = poli ? await poli.ask({ cmd: 'dump', dir: dirs.poliastro }) : null;
  await wasm.quit();
  if (poli) await poli.quit();

  const col = (list, key) => list.map((x) => x[key]);
  // Section 1
  const kernels = {};
  const rowsK = [];
  for (const k of KERNELS) {
    const nat = stat(col(rounds.native, k)), was = stat(col(rounds.wasm, k));
    // The ratio of each round (native and wasm ran back to back), then its median and spread.
    const m = Math.min(rounds.native.length, rounds.wasm.length);
    const ratios = [], cpuRatios = [];
    for (let i = 0; i < m; i++) {
      ratios.push(rounds.wasm[i][k] / rounds.native[i][k]);
      cpuRatios.push(rounds.wasm[i][`${k}_cpu`] / rounds.native[i][`${k}_cpu`]);
    }
    const ratio = stat(ratios), cpuRatio = stat(cpuRatios);
    // The ratios are printed side by side, without a budget: the single-kernel wasm/native
    // budgets are retired (README, "Benchmarks": they sit near 1, and the rest is not worth
    // unreadable kernels).
    kernels[k] = { native_ns: nat, wasm_ns: was, ratio, ratio_rounds: ratios, ratio_cpu: cpuRatio };
    rowsK.push([KERNEL_LABEL[k], spread(nat), spread(was), spread(ratio), num(cpuRatio.median)]);
  }
  const identical = {};
  for (const f of ['keplerE', 'keplerF', 'rv2coe', 'coe2rv', 'propagate', 'lambert', 'sample_ellipse', 'sample_hyperbola']) {
    const a = join(dirs.wasm, `${f}.f64`), b = join(dirs.native, `${f}.f64`);
    if (existsSync(a) && existsSync(b)) identical[f] = identicalFraction(a, b);
  }
  const wasmVsNative = bin ? compareDirs(dirs.wasm, dirs.native) : {};
  results.kernels = { items: N_ITEMS, rounds: ROUNDS, figures: kernels, wasm_vs_native_diff: wasmVsNative, bitwise_identical_fraction: identical };
  table('1. wasm against native: batched kernels, ns per item (median [min–max] over rounds)',
    ['kernel', 'native ns', 'wasm ns', 'wasm/native', 'cpu ratio'], rowsK, [
      `${N_ITEMS.toLocaleString('en')} items per call (sampleOrbit: 10,000 points per call); ${ROUNDS} interleaved rounds native → wasm → poliastro, order rotated each round.`,
      'native: Google Benchmark (bench/kernels.cpp; kernels g++ -O3 -fno-math-errno, as in wasm; the rest of the core -O2), wall time; wasm (kernels em++ -O3 -fno-math-errno, link -Oz):',
      'calc.kernels.* / calc.sampleOrbit under Node, one call per array, wall time,',
      'copies in and out of wasm memory included. "cpu ratio": the same from CPU time (less sensitive to other load on the machine).',
      `wasm and native results: bitwise identical for ${Object.entries(identical).map(([k, v]) => `${k} ${(100 * v).toFixed(1)}%`).join(', ')};`,
      `max rel difference ${Object.entries(wasmVsNative).map(([k, v]) => `${k} ${num(maxRel(v))}`).join(', ')}.`,
    ]);

  // Section 2
  const B = (k) => stat(col(rounds.boundary, k));
  const N = (k) => stat(col(rounds.native, k));
  const nsToUs = (s) => ({ median: s.median / 1e3, min: s.min / 1e3, max: s.max / 1e3, n: s.n });
  const boundary = {
    create_apsis_ms: B('create_ms'),
    solve_orbit_shape_us: B('solve_orbit_shape_us'),
    solve_orbit_shape_first_us: B('solve_orbit_shape_first_us'),
    solve_orbit_shape_wasm_call_us: B('solve_orbit_shape_wasm_call_us'),
    solve_orbit_shape_json_parse_us: B('solve_orbit_shape_json_parse_us'),
    solve_orbit_shape_native_us: nsToUs(N('solve_orbit_shape')),
    solve_launch_inclination_us: B('solve_launch_inclination_us'),
    solve_launch_inclination_wasm_call_us: B('solve_launch_inclination_wasm_call_us'),
    solve_launch_inclination_native_us: nsToUs(N('solve_launch_inclination')),
    keplerE_1_call_us: B('keplerE_1_call_us'),
    keplerE_100_call_us: B('keplerE_100_call_us'),
    keplerE_1_native_us: nsToUs(N('keplerE_1')),
    keplerE_100_native_us: { ...nsToUs(stat(col(rounds.native, 'keplerE_100').map((x) => x * 100))) },
    elements_1_call_us: B('elements_1_call_us'),
    rv2coe_1_native_us: nsToUs(N('rv2coe')),
    problems_first_us: B('problems_first_us'),
    problems_cached_us: B('problems_cached_us'),
    problems_wasm_call_us: B('problems_wasm_call_us'),
    problems_json_parse_us: B('problems_json_parse_us'),
    problems_native_us: nsToUs(N('problems_json')),
    problems_cached_by_facade: true,
    wire_bytes: { solve_orbit_shape: rounds.boundary[0]?.solve_orbit_shape_wire_bytes, problems: rounds.boundary[0]?.problems_wire_bytes },
  };
  boundary.keplerE_per_call_overhead_us = stat(rounds.boundary.map((b, i) => b.keplerE_1_call_us - (rounds.native[i]?.keplerE_1 ?? NaN) / 1e3));
  results.boundary = boundary;
  const b = boundary;
  table('2. The boundary: one call from JS (µs, median [min–max] over rounds)', ['call', 'wasm via facade', 'of which', 'native C++', 'budget', ''], [
    ['createApsis() (ms)', spread(b.create_apsis_ms), '', '', '—', ''],
    ['calc.solve orbit.shape (Q1), warm', spread(b.solve_orbit_shape_us), `wasm call ${num(b.solve_orbit_shape_wasm_call_us.median)}, JSON.parse ${num(b.solve_orbit_shape_json_parse_us.median)}`, spread(b.solve_orbit_shape_native_us), '—', ''],
    ['calc.solve orbit.shape, first call of an instance', spread(b.solve_orbit_shape_first_us), '', '', '—', ''],
    ['calc.solve launch.inclination, warm', spread(b.solve_launch_inclination_us), `wasm call ${num(b.solve_launch_inclination_wasm_call_us.median)}`, spread(b.solve_launch_inclination_native_us), '—', ''],
    ['calc.kernels.keplerE, 1 item', spread(b.keplerE_1_call_us), `overhead ≈ ${num(b.keplerE_per_call_overhead_us.median)} per call`, spread(b.keplerE_1_native_us), '—', ''],
    ['calc.kernels.keplerE, 100 items', spread(b.keplerE_100_call_us), '', spread(b.keplerE_100_native_us), '—', ''],
    ...(Number.isFinite(b.elements_1_call_us.median) ? [['calc.kernels.elements, one state (value_object)', spread(b.elements_1_call_us), '', `${spread(b.rv2coe_1_native_us)} (batched, per item)`, '—', '']] : []),
    ['calc.problems(), first (uncached)', spread(b.problems_first_us), `wasm call ${num(b.problems_wasm_call_us.median)}, JSON.parse ${num(b.problems_json_parse_us.median)}`, spread(b.problems_native_us), '—', ''],
    ['calc.problems(), cached', spread(b.problems_cached_us), 'structuredClone of the cached schema', '', '—', ''],
  ], [
    'problems() (and sites/orbits/presets/units) IS cached by the facade (wasm/facade.mjs `cached`): the first call parses the schema, later calls return',
    'a structuredClone of it, so each caller gets its own copy. "native C++": the same work in C++ (the inputs from their arrays, solve, write the wire JSON),',
    `from Google Benchmark. Wire text: orbit.shape solution ${b.wire_bytes.solve_orbit_shape} bytes, schema ${b.wire_bytes.problems} bytes. "first call": a fresh instance's first solve (lazy wasm compilation).`,
  ]);

  // Section 3
  if (rounds.poliastro.length) {
    const poliastro = { jit_warmup_s: jit, functions: {}, diff_vs_ours: compareDirs(dirs.native, dirs.poliastro), python_calls_match_loop: poliDump?.python_calls_match_loop };
    const rowsP = [];
    for (const [fn, ours, diffKey = ours] of POLI) {
      const py = stat(col(rounds.poliastro, fn)), loop = stat(col(rounds.poliastro, `${fn}_numba_loop`));
      const d = poliastro.diff_vs_ours[diffKey];
      // How many times faster native is, round by round (both ran in the same round).
      const speedups = [];
      for (let i = 0; i < Math.min(rounds.poliastro.length, rounds.native.length); i++) speedups.push(rounds.poliastro[i][`${fn}_numba_loop`] / rounds.native[i][ours]);
      poliastro.functions[fn] = { python_loop_ns: py, numba_loop_ns: loop, jit_s: jit?.[`${fn}_jit_s`], ours_native_ns: kernels[ours].native_ns, ours_wasm_ns: kernels[ours].wasm_ns, speedup_rounds: speedups, diff: d };
      rowsP.push([fn, spread(py), spread(loop), num(kernels[ours].native_ns.median), num(kernels[ours].wasm_ns.median), num(jit?.[`${fn}_jit_s`]), num(maxAbs(d)), num(maxRel(d))]);
    }
    results.poliastro = poliastro;
    table('3. poliastro 0.17 (numba) on the same inputs: ns per item, and how far its results are from ours', ['function', 'Python loop', 'numba loop', 'ours native', 'ours wasm', 'JIT s', 'max abs diff', 'max rel diff'], rowsP, [
      '"Python loop": a per-item Python for-loop calling the @njit function (what a Python user writes; most of it is numba\'s dispatch);',
      '"numba loop": the same calls from inside one @njit loop (the compiled code alone). Warm: JIT time excluded, reported in "JIT s" (first call',
      `of each function, compilation included; import ${num(jit?.import_s)} s). Differences: ours (native) − poliastro over all ${N_ITEMS.toLocaleString('en')} items`,
      `(propagation and Lambert: ${N_TRAJ.toLocaleString('en')} items; izzo with M=0, prograde, low path, numiter 35, rtol 1e-8; vallado numiter 350);`,
      'rv2coe: p relative, e, and the angles i, Ω, ω, ν absolute in rad (mod 2π); coe2rv, propagation: r, v per component against |r|, |v|; Lambert: v1, v2 against |v1|, |v2|.',
      diffLine(poliastro.diff_vs_ours),
    ]);
  }
}

function diffLine(d) {
  const f = (x) => num(x);
  const parts = [];
  if (d.keplerE) parts.push(`M_to_E: E abs ${f(d.keplerE.abs)} rad`);
  if (d.keplerF) parts.push(`M_to_F: F abs ${f(d.keplerF.abs)}`);
  if (d.rv2coe) parts.push(`rv2coe: p rel ${f(d.rv2coe.p_km.rel)}, e abs ${f(d.rv2coe.e.abs)}, angles abs ${f(d.rv2coe.angles_rad.abs)} rad`);
  if (d.propagate) parts.push(`farnocchia: r abs ${f(d.propagate.r_km.abs)} km (rel ${f(d.propagate.r_km.rel)}), v rel ${f(d.propagate.v_kms.rel)}`);
  if (d.propagate_vallado) parts.push(`vallado: r abs ${f(d.propagate_vallado.r_km.abs)} km (rel ${f(d.propagate_vallado.r_km.rel)}), v rel ${f(d.propagate_vallado.v_kms.rel)}, ${d.propagate_vallado.nonfinite / 6} rows where vallado did not converge`);
  if (d.lambert) parts.push(`izzo: v1 rel ${f(d.lambert.v1_kms.rel)}, v2 rel ${f(d.lambert.v2_kms.rel)}`);
  if (d.coe2rv) parts.push(`coe2rv: r abs ${f(d.coe2rv.r_km.abs)} km (rel ${f(d.coe2rv.r_km.rel)}), v abs ${f(d.coe2rv.v_kms.abs)} km/s (rel ${f(d.coe2rv.v_kms.rel)})`);
  const bad = Object.values(d).reduce((s, x) => s + (x?.nonfinite ?? 0), 0);
  return `By part: ${parts.join('; ')}; non-finite results: ${bad}.`;
}

function maxAbs(d) {
  if (!d) return NaN;
  if ('abs' in d) return d.abs;
  return Math.max(...Object.values(d).filter((v) => v && typeof v === 'object' && 'abs' in v).map((v) => v.abs));
}
function maxRel(d) {
  if (!d) return NaN;
  if ('rel' in d) return d.rel;
  const rels = Object.values(d).filter((v) => v && typeof v === 'object' && 'rel' in v).map((v) => v.rel);
  return rels.length ? Math.max(...rels) : NaN;
}

/** The budgets of the README's "Benchmarks" table that sections 1–5 measure: each a figure and
 *  PASS/MISS (null: not measured in this run). */
function pageBudgets(results) {
  const out = [];
  const add = (budget, figure, value, ok) => out.push({ budget, figure, pass: Number.isFinite(value) ? ok(value) : null });
  const K = results.kernels?.figures ?? {}, P = results.poliastro?.functions ?? {};
  const med = (x) => x?.median ?? NaN;
  add('Kepler E native ≤ 45 ns per item', `${num(med(K.keplerE?.native_ns))} ns`, med(K.keplerE?.native_ns), (v) => v <= 45);
  add('Kepler F native ≤ 60 ns per item', `${num(med(K.keplerF?.native_ns))} ns`, med(K.keplerF?.native_ns), (v) => v <= 60);
  for (const [fn, ours, want] of [['M_to_E', 'keplerE', 3], ['M_to_F', 'keplerF', 3], ['izzo', 'lambert', BUDGET_LAMBERT_VS_POLIASTRO]]) {
    const x = med(P[fn]?.numba_loop_ns) / med(K[ours]?.native_ns);
    add(`${ours} native ≥ ${want}× faster than poliastro's ${fn} numba loop`, `${num(x)}×${roundsText(P[fn]?.speedup_rounds, (v) => v >= want)}`, x, (v) => v >= want);
  }
  const b = results.boundary;
  const solveRatio = med(b?.solve_orbit_shape_us) / med(b?.solve_orbit_shape_native_us);
  add('calc.solve from JS ≤ 2× the native solve (orbit.shape)', `${num(solveRatio)}×`, solveRatio, (v) => v <= 2);
  // Issue 22's page budgets (the page section, 4a–4e, and the size section, 5).
  const PG = results.page ?? {}, f = PG.first_result_ms;
  if (f) {
    for (const [k, what, blank, permalink] of PAGE_ROWS) {
      if (!f[k]) continue;
      const d = f[k].p50 - f[blank].p50, limit = permalink ? 80 : 20;
      add(`first result visible ≤ ${limit} ms after a blank page: ${what}`, `+${num(d)} ms`, d, (v) => v <= limit);
    }
    for (const [k, what, blank, permalink] of PAGE_ROWS) {
      if (permalink || !PG.answers_ms?.[k]) continue;
      const d = PG.answers_ms[k].p50 - f[blank].p50;
      add(`first panel answers an input ≤ 120 ms after a blank page: ${what}`, `+${num(d)} ms`, d, (v) => v <= 120);
    }
    for (const [k, what] of PAGE_ROWS) {
      if (!PG.tbt_ms?.[k]) continue;
      add(`total blocking time during load ≤ 50 ms: ${what}`, `${num(PG.tbt_ms[k].p50)} ms (longest task ${num(PG.longest_task_ms[k].p50)} ms)`, PG.tbt_ms[k].p50, (v) => v <= 50);
      add(`CLS 0 during load: ${what}`, `${PG.cls[k].max.toFixed(4)} (worst of ${PG.cls[k].n})`, PG.cls[k].max, (v) => v === 0);
    }
  }
  const open = Object.entries(PG.open_chapter_ms ?? {});
  if (open.length) {
    const failed = open.filter(([, o]) => o.error);
    const worst = failed.length ? NaN : Math.max(...open.map(([, o]) => o.first_panel));
    add('a chapter not built yet: its first panel (or part) ready ≤ 50 ms after the click', failed.length ? `not measured: ${failed.map(([k, o]) => `${k}: ${o.error}`).join('; ')}` : `${num(worst)} ms (worst of ${open.map(([k, o]) => `${k} ${num(o.first_panel)}`).join(', ')})`, worst, (v) => v <= 50);
  }
  const LH = PG.lighthouse;
  for (const [k, what] of [['mobile', 'Lighthouse (its defaults: mobile, simulated throttling)'], ['desktop', 'Lighthouse (desktop, no throttling)']]) {
    const x = LH?.[k];
    if (!x || x.error) { if (LH) add(`${what}: TBT ≤ 50 ms, CLS 0`, `not measured: ${x?.error ?? 'n/a'}`, NaN, () => false); continue; }
    add(`${what}: TBT ≤ 50 ms (LCP ${num(x.lcp_ms)} ms)`, `${num(x.tbt_ms)} ms`, x.tbt_ms, (v) => v <= 50);
    add(`${what}: CLS 0`, x.cls.toFixed(4), x.cls, (v) => v === 0);
  }
  const L = PG.input_latency_ms?.panel_input;
  if (L && !L.error) add('input handler p95 ≤ 4 ms (orbit.shape panel input; paint times in 4c)', `${num(L.handler_p95)} ms`, L.handler_p95, (v) => v <= 4);
  const S = results.size;
  if (S) {
    const site = S.site.total.gzip / 1024, single = (S.single_file.whole?.gzip ?? NaN) / 1024, first = (S.before_first_result?.gzip ?? NaN) / 1024;
    add('bytes before the first result ≤ 60 KB gzip -9: index.html, its stylesheet and head script (the first view is in the HTML)', `${first.toFixed(1)} KB`, first, (v) => v <= 60);
    // apsis.html paints at its footer (<link rel=expect>), its style inline before it.
    const firstSingle = (S.single_file.before_first_result?.gzip ?? NaN) / 1024;
    add('bytes before the first result ≤ 60 KB gzip -9: apsis.html up to its footer (its style inline)', `${firstSingle.toFixed(1)} KB`, firstSingle, (v) => v <= 60);
    add('whole site ≤ 200 KB gzip -9 (dist/ less apsis.html)', `${site.toFixed(1)} KB`, site, (v) => v <= 200);
    add('apsis.html ≤ 190 KB gzip -9', `${single.toFixed(1)} KB`, single, (v) => v <= 190);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Section 4: the page

// [bench/page.mjs target, what it is, its blank page, a permalink off the defaults]
const PAGE_ROWS = [
  ['index_http', 'index.html over http', 'blank_http', false],
  ['permalink_http', 'index.html over http, a permalink off the defaults', 'blank_http', true],
  ['single_file', 'apsis.html from file://', 'blank_file', false],
  ['permalink_file', 'apsis.html from file://, a permalink off the defaults', 'blank_file', true],
];

async function pageSection(tmp, results) {
  if (!(await waitFor(['dist/index.html', 'dist/apsis.html', 'dist/apsis.js', 'dist/apsis-wasm.js']))) return;
  const { runPage, PERMALINK } = await import('../bench/page.mjs');
  const p = await runPage({ distDir: join(root, 'dist'), tmpDir: tmp, loads: QUICK ? 3 : 7, inputs: QUICK ? 15 : 40, panMs: QUICK ? 1500 : 2500, log: note });
  results.page = p;
  const f = p.first_result_ms, r = p.ready_ms;
  const s = (x) => (x ? `${num(x.p50)} [${num(x.min)}–${num(x.max)}]` : 'n/a');
  const A = p.answers_ms ?? {};
  table('4a. The page: navigation start → first result visible (a DOM watcher: the first panel shows its number, painted), ms (median [min–max])', ['page', 'first result', 'blank page, same way', 'difference', 'first input answered', 'opening chapter built (apsis:ready)', 'TBT', 'CLS'],
    PAGE_ROWS.filter(([k]) => f[k]).map(([k, what, blank]) => [what, s(f[k]), s(f[blank]), num(f[k].p50 - f[blank].p50), A[k] ? `${s(A[k])} (+${num(A[k].p50 - f[blank].p50)})` : 'n/a', s(r[k]), s(p.tbt_ms?.[k]), p.cls?.[k] ? p.cls[k].max.toFixed(4) : 'n/a']),
    [`${f.index_http.n} cold loads per page (a fresh browser context each), interleaved; Chromium ${p.chromium}, headless, loopback.`,
      `The permalink: ${PERMALINK}; its first result is the core's e for it (computed here), not the default view's in the HTML.`,
      'First input answered: once the result shows, rp_km is typed into the first panel at once (the HTML’s field, before the script has taken it over)',
      'and the time its e shows the new number, painted. TBT: the long tasks\' time over 50 ms each, from the start until the page is quiet; CLS: the worst load\'s layout shift.']);
  if (p.open_chapter_ms) table('4e. A chapter not built yet, opened from the contents: ms from the click', ['chapter', 'first panel built', 'whole chapter built', 'budget'],
    Object.entries(p.open_chapter_ms).map(([k, o]) => (o.error ? [k, o.error, '', '—'] : [`${k} (${o.panel})`, num(o.first_panel), num(o.whole), o.first_panel <= 50 ? 'PASS' : 'MISS'])),
    ['Each chapter opened in a page of its own, just loaded. The rest of a chapter is built one part per task after its first panel (web/app.mjs openChapter);',
      'a chapter without a panel (Assignments) counts its first part.']);
  if (p.lighthouse) table('4f. Lighthouse 12.2.3 on index.html over http (system Chromium)', ['run', 'LCP ms', 'TBT ms', 'CLS', 'performance score'],
    Object.entries(p.lighthouse).map(([k, x]) => (x.error ? [k, x.error, '', '', ''] : [k, num(x.lcp_ms), num(x.tbt_ms), x.cls.toFixed(4), num(x.score * 100)])),
    ['mobile: Lighthouse\'s defaults (a phone, simulated slow 4G and 4× CPU); desktop: --preset=desktop --throttling-method=provided (this machine as it is).']);
  const B = p.boot_marks_ms;
  if (B) {
    table('4a (trace). Where the time goes: median ms after navigation start of each boot mark, and the step from the one before', ['page', 'script runs (apsis:script)', 'wasm ready (apsis:calc)', 'first result', 'all panels'],
      PAGE_ROWS.filter(([k]) => B[k]).map(([k, what]) => {
        const m = B[k], c = (t, prev) => `${num(t)} (+${num(t - prev)})`;
        return [what, num(m.script), c(m.calc, m.script), c(m['first-result'], m.calc), c(m.ready, m['first-result'])];
      }),
      ['apsis:script: the bundle starts running (web/entry.mjs), after the HTML and the script are loaded and parsed; apsis:calc: the wasm is decoded,',
        'compiled and instantiated (web/app.mjs); first result: the catalogue read, the header and the first panel built and solved; all panels: the rest of the page.']);
  }
  const L = p.input_latency_ms;
  const lrow = (name, x) => (x.error ? [name, 'n/a', 'n/a', x.error, '', '—'] : [name, num(x.p50), num(x.p95), num(x.handler_p50), num(x.frames_p50, 1), '—']);
  table('4b. Input event → redrawn output text and canvases, ms', ['input', 'p50', 'p95', 'handler p50', 'frames', 'budget'], [
    lrow('orbit.shape panel: rp_km input → [data-output] text', L.panel_input),
    lrow('orbit list: ν input → orbit canvas + orbit table', L.orbit_nu_input),
    lrow('constants preset change → every panel, table, canvas', L.preset_change),
  ], [
    'Measured in the page: value set, event dispatched, then frames until the watched text changed and each canvas painted; the time is taken',
    'in a task after that frame. "handler": the synchronous event handler alone. The headless frame clock is 60 Hz (16.7 ms).',
    'Panel and ν inputs use a new value each time (no memo hits); the preset alternates precise/course (the page memoises solves after the first two).',
  ]);
  const P = p.pan, PF = p.pan_every_frame;
  if (!P?.frame_ms || !PF) {
    table('4c. Panning the orbit plot', ['drag', 'result'], [['page.mouse drag', `not measured: ${p.pan_error ?? 'unknown error'}`]], ['The page\'s controls changed? See bench/page.mjs (the Sun preset button, the "Add an orbit" form).']);
    return;
  }
  table(`4c. Panning the orbit plot (${P.orbits_drawn} heliocentric orbits: Halley, Earth and five more), ms`, ['drag', 'frame p50', 'frame p95', 'frame max', 'frames > 16.7 ms', 'draw p50', 'draw p95', 'paints / frames', 'budget'], [
    ['page.mouse drag', num(P.frame_ms.p50), num(P.frame_ms.p95), num(P.frame_ms.max), `${P.over_16_7ms}/${P.frames}`, num(P.draw_ms.p50), num(P.draw_ms.p95), `${P.paints}/${P.frames}`, '—'],
    ['one pointermove per frame', num(PF.frame_ms.p50), num(PF.frame_ms.p95), num(PF.frame_ms.max), `${PF.over_16_7ms}/${PF.frames}`, num(PF.draw_ms.p50), num(PF.draw_ms.p95), `${PF.paints}/${PF.frames}`, '—'],
  ], [
    'frame: interval between requestAnimationFrame timestamps during the drag; draw: the orbit canvas\'s paint (clearRect → last restore).',
    `page.mouse: ${P.mouse_moves} moves sent (a few in flight at a time), which reached the page and repainted on ${P.paints} of ${P.frames} frames; the second row`,
    'dispatches a pointermove with the real pointer\'s id at the start of every frame after a real press, so every frame pans and repaints.',
    ...(p.page_errors?.length ? [`page errors: ${p.page_errors.join('; ')}`] : []),
  ]);
  const S = p.solar;
  table('4d. The solar view (13 orbits, 13 bodies with trails): animating at 100 days per second while a drag rotates it, ms', ['frame p50', 'frame p95', 'paints / frames', '16.7 ms budget'],
    [S?.frame_ms ? [num(S.frame_ms.p50), num(S.frame_ms.p95), `${S.paints}/${S.frames}`, S.budget_16_7ms] : [`not measured: ${S?.error ?? 'unknown error'}`, '', '', '']],
    ['bench/solar.mjs, one pointermove per frame; alone (after a build): node bench/solar.mjs [ms]. PASS: frame p95 ≤ 17.7 ms.']);
}

// ---------------------------------------------------------------------------------------------
// Section 5: size

function gz(buf) {
  const r = spawnSync('gzip', ['-9', '-n', '-c'], { input: buf, maxBuffer: 1 << 28 });
  if (r.status === 0) return r.stdout.length;
  return null;
}
function sizeSection(results) {
  const dist = join(root, 'dist');
  if (!existsSync(dist)) return;
  // apsis-solar.js is the second wasm module, its glue with its bytes (web/solarwasm.mjs).
  const kindOf = (f) => (f === 'apsis-wasm.js' || f === 'apsis-solar.js' || f.endsWith('.wasm') ? 'wasm' : f.endsWith('.js') || f.endsWith('.mjs') ? 'JS' : f.endsWith('.css') ? 'CSS' : f.endsWith('.html') ? 'HTML' : 'other');
  const site = { wasm: { bytes: 0, gzip: 0 }, JS: { bytes: 0, gzip: 0 }, CSS: { bytes: 0, gzip: 0 }, HTML: { bytes: 0, gzip: 0 }, other: { bytes: 0, gzip: 0 } };
  const files = {};
  for (const f of readdirSync(dist)) {
    // apsis-schema.json is for scripts; the page does not load it (scripts/bundle-web.mjs).
    if (f === 'apsis.html' || f === 'apsis-schema.json' || !statSync(join(dist, f)).isFile()) continue;
    const b = readFileSync(join(dist, f));
    const z = gz(b);
    files[f] = { bytes: b.length, gzip: z };
    site[kindOf(f)].bytes += b.length;
    site[kindOf(f)].gzip += z;
  }
  const total = (o) => Object.values(o).reduce((s, x) => ({ bytes: s.bytes + x.bytes, gzip: s.gzip + x.gzip }), { bytes: 0, gzip: 0 });
  // dist/apsis.html: its inline <style>, its inline <script> (and the wasm's base64 inside it),
  // and the HTML around them, each gzipped on its own.
  const single = {};
  if (existsSync(join(dist, 'apsis.html'))) {
    const text = readFileSync(join(dist, 'apsis.html'), 'utf8');
    const css = [...text.matchAll(/<style>([\s\S]*?)<\/style>/g)].map((m) => m[1]).join('');
    const js = [...text.matchAll(/<script>([\s\S]*?)<\/script>/g)].map((m) => m[1]).join('');
    const b64 = [...js.matchAll(/[A-Za-z0-9+/]{4096,}={0,2}/g)].map((m) => m[0]).sort((a, b) => b.length - a.length)[0] ?? '';
    const jsRest = js.replace(b64, '');
    const html = text.replace(/<style>[\s\S]*?<\/style>/g, '<style></style>').replace(/<script>[\s\S]*?<\/script>/g, '<script></script>');
    const part = (s) => ({ bytes: Buffer.byteLength(s), gzip: gz(Buffer.from(s)) });
    single.parts = { wasm: part(b64), JS: part(jsRest), CSS: part(css), HTML: part(html) };
    single.whole = { bytes: Buffer.byteLength(text), gzip: gz(Buffer.from(text)) };
  }
  const rawWasm = join(root, 'build/wasm/apsis_split.wasm');
  const wasmFile = existsSync(rawWasm) ? { bytes: statSync(rawWasm).size, gzip: gz(readFileSync(rawWasm)) } : null;
  // Before the first result: the first view is in the HTML, so the first paint waits only for the
  // document, its render-blocking stylesheet and head script (web/head.mjs; the page's scripts are
  // deferred); in apsis.html, for the file up to its footer (<link rel=expect> holds the paint
  // until then; the inline script follows).
  const beforeFirst = ['index.html', 'apsis.css', 'apsis-head.js'].filter((f) => files[f]).reduce((a, f) => ({ bytes: a.bytes + files[f].bytes, gzip: a.gzip + files[f].gzip }), { bytes: 0, gzip: 0 });
  if (existsSync(join(dist, 'apsis.html'))) {
    const text = readFileSync(join(dist, 'apsis.html'), 'utf8'), end = text.indexOf('</footer>');
    if (end > 0) single.before_first_result = { bytes: Buffer.byteLength(text.slice(0, end + 9)), gzip: gz(Buffer.from(text.slice(0, end + 9))) };
  }
  results.size = { site: { ...site, total: total(site), files }, single_file: single, raw_wasm: wasmFile, before_first_result: beforeFirst, method: 'gzip -9 -n, each file (or part) separately' };
  const kb = (x) => (x ? `${(x.gzip / 1024).toFixed(1)} KB` : 'n/a');
  const raw = (x) => (x ? `${(x.bytes / 1024).toFixed(1)} KB` : 'n/a');
  const st = total(site);
  table('5. Size, gzip -9 (raw in brackets)', ['', 'wasm', 'JS', 'CSS', 'HTML', 'total', 'budget'], [
    ['dist/ less apsis.html (site)', ...['wasm', 'JS', 'CSS', 'HTML'].map((k) => `${kb(site[k])} (${raw(site[k])})`), `${kb(st)} (${raw(st)})`, '—'],
    ...(single.parts ? [['dist/apsis.html, by inline part', ...['wasm', 'JS', 'CSS', 'HTML'].map((k) => `${kb(single.parts[k])} (${raw(single.parts[k])})`), `${kb(single.whole)} (${raw(single.whole)}) whole file`, '—']] : []),
  ], [
    `site files: ${Object.entries(files).map(([f, v]) => `${f} ${(v.gzip / 1024).toFixed(1)} KB`).join(', ')}${site.other.bytes ? ' (other: ' + kb(site.other) + ')' : ''}.`,
    'wasm: the site ships it as apsis-wasm.js, base64 of its gzip (the CSP has no connect-src, so no fetch of a .wasm), and the solar system\'s second module with its glue as apsis-solar.js, loaded when a part needs it; apsis.html has the one whole module inline.',
    wasmFile ? `For scale: the raw build/wasm/apsis_split.wasm is ${raw(wasmFile)}, ${kb(wasmFile)} gzipped — what a .wasm served with Content-Encoding: gzip would cost.` : '',
    'JS includes the Emscripten glue. apsis.html parts are gzipped separately, so they add up to more than the whole file gzipped.',
    `Before the first result (the first view is in the HTML): index.html + apsis.css + apsis-head.js ${kb(beforeFirst)}; apsis.html up to its footer ${kb(single.before_first_result)}.`,
  ].filter(Boolean));
}

// ---------------------------------------------------------------------------------------------
// Section 6: the CLI at scale

async function cliSection(tmp, results) {
  if (!(await waitFor(['build/wasm/apsis_single.mjs']))) return;
  const sizes = [100, 10000, 100000];
  const reps = { 100: QUICK ? 3 : 5, 10000: QUICK ? 2 : 4, 100000: QUICK ? 1 : 2 };
  const files = {};
  for (const n of sizes) {
    files[n] = join(tmp, `cases-${n}.json`);
    writeCases(files[n], n);
  }
  // Valid inputs: every generated kind of case solves (checked in-process on the first 2,200).
  const { createApsis } = await import('../wasm/apsis.mjs');
  const calc = await createApsis();
  const sample = makeCases(2200);
  const failed = sample.filter((c) => !calc.solve(c.problem, c.inputs).ok);
  if (failed.length) note(`cli: ${failed.length} of ${sample.length} generated cases do not solve, e.g. ${JSON.stringify(failed[0])}`);
  const timeV = existsSync('/usr/bin/time');
  const runs = Object.fromEntries(sizes.map((n) => [n, []]));
  const maxReps = Math.max(...Object.values(reps));
  for (let r = 0; r < maxReps; r++) {
    for (const n of r % 2 ? [...sizes].reverse() : sizes) {
      if (r >= reps[n]) continue;
      const args = [process.execPath, 'wasm/cli.mjs', 'solve', files[n]];
      const t0 = process.hrtime.bigint();
      const p = timeV
        ? spawnSync('/usr/bin/time', ['-v', ...args], { cwd: root, stdio: ['ignore', 'ignore', 'pipe'], encoding: 'utf8' })
        : spawnSync(args[0], args.slice(1), { cwd: root, stdio: ['ignore', 'ignore', 'pipe'], encoding: 'utf8' });
      const s = Number(process.hrtime.bigint() - t0) / 1e9;
      if (p.status !== 0) { note(`cli: exit ${p.status} for ${n} cases: ${p.stderr?.slice(-300)}`); continue; }
      const rssKb = Number(p.stderr?.match(/Maximum resident set size \(kbytes\): (\d+)/)?.[1]);
      runs[n].push({ s, rss_mb: Number.isFinite(rssKb) ? rssKb / 1024 : NaN });
    }
    note(`cli: repetition ${r + 1}/${maxReps} done`);
  }
  // The same CLI writing into an OS pipe (as in `apsis solve f.json | jq`), read by cat: one run
  // each for 10^2 and 10^4 (10^5 this way takes too long for the time budget).
  const piped = {};
  if (timeV) {
    for (const n of [100, 10000]) {
      const report = join(tmp, `time-${n}.txt`);
      const t0 = process.hrtime.bigint();
      const p = spawnSync('sh', ['-c', `/usr/bin/time -v -o '${report}' '${process.execPath}' wasm/cli.mjs solve '${files[n]}' | cat > /dev/null`], { cwd: root, stdio: 'ignore' });
      const s = Number(process.hrtime.bigint() - t0) / 1e9;
      const rssKb = Number((existsSync(report) ? readFileSync(report, 'utf8') : '').match(/Maximum resident set size \(kbytes\): (\d+)/)?.[1]);
      if (p.status === 0) piped[n] = { wall_s: s, us_per_case: (s / n) * 1e6, peak_rss_mb: rssKb / 1024 };
    }
  }
  const per = {};
  for (const n of sizes) {
    per[n] = {
      cases: n,
      wall_s: stat(runs[n].map((x) => x.s)),
      cases_per_s: stat(runs[n].map((x) => n / x.s)),
      us_per_case: stat(runs[n].map((x) => (x.s / n) * 1e6)),
      peak_rss_mb: stat(runs[n].map((x) => x.rss_mb)),
    };
  }
  const T = (n) => per[n].wall_s.median;
  const speedup = per[100].us_per_case.median / per[100000].us_per_case.median;
  const marginalSmall = (T(10000) - T(100)) / (10000 - 100), marginalBig = (T(100000) - T(10000)) / (100000 - 10000);
  const linearRatio = marginalBig / marginalSmall;
  // Linear: the cost of one more case does not grow with the number of cases (it may fall, as
  // V8 warms up over the first thousands).
  const linear = linearRatio <= LINEAR_TOLERANCE;
  // Least squares t = a + b n over every run: a is the start-up, b the cost of one case.
  const pts = sizes.flatMap((n) => runs[n].map((x) => [n, x.s]));
  const mx = pts.reduce((s, p) => s + p[0], 0) / pts.length, my = pts.reduce((s, p) => s + p[1], 0) / pts.length;
  const slope = pts.reduce((s, p) => s + (p[0] - mx) * (p[1] - my), 0) / pts.reduce((s, p) => s + (p[0] - mx) ** 2, 0);
  const intercept = my - slope * mx;
  results.cli = {
    sizes: per, generated_cases_failing: failed.length, peak_memory_from: timeV ? '/usr/bin/time -v' : 'n/a',
    speedup_per_case_1e5_vs_1e2: speedup, budget_speedup: `>= ${BUDGET_CLI_SPEEDUP}x`, pass_speedup: speedup >= BUDGET_CLI_SPEEDUP,
    marginal_us_per_case: { from_1e2_to_1e4: marginalSmall * 1e6, from_1e4_to_1e5: marginalBig * 1e6 }, linear_ratio: linearRatio,
    budget_linear: `marginal cost ratio <= ${LINEAR_TOLERANCE}x`, pass_linear: linear, piped_stdout: piped,
    fit: { startup_s: intercept, us_per_case: slope * 1e6 },
  };
  table('6. The CLI at scale: node wasm/cli.mjs solve over generated cases (11 problems, valid inputs)', ['cases', 'runs', 'cases/s', 'µs per case', 'wall s', 'peak RSS MB', 'budget', ''], [
    ...sizes.map((n) => [n.toLocaleString('en'), String(per[n].wall_s.n), spread(per[n].cases_per_s), spread(per[n].us_per_case), spread(per[n].wall_s), spread(per[n].peak_rss_mb), '', '']),
    ['per case, 10^2 / 10^5 (startup amortised)', '', '', `${num(speedup)}×`, '', '', `≥ ${BUDGET_CLI_SPEEDUP}×`, verdict(speedup >= BUDGET_CLI_SPEEDUP)],
    ['linear: marginal µs/case 10^4→10^5 vs 10^2→10^4', '', '', `${num(marginalBig * 1e6)} vs ${num(marginalSmall * 1e6)} (${num(linearRatio)}×)`, '', '', `≤ ${LINEAR_TOLERANCE}×`, verdict(linear)],
    ...Object.entries(piped).map(([n, v]) => [`${Number(n).toLocaleString('en')}, stdout into a pipe`, '1', num(n / v.wall_s), num(v.us_per_case), num(v.wall_s), num(v.peak_rss_mb), '', '']),
  ], [
    `fit over every run: t = ${num(intercept)} s + ${num(slope * 1e6)} µs × cases. Output goes to /dev/null (last rows: into a pipe, \`| cat > /dev/null\`); peak RSS from ${timeV ? '/usr/bin/time -v' : 'n/a'}.`,
    ...(piped[10000] && piped[10000].peak_rss_mb > 1.5 * per[10000].peak_rss_mb.median
      ? [`Into a pipe the CLI needs ${num(piped[10000].peak_rss_mb)} MB at 10^4 cases against ${num(per[10000].peak_rss_mb.median)} MB to /dev/null: its writes to a pipe are queued in memory (cli.mjs ignores out.write's return value),`,
        'so peak memory grows with the whole output (≈2.5 KB per case).']
      : []),
    failed.length ? `${failed.length} of the first 2,200 generated cases do not solve` : 'Every generated case solves (checked on the first 2,200: 200 of each problem).',
  ]);
}

// node wasm/cli.mjs assign: the seed homework's template (wasm/assign-template.mjs) for 30
// students, every file, against `solve` of the same 180 variants (the core's share), and where
// the rest of the time goes, file by file, in one process.
async function assignSection(tmp, results) {
  if (!(await waitFor(['build/wasm/apsis_single.mjs', 'dist/apsis.html']))) return;
  const { SEED_TEMPLATE, checkAssignment, countRoster, solveAssignment, variantsJson } = await import('../wasm/assign.mjs');
  const files = await import('../wasm/assign-files.mjs');
  const html = await import('../wasm/assign-html.mjs');
  const lms = await import('../wasm/assign-lms.mjs');
  const { createApsis } = await import('../wasm/apsis.mjs');
  const calc = await createApsis();
  const hw = join(tmp, 'assign-hw.json'), roster = join(tmp, 'assign-roster.csv'), cases = join(tmp, 'assign-cases.json');
  writeFileSync(hw, JSON.stringify(SEED_TEMPLATE));
  writeFileSync(roster, ['id,name', ...Array.from({ length: 30 }, (_, k) => `s${k + 1},Student ${k + 1}`)].join('\n'));
  const catalogue = calc.problems();
  const checked = checkAssignment(SEED_TEMPLATE, catalogue);
  const students = countRoster(30).map((s) => ({ ...s, id: `s${s.id}` }));
  const solved = solveAssignment(calc, checked, students, catalogue);
  writeFileSync(cases, JSON.stringify(solved.questions.flatMap((q) => students.map((s) => ({ id: `${s.id}-${q.question.id}`, problem: q.question.problem, inputs: q.variants.get(s.id).inputs })))));
  const reps = QUICK ? 3 : 7;
  const run = (args) => {
    const t0 = process.hrtime.bigint();
    const p = spawnSync(process.execPath, ['wasm/cli.mjs', ...args], { cwd: root, stdio: ['ignore', 'ignore', 'pipe'], encoding: 'utf8' });
    if (p.status !== 0) note(`assign: exit ${p.status}: ${p.stderr?.slice(-300)}`);
    return Number(process.hrtime.bigint() - t0) / 1e9;
  };
  const assignS = [], solveS = [];
  for (let r = 0; r < reps; r++) {
    assignS.push(run(['assign', hw, '--roster', roster, '--out', join(tmp, 'assign-out')]));
    solveS.push(run(['solve', cases]));
  }
  // In-process, warm: each file's cost (the median of 5).
  const parts = {
    solve: () => solveAssignment(calc, checked, students, catalogue),
    'variants.json + key.csv': () => { variantsJson(solved); files.keyCsv(solved); },
    'key.html': () => html.keyHtml(solved),
    'handouts.html': () => html.handoutsHtml(solved, (id) => id),
    'moodle.xml + questions.gift': () => { const s2 = solveAssignment(calc, checked, students, catalogue); lms.moodleXml(s2); lms.giftText(s2); },
    'apsis-scorm.zip': () => lms.scormPackage(checked, readFileSync(join(root, 'dist/apsis.html'), 'utf8')),
  };
  const ms = {};
  for (const [k, fn] of Object.entries(parts)) {
    const xs = [];
    for (let r = 0; r < 5; r++) { const t0 = performance.now(); await fn(); xs.push(performance.now() - t0); }
    ms[k] = stat(xs);
  }
  const a = stat(assignS), s = stat(solveS);
  results.assign = { students: 30, questions: 6, assign_s: a, solve_same_cases_s: s, ratio: a.median / s.median, in_process_ms: ms, budget: `< ${BUDGET_ASSIGN_S} s`, pass: a.median < BUDGET_ASSIGN_S };
  table('7. node wasm/cli.mjs assign: the seed template (6 questions) for 30 students, every file', ['run', 'runs', 'wall s', 'budget', ''], [
    ['assign (7 files)', String(a.n), spread(a), `< ${BUDGET_ASSIGN_S} s`, verdict(a.median < BUDGET_ASSIGN_S)],
    ['solve of the same 180 variants', String(s.n), spread(s), '', ''],
    ['assign / solve', '', `${num(a.median / s.median)}×`, '', ''],
    ...Object.entries(ms).map(([k, v]) => [`in-process, warm: ${k}`, String(v.n), `${num(v.median)} ms`, '', '']),
  ], ['Both commands start Node and load the wasm; the difference is drawing, checking and writing the files.']);
}

// ---------------------------------------------------------------------------------------------
// bench/RESULTS.md

function writeResultsMd(results) {
  const m = results.machine;
  const esc = (s) => String(s).replace(/\|/g, '\\|');
  const lines = [
    '# Benchmark results',
    '',
    `Latest \`npm run bench\` (scripts/bench.mjs), ${results.date}, ${results.elapsed_s.toFixed(0)} s. Written by the benchmark itself; numbers from`,
    'one machine, so compare ratios more than absolute times. Medians over interleaved rounds, [min–max] in brackets.',
    '',
    '## Machine',
    '',
    '| | |',
    '| --- | --- |',
    `| CPUs (nproc) | ${m.nproc} |`,
    `| CPU | ${esc(m.cpu)} |`,
    `| memory | ${m.memory_gb} GB |`,
    `| node | ${m.node} |`,
    `| emcc | ${esc(m.emcc)} |`,
    `| g++ | ${esc(m.gxx)} |`,
    `| chromium | ${esc(m.chromium)} |`,
    `| Google Benchmark | ${m.google_benchmark} |`,
    `| poliastro / numba | ${m.poliastro} / ${m.numba} |`,
    `| load average at start / end | ${m.load_average_start.join(' ')} / ${m.load_average_end.join(' ')} |`,
    '',
  ];
  if (results.build_changed_during_run?.length) lines.push(`**Rebuilt during this run** (${results.build_changed_during_run.join(', ')}): these figures mix two builds.`, '');
  if (m.load_average_start[0] > m.nproc * 0.75) lines.push(`The machine was busy when this ran (load ${m.load_average_start[0]} on ${m.nproc} CPUs): absolute times are inflated and spreads wide; the wasm/native ratios, taken round by round, hold up better.`, '');
  const summary = results.budgets;
  lines.push('## Budgets', '', '| budget | figure | result |', '| --- | --- | --- |');
  for (const b of summary) lines.push(`| ${esc(b.budget)} | ${esc(b.figure)} | ${b.pass === null ? 'n/a' : b.pass ? 'PASS' : 'MISS'} |`);
  lines.push('');
  for (const s of sections.filter((x) => x.title !== 'Budgets')) {
    lines.push(`## ${s.title}`, '', `| ${s.headers.map(esc).join(' | ')} |`, `| ${s.headers.map(() => '---').join(' | ')} |`);
    for (const r of s.rows) lines.push(`| ${r.map(esc).join(' | ')} |`);
    lines.push('');
    for (const n of s.notes) lines.push(`${n}`);
    if (s.notes.length) lines.push('');
  }
  lines.push('The JSON of every figure is the last line `npm run bench` prints.', '');
  writeFileSync(join(root, 'bench/RESULTS.md'), lines.join('\n'));
}

// ---------------------------------------------------------------------------------------------

// The build outputs measured: if one changes during the run (someone rebuilt), the figures mix
// two builds, and the run says so.
const WATCHED = ['build/native/apsis_bench', 'build/native/libapsis_astro.a', 'build/native/libapsis_catalog.a', 'build/wasm/apsis_single.mjs', 'build/wasm/apsis_split.wasm',
  'build/wasm/apsis_solar.wasm', 'build/wasm/apsis_whole.wasm', 'dist/apsis-solar.js', 'dist/index.html', 'dist/apsis-head.js', 'dist/apsis.js', 'dist/apsis-wasm.js', 'dist/apsis.html'];
const stamps = () => Object.fromEntries(WATCHED.map((f) => [f, existsSync(join(root, f)) ? statSync(join(root, f)).mtimeMs : null]));

async function main() {
  if (!(await waitFor(['build/wasm/apsis_single.mjs']))) process.exit(1);
  const stamps0 = stamps();
  const results = { date: new Date().toISOString(), machine: machine() };
  const m = results.machine;
  console.log(`Apsis benchmark — ${m.nproc} × ${m.cpu}, ${m.node}, ${m.emcc}, ${m.chromium}; load ${m.load_average_start.join(' ')}`);
  const tmp = mkdtempSync(join(tmpdir(), 'apsis-bench-'));
  try {
    const timed = async (name, fn) => {
      const t = Date.now();
      await fn();
      (results.section_seconds ??= {})[name] = (Date.now() - t) / 1000;
      note(`${name}: ${((Date.now() - t) / 1000).toFixed(0)} s`);
    };
    if (ONLY.has('kernels')) await timed('kernels', () => kernelsSections(tmp, results));
    if (ONLY.has('porkchop')) {
      await timed('porkchop', async () => {
        const { porkchopSection } = await import('../bench/porkchop.mjs');
        await porkchopSection({ tmp, results, rounds: ROUNDS, quick: QUICK, nativeBin: nativeBench(), root, t: { table, note, stat, spread, num, verdict } })
          .catch((e) => note(`porkchop: ${e.stack ?? e}`));
      });
    }
    if (ONLY.has('page')) await timed('page', () => pageSection(tmp, results).catch((e) => note(`page: ${e.stack ?? e}`)));
    if (ONLY.has('size')) await timed('size', () => sizeSection(results));
    if (ONLY.has('cli')) await timed('cli', () => cliSection(tmp, results));
    if (ONLY.has('assign')) await timed('assign', () => assignSection(tmp, results));
  } finally {
    if (!flag('--keep')) rmSync(tmp, { recursive: true, force: true });
    else note(`kept ${tmp}`);
  }
  m.load_average_end = loadavg().map((x) => Number(x.toFixed(2)));
  const stamps1 = stamps();
  results.build_changed_during_run = WATCHED.filter((f) => stamps0[f] !== stamps1[f]);
  if (results.build_changed_during_run.length) note(`WARNING: rebuilt during the run, so the figures mix builds: ${results.build_changed_during_run.join(', ')}`);
  results.elapsed_s = (Date.now() - t00) / 1000;

  const budgets = [];
  budgets.push(...pageBudgets(results));
  budgets.push(...(results.porkchop?.budgets ?? []));
  if (results.cli) {
    const cps = results.cli.sizes[100000]?.cases_per_s?.median;
    budgets.push({ budget: 'CLI ≥ 50,000 cases/s at 10^5 cases', figure: `${num(cps)} cases/s`, pass: Number.isFinite(cps) ? cps >= 50000 : null });
    budgets.push({ budget: `CLI per case at 10^5 ≥ ${BUDGET_CLI_SPEEDUP}× faster than at 10^2`, figure: `${num(results.cli.speedup_per_case_1e5_vs_1e2)}×`, pass: results.cli.pass_speedup });
    budgets.push({ budget: `CLI linear (marginal cost per case, 10^4→10^5 against 10^2→10^4, ≤ ${LINEAR_TOLERANCE}×)`, figure: `${num(results.cli.linear_ratio)}×`, pass: results.cli.pass_linear });
  }
  if (results.assign) budgets.push({ budget: `assign, seed template × 30 students, every file < ${BUDGET_ASSIGN_S} s`, figure: `${num(results.assign.assign_s.median)} s`, pass: results.assign.pass });
  results.budgets = budgets;
  table('Budgets', ['budget', 'figure', ''], budgets.map((b) => [b.budget, b.figure, verdict(b.pass)]), [
    ...(results.build_changed_during_run.length ? [`WARNING: rebuilt during this run (${results.build_changed_during_run.join(', ')}): the figures mix two builds; run again.`] : []),
    `${budgets.filter((b) => b.pass).length} pass, ${budgets.filter((b) => b.pass === false).length} missed; ${results.elapsed_s.toFixed(0)} s; load average at the end ${m.load_average_end.join(' ')}.`,
  ]);
  if (!flag('--no-results') && ONLY.size === SECTIONS.split(',').length) {
    writeResultsMd(results);
    note('wrote bench/RESULTS.md');
  }
  console.log(JSON.stringify(results));
}

main().catch((e) => {
  note(e.stack ?? String(e));
  process.exit(1);
});
