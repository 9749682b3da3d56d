# GoogleTest from Debian's package, or built from a source tree (STARALGO_GTEST_SOURCE_DIR, e.g.
# /usr/src/googletest from libgtest-dev) for builds the packaged library cannot serve (-m32).
set(STARALGO_GTEST_SOURCE_DIR "" CACHE PATH "Build GoogleTest from this source folder instead of find_package(GTest)")
if(STARALGO_GTEST_SOURCE_DIR)
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(${STARALGO_GTEST_SOURCE_DIR} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
else()
  find_package(GTest REQUIRED)
endif()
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

staralgo_test(core_tests SOURCES core/arena_test.cpp core/rng_test.cpp core/check_test.cpp LIBS staralgo::core)
staralgo_test(model_tests
  SOURCES model/catalog_test.cpp model/damage_test.cpp model/combat_scenarios_test.cpp
          model/region_graph_test.cpp model/forward_model_test.cpp model/fidelity_test.cpp
          model/action_test.cpp model/squad_scripts_test.cpp model/fight_memo_test.cpp
          model/full_state_test.cpp
  LIBS staralgo::model)
staralgo_test(mapping_tests SOURCES mapping/map_analyzer_test.cpp LIBS staralgo::mapping)
staralgo_test(search_tests SOURCES search/mctscd_toy_test.cpp search/naive_mc_test.cpp search/negamax_toy_test.cpp search/search_steps_test.cpp LIBS staralgo::search staralgo::sched LABEL "unit;parallel")
# The BWEM/BWAPI adapter against stand-ins that declare only what it calls.
staralgo_test(bwapi_adapter_tests SOURCES bwapi/bwem_adapter_test.cpp LIBS staralgo::planner)
target_include_directories(bwapi_adapter_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/bwapi/standins)
staralgo_test(planner_tests SOURCES planner/planner_test.cpp planner/opponent_watch_test.cpp planner/scenario_test.cpp planner/match_test.cpp planner/match_stats_test.cpp planner/pictures_test.cpp planner/hostile_input_test.cpp search/rts_search_test.cpp
  LIBS staralgo::planner staralgo::mapping LABEL "unit;parallel")

# The fuzz targets' seed and regression corpora, replayed (tests/fuzz).
add_subdirectory(fuzz)

# The CLI end to end: the behaviour signature (see docs/benchmarks.md for when to update it),
# a JSON plan and arena on bundled data, and clean failures on bad input.
if(TARGET staralgo)
  set(SA $<TARGET_FILE:staralgo>)
  set(SC ${PROJECT_SOURCE_DIR}/data/scenarios)
  add_test(NAME cli.bench_signature COMMAND ${SA} bench --data ${PROJECT_SOURCE_DIR}/data --expect ${PROJECT_SOURCE_DIR}/data/bench_signature.json)
  # From another directory, without --data, bench finds the data itself.
  add_test(NAME cli.bench_from_elsewhere COMMAND ${SA} bench --expect ${PROJECT_SOURCE_DIR}/data/bench_signature.json WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_test(NAME cli.version COMMAND ${SA} --version)
  # Every JSON output against its schema (docs/schemas), with Debian's python3 and python3-jsonschema.
  find_program(STARALGO_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT STARALGO_SYSTEM_PYTHON)
    find_program(STARALGO_SYSTEM_PYTHON python3)
  endif()
  add_test(NAME cli.json_outputs_match_schemas
           COMMAND ${STARALGO_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schemas/validate_outputs.py ${SA} ${PROJECT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/docs/schemas)
  set_tests_properties(cli.json_outputs_match_schemas PROPERTIES LABELS "unit;cli" TIMEOUT 300)
  # The generalisation scenarios (scripts/make_variants.py, docs/results.md): deterministic
  # mirrors that load, plan and play.
  add_test(NAME cli.variant_mirrors_play
           COMMAND ${STARALGO_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/variants_play.py ${SA} ${PROJECT_SOURCE_DIR}/scripts ${PROJECT_SOURCE_DIR}/data/scenarios)
  set_tests_properties(cli.variant_mirrors_play PROPERTIES LABELS "unit;cli" TIMEOUT 600 PASS_REGULAR_EXPRESSION "variants: 0 failures")
  # The root-convergence tool (docs/results.md, "Strength with time") runs on a small case and
  # prints its table: caps 1 and 50 against a 300-iteration reference, two seeds.
  add_test(NAME cli.root_convergence_runs
           COMMAND ${STARALGO_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/root_convergence.py --staralgo ${SA} --iterations 1,50
                   --reference 300 --seeds 2 ${SC}/fightingspirit-mid.json ${SC}/python-mid.json)
  set_tests_properties(cli.root_convergence_runs PROPERTIES LABELS "unit;cli" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "2 scenarios, 2 seeds a cap.*\\| 1 \\| [01][.][0-9]+ \\([0-4] / 4\\) \\| [01][.][0-9]+ \\| [01][.][0-9]+ \\|.*\\| 50 \\|")
  # Every hostile input we know of is a named error or a correct run: no internal error, crash,
  # hang or raw binary on stderr (the reliability issue's list and the fuzz regressions).
  add_test(NAME cli.bad_inputs_give_named_errors
           COMMAND ${STARALGO_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_inputs.py ${SA} ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
  set_tests_properties(cli.bad_inputs_give_named_errors PROPERTIES LABELS "unit;cli" TIMEOUT 600 PASS_REGULAR_EXPRESSION " 0 crashes, hangs or internal errors")
  # Usage errors exit 2 like bad input (docs/formats.md, exit codes).
  foreach(case "frobnicate" "plan;--budget-ms;abc" "match;--games;0;--scenario;x.json" "plan;--scenario;x.json;--threads;0"
               "plan;--scenario;x.json;--iterations;-1" "plan;--scenario;x.json;--budget-ms;inf" "match;--scenario;x.json;--threads;-3")
    string(MAKE_C_IDENTIFIER "${case}" id)
    add_test(NAME cli.usage_exit_2_${id} COMMAND ${CMAKE_COMMAND} "-DARGS=$<TARGET_FILE:staralgo>;${case}" -DEXPECT=2 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_code.cmake)
    set_tests_properties(cli.usage_exit_2_${id} PROPERTIES LABELS "unit;cli")
  endforeach()
  set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^staralgo ${PROJECT_VERSION}")
  add_test(NAME cli.plan_json COMMAND ${SA} plan --scenario ${SC}/fightingspirit-mid.json --budget-ms 0 --iterations 200 --json)
  set_tests_properties(cli.plan_json PROPERTIES PASS_REGULAR_EXPRESSION "\"algorithm\":\"mctscd\",.*\"plan\":\\[\\{\"squad\":1,.*\"stats\":\\{\"iterations\":200")
  add_test(NAME cli.plan_negamax COMMAND ${SA} plan --scenario ${SC}/destination-small.json --algo negamax --budget-ms 5 --json)
  set_tests_properties(cli.plan_negamax PROPERTIES PASS_REGULAR_EXPRESSION "\"tt_hits\"")
  add_test(NAME cli.match_json COMMAND ${SA} match --scenario ${SC}/fightingspirit-small.json --a attack-nearest --b hold --games 2 --budget-ms 0 --iterations 1 --json --quiet)
  set_tests_properties(cli.match_json PROPERTIES PASS_REGULAR_EXPRESSION "\"games\":2,\"a_wins\":[0-9]+,\"b_wins\":[0-9]+,\"draws\":[0-9]+,\"score_a\":.*\"ci95\":\\[.*\"elo\"")
  add_test(NAME cli.bad_scenario_fails COMMAND ${SA} plan --scenario ${PROJECT_SOURCE_DIR}/data/units/bw_units.csv --map ${PROJECT_SOURCE_DIR}/data/maps/sscait/Jade.map)
  set_tests_properties(cli.bad_scenario_fails PROPERTIES PASS_REGULAR_EXPRESSION "staralgo: error: .*malformed JSON")
  add_test(NAME cli.unknown_algorithm_fails COMMAND ${SA} plan --scenario ${SC}/destination-small.json --algo alphago)
  set_tests_properties(cli.unknown_algorithm_fails PROPERTIES PASS_REGULAR_EXPRESSION "unknown algorithm 'alphago' \\(known: mctscd")
  # The catalogue comes from the schemas; a key an algorithm does not have is named.
  add_test(NAME cli.algorithms_lists_keys COMMAND ${SA} algorithms)
  set_tests_properties(cli.algorithms_lists_keys PROPERTIES PASS_REGULAR_EXPRESSION "negamax-classic.*depth=2.*simulate-retreat.*threads=1")
  add_test(NAME cli.unknown_key_fails COMMAND ${SA} plan --scenario ${SC}/destination-small.json --algo negamax:policy=ucb1)
  set_tests_properties(cli.unknown_key_fails PROPERTIES PASS_REGULAR_EXPRESSION "negamax has no key 'policy' \\(its keys: depth")
  set_tests_properties(cli.bench_signature cli.plan_json cli.plan_negamax cli.match_json cli.bad_scenario_fails
                       cli.unknown_algorithm_fails cli.algorithms_lists_keys cli.unknown_key_fails cli.bench_from_elsewhere cli.version PROPERTIES LABELS "unit;cli" TIMEOUT 300)
endif()

# The layer check catches what it promises: a lower layer including a higher one however the
# include is spaced, and includes through "../" (tests/fixtures/bad_layers).
add_test(NAME layers.check_catches_violations
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bad_layers -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layers.check_catches_violations PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "spaced.h: layer 'model' includes layer 'planner'.*relative.cpp: includes through '../'")

# Consumer projects: a bot taking staralgo in by add_subdirectory, by find_package after an
# install into a private prefix, and by pkg-config — each builds and calls the Planner on a
# bundled map. Label "package" (the subdirectory one rebuilds the libraries: a few minutes).
if(STARALGO_INSTALL)
  foreach(kind subdirectory find_package pkgconfig)
    add_test(NAME package.${kind}
             COMMAND ${CMAKE_COMMAND} -DKIND=${kind} -DSOURCE=${PROJECT_SOURCE_DIR} -DBINARY=${PROJECT_BINARY_DIR}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumers/${kind} -DMAP=${PROJECT_SOURCE_DIR}/data/maps/sscait/FightingSpirit.map
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/consumers/run_consumer.cmake)
    set_tests_properties(package.${kind} PROPERTIES LABELS package TIMEOUT 900 PASS_REGULAR_EXPRESSION "squad 1: ")
  endforeach()
endif()

# The Python module with Debian's pytest (tests/python), this build's module first on the path.
if(TARGET staralgo_python)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE staralgo_no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(staralgo_no_pytest)
    message(STATUS "staralgo: python tests off (no pytest for ${Python_EXECUTABLE}; apt-get install python3-pytest)")
  else()
    add_test(NAME python.pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.pytest PROPERTIES LABELS "unit;python" TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${STARALGO_PYTHON_DIR};STARALGO_DATA=${PROJECT_SOURCE_DIR}/data;PYTHONDONTWRITEBYTECODE=1")
  endif()
endif()
