# Layer 1: the topic types. fastddsgen turns each IDL file into C++ at build time, into the
# build tree only. Names follow rosidl's DDS mapping: module pkg::msg::dds_, struct Name_,
# so a ROS 2 machine or any DDS tool on the same domain sees ROS 2 types.

find_program(FASTDDSGEN fastddsgen REQUIRED)

# Every IDL file, as pkg/Name (the file idl/pkg/msg/Name.idl).
set(FOOTFALL_IDL_TYPES
  builtin_interfaces/Time builtin_interfaces/Duration
  std_msgs/Header rosgraph_msgs/Clock
  geometry_msgs/Point geometry_msgs/Vector3 geometry_msgs/Quaternion geometry_msgs/Pose
  geometry_msgs/PoseStamped geometry_msgs/Wrench
  sensor_msgs/Image sensor_msgs/RegionOfInterest sensor_msgs/CameraInfo
  sensor_msgs/PointField sensor_msgs/PointCloud2 sensor_msgs/JointState sensor_msgs/Imu
  octomap_msgs/Octomap
  diagnostic_msgs/KeyValue diagnostic_msgs/DiagnosticStatus diagnostic_msgs/DiagnosticArray
  footfall/Footstep footfall/FootstepRequest footfall/FootstepPlan footfall/PlanarRegion
  footfall/TerrainGrid footfall/TerrainMap footfall/RobotState footfall/JointCommand
  footfall/ControllerStatus footfall/WorldState footfall/WalkCommand)
set(FOOTFALL_IDL_TYPES ${FOOTFALL_IDL_TYPES} PARENT_SCOPE)

set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(GEN_SOURCES "")
set(IDL_FILES "")
foreach(entry ${FOOTFALL_IDL_TYPES})
  string(REPLACE "/" ";" parts ${entry})
  list(GET parts 0 pkg)
  list(GET parts 1 name)
  set(idl ${CMAKE_CURRENT_SOURCE_DIR}/${pkg}/msg/${name}.idl)
  list(APPEND IDL_FILES ${idl})
  # fastddsgen also writes the files an IDL includes into its output folder; each file is
  # generated into a scratch folder of its own and only its own four files are kept, so
  # parallel runs never write the same path. Its preprocessor output goes there too (-t):
  # by default it is /tmp/<Name>.idl.cc, which concurrent builds on one machine overwrite
  # (seen: PubSubTypes files missing, another tree's paths in the log).
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch/${pkg}_${name})
  set(out ${GEN_DIR}/${pkg}/msg)
  set(outputs ${out}/${name}.h ${out}/${name}.cxx ${out}/${name}PubSubTypes.h
              ${out}/${name}PubSubTypes.cxx)
  # Re-run when any IDL changes: includes are not tracked one by one.
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${scratch} ${out}
    COMMAND ${FASTDDSGEN} -replace -t ${scratch} -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${scratch} ${idl} > ${scratch}/fastddsgen.log
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${scratch}/${name}.h ${scratch}/${name}.cxx
            ${scratch}/${name}PubSubTypes.h ${scratch}/${name}PubSubTypes.cxx ${out}
    DEPENDS ${idl}
    COMMENT "fastddsgen ${pkg}/msg/${name}.idl"
    VERBATIM)
  list(APPEND GEN_SOURCES ${out}/${name}.cxx ${out}/${name}PubSubTypes.cxx)
endforeach()

# types.hpp: short aliases (footfall::msg::FootstepPlan for footfall::msg::dds_::FootstepPlan_)
# and FOOTFALL_FOR_EACH_MSG_TYPE(X), the list the runtime registers for DDS and `topic echo`.
set(TYPES_INCLUDES "")
set(TYPES_ALIASES "")
set(TYPES_XMACRO "")
foreach(entry ${FOOTFALL_IDL_TYPES})
  string(REPLACE "/" ";" parts ${entry})
  list(GET parts 0 pkg)
  list(GET parts 1 name)
  string(APPEND TYPES_INCLUDES "#include \"${pkg}/msg/${name}PubSubTypes.h\"\n")
  string(APPEND TYPES_ALIASES "namespace ${pkg}::msg { using ${name} = dds_::${name}_; }\n")
  string(APPEND TYPES_XMACRO "  X(${pkg}, ${name}) \\\n")
endforeach()
configure_file(types.hpp.in ${GEN_DIR}/footfall_msgs/types.hpp @ONLY)

# The IDL text itself, compiled in, so `footfall topic echo` can decode any sample without
# generated code for it (runtime/src/cdr_schema.cpp parses it).
set(IDL_TEXT_CPP ${GEN_DIR}/footfall_msgs/idl_text.cpp)
add_custom_command(
  OUTPUT ${IDL_TEXT_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${IDL_TEXT_CPP} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}
          "-DFILES=${IDL_FILES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  DEPENDS ${IDL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  COMMENT "embedding IDL text"
  VERBATIM)

add_library(footfall_msgs SHARED ${GEN_SOURCES} ${IDL_TEXT_CPP})
target_include_directories(footfall_msgs PUBLIC
  $<BUILD_INTERFACE:${GEN_DIR}> $<INSTALL_INTERFACE:${FOOTFALL_INSTALL_MSGS_INCLUDEDIR}>)
set_target_properties(footfall_msgs PROPERTIES EXPORT_NAME msgs)
target_link_libraries(footfall_msgs PUBLIC fastrtps fastcdr)
# Generated code is not ours to warn about.
target_compile_options(footfall_msgs PRIVATE -w)

# Installed: the library, its generated headers under include/footfall/msgs (their own
# includes are relative to that root, as fastddsgen writes them) and the IDL files.
install(TARGETS footfall_msgs EXPORT footfallTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${GEN_DIR}/ DESTINATION ${FOOTFALL_INSTALL_MSGS_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${FOOTFALL_INSTALL_DATADIR}/idl
        FILES_MATCHING PATTERN "*.idl")
