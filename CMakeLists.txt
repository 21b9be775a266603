cmake_minimum_required(VERSION 3.16)
project(knotbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KNOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KNOT_BUILD_TESTS "Build the test suite" ON)
option(KNOT_BUILD_BENCH "Build the benchmarks under tests/bench" ON)
option(KNOT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; make fuzz)" OFF)

# Warnings for every target of ours.
add_library(knot_warnings INTERFACE)
target_compile_options(knot_warnings INTERFACE -Wall -Wextra)

if(KNOT_FUZZ)
  # Coverage for libFuzzer in every library, with ASan and UBSan (float-cast-overflow
  # included, which GCC's UBSan lacks).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

if(KNOT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# CGAL 5 is header-only; it must not override our build type.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Boost 1.74 REQUIRED)

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(app)

if(KNOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(KNOT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
