// Apsis JavaScript API: the hand-written facade (wasm/apsis.mjs) around the embind module.
// Every number is computed by the C++ core (core/); this layer only moves data.
//
//   import { createApsis } from './apsis.mjs';
//   const calc = await createApsis();
//   const r = calc.solve('orbit.shape', { rp_km: 7000, ra_km: 10000, nu_deg: 90, constants: 'course' });
//   if (r.ok) console.log(r.outputs.alt_km);        // 1855.17… km
//   else console.error(r.error.input, r.error.message);

/** A value a problem input accepts. Numbers must be finite; text is for `constants`, `body`, `utc`. */
export type InputValue = number | string | boolean;

/** Physical dimension of a value, for unit choice in the page (calc.units() lists the units of each):
 *  'mu' is a gravitational parameter (km^3/s^2), 'rate' an angular rate (rad/s). */
export type Dimension = 'length' | 'angle' | 'time' | 'speed' | 'mu' | 'rate' | 'none' | 'text' | 'choice' | 'bool';

export interface InputSpec {
  /** Catalogue key, with its unit in the name (`rp_km`, `nu_deg`, `v0_kms`). */
  key: string;
  label: string;
  /** Unit of the value the core expects: 'km', 'deg', 's', 'km/s', 'km^3/s^2', 'rad/s', 'm/s', '' (dimensionless). */
  unit: string;
  dimension: Dimension;
  kind: 'number' | 'text' | 'choice' | 'bool';
  /** True when the problem works without it (the core then uses `default` or derives it). */
  optional: boolean;
  default?: number | string | boolean;
  /** Bounds where the input has them, inclusive unless minExclusive says otherwise. */
  min?: number;
  max?: number;
  /** True when the value must exceed `min` (a radius, a period), not merely reach it. */
  minExclusive?: boolean;
  /** For kind 'choice'. */
  choices?: string[];
  /** Inputs of the same group are alternatives: the problem's `rule` says how many to give. */
  group?: string;
  help: string;
}

export interface OutputSpec {
  key: string;
  label: string;
  unit: string;
  dimension: Dimension;
  /** Decimal places the references print for this output (a display hint). */
  digits: number;
}

export interface ProblemSpec {
  id: string;            // 'orbit.shape', 'launch.delta_v', …
  title: string;
  topic: 'orbits' | 'launch' | 'time' | 'transfers' | 'interplanetary';
  summary: string;
  /** Plain-language rule for grouped inputs, e.g. 'Give exactly two of rp_km, ra_km, a_km, e, p_km.' */
  rule: string;
  inputs: InputSpec[];   // problem inputs first, then the common optional ones (constants, body, overrides)
  outputs: OutputSpec[];
  /** A worked example the page pre-fills (the seeds' numbers where one exists). */
  example: Record<string, InputValue>;
}

export interface Step {
  title: string;
  /** Symbolic relation, TeX-like text: 'e = \\frac{r_a - r_p}{r_a + r_p}'. */
  formula: string;
  /** The same with numbers put in. */
  substituted: string;
  /** The result, equal to the matching output. */
  value: number;
  unit: string;
  /** The output key this step produces, when it produces one. */
  output?: string;
  /** An iteration's table (the universal anomaly, Lambert's x): the column
   *  heads, TeX-like, and one row of numbers per iterate. */
  table?: StepTable;
  /** The step's own symbol as the glossary writes it (calc.glossary()): its left-hand side, or
   *  the unknown of the equation it solves ('E' for Kepler's equation). */
  symbol?: string;
  /** Every symbol the formula names, in order of first appearance, each a glossary entry's tex. */
  symbols?: string[];
}

/** One symbol of the worked solutions (calc.glossary()): one symbol, one meaning, everywhere. */
export interface GlossaryEntry {
  /** As the formulas write it: 'r_p', '\\Delta v_1', '\\mathbf{r}_0'. */
  tex: string;
  /** What it stands for: 'periapsis radius'. */
  quantity: string;
  /** The core unit of its values ('km', 'deg', 'rad/s'); '' for a pure number. */
  unit: string;
  /** Where the lecture slides, Curtis (3rd ed.) or Vallado (4th ed.) write it otherwise. */
  sources?: string;
}

export interface StepTable {
  columns: string[];
  rows: number[][];
}

export interface ConstantsUsed {
  preset: 'precise' | 'course' | 'slides';
  body: 'earth' | 'sun';
  mu_km3s2: number;
  radius_km: number;
  site_radius_km?: number;
  omega_rads?: number;
  /** Where each value came from: 'preset', 'override', 'ellipsoid at latitude'. */
  source: Record<string, string>;
}

