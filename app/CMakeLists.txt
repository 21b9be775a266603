# The command language, CLI and REPL. main.cpp stays thin.
file(GLOB KNOT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM KNOT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(knot_app STATIC ${KNOT_APP_SOURCES})
target_include_directories(knot_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_app PUBLIC knot_render knot_core PRIVATE knot_warnings)

add_executable(knotbench main.cpp)
target_link_libraries(knotbench PRIVATE knot_app knot_warnings)
set_target_properties(knotbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
