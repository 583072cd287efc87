# cullbench — a research testbed for ray-tracing acceleration structures.
cmake_minimum_required(VERSION 3.25)
project(cullbench VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Target ISA. "native" by default: the machine that runs the benchmarks is the machine that
# built them. Counted decisions never depend on it because floating-point contraction is off
# (DESIGN.md rule 2): -march only changes speed, never a golden count.
set(CB_MARCH "native" CACHE STRING "value for -march (e.g. native, x86-64-v3, x86-64-v2)")
option(CB_BUILD_TESTS "build the GoogleTest suite" ON)
option(CB_BUILD_BENCHMARKS "build the Google Benchmark micro-benchmarks" ON)
# libFuzzer targets (clang only; the `fuzz` preset turns this on with the right flags).
option(CB_BUILD_FUZZERS "build the libFuzzer targets in fuzz/" OFF)

add_compile_options(-Wall -Wextra -ffp-contract=off)
if(CB_MARCH)
  add_compile_options(-march=${CB_MARCH})
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Debian's OpenImageIO CMake config names /usr/include/opencv4 even without OpenCV installed;
# its pkg-config file is clean, so use that.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(src)
add_subdirectory(accel)

if(CB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(experiments)
endif()

if(CB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CB_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
