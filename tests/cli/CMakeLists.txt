# The command line as a user meets it: exit codes, usage on stderr, messages naming files.
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
function(spinpdr_cli_test name exit_code pattern)
  string(REPLACE ";" "|" _args "${ARGN}")  # ctest would split a ;-list into separate words
  string(REPLACE ";" "<semicolon>" _pattern "${pattern}")  # and a pattern holding a ';'
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:spinpdr> -DEXIT=${exit_code}
                   "-DPATTERN=${_pattern}" "-DARGS=${_args}" "-DCLEAN=${SPINPDR_CLI_CLEAN}"
                   "-DABSENT=${SPINPDR_CLI_ABSENT}" "-DREJECT=${SPINPDR_CLI_REJECT}"
                   -P ${_expect})
endfunction()

set(_demo ${PROJECT_SOURCE_DIR}/rawlogs/xsens_k_calibration_test1.rawlog)
spinpdr_cli_test(help 0 "Subcommands:.*info" --help)
spinpdr_cli_test(version 0 "spinpdr ${PROJECT_VERSION} \\(MRPT 2\\.5" --version)
# Bare `spinpdr` lists the subcommands; a usage error is one line and a pointer to --help,
# never the help itself, which would scroll the error away.
spinpdr_cli_test(no_subcommand 2 "^spinpdr: a subcommand is required .*Usage: spinpdr")
set(SPINPDR_CLI_REJECT "Usage:")
spinpdr_cli_test(unknown_subcommand 2
                 "^spinpdr: unknown subcommand 'fly' run 'spinpdr --help' for the subcommands $" fly)
spinpdr_cli_test(unknown_subcommand_suggests 2
                 "^spinpdr: unknown subcommand 'rn' \\(did you mean 'run'\\?\\) run 'spinpdr --help'" rn)
spinpdr_cli_test(option_without_subcommand 2
                 "^spinpdr: unknown option '--json' run 'spinpdr --help' for the subcommands $" --json)
spinpdr_cli_test(unknown_option 2
                 "^spinpdr info: unknown option '--frobnicate' run 'spinpdr info --help' for the options $"
                 info --frobnicate x)
spinpdr_cli_test(unknown_option_suggests 2
                 "^spinpdr run: unknown option '--outt' \\(did you mean '--out'\\?\\) run 'spinpdr run --help' for the options $"
                 run ${_demo} --outt out)
spinpdr_cli_test(unknown_option_with_value_suggests 2
                 "^spinpdr sim: unknown option '--sed' \\(did you mean '--seed'\\?\\) run 'spinpdr sim --help' for the options $"
                 sim ${PROJECT_SOURCE_DIR}/config_ini/scenarios/paper_loop150.ini --out x --sed=3)
# A required option missing beside an unknown one: the unknown one is the typo to name.
spinpdr_cli_test(unknown_option_before_required 2
                 "^spinpdr sim: unknown option '--outt' \\(did you mean '--out'\\?\\) run 'spinpdr sim --help' for the options $"
                 sim ${PROJECT_SOURCE_DIR}/config_ini/scenarios/paper_loop150.ini --outt x)
spinpdr_cli_test(missing_argument 2
                 "^spinpdr info: files is required run 'spinpdr info --help' for the options $" info)
