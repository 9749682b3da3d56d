# The Python module `staralgo` (pybind11). Built into build/<preset>/python/, where the tests and
# scripts/demo.sh point Python; installed into <prefix>/lib/python3/dist-packages (Debian's
# path for modules of the system python3).
pybind11_add_module(staralgo_python MODULE staralgo_python.cpp)
set_target_properties(staralgo_python PROPERTIES
  OUTPUT_NAME staralgo
  LIBRARY_OUTPUT_DIRECTORY ${STARALGO_PYTHON_DIR})
target_link_libraries(staralgo_python PRIVATE staralgo::staralgo $<BUILD_INTERFACE:staralgo_warnings> ${STARALGO_FMT})
# The library's functions call each other directly inside the module, not through its PLT: no
# other object interposes on a Python extension's symbols (docs/benchmarks.md).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(staralgo_python PRIVATE -Wl,-Bsymbolic-functions)
endif()
if(STARALGO_INSTALL)
  install(TARGETS staralgo_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages COMPONENT python)
endif()
