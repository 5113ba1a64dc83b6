// The JavaScript facade around the embind module (types and docs: apsis.d.ts).
// It moves data only: inputs go to the core as arrays (keys and texts, kinds, one Float64Array
// of numbers), solutions come back as one JSON text with their numbers in a Float64Array, bulk
// arrays come back as Float64Array copies. No astrodynamics happens here.

const VERSION = '0.1.0';

// An inputs object as the core reads it (wasm/wire.hpp inputsFromWire): each key, and a text's
// value after it, in one array of strings; one kind letter per input; every number (and bool,
// as 0 or 1) exactly in one Float64Array, NaN and ±Infinity too, so the core, not the
// transport, reports them, and no text is parsed in wasm. undefined is null; a bigint is its
// text; a nested value is a list or an object, which the core reports as the wrong kind (a
// value with toJSON, such as a Date, travels as what toJSON gives).
function wireInputs(inputs) {
  if (inputs === null || typeof inputs !== 'object' || Array.isArray(inputs)) return null;
  const strings = [], numbers = [];
  let kinds = '';
  const put = (v, nested) => {
    if (typeof v === 'number') { kinds += 'n'; numbers.push(v); }
    else if (typeof v === 'boolean') { kinds += 'b'; numbers.push(v ? 1 : 0); }
    else if (typeof v === 'string' || typeof v === 'bigint') { kinds += 't'; strings.push(String(v)); }
    else if (Array.isArray(v)) kinds += 'l';
    else if (v !== null && typeof v === 'object' && !nested && typeof v.toJSON === 'function') {
      let j;
      try { j = v.toJSON(); } catch { j = {}; }
      put(j, true);
    } else if (v !== null && typeof v === 'object') kinds += 'o';
    else kinds += 'z';  // null, undefined, a function or a symbol
  };
  for (const key of Object.keys(inputs)) {
    strings.push(key);
    put(inputs[key], false);
  }
  return { strings, kinds, numbers: Float64Array.from(numbers) };
}

// The core sends a solution's numbers as one Float64Array, with their indices in the JSON
// (exact, and no decimal formatting in wasm): put the numbers back in place.
function fromWire(r, numbers) {
  if (!r.ok) return r;
  const outputs = r.outputs;
  for (const k of Object.keys(outputs)) outputs[k] = numbers[outputs[k]];
  for (const s of r.steps) {
    s.value = numbers[s.value];
    if (s.table) s.table.rows = s.table.rows.map((row) => row.map((i) => numbers[i]));
  }
  const c = r.constants;
  for (const k of ['mu_km3s2', 'radius_km', 'site_radius_km', 'omega_rads']) if (k in c) c[k] = numbers[c[k]];
  return r;
}

function failure(input, message) {
  return { ok: false, error: { input, message } };
}

// How a ground-track error names its input (core/astro/groundtrack.hpp trackStatusInput); others by key.
const TRACK_INPUTS = { points: 'number of points (1 to 100000)', duration: 'duration (s)', theta_g: 'θ_g (rad)' };

/**
 * Wraps an Emscripten module factory (MODULARIZE=1) as the Apsis API.
 * @param {(opts?: object) => Promise<any>} factory
 * @param {object} [moduleOptions] passed to the factory (wasmBinary, locateFile, …)
 * @param {object} [schema] the catalogue this same module gives ({ problems, units, sites,
 *   presets, orbits, bodies }, as scripts/bundle-web.mjs writes it to dist/apsis-schema.json):
 *   served instead of asking the wasm.
 * @param {{ solar?: () => Promise<any> }} [more] the page's first module (build/wasm/apsis_split)
 *   lists the solar system's problems without their solvers and has no solar kernels; solar()
 *   gives the second module that has them (build/wasm/apsis_solar), on loadSolar(). The whole
 *   module (apsis_single, wasm/apsis.mjs) needs none.
 */
