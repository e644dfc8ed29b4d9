add_executable(climb-bench-solvers bench_solvers.cpp)
target_link_libraries(climb-bench-solvers PRIVATE climb_solver CLI11::CLI11)
