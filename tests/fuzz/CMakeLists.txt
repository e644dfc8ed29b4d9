# libFuzzer targets of the readers of files from outside: wall, sweep and robot files,
# and results folders (what `climb report` and `climb compare` read). Built alone
# (-DCLIMB_FUZZ=ON with clang; the top-level CMakeLists.txt builds nothing else then),
# from only the sources each reader needs, so CI pays seconds for the build.
# scripts/fuzz.sh builds and runs them on the seed corpora in corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CLIMB_FUZZ needs clang (libFuzzer): -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(nlohmann_json REQUIRED)
find_path(CSV_INCLUDE_DIR csv.h REQUIRED)
find_library(CSV_LIBRARY csv REQUIRED)

set(climb_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
set(src ${PROJECT_SOURCE_DIR})

# Each reader source is compiled once (object libraries), with the fuzzer's coverage.
function(climb_fuzz_objects name)
  add_library(${name} OBJECT ${ARGN})
  target_include_directories(${name} PRIVATE ${src} ${src}/codegen/src ${CSV_INCLUDE_DIR})
  target_compile_options(${name} PRIVATE ${climb_fuzz_flags})
  target_link_libraries(${name} PRIVATE yaml-cpp)
endfunction()
climb_fuzz_objects(fuzz_yaml_objects ${src}/common/yaml_entry.cpp ${src}/common/yaml_load.cpp)
climb_fuzz_objects(fuzz_wall_objects ${src}/cli/wall_file.cpp)
target_link_libraries(fuzz_wall_objects PRIVATE PkgConfig::XXHASH)
climb_fuzz_objects(fuzz_results_objects ${src}/reports/results_folder.cpp ${src}/reports/statistics.cpp
                   ${src}/common/quantile.cpp ${src}/cli/csv.cpp)
target_link_libraries(fuzz_results_objects PRIVATE nlohmann_json::nlohmann_json)

function(climb_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${src} ${src}/codegen/src ${CSV_INCLUDE_DIR})
  target_compile_options(${name} PRIVATE ${climb_fuzz_flags})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE fuzz_yaml_objects yaml-cpp)
endfunction()

climb_fuzz_target(fuzz_wall fuzz_wall.cpp)
target_link_libraries(fuzz_wall PRIVATE fuzz_wall_objects PkgConfig::XXHASH)

climb_fuzz_target(fuzz_sweep fuzz_sweep.cpp ${src}/cli/sweep_file.cpp)

climb_fuzz_target(fuzz_robot fuzz_robot.cpp ${src}/codegen/src/robot_description.cpp)

climb_fuzz_target(fuzz_results fuzz_results.cpp)
target_link_libraries(fuzz_results PRIVATE fuzz_results_objects fuzz_wall_objects PkgConfig::XXHASH
                      nlohmann_json::nlohmann_json ${CSV_LIBRARY})
