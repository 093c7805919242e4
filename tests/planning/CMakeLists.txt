# The planner core's tests (and the ground-truth rasterizer's, components/terrain), one file
# per class. Seeded maps; sample budgets, never wall-clock assertions.
set(_planning_test_libs footfall_planning footfall_terrain)
foreach(t box_rasterizer test_points reachable_region validity_test safety_score footstep_tree
          footstep_planner replanning replan_policy)
  footfall_add_gtest(NAME planning_${t}_test SOURCES ${t}_test.cpp LIBS ${_planning_test_libs}
                     LABELS planning)
endforeach()
