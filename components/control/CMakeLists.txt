# footfall_control: the walking controller core (paper Sec. VI). Eigen only, no middleware;
# the walking_controller component (component/, the lead's) adapts it to topics.
add_library(footfall_control STATIC
  src/robot_model.cpp
  src/leg_ik.cpp
  src/com_model.cpp
  src/preview_controller.cpp
  src/step_data_buffer.cpp
  src/quintic.cpp
  src/swing_trajectory.cpp
  src/stabiliser.cpp
  src/state_estimator.cpp
  src/walking_state_machine.cpp
  src/plan_gate.cpp
  src/goal_steering.cpp
  src/walking_controller.cpp)
target_include_directories(footfall_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_control PUBLIC Eigen3::Eigen)
# component/ (the adapter) is added by components/CMakeLists.txt when the runtime is built.
