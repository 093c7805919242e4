# Pictures of the simulation: MuJoCo's renderer on an offscreen EGL context, videos
# encoded with OpenCV. No DDS here: the scenario runner feeds it what to draw.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc videoio)
add_library(footfall_viz STATIC src/offscreen_gl.cpp src/trial_video.cpp)
target_include_directories(footfall_viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_viz PUBLIC mujoco::mujoco Eigen3::Eigen
  PRIVATE OpenGL::EGL fmt::fmt opencv_core opencv_imgproc opencv_videoio)
