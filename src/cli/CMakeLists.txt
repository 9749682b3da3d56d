find_package(CLI11 REQUIRED)
add_executable(staralgo main.cpp cmd_units.cpp cmd_combat.cpp cmd_fidelity.cpp cmd_map.cpp cmd_plan.cpp cmd_match.cpp cmd_bench.cpp cmd_algorithms.cpp)
target_link_libraries(staralgo PRIVATE staralgo::staralgo staralgo_warnings CLI11::CLI11 ${STARALGO_FMT} nlohmann_json::nlohmann_json)
include(GNUInstallDirs)
target_compile_definitions(staralgo PRIVATE STARALGO_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                            STARALGO_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/staralgo")
