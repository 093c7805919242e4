# Small helpers so every area declares its tests and benchmarks the same way.

# footfall_add_gtest(NAME <name> SOURCES <files...> LIBS <targets...> [TIMEOUT <s>] [LABELS <l...>])
# One GoogleTest executable; each TEST becomes its own CTest test (gtest_discover_tests),
# so a failure names the case and one hanging case cannot hide the others.
function(footfall_add_gtest)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    FOOTFALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FOOTFALL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${T_NAME}
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
endfunction()

# footfall_add_bench(NAME bench_<area> SOURCES <files...> LIBS <targets...>)
# A benchmark executable: prints a table, writes JSON with --json FILE (bench_report.hpp).
function(footfall_add_bench)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} footfall_bench_report)
  target_compile_definitions(${B_NAME} PRIVATE FOOTFALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
