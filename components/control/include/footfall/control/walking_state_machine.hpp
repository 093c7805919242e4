// The walking controller's modes: standing, walking, stopping, fallen, fault.
#pragma once

#include <cstdint>

namespace footfall::control {

/// Values match footfall/msg/ControllerStatus.idl's `state`.
enum class WalkingState : std::uint8_t {
  kStanding = 0,  ///< both feet down, ZMP at mid-feet, no steps
  kWalking = 1,   ///< steps in the Step Data Buffer
  kStopping = 2,  ///< buffer empty: finishing the last step, ZMP back to mid-feet
  kFallen = 3,    ///< tilt or height beyond bounds (latched until Reset)
  kFault = 4,     ///< leg IK unreachable for too long, or bad sensor input (latched)
};

const char* Name(WalkingState s);

/// What the state machine looks at each tick.
struct StateMachineInput {
  bool buffer_empty = true;        ///< Step Data Buffer has no steps
  bool transition_done = true;     ///< the ZMP shift to mid-feet has ended
  double tilt_rad = 0.0;           ///< pelvis tilt from vertical, rad
  double pelvis_height_m = 0.75;   ///< pelvis above the loaded sole, m
  int ik_unreachable_ticks = 0;    ///< consecutive ticks the IK reported unreachable
  int bad_input_ticks = 0;         ///< consecutive ticks with non-finite sensor input
};

struct StateMachineOptions {
  double max_tilt_rad = 0.6;         ///< beyond: fallen, rad
  double min_pelvis_height_m = 0.45; ///< below: fallen, m
  int max_ik_unreachable_ticks = 10; ///< more consecutive unreachable ticks: fault
  int max_bad_input_ticks = 5;       ///< more consecutive bad inputs: fault
};

/// Transitions (lipm_walking_controller's Standing / DoubleSupport / SingleSupport states,
/// reduced to the modes the outside sees):
///   standing -> walking          when the buffer gets steps
///   walking  -> stopping         when the buffer runs out (plan over, stop request,
///                                planner silent past its timeout, every plan refused)
///   stopping -> walking          when steps arrive again
///   stopping -> standing         when the ZMP has come back to mid-feet (double support)
///   any      -> fallen           tilt > max_tilt_rad or pelvis height < min_pelvis_height_m
///   any      -> fault            IK unreachable or bad input for too many ticks
/// fallen and fault are latched until Reset().
class WalkingStateMachine {
 public:
  explicit WalkingStateMachine(const StateMachineOptions& options = StateMachineOptions())
      : options_(options) {}
  void Reset() { state_ = WalkingState::kStanding; reason_ = ""; }
  WalkingState Update(const StateMachineInput& in);
  WalkingState state() const { return state_; }
  /// Why the last transition happened (a static string).
  const char* reason() const { return reason_; }
  const StateMachineOptions& options() const { return options_; }

 private:
  StateMachineOptions options_;
  WalkingState state_ = WalkingState::kStanding;
  const char* reason_ = "";
};

}  // namespace footfall::control
