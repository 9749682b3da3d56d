# A bot whose build uses pkg-config (as a Makefile would: pkg-config --cflags --libs staralgo).
cmake_minimum_required(VERSION 3.25)
project(staralgo_consumer_pkgconfig LANGUAGES CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STARALGO REQUIRED IMPORTED_TARGET staralgo)
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../common/consumer.cpp)
target_link_libraries(consumer PRIVATE PkgConfig::STARALGO)
