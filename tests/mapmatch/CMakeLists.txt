add_executable(test_mapmatch
  test_grid.cpp
  test_map_build.cpp
  test_map_file.cpp
  test_particle_filter.cpp
  test_step_bound.cpp
  test_modes.cpp
  test_particle_stage.cpp
  office_study.cpp
  test_office_floorplan.cpp)
target_link_libraries(test_mapmatch PRIVATE spinpdr::mapmatch spinpdr::pipeline spinpdr::study
                                            spinpdr_test_support GTest::gtest_main)
target_compile_definitions(test_mapmatch PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_mapmatch)
gtest_discover_tests(test_mapmatch DISCOVERY_TIMEOUT 60)
