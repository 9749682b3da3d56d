# Fuzz targets, one per loader and parser (README in this folder). Two builds of each:
#  * STARALGO_BUILD_FUZZ (the `fuzz` preset, clang): libFuzzer binaries fuzz_<target>, and a ctest
#    per target (label "fuzz") that fuzzes for STARALGO_FUZZ_SECONDS from the seed corpus;
#  * otherwise: replay_<target>, which runs the seed and regression corpus once, on every build
#    and under every sanitizer preset (ctest fuzz.replay_<target>, label "unit").
set(STARALGO_FUZZ_TARGETS region_graph scenario_plan map sidecars unit_csv spec fight)
set(STARALGO_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs in ctest (fuzz preset)")
foreach(t IN LISTS STARALGO_FUZZ_TARGETS)
  if(STARALGO_BUILD_FUZZ)
    set(exe fuzz_${t})
    add_executable(${exe} fuzz_${t}.cpp)
    target_compile_options(${exe} PRIVATE -fsanitize=fuzzer)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe replay_${t})
    add_executable(${exe} fuzz_${t}.cpp replay_main.cpp)
  endif()
  target_link_libraries(${exe} PRIVATE staralgo::staralgo)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${exe} PRIVATE STARALGO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(STARALGO_BUILD_FUZZ)
    # New inputs go to the build tree; the seeds and regressions in the source tree are read only.
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/found_${t})
    add_test(NAME fuzz.${t}
             COMMAND ${exe} -max_total_time=${STARALGO_FUZZ_SECONDS} -max_len=16384 -timeout=20 -rss_limit_mb=2048
                     -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/found_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    math(EXPR limit "${STARALGO_FUZZ_SECONDS} * 3 + 120")
    set_tests_properties(fuzz.${t} PROPERTIES LABELS "fuzz" TIMEOUT ${limit})
  else()
    add_test(NAME fuzz.replay_${t} COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz.replay_${t} PROPERTIES LABELS "unit" PASS_REGULAR_EXPRESSION "replayed [1-9][0-9]* inputs")
  endif()
endforeach()
