# libFuzzer targets (configure with clang and -DSPINPDR_FUZZ=ON in a build directory of their
# own: ./spinpdr.sh fuzz). Each links spinpdr's io/config modules, instrumented for coverage
# and ASan+UBSan by cmake/SpinpdrSanitize.cmake.
function(spinpdr_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  spinpdr_warnings(${name})
  add_dependencies(fuzz_all ${name})
endfunction()

add_custom_target(fuzz_all)
spinpdr_fuzz_target(fuzz_rawlog fuzz_rawlog.cpp spinpdr::io)
spinpdr_fuzz_target(fuzz_ini fuzz_ini.cpp spinpdr::io spinpdr::config)
set(_formats csv ipin xsens oxford)
foreach(_i RANGE 3)
  list(GET _formats ${_i} _format)
  spinpdr_fuzz_target(fuzz_import_${_format} fuzz_import.cpp spinpdr::io spinpdr::config)
  target_compile_definitions(fuzz_import_${_format} PRIVATE SPINPDR_FUZZ_FORMAT=${_i})
endforeach()
