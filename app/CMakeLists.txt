# The command language, CLI and REPL. main.cpp stays thin.
file(GLOB_RECURSE KNOT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM KNOT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/docgen.cpp)
add_library(knot_app STATIC ${KNOT_APP_SOURCES})
target_include_directories(knot_app PUBLIC ${PROJECT_SOURCE_DIR})
# libxml2 reads JUnit reports back (knotbench test --merge-reports, app/testing/junit.cpp).
find_package(LibXml2 REQUIRED)
target_link_libraries(knot_app PUBLIC knot_render knot_core PRIVATE knot_warnings LibXml2::LibXml2)

# `knotbench --version` names the git commit of the build (cmake/build_info.cmake, run at
# every build; "unknown" outside a git checkout).
find_package(Git QUIET)
set(KNOT_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/knotbench_build_info.hpp)
add_custom_target(knot_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${KNOT_BUILD_INFO} "-DGIT=${GIT_EXECUTABLE}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${KNOT_BUILD_INFO}
  COMMENT "Recording the git commit" VERBATIM)
add_dependencies(knot_app knot_build_info)
target_include_directories(knot_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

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

# The man page and the shell completions, made from the subcommands' help by
# knotbench-docgen (app/cli/help_docs.cpp), so that they cannot drift from --help.
add_executable(knotbench-docgen docgen.cpp)
target_link_libraries(knotbench-docgen PRIVATE knot_app knot_warnings)
set_target_properties(knotbench-docgen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
set(KNOT_GENERATED_DOCS ${PROJECT_BINARY_DIR}/share)
set(KNOT_MAN_PAGE ${KNOT_GENERATED_DOCS}/man/knotbench.1)
set(KNOT_BASH_COMPLETION ${KNOT_GENERATED_DOCS}/bash-completion/knotbench)
set(KNOT_ZSH_COMPLETION ${KNOT_GENERATED_DOCS}/zsh/_knotbench)
add_custom_command(
  OUTPUT ${KNOT_MAN_PAGE} ${KNOT_BASH_COMPLETION} ${KNOT_ZSH_COMPLETION}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${KNOT_GENERATED_DOCS}/man ${KNOT_GENERATED_DOCS}/bash-completion
          ${KNOT_GENERATED_DOCS}/zsh
  COMMAND knotbench-docgen man ${KNOT_MAN_PAGE}
  COMMAND knotbench-docgen bash ${KNOT_BASH_COMPLETION}
  COMMAND knotbench-docgen zsh ${KNOT_ZSH_COMPLETION}
  DEPENDS knotbench-docgen
  COMMENT "Writing the man page and the shell completions" VERBATIM)
add_custom_target(knot_docs ALL DEPENDS ${KNOT_MAN_PAGE} ${KNOT_BASH_COMPLETION} ${KNOT_ZSH_COMPLETION})

# cmake --install BUILD [--prefix P] (make install PREFIX=P): the binary, the man page,
# the completions for bash and zsh, and the documentation.
include(GNUInstallDirs)
install(TARGETS knotbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${KNOT_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${KNOT_BASH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${KNOT_ZSH_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
