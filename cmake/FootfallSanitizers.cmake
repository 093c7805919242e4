# Sanitizer and fuzzing builds (docs/hardening.md). Included before any target is made, so
# every object of the tree, component libraries and tests alike, is instrumented the same
# way: a sanitizer sees a bad access only in code it instrumented.
#
#   FOOTFALL_SANITIZER=address,undefined   AddressSanitizer + UndefinedBehaviorSanitizer
#   FOOTFALL_SANITIZER=thread              ThreadSanitizer
#   FOOTFALL_FUZZ=ON                       libFuzzer targets under tests/fuzz (clang only),
#                                          themselves built with ASan + UBSan
#
# Third-party libraries (Fast DDS, MuJoCo, PCL) come from Debian uninstrumented; what their
# threads do is only seen through the interceptors (tests/sanitizers/*.supp say what that
# costs).
set(FOOTFALL_SANITIZER "" CACHE STRING "Sanitizers for every target: '', 'address,undefined' or 'thread'")
set_property(CACHE FOOTFALL_SANITIZER PROPERTY STRINGS "" "address,undefined" "thread")
option(FOOTFALL_FUZZ "libFuzzer targets in tests/fuzz (needs clang; implies ASan + UBSan)" OFF)
# Sanitized code runs 2-15 times slower: CTest timeouts are multiplied by this.
set(FOOTFALL_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on every test's CTest timeout")

if(FOOTFALL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FOOTFALL_FUZZ needs clang (libFuzzer): configure with "
      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang, or the 'fuzz' preset; "
      "this compiler is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(FOOTFALL_SANITIZER STREQUAL "")
    set(FOOTFALL_SANITIZER "address,undefined" CACHE STRING "" FORCE)
  elseif(NOT FOOTFALL_SANITIZER STREQUAL "address,undefined")
    message(FATAL_ERROR "FOOTFALL_FUZZ runs its targets under address,undefined; "
      "FOOTFALL_SANITIZER is '${FOOTFALL_SANITIZER}'")
  endif()
  # Coverage feedback for libFuzzer in every library the targets reach; the targets
  # themselves link -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(FOOTFALL_SANITIZER STREQUAL "address,undefined")
  # -fno-sanitize-recover: undefined behaviour fails the test instead of printing and going
  set(_ff_san -fsanitize=address,undefined -fno-sanitize-recover=undefined
              -fno-omit-frame-pointer)
  # Eigen stops trusting malloc's 16-byte alignment under AddressSanitizer and offsets its
  # aligned blocks by hand, but Debian's PCL (uninstrumented) frees point clouds it
  # destroys with plain free(): a cloud whose points this tree allocated is then a bad-free
  # inside libpcl_io (test_components' pcl backend case). glibc's and ASan's malloc both
  # return 16-byte aligned blocks, so the tree keeps PCL's assumption. Seen with g++ (the
  # asan preset); the clang fuzz build is left as it was, where the free was not seen.
  if(NOT FOOTFALL_FUZZ)
    add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
elseif(FOOTFALL_SANITIZER STREQUAL "thread")
  set(_ff_san -fsanitize=thread -fno-omit-frame-pointer)
  # tests/sanitizers/tsan.supp, compiled into every test executable as
  # __tsan_default_suppressions(): gtest_discover_tests runs each executable at build time,
  # where the test preset's TSAN_OPTIONS do not reach, and an uninstrumented library's
  # report at load (OpenNI2, under PCL's io) would fail the build.
  file(STRINGS ${PROJECT_SOURCE_DIR}/tests/sanitizers/tsan.supp _ff_supp REGEX "^[a-z_]+:")
  list(JOIN _ff_supp "\\n" _ff_supp_text)
  file(WRITE ${CMAKE_BINARY_DIR}/tsan_default_suppressions.cpp.in
    "// Generated from tests/sanitizers/tsan.supp by cmake/FootfallSanitizers.cmake.\n"
    "extern \"C\" const char* __tsan_default_suppressions() { return \"${_ff_supp_text}\\n\"; }\n")
  configure_file(${CMAKE_BINARY_DIR}/tsan_default_suppressions.cpp.in
                 ${CMAKE_BINARY_DIR}/tsan_default_suppressions.cpp COPYONLY)
  set(FOOTFALL_TSAN_DEFAULTS_SOURCE ${CMAKE_BINARY_DIR}/tsan_default_suppressions.cpp)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/sanitizers/tsan.supp)
elseif(NOT FOOTFALL_SANITIZER STREQUAL "")
  message(FATAL_ERROR "FOOTFALL_SANITIZER must be '', 'address,undefined' or 'thread', "
    "not '${FOOTFALL_SANITIZER}'")
endif()
if(DEFINED _ff_san)
  add_compile_options(${_ff_san})
  add_link_options(${_ff_san})
  message(STATUS "footfall: sanitizers ${FOOTFALL_SANITIZER}, test timeouts x${FOOTFALL_TEST_TIMEOUT_SCALE}")
endif()
