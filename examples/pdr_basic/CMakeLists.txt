# Built against an installed spinpdr, never from the source tree: see examples/README.md.
cmake_minimum_required(VERSION 3.22)
project(pdr_basic LANGUAGES CXX)

find_package(spinpdr REQUIRED)

add_executable(pdr_basic main.cpp)
target_link_libraries(pdr_basic PRIVATE spinpdr::pdr)
target_compile_options(pdr_basic PRIVATE -Wall -Wextra)
