find_package(benchmark REQUIRED)
# Each tests/bench/*_bench.cpp becomes one Google Benchmark executable (not run by ctest).
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(b ${benches})
  get_filename_component(name ${b} NAME_WE)
  add_executable(${name} ${b} ${PROJECT_SOURCE_DIR}/tests/support/random_knots.cpp)
  target_link_libraries(${name} PRIVATE knot_app benchmark::benchmark knot_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()

# The long sweep of tying motions over random codes (docs/motions.md); a plain program.
add_executable(motion_sweep ${CMAKE_CURRENT_SOURCE_DIR}/motion_sweep.cpp ${PROJECT_SOURCE_DIR}/tests/support/random_knots.cpp)
target_link_libraries(motion_sweep PRIVATE knot_core knot_warnings)
target_include_directories(motion_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# process_bench starts the built knotbench itself (whole processes, as a user runs them).
if(TARGET process_bench)
  target_compile_definitions(process_bench PRIVATE KNOT_BINARY="$<TARGET_FILE:knotbench>")
  add_dependencies(process_bench knotbench)
endif()
