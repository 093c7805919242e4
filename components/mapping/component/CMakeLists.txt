# The mapping family's component: terrain_mapper (vision host), and the TerrainMap message
# conversion it shares with the planner's component.
add_library(footfall_map_conversion STATIC map_conversion.cpp)
target_include_directories(footfall_map_conversion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(footfall_map_conversion PUBLIC footfall_mapping footfall_msg_conversion)

# /terrain/points through pcl::PointCloud (the mapper's alone: the planner links no PCL).
add_library(footfall_points_to_msg STATIC points_to_msg.cpp)
target_include_directories(footfall_points_to_msg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(footfall_points_to_msg SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(footfall_points_to_msg PUBLIC footfall_mapping_pcl footfall_msg_conversion_pcl)

add_library(footfall_mapping_components SHARED terrain_mapper_component.cpp)
target_link_libraries(footfall_mapping_components PRIVATE footfall_runtime footfall_map_conversion
  footfall_points_to_msg footfall_mapping_pcl)
