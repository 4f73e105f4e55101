# tmprl::render — off-screen pictures of worlds and recorded drives: maps drawn with Cairo, RGBA
# images and PNG files (libpng), text (FreeType) and meshes (assimp). It reads world specs,
# trajectories and scans; it needs neither the physics nor the planners.
add_library(tmprl_render
  src/image.cpp
  src/font.cpp
  src/mesh.cpp
  src/shapes.cpp
  src/map_painter.cpp
  src/renderer.cpp
  src/top_down.cpp
)
add_library(tmprl::render ALIAS tmprl_render)
target_include_directories(tmprl_render
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(tmprl_render PUBLIC tmprl::world PRIVATE tmprl_render_deps)
set_target_properties(tmprl_render PROPERTIES EXPORT_NAME render)

# The perspective view, drawn with OSMesa (Mesa's software GL, llvmpipe): a module that the
# renderer loads on its first perspective picture, so that LLVM, which OSMesa brings along, is
# in no other process (src/renderer_impl.hpp). It is built beside libtmprl_render and
# installed beside it.
add_library(tmprl_render_gl MODULE src/perspective.cpp src/gl_draw.cpp)
target_include_directories(tmprl_render_gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(tmprl_render_gl SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(tmprl_render_gl PRIVATE tmprl_render ${OSMESA_LINK_LIBRARIES})
set_target_properties(tmprl_render_gl PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:tmprl_render>
  INSTALL_RPATH "$ORIGIN")
target_compile_definitions(tmprl_render PRIVATE TMPRL_RENDER_GL_BUILT="$<TARGET_FILE:tmprl_render_gl>")
install(TARGETS tmprl_render_gl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
