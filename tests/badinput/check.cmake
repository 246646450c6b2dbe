# One bad-input case: runs EXE with ARGS (words separated by |), checks the exit code, that
# stdout+stderr (newlines folded to spaces) match PATTERN, that no line of the output is a bare
# exception or sanitizer report, and that no partial output (*.tmp-*) is left in OUT (this
# case's own output folder, recursively) or beside the inputs in INPUTS (not recursively: the
# other cases, which ctest may run at the same time, write below INPUTS/out).
string(REPLACE "|" ";" _args "${ARGS}")
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND ${EXE} ${_args} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out
                ERROR_VARIABLE _out TIMEOUT 120)
string(REPLACE "\n" " " _flat "${_out}")
if(NOT _rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit code ${_rc}, expected ${EXIT}; output:\n${_out}")
endif()
if(NOT _flat MATCHES "${PATTERN}")
  message(FATAL_ERROR "output does not match '${PATTERN}':\n${_out}")
endif()
if(_flat MATCHES "(std::|terminate called|Sanitizer|runtime error:)")
  message(FATAL_ERROR "output has a bare exception or sanitizer report:\n${_out}")
endif()
file(GLOB_RECURSE _partial_out "${OUT}/*.tmp-*")
file(GLOB _partial_inputs "${INPUTS}/*.tmp-*")
if(_partial_out OR _partial_inputs)
  message(FATAL_ERROR "partial output left behind: ${_partial_out} ${_partial_inputs}")
endif()
message(STATUS "exit ${_rc}, output matches '${PATTERN}'")
