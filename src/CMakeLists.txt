include(GNUInstallDirs)
# One target per layer, lowest first. Each links only the layers below it.

# ---- core ------------------------------------------------------------------------------------
add_library(staralgo_core STATIC core/arena.cpp core/checked.cpp core/file_io.cpp core/version.cpp)
set_source_files_properties(core/version.cpp PROPERTIES COMPILE_DEFINITIONS STARALGO_VERSION="${PROJECT_VERSION}")
add_library(staralgo::core ALIAS staralgo_core)
target_include_directories(staralgo_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(staralgo_core PUBLIC cxx_std_20)
target_link_libraries(staralgo_core PRIVATE $<BUILD_INTERFACE:staralgo_warnings> ${STARALGO_FMT} PUBLIC Threads::Threads)
if(STARALGO_WITH_MIMALLOC)
  target_compile_definitions(staralgo_core PRIVATE STARALGO_WITH_MIMALLOC=1)
  target_link_libraries(staralgo_core PRIVATE mimalloc)
endif()
add_dependencies(staralgo_core staralgo_check_layers)

# ---- model -----------------------------------------------------------------------------------
set(EMBEDDED_TABLES ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_tables.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_TABLES}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED_TABLES} -DNAMES=embedded_units_csv|embedded_weapons_csv
          -DFILES=${PROJECT_SOURCE_DIR}/data/units/bw_units.csv|${PROJECT_SOURCE_DIR}/data/units/bw_weapons.csv
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/data/units/bw_units.csv ${PROJECT_SOURCE_DIR}/data/units/bw_weapons.csv
          ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the Brood War unit tables"
  VERBATIM)

add_library(staralgo_model STATIC
  model/text_util.cpp
  model/csv_table.cpp
  model/upgrades.cpp
  model/unit_catalog.cpp
  ${EMBEDDED_TABLES}
  model/region_graph.cpp
  model/game_state.cpp
  model/combat/damage_table.cpp
  model/combat/combat_model.cpp
  model/combat/sustained_dpf.cpp
  model/combat/decreased_dpf.cpp
  model/combat/lanchester.cpp
  model/forward_model.cpp
  model/fight_memo.cpp
  model/action_generator.cpp
  model/bias_policy.cpp
  model/army_strength.cpp
  model/squad_scripts.cpp
  model/portfolio_game.cpp
  model/evaluation.cpp
  model/fight.cpp
  model/fidelity.cpp)
add_library(staralgo::model ALIAS staralgo_model)
target_include_directories(staralgo_model PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/model)
target_link_libraries(staralgo_model PUBLIC staralgo_core PRIVATE $<BUILD_INTERFACE:staralgo_warnings> nlohmann_json::nlohmann_json ${STARALGO_FMT})

# ---- mapping: region graphs from walkability grids ----------------------------------------
add_library(staralgo_mapping STATIC mapping/walk_grid.cpp mapping/map_analyzer.cpp mapping/svg.cpp)
add_library(staralgo::mapping ALIAS staralgo_mapping)
target_link_libraries(staralgo_mapping PUBLIC staralgo_model PRIVATE $<BUILD_INTERFACE:staralgo_warnings> ${STARALGO_FMT})

# ---- search: algorithms against the DurativeGame concept (no StarCraft) ----------------------
add_library(staralgo_search STATIC search/mctscd_params.cpp search/naive_mc_params.cpp search/negamax_params.cpp)
add_library(staralgo::search ALIAS staralgo_search)
target_link_libraries(staralgo_search PUBLIC staralgo_core PRIVATE $<BUILD_INTERFACE:staralgo_warnings> ${STARALGO_FMT})

# ---- sched: thread backends (executors) --------------------------------------------------------
add_library(staralgo_sched STATIC sched/executors.cpp)
add_library(staralgo::sched ALIAS staralgo_sched)
target_link_libraries(staralgo_sched PUBLIC staralgo_core PRIVATE $<BUILD_INTERFACE:staralgo_warnings> ${STARALGO_FMT})
if(STARALGO_WITH_TBB)
  target_compile_definitions(staralgo_sched PRIVATE STARALGO_WITH_TBB=1)
  target_link_libraries(staralgo_sched PRIVATE TBB::tbb)
endif()

# ---- planner: the bot-facing API, algorithm registry, scenarios and matches -------------------
add_library(staralgo_planner STATIC
  planner/opponent_watch.cpp
  planner/root_state.cpp
  planner/algorithm_registry.cpp
  planner/strategy.cpp
  planner/search_instances.cpp
  planner/mctscd_strategy.cpp
  planner/negamax_strategy.cpp
  planner/scripted_strategies.cpp
  planner/planner.cpp
  planner/scenario.cpp
  planner/match.cpp
  planner/match_stats.cpp
  planner/pictures.cpp)
add_library(staralgo::planner ALIAS staralgo_planner)
target_include_directories(staralgo_planner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/planner)
# The planner includes search (engines, stats), sched (executors) and model; not mapping (a bot or
# the CLI brings its own region graph; the umbrella target links mapping for them).
target_link_libraries(staralgo_planner PUBLIC staralgo_search staralgo_sched staralgo_model
                      PRIVATE $<BUILD_INTERFACE:staralgo_warnings> ${STARALGO_FMT} nlohmann_json::nlohmann_json)

# ---- umbrella --------------------------------------------------------------------------------
add_library(staralgo_staralgo INTERFACE)
add_library(staralgo::staralgo ALIAS staralgo_staralgo)
target_link_libraries(staralgo_staralgo INTERFACE staralgo_planner staralgo_sched staralgo_mapping staralgo_model)

# Installed and exported as staralgo::core, staralgo::model, ..., staralgo::staralgo (the names
# the aliases above give inside a build tree).
set(STARALGO_LIBRARIES staralgo_core staralgo_model staralgo_mapping staralgo_search staralgo_sched staralgo_planner staralgo_staralgo)
foreach(t IN LISTS STARALGO_LIBRARIES)
  string(REPLACE "staralgo_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
endforeach()
set(STARALGO_LIBRARIES ${STARALGO_LIBRARIES} PARENT_SCOPE)

if(STARALGO_BUILD_CLI)
  add_subdirectory(cli)
endif()
