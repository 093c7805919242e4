footfall_add_bench(NAME bench_sim SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_sim.cpp LIBS footfall_sim)
