add_executable(bench_reader bench_reader.cpp)
target_link_libraries(bench_reader PRIVATE spinpdr::io mrpt::io mrpt::serialization)
spinpdr_warnings(bench_reader)
