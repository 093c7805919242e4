# bench_mapping: the terrain mapper per stage on generated 512 x 512 frames (sim camera),
# at 1 cm and at 0.5 cm on the narrow path, and both backends (native, pcl) on the same frames.
if(TARGET footfall_sim_camera AND TARGET footfall_mapping_pcl)
  footfall_add_bench(NAME bench_mapping SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_mapping.cpp
    LIBS footfall_mapping footfall_mapping_pcl footfall_sim_camera)
  target_include_directories(bench_mapping PRIVATE ${PROJECT_SOURCE_DIR}/tests/mapping)
else()
  message(STATUS "bench_mapping: skipped (needs footfall_sim_camera: FOOTFALL_WITH_SIM=ON)")
endif()
