# Layer 3: the graph runtime. Knows nothing of robots.
add_library(footfall_runtime SHARED
  src/callback_executor.cpp
  src/clock.cpp
  src/component.cpp
  src/component_registry.cpp
  src/container.cpp
  src/context.cpp
  src/dds_inspector.cpp
  src/dds_participant.cpp
  src/dds_send_queue.cpp
  src/diagnostics.cpp
  src/effective_parameters.cpp
  src/idl_schema.cpp
  src/latency_histogram.cpp
  src/launch_config.cpp
  src/launch_scanner.cpp
  src/logger.cpp
  src/parameters.cpp
  src/periodic_loop.cpp
  src/qos.cpp
  src/timers.cpp)
target_include_directories(footfall_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_runtime
  PUBLIC footfall_msgs fastrtps fastcdr spdlog::spdlog fmt::fmt Threads::Threads
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

add_executable(footfall tools/footfall.cpp)
target_link_libraries(footfall PRIVATE footfall_runtime CLI11::CLI11)

# A CMake package in the build tree: out-of-tree component libraries use
# find_package(footfall) with footfall_DIR=<build dir> (tests/runtime/out_of_tree).
export(TARGETS footfall_runtime footfall_msgs NAMESPACE footfall::
       FILE ${PROJECT_BINARY_DIR}/footfallTargets.cmake)
configure_file(${PROJECT_SOURCE_DIR}/cmake/footfallConfig.cmake.in
               ${PROJECT_BINARY_DIR}/footfallConfig.cmake @ONLY)
