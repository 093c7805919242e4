# The whole graph: every scenario walked with perception in the loop, in lock step.
footfall_add_gtest(NAME test_system_scenarios SOURCES test_scenarios.cpp LIBS footfall_scenario_runner TIMEOUT 300)
add_dependencies(test_system_scenarios footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)
