# Message <-> Eigen conversions shared by the component adapters (header only).
add_library(footfall_msg_conversion INTERFACE)
target_include_directories(footfall_msg_conversion INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_msg_conversion INTERFACE footfall_msgs Eigen3::Eigen)

# sensor_msgs/PointCloud2 <-> pcl::PointCloud<pcl::PointXYZ> (needs PCL: the mapping area).
if(FOOTFALL_WITH_MAPPING)
  add_library(footfall_msg_conversion_pcl STATIC src/point_cloud.cpp)
  target_include_directories(footfall_msg_conversion_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(footfall_msg_conversion_pcl PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(footfall_msg_conversion_pcl PUBLIC footfall_msg_conversion ${PCL_LIBRARIES} PRIVATE fmt::fmt)
endif()