unset(SPINPDR_CLI_REJECT)
# spinpdr keys: the defaults are the options structs' own ([step_length] k = 0.052 in
# modules/pdr/include/spinpdr/pdr/step_length.h), with ranges and units.
spinpdr_cli_test(keys_section 0 "run  \\[step_length\\] k = 0\\.052    ; \\[0, 10\\]" keys --section step_length)
spinpdr_cli_test(keys_units 0 "run  \\[render\\] step_window_s = 20    ; \\[0, 1e\\+06\\], s" keys)
spinpdr_cli_test(keys_markdown 0 "### \\[fused\\]..\\| key \\| default \\| range \\| unit \\| meaning \\|" keys --markdown)
spinpdr_cli_test(keys_no_section 1 "spinpdr keys: error: no section \\[fussed\\]" keys --section fussed)
spinpdr_cli_test(info_help 0 "Usage: spinpdr info.*--json" info --help)
spinpdr_cli_test(info_missing_file 1 "error: /no/such/walk.rawlog: no such file" info /no/such/walk.rawlog)
spinpdr_cli_test(info_text_file 1 "CMakeLists.txt: not an MRPT rawlog" info ${PROJECT_SOURCE_DIR}/CMakeLists.txt)
spinpdr_cli_test(info_demo 0 "CObservationIMU +XSENS +1821 .*IMU fields of 'XSENS': acc 1821 gyr 1821 mag 1821" info ${_demo})
spinpdr_cli_test(info_keeps_going 1 "no such file.*CObservationIMU" info /no/such/walk.rawlog ${_demo})
spinpdr_cli_test(info_json 0 "\"imu_observations\": 1821" info --json ${_demo})
# The gravity axis, averaged over the first 300 s: the real chest-worn Xsens and the simulated
# paper walk are both configured with up_axis = +x (config_ini/real/xsens_chest.ini,
# scenarios/paper_loop150.ini); the simulated torso leans forward by its lean_deg = 8, and its
# steps and turns add under a degree.
spinpdr_cli_test(info_gravity_axis 0 "gravity axis: \\+x \\(12\\.1 deg off, mean over 18\\.0 s\\)"
                 info ${_demo})
spinpdr_cli_test(info_gravity_axis_sim 0 "gravity axis: \\+x \\(8\\.[0-9] deg off, mean over 140\\.0 s\\)"
                 info ${PROJECT_SOURCE_DIR}/rawlogs/paper_loop150.rawlog)
spinpdr_cli_test(info_json_gravity_axis 0 "\"gravity_axis\": {[^}]*\"axis\": \"\\+x\""
                 info --json ${_demo})

# spinpdr import: exit codes, messages naming files and lines, and the summary it prints.
set(_data ${PROJECT_SOURCE_DIR}/tests/data)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/import)
file(MAKE_DIRECTORY ${_out})
# A copy to try to overwrite (never the committed excerpt), and inputs that are bad on purpose.
configure_file(${_data}/xsens_k_calibration_test1_head.txt ${_out}/xsens_copy.txt COPYONLY)
file(WRITE ${_out}/bad_unit.ini "[csv]\ntime_column = t\nacc_columns = a, b, c\nacc_unit = mps\n")
file(WRITE ${_out}/unknown_section.ini "[xsens]\nmag_scale_uT = 50\n[cvs]\n")
file(WRITE ${_out}/posi_only.txt "POSI;61.4235;1;49.461316433032;11.110964442580;0;100\n")
file(WRITE ${_out}/oxford_bad.csv
     "1000000000,0,0,9.8,0,0,0\n1010000000,0,x,9.8,0,1,0\n1020000000,0,0,9.8,0,1,0\n")
set(_xsens ${_data}/xsens_k_calibration_test1_head.txt)
set(_fusion_ini ${PROJECT_SOURCE_DIR}/config_ini/import/fusion_ahrs_csv.ini)
spinpdr_cli_test(import_help 0 "Usage: spinpdr import .*FORMAT.*Formats:.*oxford" import --help)
set(SPINPDR_CLI_REJECT "Usage:")
spinpdr_cli_test(import_unknown_format 2
                 "unknown format 'fly' \\(csv, ipin, xsens or oxford\\) run 'spinpdr import --help' for the options $"
                 import fly ${_xsens} -o ${_out}/never.rawlog)
spinpdr_cli_test(import_missing_output 2
                 "^spinpdr import: --output is required run 'spinpdr import --help' for the options $"
                 import xsens ${_xsens})
spinpdr_cli_test(import_bad_gzip_level 2
                 "^spinpdr import: --gzip-level: Value 12 not in range .* run 'spinpdr import --help' for the options $"
                 import xsens ${_xsens} -o ${_out}/never.rawlog --gzip-level 12)
unset(SPINPDR_CLI_REJECT)
spinpdr_cli_test(import_missing_input 1 "spinpdr import: error: /no/such/walk.txt: no such file"
                 import xsens /no/such/walk.txt -o ${_out}/never.rawlog)
spinpdr_cli_test(import_missing_config 1 "error: /no/such/import.ini: no such file"
                 import xsens ${_xsens} -o ${_out}/never.rawlog --config /no/such/import.ini)
