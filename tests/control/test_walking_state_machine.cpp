#include "footfall/control/walking_state_machine.hpp"

#include <gtest/gtest.h>

namespace footfall::control {
namespace {

TEST(WalkingStateMachine, StandWalkStopStand) {
  WalkingStateMachine m;
  StateMachineInput in;
  EXPECT_EQ(m.Update(in), WalkingState::kStanding);
  in.buffer_empty = false;
  in.transition_done = false;
  EXPECT_EQ(m.Update(in), WalkingState::kWalking);
  in.buffer_empty = true;
  EXPECT_EQ(m.Update(in), WalkingState::kStopping);
  EXPECT_STREQ(m.reason(), "step data buffer ran out");
  in.transition_done = true;
  EXPECT_EQ(m.Update(in), WalkingState::kStanding);
}

TEST(WalkingStateMachine, FallenIsLatched) {
  WalkingStateMachine m;
  StateMachineInput in;
  in.tilt_rad = 0.9;
  EXPECT_EQ(m.Update(in), WalkingState::kFallen);
  in.tilt_rad = 0.0;
  EXPECT_EQ(m.Update(in), WalkingState::kFallen);
  m.Reset();
  EXPECT_EQ(m.Update(in), WalkingState::kStanding);
  in.pelvis_height_m = 0.2;
  EXPECT_EQ(m.Update(in), WalkingState::kFallen);
}

TEST(WalkingStateMachine, PersistentIkFailureIsAFault) {
  WalkingStateMachine m;
  StateMachineInput in;
  in.ik_unreachable_ticks = 3;
  EXPECT_EQ(m.Update(in), WalkingState::kStanding);
  in.ik_unreachable_ticks = 11;
  EXPECT_EQ(m.Update(in), WalkingState::kFault);
  EXPECT_STREQ(Name(m.state()), "fault");
}

}  // namespace
}  // namespace footfall::control
