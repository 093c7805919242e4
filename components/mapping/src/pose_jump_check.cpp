#include "footfall/mapping/pose_jump_check.hpp"

#include <cmath>
#include <sstream>

namespace footfall::mapping {

std::string PoseJumpLimits::Validate() const {
  auto bad = [](const char* f, double v) {
    std::ostringstream s;
    s << "PoseJumpLimits." << f << " = " << v << ": must be finite and >= 0";
    return s.str();
  };
  if (!(max_linear_speed_mps >= 0) || !std::isfinite(max_linear_speed_mps)) return bad("max_linear_speed_mps", max_linear_speed_mps);
  if (!(max_angular_speed_radps >= 0) || !std::isfinite(max_angular_speed_radps)) return bad("max_angular_speed_radps", max_angular_speed_radps);
  if (!(translation_margin_m >= 0) || !std::isfinite(translation_margin_m)) return bad("translation_margin_m", translation_margin_m);
  if (!(rotation_margin_rad >= 0) || !std::isfinite(rotation_margin_rad)) return bad("rotation_margin_rad", rotation_margin_rad);
  return "";
}

PoseJump CheckPoseJump(const StampedPose& previous, const StampedPose& current,
                       const PoseJumpLimits& limits) {
  PoseJump j;
  j.dt_s = current.stamp_s - previous.stamp_s;
  const Eigen::Isometry3d delta = previous.pose.inverse() * current.pose;
  j.translation_m = delta.translation().norm();
  j.rotation_rad = Eigen::AngleAxisd(delta.linear()).angle();
  const double dt = std::abs(j.dt_s);
  const double max_t = limits.translation_margin_m + limits.max_linear_speed_mps * dt;
  const double max_r = limits.rotation_margin_rad + limits.max_angular_speed_radps * dt;
  std::ostringstream why;
  if (!std::isfinite(j.translation_m) || !std::isfinite(j.rotation_rad)) {
    why << "pose not finite";
  } else if (j.translation_m > max_t) {
    why << "pose jumped " << j.translation_m << " m in " << j.dt_s << " s (bound " << max_t << " m)";
  } else if (j.rotation_rad > max_r) {
    why << "pose jumped " << j.rotation_rad << " rad in " << j.dt_s << " s (bound " << max_r << " rad)";
  }
  j.reason = why.str();
  j.jumped = !j.reason.empty();
  return j;
}

}  // namespace footfall::mapping
