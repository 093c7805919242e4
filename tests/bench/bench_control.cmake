# bench_control: compute time of one control tick and its parts, and of a mid-swing replan.
footfall_add_bench(NAME bench_control SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_control.cpp
  LIBS footfall_control)
target_include_directories(bench_control PRIVATE ${PROJECT_SOURCE_DIR}/tests/control)
if(FOOTFALL_WITH_SIM AND TARGET footfall_sim)
  # Also time ticks on the MuJoCo biped's own sensor readings while it walks.
  target_link_libraries(bench_control PRIVATE footfall_sim)
  target_compile_definitions(bench_control PRIVATE FOOTFALL_BENCH_WITH_SIM=1)
endif()
