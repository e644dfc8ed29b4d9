cmake_minimum_required(VERSION 3.22)
project(climbmpc VERSION 0.1.0 DESCRIPTION "NMPC for multi-limbed wall-climbing robots" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CLIMB_NATIVE "Optimise for this CPU (-O3 -march=native)" OFF)
option(CLIMB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CLIMB_FUZZ "Build only the libFuzzer targets of the file readers (clang; tests/fuzz, scripts/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra)
if(CLIMB_NATIVE)
  add_compile_options(-O3 -march=native)
  # Without AVX-512: built with it (GCC 12, Eigen 3.4, on this project's 2-core
  # machine) rti fails its line search at most updates of the grid climb and 33 of
  # climb_tests fail; with it off they pass and the grid is climbed. Not understood
  # yet (README "Solver benchmark"); AVX2 and FMA stay on.
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mno-avx512f CLIMB_HAS_MNO_AVX512F)
  if(CLIMB_HAS_MNO_AVX512F)
    add_compile_options(-mno-avx512f)
  endif()
  # GCC 12's AVX-512 intrinsics self-initialise a variable (__Y = __Y, GCC PR 105593):
  # hundreds of false -Wmaybe-uninitialized from inside Eigen's kernels.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
  endif()
endif()
if(CLIMB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

# The fuzz targets alone: a few reader sources each, nothing else of the project.
if(CLIMB_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

# Generated code lives here, in the build tree only.
set(CLIMB_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)

# Small pieces shared by libraries that do not otherwise know each other (common/):
# below everything else.
add_subdirectory(common)
add_subdirectory(codegen)
add_subdirectory(solver)
# Wall files and the `climb` command's pieces.
add_subdirectory(cli)
# report.html and `climb compare`: read only results folders.
add_subdirectory(reports)
# The hand-written Eigen model: ground truth for the tests, the competitor in benchmarks.
add_subdirectory(tests/reference)
# The benchmark programs (scripts/run.sh runs them; no test does): the sanitizer
# build of the test command leaves them out (CI time).
option(CLIMB_BENCHMARKS "Build the benchmark programs" ON)
if(CLIMB_BENCHMARKS)
  add_subdirectory(codegen/bench)
  add_subdirectory(solver/bench)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
