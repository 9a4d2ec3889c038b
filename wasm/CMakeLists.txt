# One project, two builds: native (g++, GoogleTest tests and benchmarks) and Emscripten (the
# browser module). scripts/build-native.sh and scripts/build-wasm.sh configure it.
cmake_minimum_required(VERSION 3.20)
project(phago_core CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
option(PHAGO_TESTS "Build the GoogleTest tests and the benchmarks (native builds)" ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3")
# The browser module's optimisation level (compile and link); the native build stays at -O3.
# -Os (with -finline-functions, below): 14 % less gzip than -O3 for the same step time in Node
# and the same state hashes (docs/performance.md, sizes). Not a cache entry: a build directory
# configured when the level was -O3 would keep it and fail the size budget.
set(PHAGO_WASM_OPT "-Os")
set(PHAGO_WASM_LINK_EXTRA "" CACHE STRING "extra link flags of the Emscripten build (analysis builds)")
# What only builds a world (scene and quality parsing, the budget, placing objects, the dish)
# compiled for size: less gzip, the same step time and state hashes (docs/performance.md, start-up
# and sizes); the rest stays at -Os (-Oz for everything: 7 % less gzip for a 1.24x slower step).
set(PHAGO_WASM_SIZE_SOURCES scene.cpp quality.cpp json.cpp budget.cpp placement.cpp positions.cpp dish.cpp)
if(EMSCRIPTEN)
  set(CMAKE_CXX_FLAGS_RELEASE "${PHAGO_WASM_OPT}")
  # No RTTI in the browser module: nothing uses dynamic_cast or typeid (with emmalloc, below).
  # -finline-functions undoes the -fno-inline-functions that emcc 3.1.6 adds at -Os and -Oz: with
  # it clang marks every function not declared `inline` noinline, member functions defined in
  # their class too, so each b2Vec2 operator and b2Min stayed a call and the step was 2.5-20x
  # slower; that, not -Os itself, is what made size-optimised builds slow.
  string(APPEND CMAKE_CXX_FLAGS " -fno-rtti -finline-functions")
endif()

set(LIQUIDFUN_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../build/third_party/liquidfun-0.8.0/liquidfun-cpp"
    CACHE PATH "LiquidFun sources, fetched by scripts/fetch-liquidfun.sh")
if(NOT EXISTS "${LIQUIDFUN_DIR}/Box2D/Box2D.h")
  message(FATAL_ERROR "LiquidFun sources not found in ${LIQUIDFUN_DIR}: run scripts/fetch-liquidfun.sh")
endif()

file(GLOB_RECURSE LIQUIDFUN_SOURCES CONFIGURE_DEPENDS "${LIQUIDFUN_DIR}/Box2D/*.cpp")
add_library(liquidfun STATIC ${LIQUIDFUN_SOURCES})
target_include_directories(liquidfun SYSTEM PUBLIC "${LIQUIDFUN_DIR}")
# Cross-build determinism (docs/replay.md), as Box2D v3 does it: no fusing of a*b+c into one FMA
# (rounded once instead of twice; g++ and clang fuse where the target has FMA, e.g. arm64), and
# LiquidFun's sines and cosines from our portable wasm/trig/deterministic_trig.h (the fetch script
# patches b2Math.h to call it). PUBLIC, so the core and everything that links it get the same.
# No -ffast-math, no relaxed SIMD: both would let compilers choose different roundings.
target_compile_options(liquidfun PUBLIC -ffp-contract=off)
target_include_directories(liquidfun PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/trig")
target_compile_options(liquidfun PRIVATE -w)

# nlohmann/json from Debian's nlohmann-json3-dev, for the tests and benchmarks (the core reads JSON
# with src/json.h, which the tests check against nlohmann). Copied on its own so the Emscripten build does not
# see the rest of /usr/include (glibc headers).
find_path(NLOHMANN_JSON_SYSTEM nlohmann/json.hpp PATHS /usr/include REQUIRED NO_CMAKE_FIND_ROOT_PATH)
set(NLOHMANN_JSON_INCLUDE "${CMAKE_BINARY_DIR}/nlohmann-json")
file(COPY "${NLOHMANN_JSON_SYSTEM}/nlohmann" DESTINATION "${NLOHMANN_JSON_INCLUDE}")

# Warnings are errors in our own sources (core, tests, benchmarks), never in LiquidFun's.
set(PHAGO_WARNINGS -Wall -Wextra -Werror)

file(GLOB CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(phago OBJECT ${CORE_SOURCES})
target_include_directories(phago PUBLIC include PRIVATE src)
target_compile_options(phago PRIVATE ${PHAGO_WARNINGS} -fno-exceptions)
target_link_libraries(phago PUBLIC liquidfun)

if(EMSCRIPTEN)
  set(PHAGO_EXPORTS "['_phago_api_version','_phago_world_create','_phago_world_destroy','_phago_world_set_input','_phago_world_step','_phago_world_set_quality','_phago_world_set_view','_phago_world_state','_phago_last_error','_malloc','_free']")
  # ABORTING_MALLOC: an allocation that cannot be served aborts the module (LiquidFun never checks
  # for NULL); the scene budget (src/budget.h) keeps every accepted world far from that point.
  # emmalloc and no RTTI (above): 4.4 kB gzip less than dlmalloc with RTTI, the same step time
  # in Node within its noise and the same state hashes (docs/performance.md, start-up and sizes).
  # The core's objects go straight into the module so the linker keeps every exported symbol.
  add_executable(phago_core $<TARGET_OBJECTS:phago>)
  target_link_libraries(phago_core PRIVATE liquidfun)
  set_target_properties(phago_core PROPERTIES SUFFIX ".js")
  target_link_options(phago_core PRIVATE
    ${PHAGO_WASM_OPT} -flto ${PHAGO_WASM_LINK_EXTRA}
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sENVIRONMENT=web -sEXPORT_NAME=createPhagoCore
    -sALLOW_MEMORY_GROWTH=1 -sMALLOC=emmalloc -sABORTING_MALLOC=1 -sINITIAL_MEMORY=33554432 -sFILESYSTEM=0 -sTOTAL_STACK=1048576
    "-sEXPORTED_FUNCTIONS=${PHAGO_EXPORTS}"
    "-sEXPORTED_RUNTIME_METHODS=['HEAPU8','HEAPU32','HEAPF32','UTF8ToString','stringToUTF8','lengthBytesUTF8']")
  target_compile_options(phago PRIVATE -flto)
  foreach(src IN LISTS PHAGO_WASM_SIZE_SOURCES)
    set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/src/${src}" PROPERTIES COMPILE_OPTIONS "-Oz")
  endforeach()
  target_compile_options(liquidfun PRIVATE -flto)
elseif(PHAGO_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
  add_executable(phago_tests ${TEST_SOURCES})
  target_include_directories(phago_tests PRIVATE src bench)
  target_include_directories(phago_tests SYSTEM PRIVATE "${NLOHMANN_JSON_INCLUDE}")
  target_compile_options(phago_tests PRIVATE ${PHAGO_WARNINGS})
  target_link_libraries(phago_tests PRIVATE phago GTest::gtest GTest::gtest_main)
  # The checkout's paths go to one file only, so the other test objects are cacheable across worktrees.
  set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/tests/test_paths.cpp" PROPERTIES COMPILE_DEFINITIONS
    "PHAGO_SCENES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../public/scenes\";PHAGO_TEST_SCENES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../tests/scenes\";PHAGO_GOLDEN_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../tests/golden\";PHAGO_QUALITY_FILE=\"${CMAKE_CURRENT_SOURCE_DIR}/../public/quality.json\"")
  add_executable(phago_bench bench/bench.cpp bench/bench_world.cpp bench/soak.cpp)
  target_include_directories(phago_bench PRIVATE src bench)
  target_include_directories(phago_bench SYSTEM PRIVATE "${NLOHMANN_JSON_INCLUDE}")
  target_compile_options(phago_bench PRIVATE ${PHAGO_WARNINGS})
  target_link_libraries(phago_bench PRIVATE phago)
  include(GoogleTest)
  gtest_discover_tests(phago_tests DISCOVERY_TIMEOUT 60)
endif()
