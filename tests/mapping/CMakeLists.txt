# Tests of the mapping core. The scene tests render frames with the sim's depth camera.
if(TARGET footfall_sim_camera)
  footfall_add_gtest(NAME terrain_mapper_test SOURCES terrain_mapper_test.cpp
    LIBS footfall_mapping footfall_sim_camera LABELS mapping)
endif()
footfall_add_gtest(NAME pose_interpolation_test SOURCES pose_interpolation_test.cpp
  LIBS footfall_mapping LABELS mapping)
