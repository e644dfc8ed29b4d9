# Wall files: reading, checking, writing, hashing, the wall families, and `climb walls`.
add_library(climb_walls STATIC
  wall_file.cpp
  wall_families.cpp
  walls_command.cpp)
target_include_directories(climb_walls PUBLIC ${PROJECT_SOURCE_DIR})
# `walls list` with no folder lists the source tree's walls/.
target_compile_definitions(climb_walls PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# xxHash (Debian libxxhash-dev) ships a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
target_link_libraries(climb_walls PUBLIC yaml-cpp CLI11::CLI11 PRIVATE PkgConfig::XXHASH)

