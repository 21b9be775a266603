find_package(benchmark REQUIRED)
# Each tests/bench/*_bench.cpp becomes one Google Benchmark executable (not run by ctest).
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(b ${benches})
  get_filename_component(name ${b} NAME_WE)
  add_executable(${name} ${b} ${PROJECT_SOURCE_DIR}/tests/support/random_knots.cpp)
  target_link_libraries(${name} PRIVATE knot_app benchmark::benchmark knot_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
