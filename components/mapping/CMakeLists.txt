# footfall_mapping: the terrain mapper of paper Sec. IV (depth frame -> steppable geometry).
# No middleware: Eigen, OpenCV (grid labelling, distance transform), OctoMap. PCL is used
# only by the `pcl` backend in pcl/ (its own library, footfall_mapping_pcl).
if(NOT OpenCV_FOUND)
  find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc)
endif()
if(NOT octomap_FOUND)
  find_package(octomap REQUIRED)
endif()

add_library(footfall_mapping STATIC
  src/crop.cpp
  src/depth_frame.cpp
  src/depth_to_points.cpp
  src/empty_map.cpp
  src/map_output.cpp
  src/mapper_options.cpp
  src/octree_builder.cpp
  src/plane_segmenter.cpp
  src/point_cloud_packing.cpp
  src/pose_interpolation.cpp
  src/pose_jump_check.cpp
  src/region_splitter.cpp
  src/step_edges.cpp
  src/terrain_grid_builder.cpp
  src/terrain_mapper.cpp
  src/voxel_downsampler.cpp)
target_include_directories(footfall_mapping PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${OpenCV_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(footfall_mapping PUBLIC footfall_terrain Eigen3::Eigen
  opencv_core opencv_imgproc octomap octomath)
add_subdirectory(pcl)
