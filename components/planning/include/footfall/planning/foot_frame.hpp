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

/// cos and sin of a foot's yaw, carried along so the sampling loop computes them once per
/// footstep (they dominated its cost).
struct Heading {
  double c = 1.0, s = 0.0;
  static Heading Of(double yaw) { return {std::cos(yaw), std::sin(yaw)}; }
  /// The heading turned by a small angle a (|a| <= 0.8 rad; Taylor series to a^8, error
  /// below 1e-7 at 0.8 and 1e-10 at 0.35 rad), without calling sin and cos.
  Heading Turned(double a) const {
    const double a2 = a * a;
    const double sa = a * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0 * (1.0 - a2 / 72.0))));
    const double ca = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0)));
    return {c * ca - s * sa, s * ca + c * sa};
  }
};

/// Pose of `step` in the frame of `support` (x, y, yaw), for the reachable-region test.
struct RelativePose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};
inline RelativePose Relative(const Footstep& support, const Footstep& step) {
  const double c = std::cos(support.yaw), s = std::sin(support.yaw);
  const double dx = step.x - support.x, dy = step.y - support.y;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(step.yaw - support.yaw)};
}

/// `step` expressed in the frame of `frame` (x, y, yaw in frame's sole frame, z relative to
/// its sole): the stance-relative form FootstepPlan carries. Side, region, safety kept.
inline Footstep InFrameOf(const Footstep& frame, const Footstep& step) {
  const RelativePose r = Relative(frame, step);
  Footstep out = step;
  out.x = r.x;
  out.y = r.y;
  out.z = step.z - frame.z;
  out.yaw = r.yaw;
  return out;
}

/// The inverse of InFrameOf: a step given relative to `frame`, back in frame's frame.
inline Footstep FromFrameOf(const Footstep& frame, const Footstep& relative) {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw);
  Footstep out = relative;
  out.x = frame.x + c * relative.x - s * relative.y;
  out.y = frame.y + s * relative.x + c * relative.y;
  out.z = frame.z + relative.z;
  out.yaw = WrapAngle(frame.yaw + relative.yaw);
  return out;
}

/// True when the two soles (rectangles length x width, at the poses' x, y, yaw) come
/// closer than `clearance`: separating-axis test of the rectangles, one grown by clearance.
bool SolesOverlap(const Footstep& a, const Footstep& b, double length, double width,
                  double clearance);
/// The same with the headings of a and b given.
bool SolesOverlap(const Footstep& a, const Heading& ha, const Footstep& b, const Heading& hb,
                  double length, double width, double clearance);

}  // namespace footfall::planning
