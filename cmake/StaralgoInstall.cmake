# Install rules: headers, the layer libraries (exported as staralgo::core ... staralgo::staralgo),
# staralgoConfig.cmake + version file, staralgo.pc, the shipped data and the CLI.
#
#   cmake --install build/release --prefix /opt/staralgo
#   find_package(staralgo CONFIG REQUIRED)  ->  target_link_libraries(bot PRIVATE staralgo::staralgo)
#   pkg-config --cflags --libs staralgo
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(STARALGO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/staralgo)
set(STARALGO_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/staralgo)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/staralgo DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(TARGETS ${STARALGO_LIBRARIES} EXPORT staralgoTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT staralgoTargets NAMESPACE staralgo:: DESTINATION ${STARALGO_CMAKE_DIR})

# The Config file finds what the static libraries need at link time: the optional backends only
# when this build used them.
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/staralgoConfig.cmake.in ${PROJECT_BINARY_DIR}/staralgoConfig.cmake
                              INSTALL_DESTINATION ${STARALGO_CMAKE_DIR} PATH_VARS STARALGO_DATA_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/staralgoConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/staralgoConfig.cmake ${PROJECT_BINARY_DIR}/staralgoConfigVersion.cmake DESTINATION ${STARALGO_CMAKE_DIR})

# pkg-config: the libraries in link order (highest layer first) and the system libraries.
set(STARALGO_PC_REQUIRES "fmt")
set(STARALGO_PC_LIBS "-lstaralgo_planner -lstaralgo_sched -lstaralgo_search -lstaralgo_mapping -lstaralgo_model -lstaralgo_core")
set(STARALGO_PC_PRIVATE "-pthread")  # (appended to Libs: static libraries)
if(STARALGO_WITH_TBB)
  string(APPEND STARALGO_PC_REQUIRES " tbb")
endif()
if(STARALGO_WITH_MIMALLOC)
  string(APPEND STARALGO_PC_PRIVATE " -lmimalloc")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/staralgo.pc.in ${PROJECT_BINARY_DIR}/staralgo.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/staralgo.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The shipped data: unit tables, maps, scenarios, SparCraft fights (a few MB).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${STARALGO_DATA_INSTALL_DIR})
if(TARGET staralgo)
  install(TARGETS staralgo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
