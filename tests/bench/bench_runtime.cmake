footfall_add_bench(NAME bench_runtime SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_runtime.cpp LIBS footfall_runtime)
