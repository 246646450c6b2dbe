find_package(Threads REQUIRED)
spinpdr_add_module(report
  SOURCES
    src/html.cpp
    src/report.cpp
    src/run_files.cpp
    src/tables.cpp
  PUBLIC_DEPS
    spinpdr::render
    nlohmann_json::nlohmann_json
  PRIVATE_DEPS
    spinpdr::io
    spinpdr::eval
    mrpt::system
    Threads::Threads)
