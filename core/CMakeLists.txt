# knot_core: the mathematics. Eigen, CGAL and Boost only: no GL, no image files.
file(GLOB_RECURSE KNOT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(knot_core STATIC ${KNOT_CORE_SOURCES})
target_include_directories(knot_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_core PUBLIC Eigen3::Eigen CGAL::CGAL Boost::boost PRIVATE knot_warnings)
target_compile_definitions(knot_core PUBLIC KNOTBENCH_VERSION="${PROJECT_VERSION}")
