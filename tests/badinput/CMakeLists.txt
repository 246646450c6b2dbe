# The bad-input suite: badinput_make writes the inputs once (a ctest fixture), then one test
# per line of cases.txt runs the spinpdr CLI on them through check.cmake.
add_executable(badinput_make make_inputs.cpp)
target_link_libraries(badinput_make PRIVATE spinpdr::io)
spinpdr_warnings(badinput_make)

set(_dir ${CMAKE_CURRENT_BINARY_DIR}/inputs)
add_test(NAME badinput.make COMMAND badinput_make ${_dir})
set_tests_properties(badinput.make PROPERTIES FIXTURES_SETUP badinput_inputs)

set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                                       ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt _lines REGEX "^[^#]")
foreach(_line IN LISTS _lines)
  # name | exit | pattern | args
  string(REGEX MATCH "^([^ |]+) *\\| *([0-9]+) *\\| (.*) \\| (.*)$" _m "${_line}")
  if(NOT _m)
    message(FATAL_ERROR "tests/badinput/cases.txt: cannot read line: ${_line}")
  endif()
  set(_name ${CMAKE_MATCH_1})
  set(_exit ${CMAKE_MATCH_2})
  set(_pattern "${CMAKE_MATCH_3}")
  set(_args "${CMAKE_MATCH_4}")
  set(_out ${_dir}/out/${_name})
  string(REPLACE "@D@" "${_dir}" _args "${_args}")
  string(REPLACE "@O@" "${_out}" _args "${_args}")
  string(REPLACE "@S@" "${PROJECT_SOURCE_DIR}" _args "${_args}")
  string(STRIP "${_args}" _args)
  string(REGEX REPLACE " +" "|" _args "${_args}")
  add_test(NAME badinput.${_name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:spinpdr> -DEXIT=${_exit}
                   "-DPATTERN=${_pattern}" "-DARGS=${_args}" "-DOUT=${_out}"
                   "-DINPUTS=${_dir}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check.cmake)
  set_tests_properties(badinput.${_name} PROPERTIES FIXTURES_REQUIRED badinput_inputs)
endforeach()
