# The command line as a user meets it: exit codes, usage on stderr, messages naming files.
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
function(spinpdr_cli_test name exit_code pattern)
  string(REPLACE ";" "|" _args "${ARGN}")  # ctest would split a ;-list into separate words
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:spinpdr> -DEXIT=${exit_code}
                   "-DPATTERN=${pattern}" "-DARGS=${_args}" -P ${_expect})
endfunction()

set(_demo ${PROJECT_SOURCE_DIR}/rawlogs/xsens_k_calibration_test1.rawlog)
spinpdr_cli_test(help 0 "Subcommands:.*info" --help)
spinpdr_cli_test(version 0 "spinpdr ${PROJECT_VERSION} \\(MRPT 2\\.5" --version)
spinpdr_cli_test(no_subcommand 2 "A subcommand is required.*Usage: spinpdr")
spinpdr_cli_test(unknown_subcommand 2 "unknown subcommand 'fly'.*Usage: spinpdr" fly)
spinpdr_cli_test(unknown_option 2 "not expected: --frobnicate.*Usage: spinpdr info" info --frobnicate x)
spinpdr_cli_test(info_help 0 "Usage: spinpdr info.*--json" info --help)
spinpdr_cli_test(info_missing_file 1 "error: /no/such/walk.rawlog: no such file" info /no/such/walk.rawlog)
spinpdr_cli_test(info_text_file 1 "CMakeLists.txt: not an MRPT rawlog" info ${PROJECT_SOURCE_DIR}/CMakeLists.txt)
spinpdr_cli_test(info_demo 0 "CObservationIMU +XSENS +1821 .*IMU fields of 'XSENS': acc 1821 gyr 1821 mag 1821" info ${_demo})
spinpdr_cli_test(info_keeps_going 1 "no such file.*CObservationIMU" info /no/such/walk.rawlog ${_demo})
spinpdr_cli_test(info_json 0 "\"imu_observations\": 1821" info --json ${_demo})
