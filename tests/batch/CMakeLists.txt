add_executable(test_batch
  batch_test_util.cpp
  test_batch_config.cpp
  test_batch_run.cpp
  test_batch_cli.cpp
  test_batch_skip.cpp
  test_real_configs.cpp
  test_typos.cpp)
target_link_libraries(test_batch PRIVATE spinpdr::batch spinpdr::sim spinpdr::study spinpdr_test_support
                                         GTest::gtest_main)
# The signal test drives the real command line.
target_compile_definitions(test_batch PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              SPINPDR_EXE="$<TARGET_FILE:spinpdr>")
add_dependencies(test_batch spinpdr)
spinpdr_warnings(test_batch)
gtest_discover_tests(test_batch DISCOVERY_TIMEOUT 60)
