add_library(climb_reference STATIC reference_model.cpp)
target_include_directories(climb_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(climb_reference PUBLIC Eigen3::Eigen)
