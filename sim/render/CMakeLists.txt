# tmprl::render — off-screen pictures of worlds and recorded drives: OSMesa (Mesa's software
# GL), RGBA images and PNG files (libpng), text (FreeType) and meshes (assimp). It reads
# world specs, trajectories and scans; it needs neither the physics nor the planners.
add_library(tmprl_render
  src/image.cpp
  src/font.cpp
  src/mesh.cpp
  src/gl_draw.cpp
  src/renderer.cpp
  src/top_down.cpp
  src/perspective.cpp
)
add_library(tmprl::render ALIAS tmprl_render)
target_include_directories(tmprl_render
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tmprl_render PUBLIC tmprl::world PRIVATE tmprl_render_deps)
set_target_properties(tmprl_render PROPERTIES EXPORT_NAME render)
