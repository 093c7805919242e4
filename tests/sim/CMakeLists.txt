footfall_add_gtest(NAME test_depth_camera SOURCES test_depth_camera.cpp LIBS footfall_sim_camera)
foreach(t sim_robot scenario scripted_events biped_model judge vio_model stepping_stone_generator touchdown_recorder course_families)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.cpp)
    footfall_add_gtest(NAME test_${t} SOURCES test_${t}.cpp LIBS footfall_sim)
  endif()
endforeach()

# The course generator's CLI and a folder run, on the built tool (bash).
if(TARGET footfall-scenario)
  add_test(NAME scenario_cli_generate
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenario_cli_test.sh $<TARGET_FILE:footfall-scenario>
                   ${CMAKE_CURRENT_BINARY_DIR}/scenario_cli_generate generate)
  add_test(NAME scenario_cli_folder_run
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenario_cli_test.sh $<TARGET_FILE:footfall-scenario>
                   ${CMAKE_CURRENT_BINARY_DIR}/scenario_cli_run run)
  set_tests_properties(scenario_cli_generate PROPERTIES TIMEOUT 60)
  set_tests_properties(scenario_cli_folder_run PROPERTIES TIMEOUT 180)
endif()
