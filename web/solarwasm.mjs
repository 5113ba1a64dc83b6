// The page's second wasm module (build/wasm/apsis_solar): the solvers of the solar system's
// problems (orbit.moid, orbit.ephemeris, the Interplanetary chapter's) and the solar kernels
// (porkchop grid, solar view). The first module lists these problems for the schema but leaves
// their code here (core/catalog/problem.hpp APSIS_SOLAR_SOLVER), so no first view compiles it:
// the facade (wasm/facade.mjs loadSolar) asks for it when a part that needs it is built
// (web/chapters.mjs). In dist/index.html this module is its own file, apsis-solar.js, loaded
// then (web/chunkload.mjs); in dist/apsis.html its bytes are inline and compiled then.
import factory from '../build/wasm/apsis_solar.mjs';
import wasm from './apsis-solar-wasm.js';
import { compileWasm, instantiateFrom } from './wasmload.mjs';

/** A promise of the instantiated second module. */
export const createSolarModule = () => instantiateFrom(factory, compileWasm(wasm));
