# The INI key reference (docs/ini-reference.md, `spinpdr keys`): every key of every INI kind,
# recorded from the loaders themselves, so that defaults and ranges are the code's.
spinpdr_add_module(reference
  SOURCES
    src/ini_reference.cpp
    src/meanings.cpp
    src/meanings_run.cpp
    src/meanings_other.cpp
  PUBLIC_DEPS
    spinpdr::config
  PRIVATE_DEPS
    spinpdr::core
    spinpdr::io
    spinpdr::pipeline
    spinpdr::batch
    spinpdr::render
    spinpdr::sim
    spinpdr::mapmatch)
