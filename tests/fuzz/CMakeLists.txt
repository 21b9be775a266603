# Fuzz targets (docs/reliability.md). Each tests/fuzz/fuzz_NAME.cpp defines
# LLVMFuzzerTestOneInput and has a seed corpus in tests/fuzz/corpus/NAME/.
# - Always: fuzz_corpus_NAME runs the target once over its corpus (a ctest test), built
#   with the project's compiler.
# - With KNOT_FUZZ (clang, `make fuzz`): fuzz_NAME links libFuzzer for real fuzzing.
file(GLOB KNOT_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${KNOT_FUZZ_TARGETS})
  get_filename_component(target ${src} NAME_WE)
  string(REPLACE "fuzz_" "" name ${target})
  if(KNOT_FUZZ)
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE knot_app knot_warnings)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_corpus_${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/corpus_main.cpp)
    target_link_libraries(fuzz_corpus_${name} PRIVATE knot_app knot_warnings)
    add_test(NAME fuzz_corpus_${name} COMMAND fuzz_corpus_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endforeach()
