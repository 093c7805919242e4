# The mapping family's component: terrain_mapper (vision host), and the TerrainMap message
# conversion it shares with the planner's component.
add_library(footfall_map_conversion STATIC map_conversion.cpp)
target_include_directories(footfall_map_conversion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(footfall_map_conversion PUBLIC footfall_mapping footfall_msg_conversion)

add_library(footfall_mapping_components SHARED terrain_mapper_component.cpp)
target_link_libraries(footfall_mapping_components PRIVATE footfall_runtime footfall_map_conversion)
