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

set(_paper ${PROJECT_SOURCE_DIR}/config_ini/scenarios/paper_loop150.ini)
spinpdr_cli_test(sim_help 0 "Usage: spinpdr sim.*--out.*--seed.*--set" sim --help)
spinpdr_cli_test(sim_no_out 2 "--out is required.*Usage: spinpdr sim" sim ${_paper})
spinpdr_cli_test(sim_missing_scenario 1 "spinpdr sim: error: /no/such/walk.ini: no such file" sim /no/such/walk.ini --out ${CMAKE_CURRENT_BINARY_DIR}/never)
spinpdr_cli_test(sim_unknown_key 1 "error: --set walker.stride_m=1: unknown key 'stride_m' in \\[walker\\]" sim ${_paper} --out ${CMAKE_CURRENT_BINARY_DIR}/never --set walker.stride_m=1)
spinpdr_cli_test(sim_bad_set 1 "error: --set spin: expected section.key=value" sim ${_paper} --out ${CMAKE_CURRENT_BINARY_DIR}/never --set spin)
spinpdr_cli_test(sim_unwritable 1 "error: /no/such/dir/walk.rawlog: cannot be written" sim ${_paper} --out /no/such/dir/walk)
spinpdr_cli_test(sim_paper_seed 0 "[0-9]+ samples .* 215 steps over 150.0 m, 3 turns, seed 5.*wrote .*cli_paper_meta.json" sim ${_paper} --out ${CMAKE_CURRENT_BINARY_DIR}/cli_paper --seed 5)
