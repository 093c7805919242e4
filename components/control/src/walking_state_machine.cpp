#include "footfall/control/walking_state_machine.hpp"

namespace footfall::control {

const char* Name(WalkingState s) {
  switch (s) {
    case WalkingState::kStanding: return "standing";
    case WalkingState::kWalking: return "walking";
    case WalkingState::kStopping: return "stopping";
    case WalkingState::kFallen: return "fallen";
    case WalkingState::kFault: return "fault";
  }
  return "unknown";
}

WalkingState WalkingStateMachine::Update(const StateMachineInput& in) {
  if (state_ == WalkingState::kFallen || state_ == WalkingState::kFault) return state_;
  if (in.tilt_rad > options_.max_tilt_rad) {
    reason_ = "pelvis tilt beyond max_tilt_rad";
    return state_ = WalkingState::kFallen;
  }
  if (in.pelvis_height_m < options_.min_pelvis_height_m) {
    reason_ = "pelvis height below min_pelvis_height_m";
    return state_ = WalkingState::kFallen;
  }
  if (in.ik_unreachable_ticks > options_.max_ik_unreachable_ticks) {
    reason_ = "leg IK target unreachable";
    return state_ = WalkingState::kFault;
  }
  if (in.bad_input_ticks > options_.max_bad_input_ticks) {
    reason_ = "sensor input not finite";
    return state_ = WalkingState::kFault;
  }
  switch (state_) {
    case WalkingState::kStanding:
      if (!in.buffer_empty) {
        reason_ = "steps arrived";
        state_ = WalkingState::kWalking;
      }
      break;
    case WalkingState::kWalking:
      if (in.buffer_empty) {
        reason_ = "step data buffer ran out";
        state_ = WalkingState::kStopping;
      }
      break;
    case WalkingState::kStopping:
      if (!in.buffer_empty) {
        reason_ = "steps arrived";
        state_ = WalkingState::kWalking;
      } else if (in.transition_done) {
        reason_ = "stopped in double support";
        state_ = WalkingState::kStanding;
      }
      break;
    default:
      break;
  }
  return state_;
}

}  // namespace footfall::control
