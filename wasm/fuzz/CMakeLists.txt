# Fuzz targets (libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer) built with clang:
# scripts/fuzz.sh configures this directory on its own, separate from the native and wasm builds.
cmake_minimum_required(VERSION 3.20)
project(phago_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(SANITIZE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g)
set(PHAGO_TESTS OFF CACHE BOOL "" FORCE)
add_subdirectory(.. core)
# LiquidFun shifts negative tags on purpose (well defined since C++20, and by every compiler);
# that one check is off for it, every other check stays on.
target_compile_options(liquidfun PRIVATE ${SANITIZE} -fno-sanitize=shift-base)
target_compile_options(phago PRIVATE ${SANITIZE})
foreach(target fuzz_scene fuzz_api)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${SANITIZE})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(${target} PRIVATE ../src)
  target_link_libraries(${target} PRIVATE phago)
endforeach()
