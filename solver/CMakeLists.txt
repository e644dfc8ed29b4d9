# The NMPC solver library: OCP, optimisers, prediction integrators, closed loop, metrics.
add_library(climb_solver STATIC
  ocp.cpp
  riccati.cpp
  integrator_discrete.cpp
  integrator_cvodes.cpp
  plant.cpp
  registry.cpp
  closed_loop.cpp
  metrics.cpp)
target_include_directories(climb_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(climb_solver PUBLIC Eigen3::Eigen)

# SUNDIALS (Debian's libsundials-dev ships SUNDIALSConfig.cmake) for the `cvodes` integrator.
# The shared cvodes target does not carry its dependencies: name them all.
find_package(SUNDIALS REQUIRED COMPONENTS cvodes nvecserial sunmatrixdense sunlinsoldense)
target_link_libraries(climb_solver PUBLIC climb_models
                      PRIVATE SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)

# climb_model_sizes.h is written by the generator: build it first.
add_dependencies(climb_solver climb_models)
