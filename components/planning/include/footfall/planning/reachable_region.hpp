// The kinematic reachable region of a support footstep (paper Sec. V, Fig. 3a) and
// RandomFootstep of Algorithm 1 (line 4): a next footstep for the other foot, drawn inside
// that region.
#pragma once

#include "footfall/planning/foot_frame.hpp"
#include "footfall/planning/footstep.hpp"
#include "footfall/planning/planner_options.hpp"
#include "footfall/planning/random.hpp"

namespace footfall::planning {

class ReachableRegion {
 public:
  ReachableRegion(const KinematicLimits& limits, double forward_sampling_bias);

  /// Algorithm 1, RandomFootstep(q_sup): side = the other foot; (dx, dy, dyaw) uniform in
  /// the region of that side, except that with probability forward_sampling_bias dx is
  /// drawn from the half of [min_step_x, max_step_x] that advances more along the
  /// commanded direction (fwd_x, fwd_y: unit vector in the map frame, or zero for none).
  /// z, region and safety are left for ValidityTest and SafetyScore.
  Footstep RandomFootstep(const Footstep& support, double fwd_x, double fwd_y, Rng& rng) const;
  /// The same with the support's heading given; writes the new step's heading to *hq.
  Footstep RandomFootstep(const Footstep& support, const Heading& hs, double fwd_x, double fwd_y,
                          Rng& rng, Heading* hq) const;

  /// True when `step` lies in the region of `support` (opposite sides, x, width and yaw
  /// limits). Heights are ValidityTest's part.
  bool Contains(const Footstep& support, const Footstep& step) const;
  /// The same with the support's heading given.
  bool Contains(const Footstep& support, const Heading& hs, const Footstep& step) const;

  const KinematicLimits& limits() const { return limits_; }

 private:
  KinematicLimits limits_;
  double forward_sampling_bias_;
};

}  // namespace footfall::planning
