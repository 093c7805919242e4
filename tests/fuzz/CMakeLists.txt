# Fuzz targets (docs/hardening.md). Each fuzz_<target>.cpp defines LLVMFuzzerTestOneInput
# and is built two ways:
#   FOOTFALL_FUZZ=ON (clang, the fuzz preset): fuzz_<target>, a libFuzzer executable that
#     scripts/run_fuzz.sh runs against corpus/<target>/;
#   FOOTFALL_BUILD_TESTS=ON (any compiler): test_fuzz_<target>, a GoogleTest case that feeds
#     every file of corpus/<target>/ and regressions/<target>/ (the crashes found, fixed)
#     through the same function, so the normal suite keeps them fixed.
# fuzz_make_seeds writes the binary seeds of the two CDR targets (see its header).
set(FUZZ_TARGETS launch_config scenario cdr_decoder message_validators)

function(footfall_fuzz_libs target out)
  if(target STREQUAL "launch_config" OR target STREQUAL "cdr_decoder")
    set(${out} footfall_runtime PARENT_SCOPE)
  elseif(target STREQUAL "scenario")
    set(${out} footfall_sim PARENT_SCOPE)
  else()
    set(${out} footfall_runtime footfall_map_conversion footfall_msg_conversion_pcl footfall_sim_camera PARENT_SCOPE)
  endif()
endfunction()

# The validators' target composes the component libraries by hand (loaded at run time).
function(footfall_fuzz_setup exe target)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(target STREQUAL "message_validators")
    target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/components/sim/component)
    target_include_directories(${exe} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_compile_definitions(${exe} PRIVATE FOOTFALL_BINARY_DIR="${PROJECT_BINARY_DIR}")
    add_dependencies(${exe} footfall_mapping_components footfall_planning_components footfall_control_components)
  endif()
endfunction()

if(FOOTFALL_FUZZ)
  add_custom_target(fuzz_targets)
  foreach(t ${FUZZ_TARGETS})
    footfall_fuzz_libs(${t} libs)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${libs})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    footfall_fuzz_setup(fuzz_${t} ${t})
    add_dependencies(fuzz_targets fuzz_${t})
  endforeach()
endif()

if(FOOTFALL_BUILD_TESTS)
  foreach(t ${FUZZ_TARGETS})
    footfall_fuzz_libs(${t} libs)
    string(REPLACE "_" ";" words ${t})
    set(suite "Fuzz")
    foreach(w ${words})
      string(SUBSTRING ${w} 0 1 first)
      string(TOUPPER ${first} first)
      string(SUBSTRING ${w} 1 -1 rest)
      string(APPEND suite "${first}${rest}")
    endforeach()
    footfall_add_gtest(NAME test_fuzz_${t} SOURCES fuzz_${t}.cpp fuzz_corpus_test.cpp LIBS ${libs} TIMEOUT 300)
    target_compile_definitions(test_fuzz_${t} PRIVATE FUZZ_SUITE=${suite}
      FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}"
      FUZZ_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}")
    footfall_fuzz_setup(test_fuzz_${t} ${t})
  endforeach()
  add_executable(fuzz_make_seeds fuzz_make_seeds.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE footfall_runtime)
endif()
