# The command language, CLI and REPL. main.cpp stays thin.
file(GLOB_RECURSE KNOT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM KNOT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(knot_app STATIC ${KNOT_APP_SOURCES})
target_include_directories(knot_app PUBLIC ${PROJECT_SOURCE_DIR})
# libxml2 reads JUnit reports back (knotbench test --merge-reports, app/testing/junit.cpp).
find_package(LibXml2 REQUIRED)
target_link_libraries(knot_app PUBLIC knot_render knot_core PRIVATE knot_warnings LibXml2::LibXml2)

add_executable(knotbench main.cpp)
target_link_libraries(knotbench PRIVATE knot_app knot_warnings)
set_target_properties(knotbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Line editing and history for `knotbench repl` (libreadline-dev), when present.
find_path(READLINE_INCLUDE_DIR readline/readline.h)
find_library(READLINE_LIBRARY readline)
if(READLINE_INCLUDE_DIR AND READLINE_LIBRARY)
  target_include_directories(knot_app PRIVATE ${READLINE_INCLUDE_DIR})
  target_link_libraries(knot_app PRIVATE ${READLINE_LIBRARY})
  target_compile_definitions(knot_app PRIVATE KNOT_HAVE_READLINE=1)
else()
  message(STATUS "readline not found: knotbench repl reads plain lines")
endif()
