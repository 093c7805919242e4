# Tests of the walking controller core, on a fake LIPM robot (no MuJoCo). One file a class.
footfall_add_gtest(NAME control_unit_tests
  SOURCES test_preview_controller.cpp test_step_data_buffer.cpp test_quintic.cpp
          test_swing_trajectory.cpp test_leg_ik.cpp test_com_model.cpp test_stabiliser.cpp
          test_state_estimator.cpp test_walking_state_machine.cpp test_plan_gate.cpp
          test_goal_steering.cpp
  LIBS footfall_control)
# Its own executable: it replaces the global operator new to count allocations.
footfall_add_gtest(NAME control_walking_controller_tests
  SOURCES test_walking_controller.cpp
  LIBS footfall_control)
# On the MuJoCo biped (needs the sim core).
if(FOOTFALL_WITH_SIM AND TARGET footfall_sim)
  footfall_add_gtest(NAME control_sim_tests
    SOURCES test_walking_controller_sim.cpp
    LIBS footfall_control footfall_sim
    TIMEOUT 180)
endif()
