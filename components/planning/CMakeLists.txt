# The footstep planner core (paper Sec. V, Algorithm 1, Eq. 1-2): Eigen and the terrain
# value types only, no middleware. The footstep_planner component (component/) adapts it.
add_library(footfall_planning STATIC
  src/planner_options.cpp
  src/foot_frame.cpp
  src/test_points.cpp
  src/reachable_region.cpp
  src/validity_test.cpp
  src/foothold_adjustment.cpp
  src/safety_score.cpp
  src/footstep_tree.cpp
  src/footstep_planner.cpp
  src/replan_policy.cpp)
target_include_directories(footfall_planning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_planning PUBLIC footfall_terrain Eigen3::Eigen)

# component/ (the adapter) is added by components/CMakeLists.txt when the runtime is built.
