# Apsis: one project, two builds.
#   native:  cmake -S . -B build/native && cmake --build build/native && ctest --test-dir build/native
#   wasm:    emcmake cmake -S . -B build/wasm -DCMAKE_CROSSCOMPILING_EMULATOR=/usr/bin/node && cmake --build build/wasm
# scripts/build.mjs runs both with the flags TOOLCHAIN.md found to work here.
cmake_minimum_required(VERSION 3.20)
project(apsis VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(EMSCRIPTEN)
  # The toolchain searches only the sysroot; Eigen is Debian's (TOOLCHAIN.md).
  find_package(Eigen3 3.3 REQUIRED NO_MODULE PATHS /usr/share/eigen3/cmake NO_CMAKE_FIND_ROOT_PATH)
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

# Two libraries, one per folder, so the include graph is the build's:
#  - core/astro/: the kernels (kepler, lambert, elements, ...) and their data tables (bodies,
#    sites), in km, s, rad. Its include path is core/astro alone, so a kernel that includes a
#    catalogue header (problem.hpp, types.hpp, steps.hpp, ...) does not compile
#    (tests/core/test_layout.cpp also checks the text).
#  - core/catalog/: the catalogue above them (value types, steps, the typed request, constants
#    presets, registry, solve and schema) and core/catalog/problems/, one file per problem.
# Every .cpp in those folders is part of its library, so adding a kernel or a problem needs no
# edit here.
file(GLOB APSIS_ASTRO_SOURCES CONFIGURE_DEPENDS core/astro/*.cpp)
file(GLOB APSIS_CATALOG_SOURCES CONFIGURE_DEPENDS core/catalog/*.cpp core/catalog/problems/*.cpp)

# Both builds compile the kernels at -O3, so the bench's wasm/native ratio compares the same C++
# at the same level, and with -fno-math-errno: the results are the same (only errno is not set),
# and g++ takes sqrt as one instruction instead of an instruction, a test and a call (the Lambert
# batch: 244 -> 223 ns a solution, -O2 -> -O3 and -fno-math-errno together, min of 8
# alternating runs).
set_source_files_properties(${APSIS_ASTRO_SOURCES} PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")

add_library(apsis_astro STATIC ${APSIS_ASTRO_SOURCES})
target_include_directories(apsis_astro PUBLIC core/astro)
target_link_libraries(apsis_astro PUBLIC Eigen3::Eigen)
target_compile_definitions(apsis_astro PUBLIC EIGEN_MPL2_ONLY EIGEN_NO_DEBUG)

# The page's wasm comes in two modules: the first has every problem's rows (the schema) and the
# solvers of all but the solar system's; the second, loaded when a part that needs it is built,
# has those (orbit.moid, orbit.ephemeris, the interplanetary chapter's) and the solar kernels
# (core/catalog/problem.hpp APSIS_SOLAR_SOLVER, core/catalog/registry.cpp's S lines). So the
# registry and these problem files are compiled once per module, outside the library.
set(APSIS_SOLAR_PROBLEMS)
foreach(f orbit_moid orbit_ephemeris transfer_departure transfer_capture maneuver_flyby transfer_interplanetary transfer_porkchop)
  list(APPEND APSIS_SOLAR_PROBLEMS ${CMAKE_SOURCE_DIR}/core/catalog/problems/${f}.cpp)
endforeach()
set(APSIS_CATALOG_LIBRARY_SOURCES ${APSIS_CATALOG_SOURCES})
if(EMSCRIPTEN)
  list(REMOVE_ITEM APSIS_CATALOG_LIBRARY_SOURCES ${APSIS_SOLAR_PROBLEMS} ${CMAKE_SOURCE_DIR}/core/catalog/registry.cpp)
endif()
add_library(apsis_catalog STATIC ${APSIS_CATALOG_LIBRARY_SOURCES})
target_include_directories(apsis_catalog PUBLIC core/catalog)
target_link_libraries(apsis_catalog PUBLIC apsis_astro)

# The wire format between the core and JavaScript (JSON with a side buffer of numbers): the
# binding's, in wasm/, built natively too for its tests and the fuzz targets.
add_library(apsis_wire STATIC wasm/wire.cpp)
target_include_directories(apsis_wire PUBLIC wasm)
target_link_libraries(apsis_wire PUBLIC apsis_catalog)

if(EMSCRIPTEN)
  # Size: the numerical kernels are compiled for speed, the string-heavy catalogue (schema,
  # worked steps, messages, JSON) for size; the link optimises for size (wasm-opt -Oz). With
  # link-time optimisation (-flto on every object and the link) the module is 7.7% smaller
  # (288.7 -> 266.4 KB, 120.6 -> 111.6 KB gzipped) and its kernels faster (CPU ns per item,
  # bench/wasm_worker.mjs side by side: Kepler E 100 -> 66, coe2rv 348 -> 223, Lambert 796 -> 694).
  target_compile_options(apsis_astro PRIVATE -fno-exceptions -flto)
  target_compile_options(apsis_catalog PRIVATE -fno-exceptions -flto)
  # The catalogue's strings at -Oz (the kernels are at -O3, above).
  set_source_files_properties(${APSIS_CATALOG_SOURCES} wasm/bindings.cpp wasm/wire.cpp PROPERTIES COMPILE_OPTIONS "-Oz")
  # The interplanetary kernels too: a porkchop grid's time is lambertBatch's (core/astro/lambert.cpp,
  # at -O3), and the hyperbolas and a minimum's refinement are a few hundred cells at most.
  set_source_files_properties(core/astro/interplanetary.cpp PROPERTIES COMPILE_OPTIONS "-Oz;-fno-math-errno")
  target_compile_options(apsis_wire PRIVATE -fno-exceptions -flto)
  set(APSIS_WASM_FLAGS
    -Oz -flto -fno-exceptions --bind
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sENVIRONMENT=web -sEXPORT_NAME=createApsisModule
    -sDYNAMIC_EXECUTION=0 -sFILESYSTEM=0 -sMALLOC=emmalloc -sALLOW_MEMORY_GROWTH=1
    -sINITIAL_MEMORY=4194304 -sTOTAL_STACK=262144 -sASSERTIONS=0 -sTEXTDECODER=2)
  # The registry and the solar problems, once per module (above): whole, the solar problems' rows
  # without their solvers (the page's first module), and the solar problems alone (its second).
  add_library(apsis_registry_all OBJECT core/catalog/registry.cpp ${APSIS_SOLAR_PROBLEMS})
  add_library(apsis_registry_first OBJECT core/catalog/registry.cpp ${APSIS_SOLAR_PROBLEMS})
  target_compile_definitions(apsis_registry_first PRIVATE APSIS_SOLAR_ELSEWHERE)
  add_library(apsis_registry_solar OBJECT core/catalog/registry.cpp ${APSIS_SOLAR_PROBLEMS})
  target_compile_definitions(apsis_registry_solar PRIVATE APSIS_SOLAR_ONLY)
  # apsis_single: everything in one file, for Node and the CLI (wasm/apsis.mjs); apsis_whole: the
  # same as a .wasm beside its glue, for the single page dist/apsis.html, which has every byte
  # inline anyway (two modules would repeat the catalogue's machinery, about 70 KB gzipped);
  # apsis_split: dist/index.html's first module; apsis_solar: its second (wasm/facade.mjs
  # loadSolar, web/solarwasm.mjs).
  foreach(kind single whole split solar)
    add_executable(apsis_${kind} wasm/bindings.cpp)
    target_link_libraries(apsis_${kind} PRIVATE apsis_wire)
    target_compile_options(apsis_${kind} PRIVATE -fno-exceptions -flto)
    set_target_properties(apsis_${kind} PROPERTIES SUFFIX ".mjs")
    target_link_options(apsis_${kind} PRIVATE ${APSIS_WASM_FLAGS})
  endforeach()
  foreach(pair "single;all" "whole;all" "split;first" "solar;solar")
    list(GET pair 0 kind)
    list(GET pair 1 registry)
    target_sources(apsis_${kind} PRIVATE $<TARGET_OBJECTS:apsis_registry_${registry}>)
  endforeach()
  foreach(registry all first solar)
    target_compile_options(apsis_registry_${registry} PRIVATE -fno-exceptions -flto)
    target_link_libraries(apsis_registry_${registry} PRIVATE apsis_catalog)
  endforeach()
  target_compile_definitions(apsis_split PRIVATE APSIS_SOLAR_ELSEWHERE)
  target_compile_definitions(apsis_solar PRIVATE APSIS_SOLAR_ONLY)
  target_link_options(apsis_single PRIVATE -sSINGLE_FILE=1)
  # The glue through the Closure Compiler (ADVANCED): Debian's is too old; npm's
  # google-closure-compiler@20220104.0.0 (a devDependency) works (TOOLCHAIN.md). emcc finds it
  # through EM_CLOSURE_COMPILER, set for the link alone. Without node_modules the glue is left
  # unminified, and the configure says so.
  set(APSIS_CLOSURE ${CMAKE_SOURCE_DIR}/node_modules/.bin/google-closure-compiler)
  if(EXISTS ${APSIS_CLOSURE})
    foreach(kind single whole split solar)
      target_link_options(apsis_${kind} PRIVATE --closure 1)
      set_target_properties(apsis_${kind} PROPERTIES CXX_LINKER_LAUNCHER "env;EM_CLOSURE_COMPILER=${APSIS_CLOSURE};NODE_PATH=/usr/share/nodejs")
    endforeach()
  else()
    message(WARNING "${APSIS_CLOSURE} is missing (npm ci): the wasm glue is built without the Closure Compiler")
  endif()
else()
  target_compile_options(apsis_astro PRIVATE -Wall -Wextra -Wpedantic -O2)
  target_compile_options(apsis_catalog PRIVATE -Wall -Wextra -Wpedantic -O2)
  target_compile_options(apsis_wire PRIVATE -Wall -Wextra -Wpedantic -O2)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB APSIS_TEST_SOURCES CONFIGURE_DEPENDS tests/core/*.cpp)
  add_executable(apsis_tests ${APSIS_TEST_SOURCES})
  target_link_libraries(apsis_tests PRIVATE apsis_wire GTest::gtest_main)
  target_compile_definitions(apsis_tests PRIVATE APSIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(apsis_tests DISCOVERY_TIMEOUT 60)
  # The catalogue as the native build writes it, for tests/node/static-schema.test.mjs.
  add_executable(apsis_schema tests/tools/print_schema.cpp)
  target_link_libraries(apsis_schema PRIVATE apsis_wire)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB APSIS_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
    if(APSIS_BENCH_SOURCES)
      add_executable(apsis_bench ${APSIS_BENCH_SOURCES})
      target_link_libraries(apsis_bench PRIVATE apsis_wire benchmark::benchmark)
    endif()
  endif()
endif()
