# A minimal BWAPI bot module that plans with staralgo through the BWEM adapter. Builds only where
# BWAPI and BWEM are found (a Windows machine with BWAPI 4 and BWEM 1.4 sources):
#   cmake -S examples/bwapi_bot -B build/bot -A Win32 -DBWAPI_DIR=C:/BWAPI -DBWEM_DIR=C:/bwem -Dstaralgo_DIR=<install>/lib/cmake/staralgo
# Not built in this project's CI (neither library is available there).
cmake_minimum_required(VERSION 3.25)
project(staralgo_bwapi_bot LANGUAGES CXX)
set(BWAPI_DIR "" CACHE PATH "BWAPI's folder (include/, lib/)")
set(BWEM_DIR "" CACHE PATH "BWEM's source folder (holding bwem.h and its .cpp files)")
find_path(BWAPI_INCLUDE_DIR BWAPI.h HINTS ${BWAPI_DIR}/include)
find_library(BWAPI_LIBRARY NAMES BWAPILIB BWAPI HINTS ${BWAPI_DIR}/lib)
find_path(BWEM_INCLUDE_DIR bwem.h HINTS ${BWEM_DIR} ${BWEM_DIR}/src)
if(NOT BWAPI_INCLUDE_DIR OR NOT BWAPI_LIBRARY OR NOT BWEM_INCLUDE_DIR)
  message(STATUS "staralgo_bwapi_bot: BWAPI or BWEM not found (BWAPI_DIR, BWEM_DIR): nothing to build")
  return()
endif()
find_package(staralgo CONFIG REQUIRED)
file(GLOB BWEM_SOURCES ${BWEM_INCLUDE_DIR}/*.cpp)
add_library(staralgo_bot SHARED bot.cpp ${BWEM_SOURCES})
target_include_directories(staralgo_bot PRIVATE ${BWAPI_INCLUDE_DIR} ${BWEM_INCLUDE_DIR})
target_link_libraries(staralgo_bot PRIVATE staralgo::staralgo ${BWAPI_LIBRARY})
