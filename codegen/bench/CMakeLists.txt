find_package(benchmark REQUIRED)
add_executable(climb-bench-codegen bench_generated.cpp)
target_link_libraries(climb-bench-codegen PRIVATE climb_models climb_reference benchmark::benchmark)
