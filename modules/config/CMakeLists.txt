spinpdr_add_module(config
  SOURCES
    src/ini.cpp
    src/section.cpp
    src/shown_text.cpp)
