# One bench_<area> executable per area; each area keeps its own fragment bench_<area>.cmake
# so the areas never edit the same file.
foreach(area runtime sim mapping planning control)
  string(TOUPPER ${area} AREA)
  if(FOOTFALL_WITH_${AREA} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_${area}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/bench_${area}.cmake)
  endif()
endforeach()
# MCAP bags need only the runtime (components/bag).
if(FOOTFALL_WITH_RUNTIME)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bench_bag.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bench_bridge.cmake)  # the Foxglove bridge (components/bridge)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bench_security.cmake)  # DDS Security: runtime only too
endif()
# The soak run needs the whole graph.
if(FOOTFALL_WITH_RUNTIME AND FOOTFALL_WITH_SIM AND FOOTFALL_WITH_MAPPING AND FOOTFALL_WITH_PLANNING AND FOOTFALL_WITH_CONTROL)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bench_soak.cmake)
endif()
