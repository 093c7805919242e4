# MCAP bags: record the graph's topics over DDS as CDR bytes, inspect and play them back.
# footfall_mcap is the file format alone (no DDS); footfall_bag adds the ROS 2 naming, the
# schemas from idl/ and the DDS recorder and player; footfall-bag is `footfall bag`.

# Compression is optional: zstd and lz4 are used when their Debian -dev packages are there.
find_path(ZSTD_INCLUDE_DIR zstd.h)
find_library(ZSTD_LIBRARY zstd)
find_path(LZ4_INCLUDE_DIR lz4frame.h)
find_library(LZ4_LIBRARY lz4)
option(FOOTFALL_BAG_ZSTD "zstd chunk compression in bags (libzstd-dev)" ON)
option(FOOTFALL_BAG_LZ4 "lz4 chunk compression in bags (liblz4-dev)" ON)
set(HAVE_ZSTD 0)
set(HAVE_LZ4 0)
if(FOOTFALL_BAG_ZSTD AND ZSTD_INCLUDE_DIR AND ZSTD_LIBRARY)
  set(HAVE_ZSTD 1)
endif()
if(FOOTFALL_BAG_LZ4 AND LZ4_INCLUDE_DIR AND LZ4_LIBRARY)
  set(HAVE_LZ4 1)
endif()
message(STATUS "footfall bag: zstd ${HAVE_ZSTD}, lz4 ${HAVE_LZ4}")

add_library(footfall_mcap SHARED
  src/compression.cpp
  src/crc32.cpp
  src/mcap_reader.cpp
  src/mcap_records.cpp
  src/mcap_writer.cpp)
target_include_directories(footfall_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_mcap PRIVATE fmt::fmt)
target_compile_definitions(footfall_mcap PRIVATE FOOTFALL_BAG_HAVE_ZSTD=${HAVE_ZSTD} FOOTFALL_BAG_HAVE_LZ4=${HAVE_LZ4})
if(HAVE_ZSTD)
  target_include_directories(footfall_mcap PRIVATE ${ZSTD_INCLUDE_DIR})
  target_link_libraries(footfall_mcap PRIVATE ${ZSTD_LIBRARY})
endif()
if(HAVE_LZ4)
  target_include_directories(footfall_mcap PRIVATE ${LZ4_INCLUDE_DIR})
  target_link_libraries(footfall_mcap PRIVATE ${LZ4_LIBRARY})
endif()

add_library(footfall_bag SHARED
  src/bag_info.cpp
  src/bag_player.cpp
  src/bag_recorder.cpp
  src/bag_recover.cpp
  src/graph_tap.cpp
  src/lockstep_player.cpp
  src/lockstep_recorder.cpp
  src/raw_dds.cpp
  src/replay_compare.cpp
  src/ros2_conventions.cpp)
target_include_directories(footfall_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(footfall_bag PUBLIC footfall_mcap footfall_runtime PRIVATE fmt::fmt)

add_executable(footfall-bag tools/footfall_bag.cpp)
target_link_libraries(footfall-bag PRIVATE footfall_bag CLI11::CLI11 fmt::fmt)
# `footfall bag play --lockstep` builds a graph in its own process: the component
# libraries it loads are built with it (a build-tree run finds them beside the others).
foreach(lib footfall_mapping_components footfall_planning_components footfall_control_components footfall_sim_components)
  if(TARGET ${lib})
    add_dependencies(footfall-bag ${lib})
  endif()
endforeach()
