# Configures, builds and runs one consumer project (ctest: package.*).
#   -DKIND=subdirectory|find_package|pkgconfig -DSOURCE=<staralgo source> -DBINARY=<staralgo build>
#   -DWORK=<scratch dir> -DMAP=<a bundled map> [-DGENERATOR=...]
set(consumer ${SOURCE}/tests/consumers/${KIND})
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(prefix ${WORK}/prefix)
set(args -S ${consumer} -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release)
if(KIND STREQUAL "subdirectory")
  # Also the build a DLL wants: fmt header-only, no oneTBB, no mimalloc (nothing to ship beside
  # it), and no CMake package of fmt or nlohmann-json: their headers from folders given, as a
  # Windows bot passes the libraries' source trees.
  list(APPEND args -DSTARALGO_SOURCE_DIR=${SOURCE} -DSTARALGO_FMT_HEADER_ONLY=ON -DSTARALGO_WITH_TBB=OFF -DSTARALGO_WITH_MIMALLOC=OFF
       -DCMAKE_DISABLE_FIND_PACKAGE_fmt=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON
       -DSTARALGO_FMT_INCLUDE_DIR=/usr/include -DSTARALGO_JSON_INCLUDE_DIR=/usr/include)
else()
  # Install this build of staralgo into a private prefix first.
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY} --prefix ${prefix} RESULT_VARIABLE rc OUTPUT_QUIET)
  if(rc)
    message(FATAL_ERROR "install into ${prefix} failed (${rc})")
  endif()
  list(APPEND args -DCMAKE_PREFIX_PATH=${prefix})
  if(KIND STREQUAL "pkgconfig")
    set(ENV{PKG_CONFIG_PATH} "${prefix}/lib/pkgconfig")
  endif()
  set(MAP ${prefix}/share/staralgo/maps/sscait/FightingSpirit.map)  # the installed data
endif()
execute_process(COMMAND ${CMAKE_COMMAND} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "configure failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build -j 2 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "build failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${WORK}/build/consumer ${MAP} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(rc)
  message(FATAL_ERROR "the consumer failed (${rc})")
endif()
