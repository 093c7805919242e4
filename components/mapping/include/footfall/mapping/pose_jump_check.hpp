// Issue 4: "a pose jump beyond a bound is reported". A VIO relocalisation or a glitch moves
// the camera farther between two frames than the robot can; a map built with such a pose
// is misplaced, and the adapter reports it (and may drop the frame).
#pragma once

#include <string>

#include "footfall/mapping/pose_interpolation.hpp"

namespace footfall::mapping {

/// The motion allowed between two poses dt apart: margin + speed * |dt|.
struct PoseJumpLimits {
  double max_linear_speed_mps = 1.5;     ///< m/s (the biped walks at 0.3 to 0.6 m/s)
  double max_angular_speed_radps = 3.0;  ///< rad/s
  double translation_margin_m = 0.02;    ///< m, VIO noise allowance
  double rotation_margin_rad = 0.05;     ///< rad
  /// "" when valid, else the first bad field and its value.
  std::string Validate() const;
};

struct PoseJump {
  bool jumped = false;
  double translation_m = 0.0;
  double rotation_rad = 0.0;
  double dt_s = 0.0;
  std::string reason;  ///< "" unless jumped
};

/// Compares two stamped poses of the same body against the limits.
PoseJump CheckPoseJump(const StampedPose& previous, const StampedPose& current,
                       const PoseJumpLimits& limits);

}  // namespace footfall::mapping
