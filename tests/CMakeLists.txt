find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read shipped data from the project's own data/ folder, never ../shared.
function(staralgo_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main staralgo_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE STARALGO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  set(labels ${T_LABEL})
  if(NOT labels)
    set(labels unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}")
endfunction()

staralgo_test(core_tests SOURCES core/arena_test.cpp core/rng_test.cpp LIBS staralgo::core)
staralgo_test(model_tests
  SOURCES model/catalog_test.cpp model/damage_test.cpp model/combat_scenarios_test.cpp
          model/region_graph_test.cpp model/forward_model_test.cpp model/fidelity_test.cpp
          model/action_test.cpp
  LIBS staralgo::model)
staralgo_test(mapping_tests SOURCES mapping/map_analyzer_test.cpp LIBS staralgo::mapping)
staralgo_test(search_tests SOURCES search/mctscd_toy_test.cpp search/negamax_toy_test.cpp LIBS staralgo::sched LABEL "unit;parallel")
staralgo_test(planner_tests SOURCES planner/planner_test.cpp planner/scenario_test.cpp planner/arena_test.cpp search/rts_search_test.cpp
  LIBS staralgo::planner LABEL "unit;parallel")
