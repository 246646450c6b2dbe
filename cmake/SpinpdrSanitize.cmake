# SPINPDR_SANITIZE (e.g. "address,undefined") instruments every target built from here on:
# spinpdr's own code, not MRPT, OpenCV or the other system libraries it links to.
# SPINPDR_FUZZ adds libFuzzer's coverage instrumentation; the fuzz targets themselves link
# with -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
if(SPINPDR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SPINPDR_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(SPINPDR_SANITIZE STREQUAL "")
    set(SPINPDR_SANITIZE "address,undefined")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(NOT SPINPDR_SANITIZE STREQUAL "")
  # Frame pointers for readable stacks; UBSan findings abort instead of printing and going on,
  # so that a test or fuzz run fails on the first one.
  add_compile_options(-fsanitize=${SPINPDR_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=${SPINPDR_SANITIZE})
endif()
