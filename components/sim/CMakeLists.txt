# The simulator core: the ray-cast depth camera (Eigen only, so the vision side can link it
# without MuJoCo), and footfall_sim (MuJoCo biped, scenes, scenarios, VIO, judge).
add_library(footfall_sim_camera STATIC src/depth_camera.cpp)
target_include_directories(footfall_sim_camera PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_sim_camera PUBLIC Eigen3::Eigen)
