# Small pieces shared by libraries that do not otherwise know each other (README
# "Layout"). Nothing here knows robots, solvers, walls or the CLI.

find_package(Threads REQUIRED)

# Quantiles (solver metrics, reports), the edit distance (reports, wall files; a
# header), the thread pool (sweeps, renders).
add_library(climb_common STATIC quantile.cpp thread_pool.cpp)
target_include_directories(climb_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(climb_common PUBLIC Threads::Threads)

# YAML messages for the wall and robot file readers (codegen may use it: it is below codegen).
add_library(climb_yaml_entry STATIC yaml_entry.cpp yaml_load.cpp)
target_include_directories(climb_yaml_entry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(climb_yaml_entry PUBLIC yaml-cpp)
