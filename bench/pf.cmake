# The particle filter's benchmark and its office_floorplan study (docs/particle-filter.md).
add_executable(pf_bench pf_bench.cpp)
target_link_libraries(pf_bench PRIVATE spinpdr::mapmatch)
spinpdr_warnings(pf_bench)

add_executable(pf_study pf_study.cpp ${PROJECT_SOURCE_DIR}/tests/mapmatch/office_study.cpp)
target_include_directories(pf_study PRIVATE ${PROJECT_SOURCE_DIR}/tests/mapmatch)
target_link_libraries(pf_study PRIVATE spinpdr::study)
target_compile_definitions(pf_study PRIVATE SPINPDR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
spinpdr_warnings(pf_study)

# Where the filter's particles die on one walk, by the map's cell classes (issue 24, item 2).
add_executable(pf_deaths pf_deaths.cpp)
target_link_libraries(pf_deaths PRIVATE spinpdr::mapmatch spinpdr::io)
spinpdr_warnings(pf_deaths)
