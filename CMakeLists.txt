# Footfall: perceptive humanoid locomotion over uneven terrain.
# One build for the IDL types, the graph runtime, the algorithm cores, their components,
# the tests and the benchmarks. Every dependency comes from Debian packages
# (scripts/install_deps.sh lists them).
cmake_minimum_required(VERSION 3.22)
# PCL pulls in VTK, which wants an MPI C target: the project must enable C as well.
project(footfall VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Areas can be switched off to build one piece alone (a developer working on the planner
# does not need PCL or generated DDS code compiled). Everything is on by default.
option(FOOTFALL_WITH_RUNTIME  "IDL types, graph runtime and the footfall tool" ON)
option(FOOTFALL_WITH_SIM      "MuJoCo biped, scenarios, depth camera, VIO" ON)
option(FOOTFALL_WITH_MAPPING  "terrain mapping core (PCL, OctoMap)" ON)
option(FOOTFALL_WITH_PLANNING "footstep planner core" ON)
option(FOOTFALL_WITH_CONTROL  "walking controller core" ON)
option(FOOTFALL_BUILD_TESTS   "GoogleTest tests registered with CTest" ON)
option(FOOTFALL_BUILD_BENCHMARKS "bench_<area> executables" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FootfallHelpers)
# Before any target: FOOTFALL_SANITIZER and FOOTFALL_FUZZ instrument the whole tree.
include(FootfallSanitizers)

# The installed layout (cmake --install build --prefix P, and the .deb under /usr):
#   bin/footfall, bin/footfall-*         the tools
#   lib/                                 libfootfall_runtime.so, libfootfall_msgs.so, the cores
#   lib/footfall/components/             component libraries (the container looks here)
#   lib/cmake/footfall/                  find_package(footfall)
#   include/footfall/..., include/footfall/msgs/...   public and generated headers
#   share/footfall/{idl,launch_configs,models}
include(GNUInstallDirs)
set(FOOTFALL_INSTALL_COMPONENTDIR ${CMAKE_INSTALL_LIBDIR}/footfall/components)
set(FOOTFALL_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/footfall)
set(FOOTFALL_INSTALL_MSGS_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/footfall/msgs)
set(FOOTFALL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/footfall)
file(RELATIVE_PATH FOOTFALL_BIN_TO_LIB_DIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
# Installed programs find the libraries relative to themselves, wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN/${FOOTFALL_BIN_TO_LIB_DIR}")
# `cmake --install` and cpack install what was built; they never start a build themselves.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

# Libraries and executables land in two folders, so the container finds component
# libraries beside itself and tests find the tools.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(FOOTFALL_WITH_RUNTIME)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps REQUIRED)
endif()
if(FOOTFALL_WITH_SIM)
  find_package(mujoco 2.2.2 REQUIRED)
  find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs)
endif()
if(FOOTFALL_WITH_MAPPING)
  find_package(PCL 1.13 REQUIRED COMPONENTS common io filters sample_consensus segmentation search kdtree)
  find_package(octomap REQUIRED)
endif()

if(FOOTFALL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_compile_options(-Wall -Wextra)

# Layer 1: the topic types.
if(FOOTFALL_WITH_RUNTIME)
  add_subdirectory(idl)
  add_subdirectory(runtime)
endif()
# Layer 2 (algorithm cores) and 4 (their components), one folder a family.
add_subdirectory(components)

install(DIRECTORY launch_configs/ DESTINATION ${FOOTFALL_INSTALL_DATADIR}/launch_configs)
include(FootfallPackage)

if(FOOTFALL_BUILD_TESTS OR FOOTFALL_BUILD_BENCHMARKS)
  add_subdirectory(tests)
endif()
# Fuzz targets (FOOTFALL_FUZZ), and their corpus replayed in the normal suite.
if(FOOTFALL_FUZZ OR (FOOTFALL_BUILD_TESTS AND FOOTFALL_WITH_RUNTIME AND FOOTFALL_WITH_SIM AND FOOTFALL_WITH_MAPPING
                     AND FOOTFALL_WITH_PLANNING AND FOOTFALL_WITH_CONTROL))
  add_subdirectory(tests/fuzz)
endif()
