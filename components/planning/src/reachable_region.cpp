#include "footfall/planning/reachable_region.hpp"

#include <cmath>

namespace footfall::planning {

ReachableRegion::ReachableRegion(const KinematicLimits& limits, double forward_sampling_bias)
    : limits_(limits), forward_sampling_bias_(forward_sampling_bias) {}

Footstep ReachableRegion::RandomFootstep(const Footstep& support, double fwd_x, double fwd_y,
                                         Rng& rng) const {
  Heading hq;
  return RandomFootstep(support, Heading::Of(support.yaw), fwd_x, fwd_y, rng, &hq);
}

Footstep ReachableRegion::RandomFootstep(const Footstep& support, const Heading& hs, double fwd_x,
                                         double fwd_y, Rng& rng, Heading* hq) const {
  const double c = hs.c, s = hs.s;
  const KinematicLimits& k = limits_;
  // Step length: uniform (the paper), or with probability forward_sampling_bias from the
  // half of the range that advances more along the commanded direction.
  double lo = k.min_step_x, hi = k.max_step_x;
  const double fwd_in_support = c * fwd_x + s * fwd_y;  // command along the support's x
  if (fwd_in_support != 0.0 && rng.Uniform() < forward_sampling_bias_) {
    const double mid = 0.5 * (lo + hi);
    if (fwd_in_support > 0.0) lo = mid; else hi = mid;
  }
  const double dx = rng.Uniform(lo, hi);
  Footstep q;
  q.side = Other(support.side);
  const double sign = q.side == Side::kLeft ? 1.0 : -1.0;
  const double dy = sign * rng.Uniform(k.min_step_width, k.max_step_width);
  // Toe-out is positive yaw for the left foot, negative for the right.
  const double dyaw = q.side == Side::kLeft ? rng.Uniform(-k.max_yaw_in, k.max_yaw_out)
                                            : rng.Uniform(-k.max_yaw_out, k.max_yaw_in);
  q.x = support.x + c * dx - s * dy;
  q.y = support.y + s * dx + c * dy;
  q.z = support.z;
  q.yaw = WrapAngle(support.yaw + dyaw);
  *hq = hs.Turned(dyaw);
  return q;
}

bool ReachableRegion::Contains(const Footstep& support, const Footstep& step) const {
  return Contains(support, Heading::Of(support.yaw), step);
}

bool ReachableRegion::Contains(const Footstep& support, const Heading& hs,
                               const Footstep& step) const {
  if (step.side == support.side) return false;  // left/right alternation
  const double dx = step.x - support.x, dy = step.y - support.y;
  const RelativePose r{hs.c * dx + hs.s * dy, -hs.s * dx + hs.c * dy,
                       WrapAngle(step.yaw - support.yaw)};
  const KinematicLimits& k = limits_;
  constexpr double kEps = 1e-9;
  const double sign = step.side == Side::kLeft ? 1.0 : -1.0;
  const double width = sign * r.y, yaw_out = sign * r.yaw;
  return r.x >= k.min_step_x - kEps && r.x <= k.max_step_x + kEps &&
         width >= k.min_step_width - kEps && width <= k.max_step_width + kEps &&
         yaw_out >= -k.max_yaw_in - kEps && yaw_out <= k.max_yaw_out + kEps;
}

}  // namespace footfall::planning