export async function createApsisFrom(factory, moduleOptions = {}, schema = null, { solar = null } = {}) {
  const m = await factory({ ...moduleOptions });
  // The module with the solar-system problems' solvers and kernels: this one when it has them.
  let second = typeof m.porkchopGrid === 'function' ? m : null;
  let loading = null;
  const loadSolar = () => {
    if (second) return Promise.resolve();
    loading ??= Promise.resolve()
      .then(() => {
        if (!solar) throw new Error('this Apsis has no solar-system module to load');
        return solar();
      })
      .then((s) => { second = s; }, (e) => { loading = null; throw e; });
    return loading;
  };
  // Whether each problem's solver is in the first module (asked once an id).
  const here = new Map();
  const solvesHere = (id) => {
    if (here.has(id)) return here.get(id);
    const yes = m.solvesHere(id);
    if (here.size < 256) here.set(id, yes);   // the catalogue's ids; any other text is not kept
    return yes;
  };
  const moduleFor = (id) => (second && second !== m && !solvesHere(id) ? second : m);
  const solarKernel = (name) => {
    if (!second) throw new Error(`calc.kernels.${name} is in the solar-system module, not loaded yet: await calc.loadSolar() first`);
    return second[name];
  };
  const cache = new Map(schema ? Object.entries(schema) : []);
  // Schema texts carry their numbers as "\u0001<index>" strings into one Float64Array.
  const parseWire = (text) => {
    const numbers = m.solveNumbers().slice();
    return JSON.parse(text, (k, v) => (typeof v === 'string' && v.charCodeAt(0) === 1 ? numbers[+v.slice(1)] : v));
  };
  const cached = (name, fn) => () => {
    if (!cache.has(name)) cache.set(name, parseWire(fn()));
    // Each caller gets its own copy, so no caller can corrupt another's schema.
    return structuredClone(cache.get(name));
  };
  const decoder = new TextDecoder();
  const copy = (view) => new Float64Array(view);  // the view aliases wasm memory: copy at once
  // With `out` (a Float64Array of the result's length, e.g. the previous result), the result is
  // copied into it and no new array is allocated: a fresh 160 KB Float64Array cost 4x the
  // 10,000-point sampling itself (V8 zero-fills and accounts its backing store, and the GC
  // follows), measured under Node with process.cpuUsage.
  const into = (view, out) => {
    if (out instanceof Float64Array && out.length === view.length) {
      out.set(view);
      return out;
    }
    return copy(view);
  };
  const f64 = (a) => (a instanceof Float64Array ? a : Float64Array.from(a));
  const bodies = cached('bodies', () => m.bodiesJson());
  // The Earth's μ and rotation rate, the kernels' defaults, as the catalogue gives them.
  let earthRow = null;
  const earth = () => (earthRow ??= bodies().find((b) => b.id === 'earth'));

  return {
    version: VERSION,
    problems: cached('problems', () => m.problemsJson()),
    sites: cached('sites', () => m.sitesJson()),
    orbits: cached('orbits', () => m.orbitsJson()),
    presets: cached('presets', () => m.presetsJson()),
    bodies,
    units: cached('units', () => m.unitsJson()),
    glossary: cached('glossary', () => m.glossaryJson()),
    solve(problem, inputs) {
      if (typeof problem !== 'string') return failure('problem', 'the problem id must be text such as "orbit.shape"');
      const w = wireInputs(inputs ?? {});
      if (w === null) return failure(null, 'the inputs must be an object of named values, such as {"lat_deg": 28.5}');
      const mod = moduleFor(problem);
      // solveWire leaves the solution's UTF-8 bytes in wasm memory: one TextDecoder call reads them.
      return fromWire(JSON.parse(decoder.decode(mod.solveWire(problem, w.strings, w.kinds, w.numbers))), mod.solveNumbers());
    },
    /** Loads the solar-system module (a no-op when it is in already): solve() of orbit.moid,
     *  orbit.ephemeris and the interplanetary problems and the solar kernels need it. */
    loadSolar,
    /** Whether problem id (an unknown id too) or, with no id, the solar kernels still wait for
     *  loadSolar(). */
    needsSolar: (id) => !second && (id === undefined || !solvesHere(String(id))),
    // With `out` the points are written into it (into, above).
    sampleOrbit(pKm, e, n, rMaxKm = 0, out = undefined) {
      return into(m.sampleOrbit(+pKm, +e, n | 0, +rMaxKm), out);
    },
    inclinationCurve(latDeg, n) {
      return copy(m.inclinationCurve(+latDeg, n | 0));
    },
    // The ground track (core/astro/groundtrack.hpp) of state [rx, ry, rz, vx, vy, vz] (km, km/s, inertial,
    // x to Greenwich at theta_g = thetaG0Rad): nPoints from 0 to durationS, and ticks every tickS.
    groundTrack(state, thetaG0Rad, durationS, nPoints, { mu = earth().mu_km3s2, omega = earth().omega_rads, tickS = 600 } = {}) {
      const s = f64(state ?? []);
      const g = m.groundTrack(s, +thetaG0Rad, +omega, +mu, +durationS, nPoints | 0, +tickS);
      const d = copy(g.data), n = 4 * (g.n ?? 0);
      if (g.input) {
        const input = g.input === 'r' && s.length !== 6 ? 'state' : g.input;
        return failure(input, `the ground track needs a finite, valid ${TRACK_INPUTS[input] ?? input}`);
      }
      return { ok: true, points: d.subarray(0, n), ticks: d.subarray(n) };
    },
    kernels: {
      azimuths: (latDeg, incDeg) => m.launchAzimuths(+latDeg, +incDeg),
      velocityTriangle: (vOrbitKms, vSiteKms, azDeg) => m.velocityTriangle(+vOrbitKms, +vSiteKms, +azDeg),
      elements: (r, v, mu) => m.elementsFromState(+r[0], +r[1], +r[2], +v[0], +v[1], +v[2], +mu),
      // The batched kernels take an optional `out` array to write into (into, above).
      keplerE: (M, e, out) => into(m.keplerE(f64(M), f64(e)), out),
      keplerF: (Mh, e, out) => into(m.keplerF(f64(Mh), f64(e)), out),
      rv2coe: (states, mu, out) => into(m.rv2coe(f64(states), +mu), out),
      coe2rv: (elements, mu, out) => into(m.coe2rv(f64(elements), +mu), out),
      propagate: (states, dts, mu = earth().mu_km3s2, out = undefined) => into(m.propagateStates(f64(states), f64(dts), +mu), out),
      lambert: (r1s, r2s, tofs, mu = earth().mu_km3s2, { revs = 0, prograde = true, lowPath = true, out } = {}) =>
        into(m.lambertBatch(f64(r1s), f64(r2s), f64(tofs), +mu, revs | 0, !!prograde, !!lowPath), out),
      solarOrbit: (id, jd, n) => copy(solarKernel('solarOrbit')(String(id), +jd, n | 0)),
      solarElements: (id, jd) => copy(solarKernel('solarElements')(String(id), +jd)),
      solarPositions: (ids, jd) => copy(solarKernel('solarPositions')([].concat(ids).join(','), +jd)),
      earthDistances: (id, jds) => copy(solarKernel('earthDistances')(String(id), f64(jds))),
      // The porkchop grid (core/astro/interplanetary.hpp): dep x arr cells, row-major by
      // departure. With `out` (a previous result) its four arrays are written into when their
      // length fits, so a page redrawing while a date is dragged allocates nothing.
      porkchop({ from = 'earth', to, dep_jd, arr_jd, alt1_km = 300, alt2_km } = {}, out = undefined) {
        const g = solarKernel('porkchopGrid')(String(from), String(to), f64(dep_jd ?? []), f64(arr_jd ?? []), +alt1_km,
          alt2_km === undefined || alt2_km === null ? NaN : +alt2_km);
        if (g.input) return failure(g.input, g.message);
        const d = g.data, n = d.length / 4;
        const part = (k, name) => into(d.subarray(k * n, (k + 1) * n), out?.[name]);
        return { ok: true, c3: part(0, 'c3'), vinf_arr: part(1, 'vinf_arr'), dv: part(2, 'dv'), tof_days: part(3, 'tof_days'), outside_validity: g.outside };
      },
    },
  };
}
