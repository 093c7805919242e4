# The scenario runner: `footfall scenario FILE` (the footfall tool runs footfall-scenario).
add_library(footfall_scenario_runner STATIC scenario_run.cpp scenario_graph_args.cpp vision_host_process.cpp scenario_report.cpp
  scenario_video.cpp)
target_include_directories(footfall_scenario_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(footfall_scenario_runner
  PUBLIC footfall_runtime footfall_sim footfall_sim_components footfall_msg_conversion footfall_viz
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
add_executable(footfall-scenario footfall_scenario.cpp)
target_link_libraries(footfall-scenario PRIVATE footfall_scenario_runner footfall_bag CLI11::CLI11)
# Every family's components, so a run from the build tree finds them.
foreach(lib footfall_mapping_components footfall_planning_components footfall_control_components)
  if(TARGET ${lib})
    add_dependencies(footfall-scenario ${lib})
  endif()
endforeach()
# Installed beside `footfall`, linking the sim components where they are installed.
set_target_properties(footfall-scenario PROPERTIES
  INSTALL_RPATH "$ORIGIN/${FOOTFALL_BIN_TO_LIB_DIR};$ORIGIN/${FOOTFALL_BIN_TO_LIB_DIR}/footfall/components")
install(TARGETS footfall-scenario RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
