add_executable(test_report report_fixture.cpp test_report.cpp test_diagnostics.cpp
                           test_report_browser.cpp test_run_files.cpp)
# test_run_files.cpp tests the module's private readers.
target_include_directories(test_report PRIVATE ${PROJECT_SOURCE_DIR}/modules/report/src)
target_link_libraries(test_report PRIVATE spinpdr::report spinpdr::pipeline spinpdr_test_support
                                          mrpt::system GTest::gtest_main)
target_compile_definitions(test_report PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(test_report)
gtest_discover_tests(test_report DISCOVERY_TIMEOUT 60)

# spinpdr report on the command line: usage errors exit 2, bad [render] INIs exit 1 naming
# file and line.
# spinpdr_cli_test (tests/cli) reads _expect from the calling scope.
set(_expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake)
set(_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${_out}/empty)
file(WRITE ${_out}/bad_render.ini "[render]\nwidth_px = 800\nheigth_px = 600\n")
file(WRITE ${_out}/bad_section.ini "[rendr]\nwidth_px = 800\n")
spinpdr_cli_test(report_help 0 "Usage: spinpdr report.*--config" report --help)
spinpdr_cli_test(report_missing_dir 2 "Directory does not exist: /no/such/out" report /no/such/out)
spinpdr_cli_test(report_bad_key 1 "bad_render.ini:3: .*heigth_px.*height_px"
                 report ${_out}/empty --config ${_out}/bad_render.ini)
spinpdr_cli_test(report_bad_section 1 "bad_section.ini:1: .*rendr.*render"
                 report ${_out}/empty --config ${_out}/bad_section.ini)
spinpdr_cli_test(report_empty_dir 0 "report.html: 0 run\\(s\\), 0 failed, 0 figure" report ${_out}/empty)
