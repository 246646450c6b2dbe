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
  # Named, because whatever links the instrumented static libraries needs them too (the
  # install test's build of examples/ against the installed package).
  set(SPINPDR_SANITIZE_COMPILE_OPTIONS -fsanitize=${SPINPDR_SANITIZE} -fno-omit-frame-pointer
                                       -fno-sanitize-recover=all -g)
  set(SPINPDR_SANITIZE_LINK_OPTIONS -fsanitize=${SPINPDR_SANITIZE})
  add_compile_options(${SPINPDR_SANITIZE_COMPILE_OPTIONS})
  add_link_options(${SPINPDR_SANITIZE_LINK_OPTIONS})
endif()
