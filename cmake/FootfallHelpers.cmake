# Small helpers so every area declares its tests and benchmarks the same way.

# footfall_add_gtest(NAME <name> SOURCES <files...> LIBS <targets...> [TIMEOUT <s>] [LABELS <l...>])
# One GoogleTest executable; each TEST becomes its own CTest test (gtest_discover_tests),
# so a failure names the case and one hanging case cannot hide the others. Every case is
# also labelled with its area (the folder under tests/), so `ctest -L runtime` picks an area,
# and target tests_<area> builds it.
function(footfall_add_gtest)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  # Sanitizer builds run slower (FootfallSanitizers.cmake).
  math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${FOOTFALL_TEST_TIMEOUT_SCALE}")
  get_filename_component(area ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  list(APPEND T_LABELS ${area})
  list(REMOVE_DUPLICATES T_LABELS)
  # tests_<area> builds one area's tests and what they load (the tsan build preset).
  if(NOT TARGET tests_${area})
    add_custom_target(tests_${area})
  endif()
  add_dependencies(tests_${area} ${T_NAME})
  add_executable(${T_NAME} ${T_SOURCES} ${FOOTFALL_TSAN_DEFAULTS_SOURCE})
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

# footfall_install_core(<target> EXPORT_NAME <name>)
# Puts a library of the tree into the footfall package as footfall::<name>: installed (a
# static core into lib/), its include folders that lie in the tree installed into include/
# and seen by the build tree only, include/ seen by the installed package instead.
# Works on a target of any folder, so each family's CMakeLists stays as it is.
function(footfall_install_core target)
  cmake_parse_arguments(C "" "EXPORT_NAME" "" ${ARGN})
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(wrapped "")
  foreach(d IN LISTS dirs)
    string(FIND "${d}" "${PROJECT_SOURCE_DIR}/" in_source)
    string(FIND "${d}" "${PROJECT_BINARY_DIR}/" in_build)
    if(d MATCHES "^\\$<")
      list(APPEND wrapped "${d}")
    elseif(in_source EQUAL 0 OR in_build EQUAL 0)
      list(APPEND wrapped "$<BUILD_INTERFACE:${d}>")
      install(DIRECTORY ${d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    elseif(d)
      list(APPEND wrapped "${d}")
    endif()
  endforeach()
  list(APPEND wrapped "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${wrapped}" EXPORT_NAME ${C_EXPORT_NAME})
  install(TARGETS ${target} EXPORT footfallTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# footfall_install_components(<target>)
# Installs a component library where the installed container looks first
# (<prefix>/lib/footfall/components), able to find libfootfall_runtime.so two folders up.
function(footfall_install_components target)
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${target} LIBRARY DESTINATION ${FOOTFALL_INSTALL_COMPONENTDIR})
endfunction()
