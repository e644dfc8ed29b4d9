# Reports and regression comparison (README "Reports and compare"): they read only a
# results folder — CSV (libcsv), JSON (nlohmann-json), walls (climb_walls) — never
# the solver, so `climb compare` can judge folders an older version wrote.
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
# PLplot's C++ binding (Debian libplplot-dev): the plots, through its built-in svg device.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)

add_library(climb_reports STATIC
  statistics.cpp
  results_folder.cpp
  document.cpp
  html_writer.cpp
  markdown_writer.cpp
  plots.cpp
  grades.cpp
  robustness.cpp
  report.cpp
  compare.cpp
  report_command.cpp)
target_include_directories(climb_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(climb_reports PUBLIC climb_walls nlohmann_json::nlohmann_json CLI11::CLI11
                      PRIVATE climb_common climb_csv fmt::fmt PkgConfig::PLPLOT)
# `climb report` and `climb compare` are subcommands of the `climb` program (cli/main.cpp
# calls add_report_commands).
target_link_libraries(climb PRIVATE climb_reports)
