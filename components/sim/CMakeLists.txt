# The simulator core: the ray-cast depth camera (Eigen only, so the vision side can link it
# without MuJoCo), and footfall_sim (MuJoCo biped, scenes, scenarios, VIO, judge).
add_library(footfall_sim_camera STATIC src/depth_camera.cpp)
target_include_directories(footfall_sim_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_sim_camera PUBLIC Eigen3::Eigen)

add_library(footfall_sim STATIC
  src/course_families.cpp
  src/judge.cpp
  src/scenario.cpp
  src/scripted_events.cpp
  src/sim_robot.cpp
  src/sim_scene.cpp
  src/stepping_stone_generator.cpp
  src/touchdown_recorder.cpp
  src/vio_model.cpp)
target_include_directories(footfall_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_sim PUBLIC footfall_sim_camera mujoco::mujoco Eigen3::Eigen
  PRIVATE yaml-cpp)
# Where the biped's MJCF lives (DefaultBipedModelPath()).
target_compile_definitions(footfall_sim PRIVATE
  FOOTFALL_SIM_MODEL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models")
