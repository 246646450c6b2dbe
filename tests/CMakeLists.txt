include(GoogleTest)

add_library(spinpdr_test_support STATIC support/test_support.cpp)
target_include_directories(spinpdr_test_support PUBLIC support)
target_link_libraries(spinpdr_test_support PUBLIC spinpdr::io GTest::gtest)
target_compile_definitions(spinpdr_test_support PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(spinpdr_test_support)

# One executable per module keeps MRPT's start-up cost (about 0.2 s a process) paid once per
# module rather than once per test file.
add_executable(test_io
  io/test_rawlog_reader.cpp
  io/test_rawlog_writer.cpp
  io/test_rawlog_info.cpp
  io/test_rawlog_edit_interop.cpp
  io/test_demo_rawlog.cpp
  io/test_text_files.cpp
  io/test_length_guard.cpp)
target_link_libraries(test_io PRIVATE spinpdr_test_support GTest::gtest_main)
target_compile_definitions(test_io PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_io)
gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60)

# Replaces the global operator new to count allocations: an executable of its own.
add_executable(test_io_alloc io/test_partial_reads.cpp)
target_link_libraries(test_io_alloc PRIVATE spinpdr_test_support GTest::gtest_main)
spinpdr_warnings(test_io_alloc)
gtest_discover_tests(test_io_alloc DISCOVERY_TIMEOUT 60)

add_executable(test_core core/test_angles.cpp core/test_atomic_file.cpp)
target_link_libraries(test_core PRIVATE spinpdr::core spinpdr_test_support GTest::gtest_main)
spinpdr_warnings(test_core)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)

add_executable(test_config config/test_ini.cpp config/test_key_recorder.cpp config/test_shown_text.cpp)
target_link_libraries(test_config PRIVATE spinpdr::config spinpdr_test_support GTest::gtest_main)
spinpdr_warnings(test_config)
gtest_discover_tests(test_config DISCOVERY_TIMEOUT 60)

add_executable(test_pdr
  pdr/test_biquad.cpp
  pdr/test_gyro_heading.cpp
  pdr/test_marg.cpp
  pdr/test_heading.cpp
  pdr/test_heuristic.cpp
  pdr/test_grid.cpp
  pdr/test_live.cpp
  pdr/test_mounting.cpp
  pdr/test_step_detector.cpp
  pdr/test_spincal3d.cpp
  pdr/test_fused.cpp
  pdr/test_smoothed.cpp
  pdr/test_turn_check.cpp
  pdr/test_gravity_axis.cpp
  pdr/test_edge_steps.cpp
  pdr/test_floor_detector.cpp)
target_link_libraries(test_pdr PRIVATE spinpdr::pdr spinpdr_test_support GTest::gtest_main)
spinpdr_warnings(test_pdr)
gtest_discover_tests(test_pdr DISCOVERY_TIMEOUT 60)

add_executable(test_stats stats/test_order.cpp)
target_link_libraries(test_stats PRIVATE spinpdr::stats GTest::gtest_main)
spinpdr_warnings(test_stats)
gtest_discover_tests(test_stats DISCOVERY_TIMEOUT 60)

add_executable(test_eval eval/test_metrics.cpp eval/test_run_metrics.cpp)
target_link_libraries(test_eval PRIVATE spinpdr::eval spinpdr_test_support GTest::gtest_main)
target_compile_definitions(test_eval PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_eval)
gtest_discover_tests(test_eval DISCOVERY_TIMEOUT 60)

add_executable(test_pipeline pipeline/test_run.cpp pipeline/test_real_steps.cpp
                             pipeline/test_sim_study.cpp pipeline/test_step_fit.cpp
  pipeline/test_real_ipin.cpp pipeline/test_sample_checks.cpp pipeline/test_truth_heading.cpp
  pipeline/test_streaming.cpp pipeline/test_prefetch.cpp pipeline/test_closed_walk.cpp
  pipeline/test_walk_warnings.cpp pipeline/test_start_stop.cpp pipeline/test_floors.cpp
  pipeline/test_field_check.cpp)
