find_package(GTest REQUIRED)
include(GoogleTest)

# Reference data beside the checkout; tests skip with a message when absent.
get_filename_component(KNOT_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)

# One test executable per source folder; tests/<dir>/*_test.cpp mirror <dir>/*.cpp.
# Files named *_gltest.cpp need a GL context and get the ctest label "gl".
function(knot_add_test_dir dir libs)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  file(GLOB_RECURSE glsrcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_gltest.cpp)
  foreach(kind plain gl)
    if(kind STREQUAL "plain")
      set(files ${srcs})
      set(target knot_${dir}_tests)
    else()
      set(files ${glsrcs})
      set(target knot_${dir}_gltests)
    endif()
    if(files)
      add_executable(${target} ${files} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp)
      target_link_libraries(${target} PRIVATE ${libs} GTest::gtest GTest::gtest_main knot_warnings)
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_compile_definitions(${target} PRIVATE
        KNOT_SHARED_DATA="${KNOT_SHARED_DATA_DIR}"
        KNOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        KNOT_BINARY="$<TARGET_FILE:knotbench>")
      add_dependencies(${target} knotbench)
      set_property(GLOBAL APPEND PROPERTY KNOT_GTEST_TARGETS ${target})
      if(kind STREQUAL "gl")
        gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)
      else()
        gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
      endif()
    endif()
  endforeach()
endfunction()

knot_add_test_dir(core knot_core)
# The random knot generator is shared by the core tests and the benchmarks.
target_sources(knot_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/random_knots.cpp
                                       ${CMAKE_CURRENT_SOURCE_DIR}/support/random_moves.cpp)
# The render tests re-import exported meshes with assimp and parse SVG with libxml2.
find_package(assimp REQUIRED)
find_package(LibXml2 REQUIRED)
knot_add_test_dir(render "knot_render;assimp::assimp;LibXml2::LibXml2")
knot_add_test_dir(app "knot_app;LibXml2::LibXml2")
target_sources(knot_app_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/random_knots.cpp
                                      ${CMAKE_CURRENT_SOURCE_DIR}/support/random_moves.cpp)
# The rope measure (coverage and width from a frame's pixels) of the framing tests.
target_sources(knot_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/rope_measure.cpp
                                         ${CMAKE_CURRENT_SOURCE_DIR}/support/random_knots.cpp)
target_sources(knot_app_gltests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/rope_measure.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/support/random_knots.cpp)

# Every script in tests/scripts/ is checked, and the scripts run as one suite through
# `knotbench test` against the goldens in tests/golden/ (knotbench.conf at the root; docs/cli.md):
# a test case per check, in parallel, with a JUnit report (golden-junit.xml) and an HTML
# report (golden-report.html) here. Goldens are never updated here; failures leave actual,
# expected and diff images in golden-out/SCRIPT/.
file(GLOB KNOT_TEST_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.kb)
foreach(script ${KNOT_TEST_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME script_check_${name} COMMAND knotbench check ${script})
endforeach()
add_test(NAME golden_scripts
         COMMAND knotbench test --config ${PROJECT_SOURCE_DIR}/knotbench.conf -j 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/golden-out
                 --junit ${CMAKE_CURRENT_BINARY_DIR}/golden-junit.xml
                 --report ${CMAKE_CURRENT_BINARY_DIR}/golden-report.html
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(golden_scripts PROPERTIES LABELS gl PROCESSORS 2)

# app/ builds through the pipeline only: no layout, lift, certificate, ALIGN or motion
# planning of core called or included directly.
add_test(NAME app_pipeline_boundary
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/app -P ${CMAKE_CURRENT_SOURCE_DIR}/check_app_pipeline.cmake)

# docs/cli.md's table of every command and option is the generator's (the source of --help).
add_test(NAME cli_doc_table
         COMMAND ${CMAKE_COMMAND} -DDOCGEN=$<TARGET_FILE:knotbench-docgen> -DDOC=${PROJECT_SOURCE_DIR}/docs/cli.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_table.cmake)

# cmake --install into a temporary prefix, then the installed binary runs.
add_test(NAME install_prefix
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)

# core/ must know nothing of GL, assimp, render/ or app/.
add_test(NAME core_include_boundary
         COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/core -P ${CMAKE_CURRENT_SOURCE_DIR}/check_core_includes.cmake)

# Under KNOT_SANITIZE (make asan) every test runs with these options: ASan and UBSan stop
# at the first finding (UBSan also by -fno-sanitize-recover), and LSan skips only the leaks
# inside system libraries listed, each with its reason, in lsan_suppressions.txt.
if(KNOT_SANITIZE)
  set(KNOT_SANITIZER_ENV
      "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1"
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.txt:print_suppressions=0"
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  get_property(tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${tests} PROPERTIES ENVIRONMENT "${KNOT_SANITIZER_ENV}")
  # Discovered gtest cases exist only when ctest reads the files gtest_discover_tests wrote
  # (and gtest_discover_tests splits a list-valued property), so a file included after
  # theirs sets the environment on each of them.
  get_property(targets GLOBAL PROPERTY KNOT_GTEST_TARGETS)
  set(lists "")
  foreach(target ${targets})
    string(APPEND lists " ${target}_TESTS")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_env.cmake
       "foreach(t IN LISTS${lists})\n"
       "  set_tests_properties(\"\${t}\" PROPERTIES ENVIRONMENT [==[${KNOT_SANITIZER_ENV}]==])\n"
       "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_env.cmake)
endif()

# The fuzz targets, run once over their corpora (make fuzz runs them for real).
add_subdirectory(fuzz)

if(KNOT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
