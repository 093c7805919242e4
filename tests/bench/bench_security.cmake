footfall_add_bench(NAME bench_security SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_security.cpp LIBS footfall_runtime)
