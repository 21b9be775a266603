# knot_render: scene graph, off-screen GL, image/mesh/video output. Depends on knot_core.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
# In-process video encoding (render/video_writer.cpp).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_package(PNG REQUIRED)
find_package(assimp REQUIRED)

# GLSL files in shaders/ are embedded into the binary at build time.
file(GLOB KNOT_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.geom ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(KNOT_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
# File lists travel to the script joined by "|" (a ";" would split the command line).
string(REPLACE ";" "|" KNOT_SHADER_LIST "${KNOT_SHADER_FILES}")
add_custom_command(
  OUTPUT ${KNOT_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${KNOT_EMBEDDED_SHADERS} "-DFILES=${KNOT_SHADER_LIST}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${KNOT_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding GLSL shaders" VERBATIM)

# Meshes in assets/ (the fingertip) are embedded the same way.
file(GLOB KNOT_ASSET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/*.ply)
set(KNOT_EMBEDDED_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp)
string(REPLACE ";" "|" KNOT_ASSET_LIST "${KNOT_ASSET_FILES}")
add_custom_command(
  OUTPUT ${KNOT_EMBEDDED_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${KNOT_EMBEDDED_ASSETS} "-DFILES=${KNOT_ASSET_LIST}" -DFUNC=embeddedAsset
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${KNOT_ASSET_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding mesh assets" VERBATIM)

file(GLOB KNOT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(knot_render STATIC ${KNOT_RENDER_SOURCES} ${KNOT_EMBEDDED_SHADERS} ${KNOT_EMBEDDED_ASSETS})
target_include_directories(knot_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_render
  PUBLIC knot_core
  PRIVATE knot_warnings PkgConfig::OSMESA PkgConfig::EGL PkgConfig::FREETYPE PNG::PNG assimp::assimp
          PkgConfig::FFMPEG)
target_compile_definitions(knot_render PRIVATE
  KNOT_FONT_PATH="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
