// Small geometry on sole poses: moving offsets between a foot's frame and the map frame,
// and the sole-overlap test behind "no crossing of the legs".
#pragma once

#include <cmath>

#include "footfall/planning/footstep.hpp"

namespace footfall::planning {

/// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

/// Pose of `step` in the frame of `support` (x, y, yaw), for the reachable-region test.
struct RelativePose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};
inline RelativePose Relative(const Footstep& support, const Footstep& step) {
  const double c = std::cos(support.yaw), s = std::sin(support.yaw);
  const double dx = step.x - support.x, dy = step.y - support.y;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(step.yaw - support.yaw)};
}

/// True when the two soles (rectangles length x width, at the poses' x, y, yaw) come
/// closer than `clearance`: separating-axis test of the rectangles, one grown by clearance.
bool SolesOverlap(const Footstep& a, const Footstep& b, double length, double width,
                  double clearance);

}  // namespace footfall::planning
