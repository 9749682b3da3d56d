cmake_minimum_required(VERSION 3.25)
project(staralgo VERSION 0.1.0 LANGUAGES CXX)

# ---- options ---------------------------------------------------------------------------------
option(STARALGO_WITH_TBB "Use oneTBB for the parallel search backend" ON)
option(STARALGO_WITH_MIMALLOC "Take arena blocks from mimalloc heaps" ON)
# Tests, benches and the CLI are for staralgo's own development: on by default only when staralgo
# is the top-level project, so a bot that adds it with add_subdirectory() gets the libraries and
# needs neither GoogleTest, Google Benchmark nor CLI11 (and our tests stay out of its ctest).
option(STARALGO_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(STARALGO_BUILD_BENCH "Build the Google Benchmark suite" ${PROJECT_IS_TOP_LEVEL})
option(STARALGO_BUILD_CLI "Build the staralgo command-line tool" ${PROJECT_IS_TOP_LEVEL})
# libFuzzer targets of the loaders (clang; the `fuzz` preset turns it on with the sanitizers).
option(STARALGO_BUILD_FUZZ "Build the libFuzzer targets (tests/fuzz) instead of their replay tests" OFF)
# Position-independent code, so the static libraries can go into a shared object (an OpenBW bot,
# a Python module, a JNA library).
option(STARALGO_PIC "Build position-independent code" ON)
# fmt as a header-only library: no libfmt.so to ship beside a bot (a Windows DLL, a JNA library).
option(STARALGO_FMT_HEADER_ONLY "Use fmt header-only (fmt::fmt-header-only) instead of the shared libfmt" OFF)
option(STARALGO_INSTALL "Generate install rules (headers, libraries, CMake package, pkg-config, data)" ${PROJECT_IS_TOP_LEVEL})
# The Python module (pybind11, Debian's pybind11-dev and python3-dev): on when both are found.
option(STARALGO_BUILD_PYTHON "Build the Python module 'staralgo' when pybind11 and Python 3 are found" ${PROJECT_IS_TOP_LEVEL})
set(STARALGO_PGO "" CACHE STRING "PGO mode: '' (off), 'generate' or 'use'")
set(STARALGO_PGO_DIR "${CMAKE_BINARY_DIR}/pgo-data" CACHE PATH "Where PGO profiles are written/read")

# C++20 is also declared on every target (target_compile_features), so a parent project built as
# C++17 still compiles staralgo — and its own code that includes our headers — as C++20.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ${STARALGO_PIC})
# Position-independent code without semantic interposition: by default GCC must assume any
# global function of a -fPIC object may be replaced at load time, so it neither inlines one
# into its callers in the same file nor calls it directly. Nothing interposes into staralgo (the
# CLI, the Python module, a bot's DLL), and the search's hot functions call each other across
# that boundary (docs/benchmarks.md, "Position-independent code").
if(STARALGO_PIC AND NOT WIN32 AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-fno-semantic-interposition)
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(StaralgoWarnings)
include(StaralgoPgo)

# ---- third-party (Debian packages) -----------------------------------------------------------
find_package(Threads REQUIRED)
# nlohmann-json is header-only: its CMake package, or its headers from a folder the user gives
# (STARALGO_JSON_INCLUDE_DIR, e.g. a source tree's include/), so a bot needs no system package.
find_package(nlohmann_json 3.10 QUIET)
if(NOT TARGET nlohmann_json::nlohmann_json)
  if(STARALGO_INSTALL)
    message(FATAL_ERROR "nlohmann-json's CMake package was not found; with STARALGO_INSTALL=ON it is required")
  endif()
  find_path(STARALGO_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)
  add_library(staralgo_nlohmann_json INTERFACE)
  target_include_directories(staralgo_nlohmann_json SYSTEM INTERFACE ${STARALGO_JSON_INCLUDE_DIR})
  add_library(nlohmann_json::nlohmann_json ALIAS staralgo_nlohmann_json)
  message(STATUS "staralgo: nlohmann-json from ${STARALGO_JSON_INCLUDE_DIR}")
endif()
if(STARALGO_FMT_HEADER_ONLY)
  # Header-only fmt needs no library of the target's architecture: when fmt's CMake package
  # does not fit (Debian's is 64-bit; a -m32 build refuses it) or is not there, its headers
  # alone serve, from STARALGO_FMT_INCLUDE_DIR when given (e.g. a source tree's include/).
  find_package(fmt QUIET)
  if(TARGET fmt::fmt-header-only)
    set(STARALGO_FMT fmt::fmt-header-only)
  else()
    if(STARALGO_INSTALL)
      message(FATAL_ERROR "fmt's CMake package was not found for this architecture; with STARALGO_INSTALL=ON it is required")
    endif()
    find_path(STARALGO_FMT_INCLUDE_DIR fmt/format-inl.h REQUIRED)
    add_library(staralgo_fmt_header_only INTERFACE)
    target_include_directories(staralgo_fmt_header_only SYSTEM INTERFACE ${STARALGO_FMT_INCLUDE_DIR})
    target_compile_definitions(staralgo_fmt_header_only INTERFACE FMT_HEADER_ONLY=1)
    set(STARALGO_FMT staralgo_fmt_header_only)
    message(STATUS "staralgo: fmt header-only from ${STARALGO_FMT_INCLUDE_DIR}")
  endif()
else()
  find_package(fmt REQUIRED)
  set(STARALGO_FMT fmt::fmt)
endif()
if(STARALGO_WITH_TBB)
  find_package(TBB REQUIRED)
endif()
if(STARALGO_WITH_MIMALLOC)
  find_package(mimalloc REQUIRED)
endif()

# ---- layering check: a lower layer never includes a higher one --------------------------------
# Runs on every build, before any library compiles: an upward include fails the build.
add_custom_target(staralgo_check_layers ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/CheckLayers.cmake
  COMMENT "Checking that no layer includes a higher layer"
  VERBATIM)

add_subdirectory(src)

if(STARALGO_BUILD_PYTHON)
  if(NOT STARALGO_PIC)
    message(STATUS "staralgo: Python module off (it needs STARALGO_PIC=ON)")
  else()
    # Debian's python3 (the one python3-pytest and the README's commands use), not whichever
    # python3 comes first on PATH; -DPython_EXECUTABLE=... picks another.
    if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
      set(Python_EXECUTABLE /usr/bin/python3)
    endif()
    find_package(Python COMPONENTS Interpreter Development.Module)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG QUIET)
    if(Python_FOUND AND pybind11_FOUND)
      set(STARALGO_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
      add_subdirectory(src/python)
    else()
      message(STATUS "staralgo: Python module off (needs pybind11-dev and python3-dev: scripts/setup.sh installs them)")
    endif()
  endif()
endif()

if(STARALGO_INSTALL)
  include(StaralgoInstall)
endif()

if(STARALGO_BUILD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(STARALGO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STARALGO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
