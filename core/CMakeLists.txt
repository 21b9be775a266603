# knot_core: the mathematics. Eigen, CGAL and Boost only: no GL, no image files.
file(GLOB_RECURSE KNOT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The knot table (assets/knots/*.tsv, KnotInfo's data) is embedded at build time, as
# render/ embeds its shaders: knot::core::embeddedKnotData("knots_upto10.tsv").
file(GLOB KNOT_KNOT_DATA_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/knots/*.tsv)
set(KNOT_EMBEDDED_KNOT_DATA ${CMAKE_CURRENT_BINARY_DIR}/embedded_knot_data.cpp)
string(REPLACE ";" "|" KNOT_KNOT_DATA_LIST "${KNOT_KNOT_DATA_FILES}")
add_custom_command(
  OUTPUT ${KNOT_EMBEDDED_KNOT_DATA}
  COMMAND ${CMAKE_COMMAND} -DOUT=${KNOT_EMBEDDED_KNOT_DATA} "-DFILES=${KNOT_KNOT_DATA_LIST}" -DFUNC=embeddedKnotData
          -DNAMESPACE=knot::core -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${KNOT_KNOT_DATA_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the knot table" VERBATIM)

add_library(knot_core STATIC ${KNOT_CORE_SOURCES} ${KNOT_EMBEDDED_KNOT_DATA})
target_include_directories(knot_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_core PUBLIC Eigen3::Eigen CGAL::CGAL Boost::boost PRIVATE knot_warnings)
target_compile_definitions(knot_core PUBLIC KNOTBENCH_VERSION="${PROJECT_VERSION}")
