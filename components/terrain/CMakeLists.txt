# The steppable geometry the mapper builds and the planner queries: a header-only value
# type with no dependency beyond Eigen, so planning does not link PCL or OctoMap.
add_library(footfall_terrain INTERFACE)
target_include_directories(footfall_terrain INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_terrain INTERFACE Eigen3::Eigen)
