// ReachableRegion: RandomFootstep of Algorithm 1 and the kinematic region it samples.
#include "footfall/planning/reachable_region.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace footfall::planning {
namespace {

TEST(ReachableRegion, RandomFootstepAlternatesAndStaysInsideTheLimits) {
  KinematicLimits k;
  const ReachableRegion region(k, 0.5);
  Rng rng(3);
  Footstep support;
  support.side = Side::kRight;
  support.x = 0.4;
  support.y = -0.2;
  support.yaw = 0.7;
  double min_x = 1, max_x = -1, min_w = 1, max_w = -1;
  for (int i = 0; i < 20000; ++i) {
    const Footstep q = region.RandomFootstep(support, 1.0, 0.0, rng);
    ASSERT_EQ(q.side, Side::kLeft);
    ASSERT_TRUE(region.Contains(support, q));
    const RelativePose r = Relative(support, q);
    min_x = std::min(min_x, r.x);
    max_x = std::max(max_x, r.x);
    min_w = std::min(min_w, r.y);
    max_w = std::max(max_w, r.y);
    support.side = Side::kRight;
  }
  // The samples cover the whole region (uniform part of the mixture).
  EXPECT_NEAR(min_x, k.min_step_x, 0.01);
  EXPECT_NEAR(max_x, k.max_step_x, 0.01);
  EXPECT_NEAR(min_w, k.min_step_width, 0.01);
  EXPECT_NEAR(max_w, k.max_step_width, 0.01);
}

TEST(ReachableRegion, ForwardSamplingBiasFavoursTheCommandedHalf) {
  const KinematicLimits k;
  const ReachableRegion uniform(k, 0.0), biased(k, 0.8);
  Rng a(1), b(1);
  Footstep support;  // left foot at the origin, heading +x
  const double mid = 0.5 * (k.min_step_x + k.max_step_x);
  int ahead_uniform = 0, ahead_biased = 0, behind_biased_back = 0;
  for (int i = 0; i < 10000; ++i) {
    ahead_uniform += Relative(support, uniform.RandomFootstep(support, 1, 0, a)).x > mid;
    ahead_biased += Relative(support, biased.RandomFootstep(support, 1, 0, b)).x > mid;
    behind_biased_back += Relative(support, biased.RandomFootstep(support, -1, 0, b)).x < mid;
  }
  EXPECT_NEAR(ahead_uniform / 10000.0, 0.5, 0.03);
  EXPECT_NEAR(ahead_biased / 10000.0, 0.9, 0.03);
  EXPECT_NEAR(behind_biased_back / 10000.0, 0.9, 0.03);
}

TEST(ReachableRegion, ContainsRejectsEachLimitAndSameSide) {
  const KinematicLimits k;
  const ReachableRegion region(k, 0.0);
  Footstep support;
  support.side = Side::kLeft;
  Footstep q;
  q.side = Side::kRight;
  q.x = 0.2;
  q.y = -0.2;
  EXPECT_TRUE(region.Contains(support, q));
  Footstep same = q;
  same.side = Side::kLeft;
  EXPECT_FALSE(region.Contains(support, same));
  Footstep far = q;
  far.x = k.max_step_x + 0.01;
  EXPECT_FALSE(region.Contains(support, far));
  Footstep crossed = q;
  crossed.y = +0.05;  // the right foot left of the left foot: legs cross
  EXPECT_FALSE(region.Contains(support, crossed));
  Footstep narrow = q;
  narrow.y = -(k.min_step_width - 0.01);
  EXPECT_FALSE(region.Contains(support, narrow));
  Footstep toe_in = q;
  toe_in.yaw = k.max_yaw_in + 0.01;  // right foot turned left = toe-in
  EXPECT_FALSE(region.Contains(support, toe_in));
  Footstep toe_out = q;
  toe_out.yaw = -(k.max_yaw_out - 0.01);
  EXPECT_TRUE(region.Contains(support, toe_out));
}

TEST(FootFrame, StanceRelativeRoundTrip) {
  Footstep stance;
  stance.side = Side::kRight;
  stance.x = 0.3;
  stance.y = -0.1;
  stance.z = 0.12;
  stance.yaw = 3.0;
  Footstep step = stance;
  step.side = Side::kLeft;
  step.x = 0.1;
  step.y = 0.05;
  step.z = 0.2;
  step.yaw = -3.0;
  const Footstep rel = InFrameOf(stance, step);
  EXPECT_NEAR(rel.z, 0.08, 1e-12);
  EXPECT_NEAR(rel.yaw, WrapAngle(-6.0), 1e-12);
  EXPECT_NEAR(std::hypot(rel.x, rel.y), std::hypot(0.2, 0.15), 1e-12);
  const Footstep back = FromFrameOf(stance, rel);
  EXPECT_NEAR(back.x, step.x, 1e-12);
  EXPECT_NEAR(back.y, step.y, 1e-12);
  EXPECT_NEAR(back.z, step.z, 1e-12);
  EXPECT_NEAR(WrapAngle(back.yaw - step.yaw), 0.0, 1e-12);
  EXPECT_EQ(back.side, Side::kLeft);
  // A small turn via the series equals sin/cos.
  const Heading h = Heading::Of(1.0).Turned(0.35);
  EXPECT_NEAR(h.c, std::cos(1.35), 1e-9);
  EXPECT_NEAR(h.s, std::sin(1.35), 1e-9);
}

}  // namespace
}  // namespace footfall::planning
