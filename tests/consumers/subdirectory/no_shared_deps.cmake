# Fails when EXE links libfmt, libtbb or libmimalloc dynamically (what a bot would have to ship).
execute_process(COMMAND ldd ${EXE} OUTPUT_VARIABLE libs RESULT_VARIABLE rc)
if(rc EQUAL 0 AND libs MATCHES "libfmt|libtbb|libmimalloc")
  message(FATAL_ERROR "${EXE} needs shared libraries a bot would have to ship:\n${libs}")
endif()
