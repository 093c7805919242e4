# Tests of the mapping core. The scene tests render frames with the sim's depth camera.
if(TARGET footfall_sim_camera)
  footfall_add_gtest(NAME terrain_mapper_test SOURCES terrain_mapper_test.cpp
    LIBS footfall_mapping footfall_sim_camera LABELS mapping)
endif()
footfall_add_gtest(NAME pose_interpolation_test SOURCES pose_interpolation_test.cpp
  LIBS footfall_mapping LABELS mapping)
footfall_add_gtest(NAME depth_to_points_test SOURCES depth_to_points_test.cpp
  LIBS footfall_mapping LABELS mapping)
footfall_add_gtest(NAME voxel_downsampler_test SOURCES voxel_downsampler_test.cpp
  LIBS footfall_mapping LABELS mapping)
footfall_add_gtest(NAME plane_segmenter_test SOURCES plane_segmenter_test.cpp
  LIBS footfall_mapping LABELS mapping)
footfall_add_gtest(NAME step_edges_test SOURCES step_edges_test.cpp
  LIBS footfall_mapping LABELS mapping)
footfall_add_gtest(NAME mapper_options_test SOURCES mapper_options_test.cpp
  LIBS footfall_mapping LABELS mapping)
footfall_add_gtest(NAME octree_builder_test SOURCES octree_builder_test.cpp
  LIBS footfall_mapping LABELS mapping)

# The `pcl` backend against native, PointSet <-> pcl::PointCloud and .pcd files.
if(TARGET footfall_mapping_pcl)
  footfall_add_gtest(NAME pcl_cloud_test SOURCES pcl_cloud_test.cpp
    LIBS footfall_mapping_pcl LABELS mapping)
  target_include_directories(pcl_cloud_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  if(TARGET footfall_sim_camera)
    footfall_add_gtest(NAME pcl_backend_test SOURCES pcl_backend_test.cpp
      LIBS footfall_mapping_pcl footfall_sim_camera TIMEOUT 300 LABELS mapping)
    target_include_directories(pcl_backend_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  endif()
endif()
# sensor_msgs/PointCloud2 <-> pcl::PointCloud (needs the IDL types: FOOTFALL_WITH_RUNTIME).
if(TARGET footfall_msg_conversion_pcl)
  footfall_add_gtest(NAME point_cloud_msg_test SOURCES point_cloud_msg_test.cpp
    LIBS footfall_msg_conversion_pcl LABELS mapping)
  target_include_directories(point_cloud_msg_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
endif()
