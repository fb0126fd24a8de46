cmake_minimum_required(VERSION 3.25)
project(icub_twin VERSION 0.1.0 DESCRIPTION "Digital twin and test harness for iCub visual recognition"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ICUB_TWIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ICUB_TWIN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ICUB_TWIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ICUB_TWIN_FUZZ "Build the libraries and the libFuzzer targets of tests/fuzz only (clang)" OFF)
set(ICUB_TWIN_GL_BACKEND "OSMESA" CACHE STRING "Off-screen GL backend, one per binary: OSMESA or EGL")
set_property(CACHE ICUB_TWIN_GL_BACKEND PROPERTY STRINGS OSMESA EGL)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ProjectOptions)
include(Dependencies)

add_subdirectory(common)
add_subdirectory(perception)
add_subdirectory(recognition)
add_subdirectory(sim)
add_subdirectory(datasets)
add_subdirectory(scenarios)

if(ICUB_TWIN_FUZZ)
  # The fuzz build is the instrumented libraries and the targets only: no CLI, suites or benchmarks.
  enable_testing()
  add_subdirectory(tests/fuzz)
else()
  add_subdirectory(tools)
  if(ICUB_TWIN_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()

include(Packaging)
