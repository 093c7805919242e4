# bench_soak needs the whole graph (every family) and the scenario runner's launch arguments.
footfall_add_bench(NAME bench_soak SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_soak.cpp
  LIBS footfall_scenario_runner footfall_runtime)
add_dependencies(bench_soak footfall_sim_components footfall_mapping_components footfall_planning_components
  footfall_control_components)
