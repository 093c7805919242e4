# bench_planning: planning time, success rate and step safety of the footstep planner core
# over seeded stepping-stone and narrow-path maps (docs/planning.md).
footfall_add_bench(NAME bench_planning SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_planning.cpp
                   LIBS footfall_planning footfall_terrain)
target_include_directories(bench_planning PRIVATE ${PROJECT_SOURCE_DIR}/tests/planning)
