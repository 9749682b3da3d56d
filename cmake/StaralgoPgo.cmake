# Profile-guided optimisation (GCC): STARALGO_PGO=generate builds an instrumented binary that
# writes profiles to STARALGO_PGO_DIR; STARALGO_PGO=use rebuilds with them.
if(STARALGO_PGO STREQUAL "generate")
  add_compile_options(-fprofile-generate -fprofile-update=atomic -fprofile-dir=${STARALGO_PGO_DIR})
  add_link_options(-fprofile-generate -fprofile-update=atomic)
elseif(STARALGO_PGO STREQUAL "use")
  add_compile_options(-fprofile-use -fprofile-dir=${STARALGO_PGO_DIR} -fprofile-partial-training
                      -Wno-missing-profile)
  add_link_options(-fprofile-use)
elseif(NOT STARALGO_PGO STREQUAL "")
  message(FATAL_ERROR "STARALGO_PGO must be '', 'generate' or 'use', not '${STARALGO_PGO}'")
endif()
