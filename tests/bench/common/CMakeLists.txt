add_library(footfall_bench_report STATIC bench_report.cpp)
target_include_directories(footfall_bench_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(footfall_bench_report PUBLIC fmt::fmt nlohmann_json::nlohmann_json)
