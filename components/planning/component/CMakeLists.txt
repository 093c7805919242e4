# The planning family's component: footstep_planner (vision host).
add_library(footfall_planning_components SHARED footstep_planner_component.cpp)
target_link_libraries(footfall_planning_components PRIVATE
  footfall_runtime footfall_planning footfall_map_conversion)
