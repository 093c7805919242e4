# MCAP bags: the file format (no DDS), the ROS 2 conventions, the recorder and player over
# DDS (domains 61-66), and an MCAP reader nobody here wrote (@mcap/core from npm).
if(NOT FOOTFALL_WITH_RUNTIME)
  return()
endif()
footfall_add_gtest(NAME test_bag_mcap_format SOURCES test_mcap_format.cpp LIBS footfall_mcap)
footfall_add_gtest(NAME test_bag_mcap_faults SOURCES test_mcap_faults.cpp LIBS footfall_mcap)
footfall_add_gtest(NAME test_bag_ros2_conventions SOURCES test_ros2_conventions.cpp LIBS footfall_bag)
target_include_directories(test_bag_ros2_conventions PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
footfall_add_gtest(NAME test_bag_record_play SOURCES test_record_play.cpp LIBS footfall_bag TIMEOUT 180)
target_include_directories(test_bag_record_play PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_bag_record_play footfall-bag footfall)
footfall_add_gtest(NAME test_bag_external_reader SOURCES test_external_reader.cpp
                   LIBS footfall_bag nlohmann_json::nlohmann_json TIMEOUT 300)
target_include_directories(test_bag_external_reader PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
# The lock-step round trip: `footfall scenario --record` then `footfall bag play --lockstep`
# into launch_configs/replay.yaml; same maps and plans (no DDS).
footfall_add_gtest(NAME test_bag_lockstep_replay SOURCES test_lockstep_replay.cpp LIBS footfall_bag nlohmann_json::nlohmann_json TIMEOUT 600)
target_include_directories(test_bag_lockstep_replay PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
add_dependencies(test_bag_lockstep_replay footfall-bag footfall footfall-scenario)
