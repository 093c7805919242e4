# `footfall bridge`: the Foxglove WebSocket protocol and server, and a client nobody here
# wrote (@foxglove/ws-protocol from npm; skipped where node or the registry is missing).
footfall_add_gtest(NAME test_foxglove_protocol SOURCES test_foxglove_protocol.cpp LIBS footfall_foxglove nlohmann_json::nlohmann_json)
footfall_add_gtest(NAME test_foxglove_server SOURCES test_foxglove_server.cpp LIBS footfall_foxglove nlohmann_json::nlohmann_json)
if(TARGET footfall_bridge)
  footfall_add_gtest(NAME test_foxglove_client SOURCES test_foxglove_client.cpp
                     LIBS footfall_bridge footfall_msgs nlohmann_json::nlohmann_json fmt::fmt TIMEOUT 300)
  target_include_directories(test_foxglove_client PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime/fixtures)
  # The 3D scene (foxglove.SceneUpdate on /footfall/scene), alone and through the bridge (DDS domain 69).
  footfall_add_gtest(NAME test_scene_update SOURCES test_scene_update.cpp
                     LIBS footfall_bridge footfall_msgs nlohmann_json::nlohmann_json TIMEOUT 120)
  # The robot's links in that scene, from RobotState and the controller's FK (DDS domain 70).
  if(TARGET footfall_control)
    footfall_add_gtest(NAME test_robot_scene SOURCES test_robot_scene.cpp
                       LIBS footfall_bridge footfall_control footfall_msgs nlohmann_json::nlohmann_json TIMEOUT 120)
  endif()
endif()
