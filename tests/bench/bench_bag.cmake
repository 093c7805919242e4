footfall_add_bench(NAME bench_bag SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_bag.cpp LIBS footfall_bag)
