# The NMPC solver library: OCP, optimisers, prediction integrators, closed loop, metrics.
add_library(climb_solver STATIC
  ocp.cpp
  riccati.cpp
  integrator_discrete.cpp
  integrator_cvodes.cpp
  cvodes_flow.cpp
  cvodes_dynamics.cpp
  plant.cpp
  registry.cpp
  fault_optimizer.cpp
  cgmres_optimizer.cpp
  ipopt_optimizer.cpp
  boundary.cpp
  closed_loop.cpp
  disturbance.cpp
  wall_holds.cpp
  climb_options.cpp
  start_pose.cpp
  release/registry.cpp
  release/arbitrated.cpp
  planner/stance_ik.cpp
  planner/reachability.cpp
  metrics.cpp
  nlopt_optimizer.cpp)
target_include_directories(climb_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(climb_solver PUBLIC Eigen3::Eigen PRIVATE climb_common)

# SUNDIALS (Debian's libsundials-dev ships SUNDIALSConfig.cmake) for the `cvodes` integrator.
# The shared cvodes target does not carry its dependencies: name them all.
find_package(SUNDIALS REQUIRED COMPONENTS cvodes nvecserial sunmatrixdense sunlinsoldense)
target_link_libraries(climb_solver PUBLIC climb_models
                      PRIVATE SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)

# Ipopt (Debian's coinor-libipopt-dev, with MUMPS) for the `ipopt` optimiser.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
target_link_libraries(climb_solver PRIVATE PkgConfig::IPOPT)

# climb_model_sizes.h is written by the generator: build it first.
add_dependencies(climb_solver climb_models)

# NLopt (Debian's libnlopt-cxx-dev ships NLoptConfig.cmake; nlopt.hpp is header-only over
# the C library) for the `nlopt` optimiser.
find_package(NLopt CONFIG REQUIRED)
if(TARGET NLopt::nlopt)
  target_link_libraries(climb_solver PRIVATE NLopt::nlopt)
else()
  target_link_libraries(climb_solver PRIVATE NLopt::nlopt_cxx)
endif()
