# Batches of runs: the batch INI, the thread pool that runs them, the summaries and the merge
# of sharded outputs.
find_package(Threads REQUIRED)
spinpdr_add_module(batch
  SOURCES
    src/batch_config.cpp
    src/batch_run.cpp
    src/summary.cpp
    src/merge.cpp
  PUBLIC_DEPS
    spinpdr::config
    spinpdr::pipeline
    spinpdr::render
    nlohmann_json::nlohmann_json
  PRIVATE_DEPS
    spinpdr::io
    spinpdr::mapmatch
    spinpdr::report
    Threads::Threads)
