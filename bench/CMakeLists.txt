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

add_executable(batch_bench batch_bench.cpp)
target_link_libraries(batch_bench PRIVATE spinpdr::batch spinpdr::sim)
target_compile_definitions(batch_bench PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(batch_bench)

add_executable(real_accuracy real_accuracy.cpp)
target_link_libraries(real_accuracy PRIVATE spinpdr::batch spinpdr::eval)
target_compile_definitions(real_accuracy PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(real_accuracy)
