if(TARGET footfall_foxglove)
  footfall_add_bench(NAME bench_bridge SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_bridge.cpp LIBS footfall_foxglove)
endif()