spinpdr_cli_test(import_csv_needs_config 1 "error: the csv importer needs --config FILE"
                 import csv ${_data}/fusion_ahrs_head.csv -o ${_out}/never.rawlog)
spinpdr_cli_test(import_bad_unit 1 "bad_unit.ini:4: \\[csv\\] acc_unit: 'mps' is not one of m/s\\^2, g"
                 import csv ${_data}/fusion_ahrs_head.csv -o ${_out}/never.rawlog
                 --config ${_out}/bad_unit.ini)
spinpdr_cli_test(import_unknown_section 1 "unknown_section.ini:3: unknown section \\[cvs\\]"
                 import xsens ${_xsens} -o ${_out}/never.rawlog --config ${_out}/unknown_section.ini)
spinpdr_cli_test(import_over_input 1 "xsens_copy.txt: is the input file: refusing to overwrite it"
                 import xsens ${_out}/xsens_copy.txt -o ${_out}/xsens_copy.txt)
spinpdr_cli_test(import_no_inertial 1 "posi_only.txt: no inertial records \\(ACCE, GYRO, MAGN\\) in 1 line"
                 import ipin ${_out}/posi_only.txt -o ${_out}/never.rawlog)
spinpdr_cli_test(import_malformed_warns 0
                 "warning: [^ ]*oxford_bad.csv:2: 1 malformed line skipped \\(first: not a number.*2 IMU samples"
                 import oxford ${_out}/oxford_bad.csv -o ${_out}/oxford_bad.rawlog)
spinpdr_cli_test(import_xsens 0 "200 IMU samples labelled 'XSENS' \\(acc 200, gyr 200, mag 200\\).* at 100.00 Hz"
                 import xsens ${_xsens} -o ${_out}/xsens.rawlog)
spinpdr_cli_test(import_ipin 0 "2 waypoints -> [^ ]*/ipin_waypoints.txt.*skipped records: AHRS 43 "
                 import ipin ${_data}/ipin_a5_trial01_excerpt.txt -o ${_out}/ipin.rawlog)
spinpdr_cli_test(import_oxford 0 "300 IMU samples.*5 true steps -> [^ ]*/oxford_steps.txt"
                 import oxford ${_data}/oxford_hand_excerpt.csv -o ${_out}/oxford.rawlog)
set(SPINPDR_CLI_CLEAN ${CMAKE_CURRENT_BINARY_DIR}/new_import)
spinpdr_cli_test(import_creates_folders 0 "5 true steps -> [^ ]*/new_import/a/oxford_steps.txt"
                 import oxford ${_data}/oxford_hand_excerpt.csv -o ${SPINPDR_CLI_CLEAN}/a/oxford.rawlog)
unset(SPINPDR_CLI_CLEAN)
# A missing input makes no output folder.
set(SPINPDR_CLI_CLEAN ${CMAKE_CURRENT_BINARY_DIR}/no_import)
set(SPINPDR_CLI_ABSENT ${SPINPDR_CLI_CLEAN})
spinpdr_cli_test(import_missing_input_no_folder 1 "error: /no/such/walk.txt: no such file"
                 import xsens /no/such/walk.txt -o ${SPINPDR_CLI_CLEAN}/b/never.rawlog)
unset(SPINPDR_CLI_ABSENT)
unset(SPINPDR_CLI_CLEAN)
# A CSV written with ';' read with the default ',': the header is one field, and says why.
file(WRITE ${_out}/semicolon.csv "t;ax;ay;az\n0;0;0;9.8\n0.01;0;0;9.8\n")
file(WRITE ${_out}/comma.ini "[csv]\ntime_column = t\nacc_columns = ax, ay, az\n")
spinpdr_cli_test(import_csv_wrong_delimiter 1
                 "comma.ini:2: \\[csv\\] time_column: no column 't' in the header at [^ ]*semicolon.csv:1; the header is one field; it holds ';' 3 times: set delimiter = semicolon"
                 import csv ${_out}/semicolon.csv -o ${_out}/never.rawlog --config ${_out}/comma.ini)
