# The trial video (components/viz), on a SimRobot; and `footfall scenario --video` whole.
if(TARGET footfall_viz)
  footfall_add_gtest(NAME test_trial_video SOURCES test_trial_video.cpp LIBS footfall_viz footfall_sim opencv_core opencv_videoio)
endif()
if(TARGET footfall_scenario_runner AND TARGET footfall_mapping_components AND TARGET footfall_planning_components
   AND TARGET footfall_control_components)
  footfall_add_gtest(NAME test_scenario_video SOURCES test_scenario_video.cpp
                     LIBS footfall_scenario_runner opencv_core opencv_videoio TIMEOUT 180)
  add_dependencies(test_scenario_video footfall_sim_components footfall_mapping_components
                   footfall_planning_components footfall_control_components)
endif()