export interface SolveOk {
  ok: true;
  outputs: Record<string, number>;
  steps: Step[];
  warnings: string[];
  constants: ConstantsUsed;
  /** Text facts: conic type ('ellipse', 'hyperbola', …), the degenerate-orbit convention used. */
  info: Record<string, string>;
}
export interface SolveError {
  ok: false;
  error: { input: string | null; message: string };
}
export type SolveResult = SolveOk | SolveError;

export interface Site {
  id: string; name: string; country: string; location: string;
  lat_deg: number; lon_deg: number;
  /** Allowed launch azimuth range, degrees from north clockwise, where published (min may exceed max across north). */
  az_min_deg?: number; az_max_deg?: number;
  source: string;
}

export interface BodyInfo {
  id: string;
  name: string;
  mu_km3s2: number;
  radius_km: number;
  /** Sidereal rotation rate; negative for retrograde rotation (Venus, Uranus, Pluto). */
  omega_rads: number;
  /** Zonal harmonic J2 referred to radius_km; 0 where none is published. */
  j2: number;
  source: string;
}

export interface NamedOrbit {
  id: string; name: string; body: 'earth' | 'sun';
  a_km: number; e: number; i_deg?: number; source: string;
}

export interface Preset { id: 'precise' | 'course' | 'slides'; label: string; description: string; constants: Record<string, number | string>; }

export interface UnitChoice { id: string; label: string; /** value in this unit × factor = value in the core unit */ factor: number; }

