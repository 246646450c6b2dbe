# The particle filter's benchmark and its office_floorplan study (docs/particle-filter.md).
spinpdr_bench(pf_bench LIBS spinpdr::mapmatch)
spinpdr_bench(pf_study SOURCE_DIR LIBS spinpdr::study
              EXTRA ${PROJECT_SOURCE_DIR}/tests/mapmatch/office_study.cpp)
target_include_directories(pf_study PRIVATE ${PROJECT_SOURCE_DIR}/tests/mapmatch)
# Where the filter's particles die on one walk, by the map's cell classes (issue 24, item 2).
spinpdr_bench(pf_deaths LIBS spinpdr::mapmatch spinpdr::io)
# The filter's two heaviest modes on one run against the truth: where a true mode was lost.
spinpdr_bench(pf_modes LIBS spinpdr::eval spinpdr::io)
# The PDR's step lengths against the walker's, by the true step's length.
spinpdr_bench(pf_steps LIBS spinpdr::io)
