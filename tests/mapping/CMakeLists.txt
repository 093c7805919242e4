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
footfall_add_gtest(NAME mapper_options_test SOURCES mapper_options_test.cpp
  LIBS footfall_mapping LABELS mapping)
footfall_add_gtest(NAME octree_builder_test SOURCES octree_builder_test.cpp
  LIBS footfall_mapping LABELS mapping)
