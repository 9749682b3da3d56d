# A bot that vendors staralgo and adds it with add_subdirectory(): it builds as C++17 itself and
# gets no staralgo tests, benches or CLI (and needs neither GoogleTest nor CLI11).
cmake_minimum_required(VERSION 3.25)
project(staralgo_consumer_subdirectory LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)  # the bot's own standard; staralgo's targets carry C++20 themselves
set(STARALGO_SOURCE_DIR "" CACHE PATH "staralgo's source tree")
add_subdirectory(${STARALGO_SOURCE_DIR} staralgo)
foreach(t staralgo_core_tests staralgo_search_bench staralgo)
  if(TARGET ${t})
    message(FATAL_ERROR "staralgo as a subproject built ${t}")
  endif()
endforeach()
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../common/consumer.cpp)
target_link_libraries(consumer PRIVATE staralgo::staralgo)
enable_testing()
# Built with fmt header-only and no optional backend: the consumer must not need libfmt, oneTBB or
# mimalloc at run time.
add_custom_command(TARGET consumer POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:consumer> -P ${CMAKE_CURRENT_SOURCE_DIR}/no_shared_deps.cmake)
