# Small pieces shared by libraries that do not otherwise know each other (README
# "Layout"). Nothing here knows robots, solvers, walls or the CLI.

# Quantiles (solver metrics, reports).
add_library(climb_common STATIC quantile.cpp)
target_include_directories(climb_common PUBLIC ${PROJECT_SOURCE_DIR})