spinpdr_cli_test(import_csv_fusion 0 "200 IMU samples labelled 'FUSION'.*units: time s, acc g, gyr deg/s, mag uT"
                 import csv ${_data}/fusion_ahrs_head.csv -o ${_out}/fusion.rawlog --config ${_fusion_ini})

# spinpdr run
set(_run ${CMAKE_CURRENT_BINARY_DIR}/run)
file(MAKE_DIRECTORY ${_run})
file(WRITE ${_run}/typo.ini "[input]\nrawlog = ${_demo}\n[step_detection]\nlowpas_hz = 5\n")
file(WRITE ${_run}/bad_number.ini "[input]\nrawlog = ${_demo}\n[step_length]\nk = 0.05x\n")
file(WRITE ${_run}/missing_rawlog.ini "[input]\nrawlog = nowhere.rawlog\n")
file(WRITE ${_run}/xsens.ini
     "[input]\nrawlog = ${_demo}\n[sensor]\nup_axis = +x\nforward_axis = +z\n[step_length]\nk = 0.09\n")
file(WRITE ${_run}/kalman.ini "[input]\nrawlog = ${_demo}\n[heading]\nalgorithms = magnetic, kalman\n")
spinpdr_cli_test(run_help 0 "Usage: spinpdr run.*--out" run --help)
spinpdr_cli_test(run_unknown_algorithm 1
                 "kalman.ini:4: \\[heading\\] algorithms: unknown algorithm 'kalman' \\(valid: spincal, magnetic, rotvec, heuristic, madgwick, mahony, spincal3d, fused, smoothed, gridded, live, truth\\)"
                 run ${_run}/kalman.ini --out ${_run}/out)
spinpdr_cli_test(run_missing_ini 1 "error: /no/such/run.ini: no such file" run /no/such/run.ini)
spinpdr_cli_test(run_unknown_key 1
                 "typo.ini:4: unknown key 'lowpas_hz' in \\[step_detection\\] \\(did you mean 'lowpass_hz'\\?\\)"
                 run ${_run}/typo.ini --out ${_run}/out)
spinpdr_cli_test(run_malformed_number 1 "bad_number.ini:4: \\[step_length\\] k: '0.05x' is not a number"
                 run ${_run}/bad_number.ini --out ${_run}/out)
spinpdr_cli_test(run_missing_rawlog 1 "error: run nowhere: [^ ]*/run/nowhere.rawlog: no such file.*1 of 1 runs done, 1 failed"
                 run ${_run}/missing_rawlog.ini --out ${_run}/out)
spinpdr_cli_test(run_real_walk 0
                 "warning: .*spincal: no spin found.*it uses the field as the sensor calibrated it instead.*28 steps.*spincal .* ok.*magnetic .* ok"
                 run ${_run}/xsens.ini --out ${_run}/out)

set(_paper ${PROJECT_SOURCE_DIR}/config_ini/scenarios/paper_loop150.ini)
spinpdr_cli_test(sim_help 0 "Usage: spinpdr sim.*--out.*--seed.*--set" sim --help)
set(SPINPDR_CLI_REJECT "Usage:")
spinpdr_cli_test(sim_no_out 2 "^spinpdr sim: --out is required run 'spinpdr sim --help' for the options $"
                 sim ${_paper})
unset(SPINPDR_CLI_REJECT)
spinpdr_cli_test(sim_missing_scenario 1 "spinpdr sim: error: /no/such/walk.ini: no such file" sim /no/such/walk.ini --out ${CMAKE_CURRENT_BINARY_DIR}/never)
spinpdr_cli_test(sim_unknown_key 1 "error: --set walker.stride_m=1: unknown key 'stride_m' in \\[walker\\]" sim ${_paper} --out ${CMAKE_CURRENT_BINARY_DIR}/never --set walker.stride_m=1)
spinpdr_cli_test(sim_bad_set 1 "error: --set spin: expected section.key=value" sim ${_paper} --out ${CMAKE_CURRENT_BINARY_DIR}/never --set spin)
# A folder under a file cannot be created, not even by root (CI runs as root).
spinpdr_cli_test(sim_unwritable 1 "error: [^ ]*/CMakeLists.txt/dir: cannot create the output folder: Not a directory"
                 sim ${_paper} --out ${PROJECT_SOURCE_DIR}/CMakeLists.txt/dir/walk)