export interface Apsis {
  version: string;
  problems(): ProblemSpec[];
  solve(problem: string, inputs: Record<string, unknown>): SolveResult;
  /**
   * The page's wasm is two modules: the first lists every problem but leaves the solvers of the
   * solar system's (orbit.moid, orbit.ephemeris and the interplanetary problems) and the solar
   * kernels (solarOrbit, solarElements, solarPositions, earthDistances, porkchop) to a second,
   * which this loads (once; a failed load is tried again on the next call). Until then solve()
   * of those problems fails saying so, and those kernels throw. createApsis() (Node, the CLI)
   * is one module with everything: this resolves at once there.
   */
  loadSolar(): Promise<void>;
  /** Whether problem id (an unknown id too), or with no id the solar kernels, wait for loadSolar(). */
  needsSolar(id?: string): boolean;
  sites(): Site[];
  orbits(): NamedOrbit[];
  presets(): Preset[];
  /** The central bodies: μ (the body's own GM), equatorial radius, rotation rate and J2, with their source. */
  bodies(): BodyInfo[];
  /** Units the page offers per dimension; the core unit has factor 1. */
  units(): Record<string, UnitChoice[]>;
  /** Every symbol the worked steps use, with its quantity and unit (core/catalog/glossary.hpp). */
  glossary(): GlossaryEntry[];
  /**
   * Points of one conic in its perifocal frame (x toward periapsis), km, as [x0, y0, x1, y1, …].
   * Hyperbolas and parabolas are cut where r exceeds rMaxKm (default 20 p). One call, one copy.
   * Given `out` of exactly 2n numbers (a previous result, say), the points are written into it
   * and it is returned, so a redraw allocates nothing; otherwise a new array is returned.
   */
  sampleOrbit(pKm: number, e: number, n: number, rMaxKm?: number, out?: Float64Array): Float64Array;
  /** Inclination reached (deg) at n azimuths evenly from 0° to 360° for a site at latDeg (cos i = cos λ sin Az). */
  inclinationCurve(latDeg: number, n: number): Float64Array;
  /**
   * Ground track of a two-body orbit over the rotating Earth (core/astro/groundtrack.hpp): state is
   * [rx, ry, rz, vx, vy, vz] (km, km/s) in the inertial frame whose x points to Greenwich when
   * θ_g = thetaG0Rad. points holds (t s, latitude rad, east longitude rad in [-π, π), r km) for
   * nPoints times from 0 to durationS; ticks the same every tickS (600 s) seconds. An error names
   * the input: "state", "r", "v", "mu", "omega", "theta_g", "duration" or "points".
   */
  groundTrack(state: ArrayLike<number>, thetaG0Rad: number, durationS: number, nPoints: number,
    options?: { mu?: number; omega?: number; tickS?: number }):
    { ok: true; points: Float64Array; ticks: Float64Array } | { ok: false; error: { input: string; message: string } };
  /**
   * Core kernels without the catalogue's checks (the caller keeps to their preconditions).
   * The single-case ones return small objects (embind value_objects); the batched ones run one
   * call over whole arrays (benchmarks and property tests). A batched kernel given `out`, a
   * Float64Array of the result's length (e.g. its previous result), writes into it and returns
   * it; without one (or of another length) it returns a new array.
   */
  kernels: {
    /** Inertial azimuths (deg) that reach incDeg from latDeg; needs |lat| <= inc <= 180 - |lat|. */
    azimuths(latDeg: number, incDeg: number): { ascending: number; descending: number };
    /** The launch velocity triangle: orbit speed at inertial azimuth azDeg against the site's eastward speed. */
    velocityTriangle(vOrbitKms: number, vSiteKms: number, azDeg: number): { dv: number; dvFixed: number; azGround: number; dvEast: number; dvNorth: number };
    /** Classical elements (km, rad) of one state (km, km/s); needs |r x v| > 0. */
    elements(r: ArrayLike<number>, v: ArrayLike<number>, mu: number): { p: number; e: number; i: number; raan: number; argp: number; nu: number };
    /** Eccentric anomaly (rad) for mean anomalies M (rad) and eccentricities e (< 1). */
    keplerE(M: Float64Array, e: Float64Array, out?: Float64Array): Float64Array;
    /** Hyperbolic anomaly F for hyperbolic mean anomalies Mh and eccentricities e (> 1). */
    keplerF(Mh: Float64Array, e: Float64Array, out?: Float64Array): Float64Array;
    /** States [rx, ry, rz, vx, vy, vz]×n (km, km/s) → elements [p, e, i, raan, argp, nu]×n (km, rad). */
    rv2coe(states: Float64Array, mu: number, out?: Float64Array): Float64Array;
    /** Elements [p, e, i, raan, argp, nu]×n → states [rx … vz]×n. */
    coe2rv(elements: Float64Array, mu: number, out?: Float64Array): Float64Array;
    /** States [rx … vz]×n (km, km/s) flown for dts[k] s each (universal variable) → states [rx … vz]×n;
     *  mu defaults to the Earth's 398600.4418 km³/s². A row that fails (r = 0, non-finite, overflow) is zeros. */
    propagate(states: Float64Array, dts: Float64Array, mu?: number, out?: Float64Array): Float64Array;
    /** Lambert (Izzo) for positions r1s, r2s [x, y, z]×n (km) and times tofs (s) → [v1x … v2z]×n (km/s);
     *  revs, prograde and lowPath as orbit.lambert's inputs. A row without a solution is zeros. */
    lambert(r1s: Float64Array, r2s: Float64Array, tofs: Float64Array, mu?: number,
            options?: { revs?: number; prograde?: boolean; lowPath?: boolean; out?: Float64Array }): Float64Array;
    /** n points [x, y, z]×n (au, heliocentric ecliptic J2000) of the orbit of the named body
     *  (calc.orbits()/orbit.ephemeris names: "earth", "jupiter", "halley" …) with its elements
     *  at jd (TDB), at equal steps of eccentric anomaly. Empty for an unknown name. */
    solarOrbit(id: string, jd: number, n: number): Float64Array;
    /** The named body's elements at jd (TDB): [a (au), e, i, Ω, ω, M (deg), epoch (JD, TDB) of
     *  the solution]; empty for an unknown name. */
    solarElements(id: string, jd: number): Float64Array;
    /** Positions [x, y, z]×ids.length (au) of the named bodies at jd (TDB); NaN for an unknown name. */
    solarPositions(ids: string[] | string, jd: number): Float64Array;
    /** The distance (au) from the Earth-Moon barycentre to the named body at each of jds (TDB),
     *  as orbit.ephemeris's dist_earth_au; NaN where the core refuses. */
    earthDistances(id: string, jds: Float64Array | number[]): Float64Array;
    /** The porkchop grid (core/astro/interplanetary.hpp): for each departure date
     *  dep_jd[i] and arrival date arr_jd[j] (JD, TDB) the prograde zero-revolution Lambert arc
     *  from planet `from` (default "earth") to `to`, at k = i·arr_jd.length + j: C3 (km²/s²),
     *  the arrival excess speed (km/s), the total Δv (km/s: the burn from a circular parking
     *  orbit at alt1_km, default 300, plus with alt2_km the burn into a circular orbit there) and
     *  the time of flight (days). A cell whose arrival is not after its departure is NaN (but
     *  its tof_days). With `out` (a previous result of the same size) the arrays are reused.
     *  An error names "from", "to", "alt1_km", "alt2_km", "dep_jd" or "arr_jd". */
    porkchop(grid: { from?: string; to: string; dep_jd: Float64Array | number[]; arr_jd: Float64Array | number[];
                     alt1_km?: number; alt2_km?: number },
             out?: PorkchopGrid): PorkchopGrid | SolveError;
  };
}

export interface PorkchopGrid {
  ok: true;
  c3: Float64Array;
  vinf_arr: Float64Array;
  dv: Float64Array;
  tof_days: Float64Array;
  /** A date outside Standish's Table 1 (1800–2050): the planets' positions are extrapolated. */
  outside_validity: boolean;
}

export function createApsis(options?: { wasmBinary?: ArrayBuffer | Uint8Array }): Promise<Apsis>;
