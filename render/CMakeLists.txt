# knot_render: scene graph, off-screen GL, image/mesh/video output. Depends on knot_core.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
# In-process video encoding (render/video_writer.cpp).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_package(PNG REQUIRED)
find_package(assimp REQUIRED)

# GLSL files in shaders/ are embedded into the binary at build time.
file(GLOB KNOT_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.geom)
set(KNOT_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${KNOT_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${KNOT_EMBEDDED_SHADERS} "-DFILES=${KNOT_SHADER_FILES}"
          -P ${PROJECT_SOURCE_DIR}/render/embed_files.cmake
  DEPENDS ${KNOT_SHADER_FILES} ${PROJECT_SOURCE_DIR}/render/embed_files.cmake
  COMMENT "Embedding GLSL shaders")

file(GLOB KNOT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(knot_render STATIC ${KNOT_RENDER_SOURCES} ${KNOT_EMBEDDED_SHADERS})
target_include_directories(knot_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_render
  PUBLIC knot_core
  PRIVATE knot_warnings PkgConfig::OSMESA PkgConfig::FREETYPE PNG::PNG assimp::assimp
          PkgConfig::FFMPEG)
target_compile_definitions(knot_render PRIVATE
  KNOT_FONT_PATH="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
