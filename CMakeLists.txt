cmake_minimum_required(VERSION 3.20)
project(propopt VERSION 0.1.0 LANGUAGES CXX)

# Composite propeller ply-angle optimization (Khan, Adams & Malik): a faithful C++ port of CONMIN,
# FSDT laminated plate finite elements, blade element propeller analysis and their coupling.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Rebuilds of several checkouts on a 2-core machine are dominated by compiling the same files again.
find_program(PROPOPT_CCACHE ccache)
if(PROPOPT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PROPOPT_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# gfortran, when installed, builds the legacy CALL CONMIN entry point (conmin/fortran) and the
# Fortran tests; without it everything else builds and those tests report themselves skipped.
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
endif()

# The test suites: CMake's standard BUILD_TESTING (what include(CTest) declares, without CTest's
# dashboard targets). The older PROPOPT_BUILD_TESTS is an alias: when given (-DPROPOPT_BUILD_TESTS=
# ON or OFF) it wins and sets BUILD_TESTING; when not given, BUILD_TESTING decides (default ON).
option(BUILD_TESTING "Build the test suites (GoogleTest, CTest)" ON)
if(DEFINED CACHE{PROPOPT_BUILD_TESTS})
  set(BUILD_TESTING ${PROPOPT_BUILD_TESTS} CACHE BOOL "Build the test suites (GoogleTest, CTest)" FORCE)
endif()
option(PROPOPT_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PROPOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PROPOPT_BUILD_PYTHON "Build the Python package propopt (pybind11; not under PROPOPT_SANITIZE)" ON)
# The clang tree of scripts/fuzz.sh: every library and the executable instrumented for libFuzzer
# (with PROPOPT_SANITIZE), plus the harnesses of tests/fuzz; tests, benchmarks and Python off.
option(PROPOPT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; see scripts/fuzz.sh)" OFF)
if(PROPOPT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PROPOPT_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  set(PROPOPT_SANITIZE ON)
  set(BUILD_TESTING OFF)
  set(PROPOPT_BUILD_BENCHMARKS OFF)
  set(PROPOPT_BUILD_PYTHON OFF)
endif()

# Results must not depend on whether the compiler fuses a*b+c into one FMA (the legacy CONMIN
# traces were made without contraction), so contraction is off everywhere.
add_compile_options(-ffp-contract=off)
set(PROPOPT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2
# (GCC bug 105329); the warning says nothing about our code, so it is off for GCC 12 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  list(APPEND PROPOPT_WARNINGS -Wno-restrict)
endif()

if(PROPOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # -O1 (ASan's recommended level) and line tables only (-g1: stack traces keep file:line) compile
  # faster than the build type's -O2 -g, which they follow on the command line and so override.
  add_compile_options(-O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PROPOPT_FUZZ)
  # Coverage for libFuzzer in every library, clang's check of float-to-integer conversions that
  # overflow (scripts/fuzz.sh adds PROPOPT_WERROR: the fuzz tree is also the proof that the project
  # builds with clang without a warning).
  add_compile_options(-fsanitize=fuzzer-no-link,float-cast-overflow -fno-sanitize-recover=float-cast-overflow)
  add_link_options(-fsanitize=fuzzer-no-link,float-cast-overflow)
endif()
# -DPROPOPT_WERROR=ON: the project's warnings are errors (.ci/run's Release and sanitizer builds,
# scripts/fuzz.sh's clang tree). Off by default: a newer compiler's new warning must not stop a
# user's build.
option(PROPOPT_WERROR "Treat the project's warnings (PROPOPT_WARNINGS) as errors" OFF)
if(PROPOPT_WERROR)
  list(APPEND PROPOPT_WARNINGS -Werror)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_path(MUPARSER_INCLUDE_DIR muParser.h PATH_SUFFIXES muParser REQUIRED)
find_library(MUPARSER_LIBRARY muparser REQUIRED)

# fem and bem install as CMake and pkg-config packages like conmin (cmake/install_library.cmake).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/install_library.cmake)
include(cmake/propopt_library.cmake)

add_subdirectory(common)
add_subdirectory(conmin)
add_subdirectory(fem)
add_subdirectory(bem)
add_subdirectory(tools/conmin_diff)
add_subdirectory(app)
add_subdirectory(tools/conmin_lab)

if(PROPOPT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# python/ reads the old name: it follows BUILD_TESTING.
set(PROPOPT_BUILD_TESTS ${BUILD_TESTING})
if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# After the tests: python/ registers its pytest suites with CTest.
if(PROPOPT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(PROPOPT_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()