# The folders above --out are created, as the scenario files' `--out out/NAME` needs.
set(SPINPDR_CLI_CLEAN ${CMAKE_CURRENT_BINARY_DIR}/new_sim)
spinpdr_cli_test(sim_creates_folders 0 "wrote [^ ]*/new_sim/a/b/walk_meta.json"
                 sim ${_paper} --out ${SPINPDR_CLI_CLEAN}/a/b/walk)
unset(SPINPDR_CLI_CLEAN)
spinpdr_cli_test(sim_paper_seed 0 "[0-9]+ samples .* 215 steps over 150.0 m, 3 turns, seed 5.*wrote .*cli_paper_meta.json" sim ${_paper} --out ${CMAKE_CURRENT_BINARY_DIR}/cli_paper --seed 5)
spinpdr_cli_test(fit_steps_demo 0
                 "paper_loop150 +215 +0 +1(49\\.9[0-9]|50\\.00)  ground_truth +0.09[01].*\\[step_length\\].*k = 0.09"
                 fit-steps ${PROJECT_SOURCE_DIR}/config_ini/paper_chest.ini --out ${_run}/fit)
spinpdr_cli_test(fit_steps_no_truth 1 "skipped: .*distance walked is unknown.*no run with a known"
                 fit-steps ${_run}/xsens.ini --out ${_run}/fit)

# spinpdr run on batches, and spinpdr merge (tests/batch runs shards, merges and Ctrl-C)
set(_batch ${CMAKE_CURRENT_BINARY_DIR}/batch)
file(MAKE_DIRECTORY ${_batch})
file(WRITE ${_batch}/three.ini
     "[batch]\nruns = good, bad, good2\n[heading]\nalgorithms = magnetic, madgwick\n"
     "[run.good]\ninput.rawlog = ${_demo}\n"
     "[run.bad]\ninput.rawlog = ${PROJECT_SOURCE_DIR}/CMakeLists.txt\n"
     "[run.good2]\ninput.rawlog = ${_demo}\nstep_length.k = 0.08\n")
file(WRITE ${_batch}/unknown_key.ini
     "[batch]\nruns = a\n[step_length]\nk = 0.1\n[run.a]\ninput.rawlog = ${_demo}\n"
     "step_length.kk = 0.2\n")
spinpdr_cli_test(batch_bad_run 1
                 "error: run bad: [^ ]*/CMakeLists.txt: not an MRPT rawlog.* 3 of 3 runs done, 1 failed"
                 run ${_batch}/three.ini --out ${_batch}/out --quiet)
spinpdr_cli_test(batch_unknown_key 1
                 "error: [^ ]*unknown_key.ini:7: unknown key 'kk' in \\[step_length\\] \\(did you mean 'k'\\?\\)"
                 run ${_batch}/unknown_key.ini --out ${_batch}/never)
spinpdr_cli_test(batch_dry_run 0
                 "\\[run 0: good\\] -> [^ ]*/never/good.*input.rawlog = [^ ]+  ; [^ ]*three.ini:6 .*\\[run 2: good2\\].*step_length.k = 0.3  ; --set step_length.k=0.3"
                 run ${_batch}/three.ini --out ${_batch}/never --dry-run --set step_length.k=0.3)
set(SPINPDR_CLI_REJECT "Usage:")
spinpdr_cli_test(batch_bad_shard 2
                 "^spinpdr run: --shard: --shard 2/2: K must be in 0..1 and N at least 1 run 'spinpdr run --help' for the options $"
                 run ${_batch}/three.ini --shard 2/2)
unset(SPINPDR_CLI_REJECT)
spinpdr_cli_test(batch_bad_set 1 "error: --set k=1: expected section.key=value"
                 run ${_batch}/three.ini --set k=1)
spinpdr_cli_test(batch_demo 0
                 "run paper_loop150: 14080 samples.*spincal: no spin found.*run xsens_k_calibration_test1: 1821 samples, 28 steps.*spincal .* ok"
                 run ${PROJECT_SOURCE_DIR}/config_ini/demo.ini --out ${_batch}/demo --jobs 2)
