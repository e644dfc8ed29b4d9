# The NMPC solver library. So far: the Riccati recursion for the stage-wise QP.
add_library(climb_solver STATIC riccati.cpp)
target_include_directories(climb_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(climb_solver PUBLIC Eigen3::Eigen)
