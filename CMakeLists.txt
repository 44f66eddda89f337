# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.25)
project(clumpflow VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CLUMPFLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CLUMPFLOW_UNIT_TESTS_ONLY "Build only the libraries and unit tests (sanitizer build)" OFF)
# Instruction set for every target, e.g. x86-64-v3 (AVX2) or x86-64-v4 (AVX-512): wider SIMD in the DEM pair
# kernel (docs/benchmarks.md). Empty (the default) keeps the compiler's portable x86-64 baseline; a build with it
# set runs only on CPUs that have that level (check /proc/cpuinfo flags). No fused multiply-add contraction, so
# the wider build rounds as the portable one does (the DEM kernels give the same numbers lane by lane).
# Default: this machine's vector units (the DEM pair kernel and sphere rotations run 8 lanes wide with AVX-512,
# docs/benchmarks.md); -DCLUMPFLOW_ARCH= (empty) for a portable binary. -ffp-contract=off: no fused multiply-adds,
# so each SIMD lane rounds as the scalar code does.
set(CLUMPFLOW_ARCH "native" CACHE STRING "-march value for all targets (empty: portable x86-64)")
if(CLUMPFLOW_ARCH)
  add_compile_options(-march=${CLUMPFLOW_ARCH} -ffp-contract=off)
endif()

include(cmake/ClumpflowWarnings.cmake)
include(cmake/ClumpflowDependencies.cmake)

enable_testing()

add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(drag)
add_subdirectory(drag/report)
if(NOT CLUMPFLOW_UNIT_TESTS_ONLY)
  add_subdirectory(flow)
  add_subdirectory(ibm)
  add_subdirectory(unresolved)
  add_subdirectory(studies/drivers)
  add_subdirectory(app)
  add_subdirectory(bench)
endif()
add_subdirectory(tests)
