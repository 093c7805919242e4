# Adapter tests: every component (components/<family>/component/) checks what it receives
# and says what it refused. The graph is composed by hand in the test process (no DDS,
# manual executor, simulated clock); the family libraries are loaded from the build tree.
if(NOT (TARGET footfall_sim_components AND TARGET footfall_mapping_components
        AND TARGET footfall_planning_components AND TARGET footfall_control_components))
  return()  # needs every family (FOOTFALL_WITH_RUNTIME and all areas on)
endif()

footfall_add_gtest(NAME test_components
  SOURCES
    test_map_conversion.cpp
    test_terrain_mapper_component.cpp
    test_footstep_planner_component.cpp
    test_walking_controller_component.cpp
    test_robot_component.cpp
    test_depth_camera_component.cpp
    test_vio_component.cpp
  LIBS footfall_runtime footfall_sim_components footfall_sim footfall_map_conversion footfall_points_to_msg footfall_msg_conversion
  TIMEOUT 60
  LABELS components)
# Loaded with LoadComponentLibrary at run time, so only an order dependency.
add_dependencies(test_components footfall_mapping_components footfall_planning_components
  footfall_control_components)
