# Converts the shared Xsens chest recordings to rawlogs for the demo and the tests until the
# importers exist (see rawlogs/README.md).
add_executable(xsens_to_rawlog xsens_to_rawlog.cpp)
target_link_libraries(xsens_to_rawlog PRIVATE spinpdr::io)
spinpdr_warnings(xsens_to_rawlog)
