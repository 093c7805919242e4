# The steppable geometry the mapper builds and the planner queries (steppable_geometry.hpp,
# header-only value types on Eigen alone, so planning does not link PCL or OctoMap), plus
# the ground-truth rasterizer from terrain boxes that tests, benchmarks and the scenario
# judge share.
add_library(footfall_terrain STATIC
  src/terrain_box.cpp
  src/box_rasterizer.cpp)
target_include_directories(footfall_terrain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_terrain PUBLIC Eigen3::Eigen)
