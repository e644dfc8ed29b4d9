# Wall files: reading, checking, writing, hashing, the wall families, and `climb walls`.
add_library(climb_walls STATIC
  wall_file.cpp
  wall_families.cpp
  moonboard_import.cpp
  walls_command.cpp)
target_include_directories(climb_walls PUBLIC ${PROJECT_SOURCE_DIR})
# `walls list` with no folder lists the source tree's walls/.
target_compile_definitions(climb_walls PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# xxHash (Debian libxxhash-dev) ships a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# The MoonBoard importer reads the dataset's CSV (quoted names with commas) with climb_csv.
target_link_libraries(climb_walls PUBLIC yaml-cpp CLI11::CLI11 climb_csv PRIVATE climb_yaml_entry PkgConfig::XXHASH)


# The `climb` program: runs, sweeps and the results folder (README "The climb program").
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json REQUIRED)
# libcsv (Debian libcsv-dev): a plain C library with no CMake or pkg-config file.
find_path(CSV_INCLUDE_DIR csv.h REQUIRED)
find_library(CSV_LIBRARY csv REQUIRED)

# What built it (meta.json): configure-time facts, and the git revision at every build.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
get_directory_property(climb_compile_options COMPILE_OPTIONS)
string(JOIN " " CLIMB_CXX_FLAGS_ALL ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} ${climb_compile_options})
configure_file(build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.h @ONLY)
add_custom_target(climb_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/git_revision.h
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_revision.h
  COMMENT "git revision for meta.json")

# CSV alone (the renderer and the reports read results with it, without the solver).
add_library(climb_csv STATIC csv.cpp)
target_include_directories(climb_csv PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CSV_INCLUDE_DIR})
target_link_libraries(climb_csv PRIVATE ${CSV_LIBRARY})

add_library(climb_cli STATIC
  parameters.cpp
  run_spec.cpp
  run_climb.cpp
  plan_wall.cpp
  plan_command.cpp
  plan_cache.cpp
  start_check.cpp
  sweep_file.cpp
  sweep_expand.cpp
  results.cpp
  progress.cpp
  sweep_runner.cpp
  meta.cpp)
add_dependencies(climb_cli climb_git_revision)
target_include_directories(climb_cli PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(climb_cli PUBLIC climb_walls climb_solver climb_csv fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE climb_common climb_yaml_entry PkgConfig::XXHASH)

add_executable(climb main.cpp)
target_include_directories(climb PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
# Climb images (OSMesa): its own library, reading only results folders.
add_subdirectory(render)
target_link_libraries(climb PRIVATE climb_cli climb_render)
