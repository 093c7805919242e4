# The whole graph: every scenario walked with perception in the loop, in lock step.
footfall_add_gtest(NAME test_system_scenarios SOURCES test_scenarios.cpp LIBS footfall_scenario_runner TIMEOUT 300)
add_dependencies(test_system_scenarios footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)

# The default graph split across two processes over DDS (vision host, motion host).
footfall_add_gtest(NAME test_system_two_host_graph SOURCES test_two_host_graph.cpp LIBS footfall_runtime TIMEOUT 120)
target_include_directories(test_system_two_host_graph PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_system_two_host_graph footfall footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)

# The motion host stays safe: the vision host killed, the link cut (two network namespaces).
footfall_add_gtest(NAME test_system_two_host_faults SOURCES test_two_host_faults.cpp LIBS footfall_scenario_runner TIMEOUT 300)
target_include_directories(test_system_two_host_faults PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_system_two_host_faults footfall footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)

# One graph definition: footfall scenario and footfall run build the same parameters.
footfall_add_gtest(NAME test_system_one_graph_definition SOURCES test_one_graph_definition.cpp
                   LIBS nlohmann_json::nlohmann_json TIMEOUT 200)
target_include_directories(test_system_one_graph_definition PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_system_one_graph_definition footfall footfall-scenario footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)

# Clocks across hosts: a vision host whose clock runs 2 s ahead (libfaketime) is refused.
footfall_add_gtest(NAME test_system_clock_offset SOURCES test_clock_offset.cpp LIBS footfall_runtime TIMEOUT 200)
target_include_directories(test_system_clock_offset PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_system_clock_offset footfall footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)

# A quiet main job: two terminal lines a trial, every log line in <report>/log.txt.
footfall_add_gtest(NAME test_system_quiet_main_job SOURCES test_quiet_main_job.cpp LIBS footfall_runtime TIMEOUT 300)
target_include_directories(test_system_quiet_main_job PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_system_quiet_main_job footfall footfall-scenario footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)

# The installed package: cmake --install of this build, an out-of-tree component against it.
footfall_add_gtest(NAME test_system_installed_package SOURCES test_installed_package.cpp LIBS footfall_runtime TIMEOUT 300)
target_include_directories(test_system_installed_package PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_system_installed_package footfall footfall-scenario footfall-bridge footfall_test_components footfall_sim_components
                 footfall_mapping_components footfall_planning_components footfall_control_components)

# The .deb: cpack -G DEB of this build, its file list and Depends (dpkg-deb).
footfall_add_gtest(NAME test_system_debian_package SOURCES test_debian_package.cpp LIBS fmt::fmt TIMEOUT 400)
target_include_directories(test_system_debian_package PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_system_debian_package footfall footfall-scenario footfall-bridge footfall_sim_components
                 footfall_mapping_components footfall_planning_components footfall_control_components)

# The free-running robot's real-time tick takes no blocking lock and allocates nothing (it
# defines pthread_mutex_lock and operator new, counting: a binary of its own).
footfall_add_gtest(NAME test_system_realtime_tick SOURCES test_realtime_tick.cpp LIBS footfall_runtime dl TIMEOUT 120)
set_target_properties(test_system_realtime_tick PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(test_system_realtime_tick footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)

# DDS Security between the hosts: launch_configs/secure/ in two network namespaces, keys
# from scripts/make_security_keys.sh, outsiders without a valid identity shut out.
footfall_add_gtest(NAME test_system_secure_two_host SOURCES test_secure_two_host.cpp LIBS footfall_scenario_runner TIMEOUT 240)
target_include_directories(test_system_secure_two_host PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_system_secure_two_host footfall footfall_sim_components footfall_mapping_components
                 footfall_planning_components footfall_control_components)
