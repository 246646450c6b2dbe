# Accuracy studies shared by the benchmark executables that print the README's tables and by
# the tests that hold those figures to their goals.
spinpdr_add_module(study
  SOURCES
    src/loo.cpp
    src/sim_study.cpp
    src/simulation.cpp
    src/study.cpp
    src/waypoint_table.cpp
  PUBLIC_DEPS
    spinpdr::io
    spinpdr::pipeline
    spinpdr::sim
    nlohmann_json::nlohmann_json)
