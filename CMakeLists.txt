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

include(cmake/ClumpflowWarnings.cmake)
include(cmake/ClumpflowDependencies.cmake)

enable_testing()

add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(drag)
add_subdirectory(drag/report)
if(NOT CLUMPFLOW_UNIT_TESTS_ONLY)
  add_subdirectory(ibm)
  add_subdirectory(app)
  add_subdirectory(bench)
endif()
add_subdirectory(tests)
