# find_package(footfall): the CMake package, for the build tree (footfall_DIR=<build dir>)
# and for an installed prefix (lib/cmake/footfall); and the Debian package (cpack -G DEB).
include(CMakePackageConfigHelpers)

# What the exported targets need found first. The mapping core's PCL stages, when it has
# any, are read off its link interface so this list never lags behind it.
set(FOOTFALL_PACKAGE_DEPENDENCIES "")
macro(footfall_package_needs text)
  string(APPEND FOOTFALL_PACKAGE_DEPENDENCIES "${text}\n")
endmacro()
footfall_package_needs("find_dependency(Threads)")
footfall_package_needs("find_dependency(Eigen3 3.4 NO_MODULE)")
footfall_package_needs("find_dependency(fmt)")
footfall_package_needs("find_dependency(spdlog)")
footfall_package_needs("find_dependency(yaml-cpp)")
if(TARGET footfall_runtime)
  footfall_package_needs("find_dependency(fastcdr)")
  footfall_package_needs("find_dependency(fastrtps)")
endif()
if(TARGET footfall_sim)
  footfall_package_needs("find_dependency(mujoco)")
endif()
if(TARGET footfall_mapping)
  footfall_package_needs("find_dependency(OpenCV COMPONENTS core imgproc)")
  footfall_package_needs("find_dependency(octomap)")
  get_target_property(mapping_links footfall_mapping INTERFACE_LINK_LIBRARIES)
  string(REGEX MATCHALL "pcl_[a-z_]+" pcl_libs "${mapping_links}")
  if(pcl_libs)
    list(REMOVE_DUPLICATES pcl_libs)
    list(TRANSFORM pcl_libs REPLACE "^pcl_" "")
    list(JOIN pcl_libs " " pcl_components)
    footfall_package_needs("find_dependency(PCL COMPONENTS ${pcl_components})")
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/footfallDependencies.cmake.in
               ${PROJECT_BINARY_DIR}/footfallDependencies.cmake @ONLY)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/footfallConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)

# The build tree's package: the targets where they were built, the data in the source tree.
export(EXPORT footfallTargets NAMESPACE footfall:: FILE ${PROJECT_BINARY_DIR}/footfallTargets.cmake)
configure_file(${CMAKE_CURRENT_LIST_DIR}/footfallBuildTreeConfig.cmake.in
               ${PROJECT_BINARY_DIR}/footfallConfig.cmake @ONLY)

# The installed package, relocatable: every path relative to the config file's folder.
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/footfallConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/install/footfallConfig.cmake
                              INSTALL_DESTINATION ${FOOTFALL_INSTALL_CMAKEDIR}
                              PATH_VARS FOOTFALL_INSTALL_DATADIR FOOTFALL_INSTALL_COMPONENTDIR)
install(EXPORT footfallTargets NAMESPACE footfall:: DESTINATION ${FOOTFALL_INSTALL_CMAKEDIR})
install(FILES ${PROJECT_BINARY_DIR}/install/footfallConfig.cmake ${PROJECT_BINARY_DIR}/footfallConfigVersion.cmake
              ${PROJECT_BINARY_DIR}/footfallDependencies.cmake
        DESTINATION ${FOOTFALL_INSTALL_CMAKEDIR})

# cpack -G DEB (in the build folder): one package under /usr. Its Depends are computed by
# dpkg-shlibdeps from the libraries the installed files link (the Debian packages Footfall
# runs on); building against it needs the -dev packages of scripts/install_deps.sh (Suggests).
set(CPACK_PACKAGE_NAME footfall)
set(CPACK_PACKAGE_VENDOR "Footfall")
set(CPACK_PACKAGE_CONTACT "Footfall maintainers <footfall@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "perceptive humanoid locomotion as a component graph over DDS")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Footfall's own libraries, which the package itself holds.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fastdds-tools, iproute2")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS
    "libfastrtps-dev, libfastcdr-dev, libeigen3-dev, libyaml-cpp-dev, libspdlog-dev, libfmt-dev, libmujoco-dev, libopencv-dev, liboctomap-dev, libpcl-dev")
set(CPACK_GENERATOR DEB)
include(CPack)
