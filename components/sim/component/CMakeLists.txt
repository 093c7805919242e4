# The sim family's components: robot (motion host), depth_camera and vio (vision host).
add_library(footfall_sim_components SHARED
  robot_component.cpp
  depth_camera_component.cpp
  vio_component.cpp)
target_link_libraries(footfall_sim_components PRIVATE footfall_runtime footfall_sim footfall_msg_conversion)
target_compile_definitions(footfall_sim_components PRIVATE FOOTFALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(footfall_sim_components PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
