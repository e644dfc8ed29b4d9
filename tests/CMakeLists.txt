find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(climb_tests
  test_expr.cpp
  test_robot_file.cpp
  test_reference_selfcheck.cpp
  test_generated_derivatives.cpp
  test_generated_vs_reference.cpp
  test_metrics.cpp
  test_integrator_cvodes.cpp
  test_sqp.cpp
  test_cgmres.cpp
  test_ipopt.cpp
  test_closed_loop.cpp
  test_integrators_agree.cpp
  test_plant.cpp
  test_riccati.cpp
  test_qh_predicted.cpp
  test_nlopt.cpp
  test_floor.cpp test_release_rules.cpp
  test_disturbances.cpp)
target_include_directories(climb_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(climb_tests PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(climb_tests PRIVATE climb_codegen_core climb_models climb_reference climb_solver
                      Eigen3::Eigen GTest::gtest GTest::gtest_main)
gtest_discover_tests(climb_tests DISCOVERY_TIMEOUT 60)

# The generated C on its own: strict C99 with every warning an error, and not one
# call to an allocator in the object code.
string(JOIN "|" generated_sources ${CLIMB_GENERATED_SOURCES})
add_test(NAME generated_c_is_strict_c99_without_allocation
  COMMAND ${CMAKE_COMMAND}
    -DCOMPILER=${CMAKE_C_COMPILER}
    -DINCLUDE_DIRS=${PROJECT_SOURCE_DIR}/codegen/include|${CLIMB_GENERATED_DIR}
    -DSOURCES=${generated_sources}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/strict_c
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated_c.cmake)

# No allocation in the control loop: a separate executable, because it replaces the
# C allocator, which AddressSanitizer owns (so not in sanitizer builds).
if(NOT CLIMB_SANITIZE)
  add_executable(climb_alloc_tests test_no_allocation.cpp)
  target_link_libraries(climb_alloc_tests PRIVATE climb_models climb_solver GTest::gtest GTest::gtest_main)
  gtest_discover_tests(climb_alloc_tests DISCOVERY_TIMEOUT 60)
endif()

# Wall files, wall families and `climb walls` (the MoonBoard importer too: its real-data
# test reads the dataset from CLIMB_MOONBOARD_DATA and is skipped, saying so, without it).
set(CLIMB_MOONBOARD_DATA "${PROJECT_SOURCE_DIR}/walls/moonboard2016" CACHE PATH
    "Folder of holds_moonboard2016.csv and problems_moonboard2016.csv (the importer's real-data test)")
add_executable(climb_wall_tests test_wall_file.cpp test_wall_families.cpp test_moonboard_import.cpp)
target_compile_definitions(climb_wall_tests PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CLIMB_MOONBOARD_DATA="${CLIMB_MOONBOARD_DATA}")
target_link_libraries(climb_wall_tests PRIVATE climb_walls GTest::gtest GTest::gtest_main)
target_include_directories(climb_wall_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(climb_wall_tests DISCOVERY_TIMEOUT 60)

# The `climb` program end to end: the built binary run as a user runs it.
add_executable(climb_cli_tests test_climb_cli.cpp)
target_compile_definitions(climb_cli_tests PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CLIMB_BINARY="$<TARGET_FILE:climb>")
target_link_libraries(climb_cli_tests PRIVATE climb_cli GTest::gtest GTest::gtest_main)
add_dependencies(climb_cli_tests climb)
# `climb --images` renders through OSMesa, whose framebuffers are never freed (see
# lsan_osmesa.supp): the same suppressions for the binary these tests run.
# Every `climb` these tests run plans its wall (runs.csv's plannable): through one plan
# cache for the suite (cli/plan_cache.h), each wall is planned once per build.
set(CLIMB_TEST_PLAN_CACHE "CLIMB_PLAN_CACHE=set:${CMAKE_CURRENT_BINARY_DIR}/plan_cache")
gtest_discover_tests(climb_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp:print_suppressions=0"
  ENVIRONMENT_MODIFICATION "${CLIMB_TEST_PLAN_CACHE}")

# What `climb` says about itself (--version, run --help) and the progress bar's line.
add_executable(climb_cli_help_tests test_cli_help.cpp test_progress.cpp)
target_compile_definitions(climb_cli_help_tests PRIVATE CLIMB_BINARY="$<TARGET_FILE:climb>")
target_link_libraries(climb_cli_help_tests PRIVATE climb_cli GTest::gtest GTest::gtest_main)
add_dependencies(climb_cli_help_tests climb)
gtest_discover_tests(climb_cli_help_tests DISCOVERY_TIMEOUT 60)

# Climb images: rendered off-screen by OSMesa (no X server), checked pixel by pixel.
add_executable(climb_render_tests test_render.cpp)
target_compile_definitions(climb_render_tests PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(GIF REQUIRED)
target_link_libraries(climb_render_tests PRIVATE climb_render climb_walls GIF::GIF GTest::gtest GTest::gtest_main)
# OSMesa never frees its framebuffers (tests/lsan_osmesa.supp says why): suppressed for
# LeakSanitizer, which CI runs (ASAN_OPTIONS=detect_leaks=1).
gtest_discover_tests(climb_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp:print_suppressions=0")

# Reports and `climb compare`: the statistics, then both commands on results folders made
# by the built `climb` binary. libxml2's HTML parser checks the HTML they write.
find_package(LibXml2 REQUIRED)
add_executable(climb_reports_tests test_mann_whitney.cpp test_compare.cpp test_reports.cpp test_grades.cpp
  test_robustness_report.cpp)
target_compile_definitions(climb_reports_tests PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CLIMB_BINARY="$<TARGET_FILE:climb>")
target_link_libraries(climb_reports_tests PRIVATE climb_reports LibXml2::LibXml2 GTest::gtest GTest::gtest_main)
add_dependencies(climb_reports_tests climb)
gtest_discover_tests(climb_reports_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
  ENVIRONMENT_MODIFICATION "${CLIMB_TEST_PLAN_CACHE}")

# The reachability planner: hand-made walls with known answers, and bundled walls.
add_executable(climb_planner_tests test_planner.cpp)
target_compile_definitions(climb_planner_tests PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           CLIMB_MOONBOARD_DATA="${CLIMB_MOONBOARD_DATA}")
target_link_libraries(climb_planner_tests PRIVATE climb_cli GTest::gtest GTest::gtest_main Threads::Threads)
gtest_discover_tests(climb_planner_tests DISCOVERY_TIMEOUT 60)

# Hostile input (issue 14): what the readers of walls, sweeps, robot files and results
# folders refuse, and the run limits; a reader that hangs again fails by the timeout.
add_executable(climb_hostile_tests test_hostile_input.cpp)
target_compile_definitions(climb_hostile_tests PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(climb_hostile_tests PRIVATE climb_cli climb_reports climb_render climb_codegen_core
                      climb_yaml_entry GTest::gtest GTest::gtest_main)
gtest_discover_tests(climb_hostile_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_osmesa.supp:print_suppressions=0")
