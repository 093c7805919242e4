# `footfall bridge`: the graph's DDS topics to Foxglove over the Foxglove WebSocket protocol.
# footfall_foxglove is the protocol and the WebSocket server (Boost.Beast, header-only in
# Debian's libboost-dev; no DDS); footfall_bridge adds DDS discovery and the bag's schemas.
find_package(Boost 1.74 REQUIRED)
add_library(footfall_foxglove STATIC src/foxglove_protocol.cpp src/foxglove_server.cpp)
target_include_directories(footfall_foxglove PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_foxglove PUBLIC Boost::headers Threads::Threads PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

add_library(footfall_bridge STATIC src/dds_bridge.cpp src/scene_update.cpp src/tf_message.cpp)
target_link_libraries(footfall_bridge PUBLIC footfall_foxglove footfall_bag footfall_runtime footfall_msgs
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json Eigen3::Eigen)
# The robot's links in the scene come from the controller's forward kinematics (LegIk in
# footfall_control, Eigen only); a build without the controller draws no robot.
if(TARGET footfall_control)
  target_sources(footfall_bridge PRIVATE src/robot_scene.cpp)
  target_link_libraries(footfall_bridge PUBLIC footfall_control)  # robot_scene.hpp includes leg_ik.hpp
  target_compile_definitions(footfall_bridge PRIVATE FOOTFALL_BRIDGE_DRAWS_ROBOT=1)
else()
  message(STATUS "footfall bridge: no footfall_control (FOOTFALL_WITH_CONTROL=OFF), /footfall/scene draws no robot")
endif()

add_executable(footfall-bridge tools/footfall_bridge.cpp)
target_link_libraries(footfall-bridge PRIVATE footfall_bridge CLI11::CLI11 fmt::fmt)
install(TARGETS footfall-bridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
