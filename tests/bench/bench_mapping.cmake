# bench_mapping: the terrain mapper per stage on generated 512 x 512 frames (sim camera),
# at 1 cm and at 0.5 cm on the narrow path, against the straightforward PCL pipeline.
if(TARGET footfall_sim_camera AND TARGET footfall_mapping)
  footfall_add_bench(NAME bench_mapping SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_mapping.cpp
    LIBS footfall_mapping footfall_sim_camera ${PCL_LIBRARIES})
  target_include_directories(bench_mapping PRIVATE ${PCL_INCLUDE_DIRS}
    ${PROJECT_SOURCE_DIR}/tests/mapping)
  target_compile_definitions(bench_mapping PRIVATE ${PCL_DEFINITIONS})
else()
  message(STATUS "bench_mapping: skipped (needs footfall_sim_camera: FOOTFALL_WITH_SIM=ON)")
endif()
