add_executable(test_render test_ticks.cpp test_figures.cpp test_palette.cpp test_heading_figures.cpp)
target_link_libraries(test_render PRIVATE spinpdr::render spinpdr_test_support GTest::gtest_main)
spinpdr_warnings(test_render)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60)
