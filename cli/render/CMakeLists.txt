# Climb images (README "Climb images"): off-screen OpenGL (OSMesa), FreeType text, libpng
# and giflib files. Reads only the results folder; never the solver's headers.
find_package(PNG REQUIRED)        # libpng-dev
find_package(Freetype REQUIRED)   # libfreetype-dev
find_package(GIF REQUIRED)        # libgif-dev
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # libosmesa6-dev (Mesa, llvmpipe)

add_library(climb_render STATIC
  image.cpp
  scene.cpp
  field.cpp
  gl_canvas.cpp
  text.cpp
  png_io.cpp
  gif_writer.cpp
  picture.cpp
  render_run.cpp
  render_command.cpp)
target_include_directories(climb_render PUBLIC ${PROJECT_SOURCE_DIR})
# The robot files (link parents) are read from the source tree's codegen/robots.
target_compile_definitions(climb_render PRIVATE CLIMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(climb_render PUBLIC climb_walls
                      PRIVATE climb_csv PkgConfig::OSMESA PNG::PNG Freetype::Freetype GIF::GIF yaml-cpp
                              CLI11::CLI11 climb_common climb_yaml_entry)

