add_executable(bench_reader bench_reader.cpp)
target_link_libraries(bench_reader PRIVATE spinpdr::io mrpt::io mrpt::serialization)
spinpdr_warnings(bench_reader)

add_executable(step_counts step_counts.cpp)
target_link_libraries(step_counts PRIVATE spinpdr::study)
target_compile_definitions(step_counts PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(step_counts)

add_executable(sim_study sim_study.cpp)
target_link_libraries(sim_study PRIVATE spinpdr::study)
spinpdr_warnings(sim_study)

add_executable(ipin_closure ipin_closure.cpp)
target_link_libraries(ipin_closure PRIVATE spinpdr::study)
target_compile_definitions(ipin_closure PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(ipin_closure)

add_executable(ipin_loo ipin_loo.cpp)
target_link_libraries(ipin_loo PRIVATE spinpdr::study)
target_compile_definitions(ipin_loo PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(ipin_loo)

add_executable(bare_read_loop bare_read_loop.cpp)
target_link_libraries(bare_read_loop PRIVATE mrpt::io mrpt::serialization mrpt::obs)
spinpdr_warnings(bare_read_loop)

# Google Benchmark (Debian's libbenchmark-dev): per-sample cost of each heading algorithm.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_heading bench_heading.cpp)
  target_link_libraries(bench_heading PRIVATE spinpdr::pipeline benchmark::benchmark)
  spinpdr_warnings(bench_heading)
else()
  message(STATUS "Google Benchmark not found (libbenchmark-dev): bench_heading not built")
endif()