# [batch] skip_missing: a missing input is a skipped run (one line on stderr), not a failure
file(WRITE ${_batch}/skip.ini
     "[batch]\nruns = good, gone\nskip_missing = true\n[heading]\nalgorithms = magnetic\n"
     "[run.good]\ninput.rawlog = ${_demo}\n[run.gone]\ninput.rawlog = nowhere.rawlog\n")
spinpdr_cli_test(batch_skip_missing 0
                 "spinpdr run: skipped: run gone: input.rawlog [^ ]*/batch/nowhere.rawlog does not exist.*2 of 2 runs done, 0 failed, 1 skipped"
                 run ${_batch}/skip.ini --out ${_batch}/skip)
# fit-steps on a batch INI: every run, then pooled; a missing input skipped
set(_loop ${PROJECT_SOURCE_DIR}/rawlogs/paper_loop150.rawlog)
file(WRITE ${_batch}/fit.ini
     "[batch]\nruns = loop, loop_high, gone\nskip_missing = true\n"
     "[sensor]\nup_axis = +x\nforward_axis = +z\n[heading]\nalgorithms = spincal\n"
     "[run.loop]\ninput.rawlog = ${_loop}\n"
     "[run.loop_high]\ninput.rawlog = ${_loop}\nstep_detection.min_peak_mps2 = 14\n"
     "[run.gone]\ninput.rawlog = nowhere.rawlog\n")
spinpdr_cli_test(fit_steps_batch 0
                 "skipped: run gone: input.rawlog [^ ]*nowhere.rawlog does not exist.* loop +215 +0 +1(49\\.9[0-9]|50\\.00)  ground_truth +0.09[01].* loop_high +[0-9]+ +0 +1(49\\.9[0-9]|50\\.00)  ground_truth .* pooled +[0-9]+ +0 +[0-9.]+  sum .*INI lines \\(pooled over 2 runs\\).*k = 0\\.[0-9]+"
                 fit-steps ${_batch}/fit.ini --out ${_batch}/fit)
spinpdr_cli_test(merge_help 0 "Usage: spinpdr merge.*--out.*--move" merge --help)
spinpdr_cli_test(merge_no_summary 1 "spinpdr merge: error: /no/such/out/summary.json: cannot be read"
                 merge /no/such/out -o ${_batch}/never)

# spinpdr map: a floor plan built from MRPT's laser simplemap, and its usage errors.
set(_maps ${CMAKE_CURRENT_BINARY_DIR}/maps)
file(MAKE_DIRECTORY ${_maps})
set(_building /usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz)
spinpdr_cli_test(map_help 0 "Usage: spinpdr map .*SOURCE.*simplemap" map --help)
spinpdr_cli_test(map_building 0 "building.yaml: 1080 x 1220 cells of 0.05 m, x -29 .. 25 m"
                 map ${_building} -o ${_maps}/building.yaml)
set(SPINPDR_CLI_CLEAN ${CMAKE_CURRENT_BINARY_DIR}/new_map)
spinpdr_cli_test(map_creates_folders 0 "new_map/a/building.yaml: 1080 x 1220 cells"
                 map ${_building} -o ${SPINPDR_CLI_CLEAN}/a/building.yaml)
unset(SPINPDR_CLI_CLEAN)
spinpdr_cli_test(map_missing_source 1 "spinpdr map: error: /no/such/plan.gridmap.gz: no such map file"
                 map /no/such/plan.gridmap.gz -o ${_maps}/never.yaml)
spinpdr_cli_test(map_resolution_of_a_grid 2
                 "--resolution applies to simplemaps only; [^ ]* keeps its own cells run 'spinpdr map --help' for the options $"
                 map ${PROJECT_SOURCE_DIR}/share/maps/malaga-cs-fac-building.yaml --resolution 0.1
                 -o ${_maps}/never.yaml)
spinpdr_cli_test(map_over_its_source 1 "malaga-cs-fac-building.yaml: is the source map: not overwritten"
                 map ${PROJECT_SOURCE_DIR}/share/maps/malaga-cs-fac-building.yaml
                 -o ${PROJECT_SOURCE_DIR}/share/maps/malaga-cs-fac-building.yaml)
