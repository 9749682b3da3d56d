# Runs ARGS (a ;-list: the command and its arguments) and fails unless it exits with EXPECT.
execute_process(COMMAND ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT)
  message(FATAL_ERROR "exit ${rc}, expected ${EXPECT}:\n${out}\n${err}")
endif()
message("exit ${rc} as expected: ${err}")