target_link_libraries(test_pipeline PRIVATE spinpdr::pipeline spinpdr::study spinpdr_test_support
                                            GTest::gtest_main)
target_compile_definitions(test_pipeline PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_pipeline)
gtest_discover_tests(test_pipeline DISCOVERY_TIMEOUT 60)

add_executable(test_magcal
  magcal/test_ellipse_fit.cpp
  magcal/test_ellipsoid_fit.cpp
  magcal/test_spin_detection.cpp
  magcal/test_spin_calibration.cpp
  magcal/test_motion_window.cpp)
target_link_libraries(test_magcal PRIVATE spinpdr::magcal GTest::gtest_main)
spinpdr_warnings(test_magcal)
gtest_discover_tests(test_magcal DISCOVERY_TIMEOUT 60)

add_executable(test_import
  import/import_test_util.cpp
  import/test_import_common.cpp
  import/test_import_csv.cpp
  import/test_import_xsens.cpp
  import/test_import_oxford.cpp
  import/test_import_ipin.cpp
  import/test_import_ipin_pressure.cpp
  import/test_import_run.cpp
  import/test_import_shared.cpp)
target_link_libraries(test_import PRIVATE spinpdr::io spinpdr::config spinpdr_test_support
                                          GTest::gtest_main)
target_compile_definitions(test_import PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_import)
gtest_discover_tests(test_import DISCOVERY_TIMEOUT 60)

add_executable(test_sim
  sim/sim_test_util.cpp
  sim/test_sim_math.cpp
  sim/test_sim_path.cpp
  sim/test_sim_physics.cpp
  sim/test_sim_sensors.cpp
  sim/test_sim_steps.cpp
  sim/test_sim_outputs.cpp
  sim/test_sim_floorplan.cpp
  sim/test_sim_scenario.cpp
  sim/test_sim_turns.cpp)
target_link_libraries(test_sim PRIVATE spinpdr::sim spinpdr::study spinpdr_test_support
                               GTest::gtest_main)
target_compile_definitions(test_sim PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_sim)
gtest_discover_tests(test_sim DISCOVERY_TIMEOUT 60)

# The INI key reference: docs/ini-reference.md against every loader, with its meanings.
add_executable(test_reference reference/test_ini_reference.cpp)
target_link_libraries(test_reference PRIVATE spinpdr::reference spinpdr::pipeline spinpdr::render
                                             spinpdr::sim GTest::gtest_main)
target_compile_definitions(test_reference PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_reference)
gtest_discover_tests(test_reference DISCOVERY_TIMEOUT 60)

add_subdirectory(batch)
add_subdirectory(cli)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(mapmatch)
add_subdirectory(badinput)

# The installed package as another CMake project meets it: `cmake --install` of this build
# into a folder of its own, then examples/pdr_basic built against it and run.
string(JOIN " " _sanitize_cxx_flags ${SPINPDR_SANITIZE_COMPILE_OPTIONS})
string(JOIN " " _sanitize_linker_flags ${SPINPDR_SANITIZE_LINK_OPTIONS})
add_test(NAME install.example_builds_against_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/example_builds.sh
                 --build-dir=${PROJECT_BINARY_DIR} --source-dir=${PROJECT_SOURCE_DIR}
                 --work-dir=${CMAKE_CURRENT_BINARY_DIR}/install_example
                 "--generator=${CMAKE_GENERATOR}" --make-program=${CMAKE_MAKE_PROGRAM}
                 --compiler=${CMAKE_CXX_COMPILER} --config=$<CONFIG>
                 "--cxx-flags=${_sanitize_cxx_flags}" "--linker-flags=${_sanitize_linker_flags}"
                 --werror=${SPINPDR_WERROR})
# Two CMake configures and one compile against MRPT's headers: about half a minute alone.
set_tests_properties(install.example_builds_against_package PROPERTIES TIMEOUT 300
                     LABELS install)
