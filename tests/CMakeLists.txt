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
  io/test_text_files.cpp)
target_link_libraries(test_io PRIVATE spinpdr_test_support GTest::gtest_main)
target_compile_definitions(test_io PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_io)
gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60)

add_executable(test_config config/test_ini.cpp)
target_link_libraries(test_config PRIVATE spinpdr::config spinpdr_test_support GTest::gtest_main)
spinpdr_warnings(test_config)
gtest_discover_tests(test_config DISCOVERY_TIMEOUT 60)

add_executable(test_sim
  sim/sim_test_util.cpp
  sim/test_sim_math.cpp
  sim/test_sim_path.cpp
  sim/test_sim_physics.cpp
  sim/test_sim_sensors.cpp
  sim/test_sim_steps.cpp
  sim/test_sim_outputs.cpp
  sim/test_sim_floorplan.cpp
  sim/test_sim_scenario.cpp)
target_link_libraries(test_sim PRIVATE spinpdr::sim spinpdr_test_support GTest::gtest_main)
target_compile_definitions(test_sim PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_sim)
gtest_discover_tests(test_sim DISCOVERY_TIMEOUT 60)

add_subdirectory(tools)
add_subdirectory(cli)
