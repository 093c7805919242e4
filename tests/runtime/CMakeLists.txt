# Components for the runtime tests, loaded by the container like any family.
add_library(footfall_test_components SHARED fixtures/test_components.cpp)
target_link_libraries(footfall_test_components PRIVATE footfall_runtime)
target_include_directories(footfall_test_components PRIVATE fixtures)

# A library that forgets to register its component (test_new_user_errors).
add_library(footfall_test_registers_nothing SHARED fixtures/registers_nothing.cpp)
target_link_libraries(footfall_test_registers_nothing PRIVATE footfall_runtime)

set(RT_LIBS footfall_runtime)
footfall_add_gtest(NAME test_runtime_topics SOURCES test_topics.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_executors SOURCES test_executors.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_dds_send_queue SOURCES test_dds_send_queue.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_read_mostly SOURCES test_read_mostly.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_bounded_mpsc_ring SOURCES test_bounded_mpsc_ring.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_network_decode SOURCES test_network_decode.cpp LIBS ${RT_LIBS})
target_include_directories(test_runtime_network_decode PRIVATE fixtures)
footfall_add_gtest(NAME test_runtime_launch_config SOURCES test_launch_config.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_launch_arguments SOURCES test_launch_arguments.cpp
                   LIBS ${RT_LIBS} nlohmann_json::nlohmann_json)
footfall_add_gtest(NAME test_runtime_launch_validation SOURCES test_launch_validation.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_graph_build SOURCES test_graph_build.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_log_output SOURCES test_log_output.cpp LIBS ${RT_LIBS})
target_include_directories(test_runtime_log_output PRIVATE fixtures)
footfall_add_gtest(NAME test_runtime_new_user_errors SOURCES test_new_user_errors.cpp LIBS ${RT_LIBS})
target_include_directories(test_runtime_new_user_errors PRIVATE fixtures)
add_dependencies(test_runtime_new_user_errors footfall footfall_test_registers_nothing)
footfall_add_gtest(NAME test_runtime_idl_schema SOURCES test_idl_schema.cpp LIBS ${RT_LIBS})
footfall_add_gtest(NAME test_runtime_processes SOURCES test_processes.cpp LIBS ${RT_LIBS} TIMEOUT 180)
footfall_add_gtest(NAME test_runtime_diagnostics SOURCES test_diagnostics.cpp LIBS ${RT_LIBS} TIMEOUT 120)
target_include_directories(test_runtime_diagnostics PRIVATE fixtures)
add_dependencies(test_runtime_diagnostics footfall)
target_include_directories(test_runtime_processes PRIVATE fixtures)
target_include_directories(test_runtime_idl_schema PRIVATE fixtures)
add_dependencies(test_runtime_processes footfall footfall_test_components footfall_sim_components
                 footfall_mapping_components footfall_planning_components footfall_control_components)
add_dependencies(test_runtime_launch_config footfall_test_components)
add_dependencies(test_runtime_graph_build footfall_test_components)

# DDS Security: keys made with openssl by scripts/make_security_keys.sh, two processes.
footfall_add_gtest(NAME test_runtime_dds_security SOURCES test_dds_security.cpp LIBS ${RT_LIBS} TIMEOUT 240)
target_include_directories(test_runtime_dds_security PRIVATE fixtures)
add_dependencies(test_runtime_dds_security footfall footfall_test_components)

# A reader written with another vendor's DDS (Cyclone), its types compiled by Cyclone's
# idlc from the same IDL: proof that any conforming DDS tool can read the graph.
find_package(CycloneDDS REQUIRED)
find_program(CYCLONE_IDLC idlc REQUIRED)
set(CYC_GEN ${CMAKE_CURRENT_BINARY_DIR}/cyclone_gen)
set(CYC_SOURCES "")
foreach(entry ${FOOTFALL_IDL_TYPES})
  string(REPLACE "/" ";" parts ${entry})
  list(GET parts 0 pkg)
  list(GET parts 1 name)
  set(idl ${PROJECT_SOURCE_DIR}/idl/${pkg}/msg/${name}.idl)
  set(out ${CYC_GEN}/${pkg}/msg/${name}.c ${CYC_GEN}/${pkg}/msg/${name}.h)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CYC_GEN}
    COMMAND ${CYCLONE_IDLC} -I ${PROJECT_SOURCE_DIR}/idl -b ${PROJECT_SOURCE_DIR}/idl -o ${CYC_GEN} ${idl}
    DEPENDS ${idl} COMMENT "idlc (Cyclone) ${pkg}/msg/${name}.idl" VERBATIM)
  list(APPEND CYC_SOURCES ${CYC_GEN}/${pkg}/msg/${name}.c)
endforeach()
add_executable(cyclone_plan_reader cyclone/cyclone_plan_reader.c ${CYC_SOURCES})
target_include_directories(cyclone_plan_reader PRIVATE ${CYC_GEN})
target_link_libraries(cyclone_plan_reader PRIVATE CycloneDDS::ddsc)
target_compile_options(cyclone_plan_reader PRIVATE -w)
add_dependencies(test_runtime_processes cyclone_plan_reader)

# Replaces the global operator new (counting), so it is a binary of its own.
footfall_add_gtest(NAME test_runtime_allocations SOURCES test_allocations.cpp LIBS ${RT_LIBS})
# Defines sched_yield (counting per thread), so it is a binary of its own.
footfall_add_gtest(NAME test_runtime_deactivation SOURCES test_deactivation.cpp LIBS ${RT_LIBS})

# Log lines on a real-time loop: no lock, no allocation on that thread (own operator new).
footfall_add_gtest(NAME test_runtime_realtime_log SOURCES test_realtime_log.cpp LIBS ${RT_LIBS} ${CMAKE_DL_LIBS})
