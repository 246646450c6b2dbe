spinpdr_add_module(config
  SOURCES
    src/ini.cpp
    src/section.cpp)
