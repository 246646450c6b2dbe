cmake_minimum_required(VERSION 3.22)
project(spinpdr VERSION 0.1.0 LANGUAGES CXX)

# MRPT 2.5's headers need C++17.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPINPDR_WERROR "Treat warnings in spinpdr's own code as errors" OFF)
option(SPINPDR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPINPDR_BUILD_BENCH "Build the benchmarks under bench/" ON)
# Sanitizer builds live in their own build directories (./spinpdr.sh test --full, fuzz): the
# normal Release build in build/ never sees these flags.
set(SPINPDR_SANITIZE "" CACHE STRING "Sanitizers for every spinpdr target, e.g. address,undefined")
option(SPINPDR_FUZZ "Build the libFuzzer targets under tests/fuzz (clang only)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Every third-party dependency is found here, once. MRPT comes in per module through its
# imported targets, so its headers arrive as system includes and our -Wall -Wextra stays clean.
# The installed package finds the same list (cmake/spinpdrConfig.cmake.in).
set(SPINPDR_MRPT_MODULES mrpt-system mrpt-io mrpt-img mrpt-serialization mrpt-config mrpt-math
                         mrpt-poses mrpt-obs mrpt-maps mrpt-bayes)
foreach(_mrpt_module IN LISTS SPINPDR_MRPT_MODULES)
  find_package(${_mrpt_module} REQUIRED)
endforeach()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
# Debian ships GeographicLib with a find module only (no config package, no imported target).
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
if(NOT TARGET GeographicLib::GeographicLib)
  add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
  target_include_directories(GeographicLib::GeographicLib SYSTEM INTERFACE
                             ${GeographicLib_INCLUDE_DIRS})
  target_link_libraries(GeographicLib::GeographicLib INTERFACE ${GeographicLib_LIBRARIES})
endif()
include(cmake/SpinpdrOpenCV.cmake)

include(cmake/SpinpdrModule.cmake)
include(cmake/SpinpdrSanitize.cmake)

add_subdirectory(modules)
add_subdirectory(app/spinpdr)
include(cmake/SpinpdrInstall.cmake)

if(SPINPDR_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPINPDR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SPINPDR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
