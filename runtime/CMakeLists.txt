# Layer 3: the graph runtime. Knows nothing of robots.
add_library(footfall_runtime SHARED
  src/callback_executor.cpp
  src/clock.cpp
  src/closest_name.cpp
  src/component.cpp
  src/component_registry.cpp
  src/container.cpp
  src/context.cpp
  src/dds_inspector.cpp
  src/dds_participant.cpp
  src/dds_security.cpp
  src/dds_send_queue.cpp
  src/diagnostics.cpp
  src/effective_parameters.cpp
  src/idl_schema.cpp
  src/install_layout.cpp
  src/latency_histogram.cpp
  src/launch_config.cpp
  src/launch_scanner.cpp
  src/log_output.cpp
  src/logger.cpp
  src/network_decode.cpp
  src/parameters.cpp
  src/periodic_loop.cpp
  src/qos.cpp
  src/realtime_log_relay.cpp
  src/sim_clock_driver.cpp
  src/timers.cpp)
target_include_directories(footfall_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(footfall_runtime PROPERTIES EXPORT_NAME runtime)
# Where an installed prefix keeps the data and the components, relative to this library
# (install_layout.cpp); the build tree's library folder tells the two layouts apart.
file(RELATIVE_PATH FOOTFALL_LIB_TO_DATA_DIR ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/footfall)
set_source_files_properties(src/install_layout.cpp PROPERTIES COMPILE_DEFINITIONS
  "FOOTFALL_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";FOOTFALL_BUILD_LIB_DIR=\"${CMAKE_LIBRARY_OUTPUT_DIRECTORY}\";FOOTFALL_LIB_TO_DATA_DIR=\"${FOOTFALL_LIB_TO_DATA_DIR}\";FOOTFALL_LIB_TO_COMPONENT_DIR=\"footfall/components\"")
target_link_libraries(footfall_runtime
  PUBLIC footfall_msgs fastrtps fastcdr spdlog::spdlog fmt::fmt Threads::Threads
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

add_executable(footfall tools/footfall.cpp)
target_link_libraries(footfall PRIVATE footfall_runtime CLI11::CLI11)

install(TARGETS footfall_runtime EXPORT footfallTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS footfall RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
