# Runs EXE with ARGS (words separated by |) and checks its exit code and that stdout+stderr
# (newlines folded to spaces) match PATTERN.
# CLEAN (optional): a folder removed first, so that a test of creating it starts without it.
# ABSENT (optional): a path that must not exist afterwards.
# REJECT (optional): a pattern the folded output must not match (e.g. a usage error's "Usage:").
string(REPLACE "|" ";" _args "${ARGS}")
string(REPLACE "<semicolon>" ";" PATTERN "${PATTERN}")
if(CLEAN)
  file(REMOVE_RECURSE "${CLEAN}")
endif()
execute_process(COMMAND ${EXE} ${_args} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out
                ERROR_VARIABLE _out)
string(REPLACE "\n" " " _flat "${_out}")
if(NOT _rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "exit code ${_rc}, expected ${EXIT}; output:\n${_out}")
endif()
if(NOT _flat MATCHES "${PATTERN}")
  message(FATAL_ERROR "output does not match '${PATTERN}':\n${_out}")
endif()
if(REJECT AND _flat MATCHES "${REJECT}")
  message(FATAL_ERROR "output matches '${REJECT}', which it must not:\n${_out}")
endif()
message(STATUS "exit ${_rc}, output matches '${PATTERN}'")
if(ABSENT AND EXISTS "${ABSENT}")
  message(FATAL_ERROR "${ABSENT} exists, but the command must not create it")
endif()
