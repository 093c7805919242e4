# footfall_mapping_pcl: the terrain mapper's `pcl` backend (PclTerrainMapper: pcl::CropBox,
# pcl::VoxelGrid, pcl::SACSegmentation, pcl::EuclideanClusterExtraction into the same
# TerrainMap as native) and PointSet <-> pcl::PointCloud / .pcd. PCL headers are included
# by the two .cpp files only; the public headers forward-declare what they name.
add_library(footfall_mapping_pcl STATIC src/pcl_terrain_mapper.cpp src/pcl_cloud.cpp)
target_include_directories(footfall_mapping_pcl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(footfall_mapping_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(footfall_mapping_pcl PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(footfall_mapping_pcl PUBLIC footfall_mapping ${PCL_LIBRARIES})
