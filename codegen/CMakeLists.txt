# The code generator: a host program built first, then run by the build on every
# robot file to produce the climb_models library.

add_library(climb_codegen_core STATIC
  src/expr.cpp
  src/diff.cpp
  src/emit_c.cpp
  src/robot_description.cpp
  src/climbing_model.cpp)
target_include_directories(climb_codegen_core PUBLIC src PRIVATE include)
target_link_libraries(climb_codegen_core PUBLIC yaml-cpp PRIVATE climb_yaml_entry)

add_executable(climb-codegen src/main.cpp)
target_link_libraries(climb-codegen PRIVATE climb_codegen_core CLI11::CLI11)

# One generated .c/.h pair per robot file; adding a file to robots/ adds a robot.
file(GLOB CLIMB_ROBOT_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robots/*.yaml)
list(SORT CLIMB_ROBOT_FILES)
set(CLIMB_ROBOT_FILES ${CLIMB_ROBOT_FILES} CACHE INTERNAL "robot description files")
file(MAKE_DIRECTORY ${CLIMB_GENERATED_DIR})
set(generated_sources)
foreach(robot_file IN LISTS CLIMB_ROBOT_FILES)
  get_filename_component(stem ${robot_file} NAME_WE)
  set(c_file ${CLIMB_GENERATED_DIR}/${stem}.c)
  set(h_file ${CLIMB_GENERATED_DIR}/${stem}.h)
  add_custom_command(
    OUTPUT ${c_file} ${h_file}
    COMMAND climb-codegen robot ${robot_file} --c ${c_file} --h ${h_file}
    DEPENDS climb-codegen ${robot_file}
    COMMENT "Generating model code for robot ${stem}"
    VERBATIM)
  list(APPEND generated_sources ${c_file})
endforeach()
set(registry_file ${CLIMB_GENERATED_DIR}/climb_models.c)
set(sizes_file ${CLIMB_GENERATED_DIR}/climb_model_sizes.h)
add_custom_command(
  OUTPUT ${registry_file} ${sizes_file}
  COMMAND climb-codegen registry ${CLIMB_ROBOT_FILES} --out ${registry_file} --sizes ${sizes_file}
  DEPENDS climb-codegen ${CLIMB_ROBOT_FILES}
  COMMENT "Generating the robot registry"
  VERBATIM)
set(CLIMB_GENERATED_SOURCES ${generated_sources} ${registry_file} CACHE INTERNAL "generated C sources")

# Generated C is strict C99 and must compile without a single warning.
add_library(climb_models STATIC ${generated_sources} ${registry_file} ${sizes_file})
set_target_properties(climb_models PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                              POSITION_INDEPENDENT_CODE ON)
target_compile_options(climb_models PRIVATE -Wall -Wextra -Werror)
target_include_directories(climb_models PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CLIMB_GENERATED_DIR})
target_link_libraries(climb_models PUBLIC m)
