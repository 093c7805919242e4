# Message <-> Eigen conversions shared by the component adapters (header only).
add_library(footfall_msg_conversion INTERFACE)
target_include_directories(footfall_msg_conversion INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_msg_conversion INTERFACE footfall_msgs Eigen3::Eigen)
