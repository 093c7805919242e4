// Pose helpers for the adapter: interpolation, the pose buffer, the levelled frame, jumps.
#include "footfall/mapping/pose_interpolation.hpp"

#include <gtest/gtest.h>

#include "footfall/mapping/pose_jump_check.hpp"

namespace footfall::mapping {
namespace {

StampedPose At(double t, double x, double yaw) {
  StampedPose p;
  p.stamp_s = t;
  p.pose.translation() = Eigen::Vector3d(x, 0.0, 0.8);
  p.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

TEST(PoseInterpolation, InterpolatesTranslationAndRotation) {
  const auto T = InterpolatePose(At(1.0, 0.0, 0.0), At(2.0, 1.0, 0.4), 1.25);
  EXPECT_NEAR(T.translation().x(), 0.25, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(T.linear()).angle(), 0.1, 1e-9);
  // Clamped, no extrapolation.
  EXPECT_NEAR(InterpolatePose(At(1.0, 0.0, 0.0), At(2.0, 1.0, 0.4), 3.0).translation().x(), 1.0, 1e-12);
}

TEST(PoseInterpolation, LookupHonoursTheTolerance) {
  EXPECT_TRUE(LookupPose(At(1.0, 0, 0), At(1.005, 0.01, 0), 1.002, 0.01).ok);
  const auto far = LookupPose(At(1.0, 0, 0), At(1.005, 0.01, 0), 1.5, 0.01);
  EXPECT_FALSE(far.ok);
  EXPECT_NE(far.reason.find("no pose within 0.01 s"), std::string::npos) << far.reason;
  const auto gap = LookupPose(At(1.0, 0, 0), At(1.2, 0.1, 0), 1.1, 0.01);
  EXPECT_FALSE(gap.ok);
  EXPECT_NE(gap.reason.find("gap"), std::string::npos) << gap.reason;
  const auto held = LookupPose(At(1.0, 0, 0), At(1.005, 0.01, 0), 1.008, 0.01);
  ASSERT_TRUE(held.ok);
  EXPECT_NEAR(held.pose.translation().x(), 0.01, 1e-12);
  EXPECT_NEAR(held.gap_s, 0.003, 1e-12);
}

TEST(PoseBuffer, FindsTheBracketingPairInARing) {
  PoseBuffer buf(50);
  EXPECT_FALSE(buf.Lookup(0.0, 0.01).ok);
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(buf.Push(At(i * 0.005, i * 0.005 * 0.3, 0.0)));
  EXPECT_EQ(buf.size(), 50u);
  EXPECT_FALSE(buf.Push(At(0.5, 0, 0)));  // older than the newest
  const auto r = buf.Lookup(0.9012, 0.01);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.pose.translation().x(), 0.9012 * 0.3, 1e-9);
  EXPECT_FALSE(buf.Lookup(0.2, 0.01).ok);  // dropped from the ring
  EXPECT_THROW(PoseBuffer(1), std::invalid_argument);
}

// A request a little newer than the newest VIO pose: carried forward at the VIO's velocity
// (a walking base at 0.3 m/s turning 0.2 rad/s), not held, and only so far.
TEST(PoseBuffer, LookupAheadCarriesTheNewestMotionForwardWithinItsLimit) {
  PoseBuffer buf;
  for (int i = 0; i <= 100; ++i) ASSERT_TRUE(buf.Push(At(i * 0.005, i * 0.005 * 0.3, i * 0.005 * 0.2)));
  EXPECT_DOUBLE_EQ(buf.newest_stamp(), 0.5);
  const auto ahead = buf.LookupAhead(0.508, 0.05, 0.012);
  ASSERT_TRUE(ahead.ok) << ahead.reason;
  EXPECT_NEAR(ahead.gap_s, 0.008, 1e-12);
  EXPECT_NEAR(ahead.pose.translation().x(), 0.508 * 0.3, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(ahead.pose.linear()).angle(), 0.508 * 0.2, 1e-9);
  // Held (Lookup's rule) beyond the limit; interpolated as before inside the buffer.
  const auto held = buf.LookupAhead(0.53, 0.05, 0.012);
  ASSERT_TRUE(held.ok);
  EXPECT_NEAR(held.pose.translation().x(), 0.5 * 0.3, 1e-12);
  EXPECT_NEAR(buf.LookupAhead(0.2512, 0.05, 0.012).pose.translation().x(), 0.2512 * 0.3, 1e-9);
  // Too sparse to know the velocity: held.
  PoseBuffer sparse;
  ASSERT_TRUE(sparse.Push(At(0.0, 0.0, 0.0)));
  ASSERT_TRUE(sparse.Push(At(0.2, 0.06, 0.0)));
  EXPECT_NEAR(sparse.LookupAhead(0.205, 0.05, 0.012).pose.translation().x(), 0.06, 1e-12);
}

// The VIO's white noise (1 mm per axis, as the simulated VIO's default) must not be
// multiplied when a pose is carried forward: from the two newest 200 Hz samples, +-1 mm of
// alternating noise carried 10 ms ahead is off by 5 mm; over the 50 ms baseline, under 1.5 mm.
TEST(PoseBuffer, LookupAheadTakesItsVelocityOverABaselineNotFromTheNoise) {
  PoseBuffer buf;
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.005, noise = (i % 2 == 0 ? 1.0 : -1.0) * 0.001;
    ASSERT_TRUE(buf.Push(At(t, t * 0.3 + noise, 0.0)));
  }
  const double t = 0.51;
  const double truth = t * 0.3;
  const double baseline_error = std::abs(buf.LookupAhead(t, 0.05, 0.012).pose.translation().x() - truth);
  const double adjacent_error = std::abs(buf.LookupAhead(t, 0.05, 0.012, 0.0).pose.translation().x() - truth);
  EXPECT_NEAR(adjacent_error, 0.001 * (1 + 2 * 0.010 / 0.005), 1e-9);  // the old estimate
  EXPECT_LT(baseline_error, 0.0015);
  // Without noise the baseline changes nothing (constant velocity).
  PoseBuffer clean;
  for (int i = 0; i <= 100; ++i) ASSERT_TRUE(clean.Push(At(i * 0.005, i * 0.005 * 0.3, 0.0)));
  EXPECT_NEAR(clean.LookupAhead(t, 0.05, 0.012).pose.translation().x(), truth, 1e-9);
}

TEST(LevelledFrame, KeepsYawDropsRollAndPitch) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitX())).toRotationMatrix();
  T.translation() = Eigen::Vector3d(1, 2, 0.8);
  const Eigen::Isometry3d L = LevelledFrame(T);
  EXPECT_NEAR((L.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::atan2(L.linear()(1, 0), L.linear()(0, 0)), 0.7, 1e-12);
  EXPECT_TRUE(L.translation().isApprox(T.translation()));
  // A camera looking straight down from a pitched base still looks straight down, levelled.
  Eigen::Isometry3d base_T_cam = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d C = OpticalInLevelledBase(T, base_T_cam);
  EXPECT_TRUE(C.linear().isApprox(L.linear().transpose() * T.linear()));
}

TEST(PoseJumpCheck, ReportsJumpsBeyondTheBound) {
  PoseJumpLimits lim;
  EXPECT_EQ(lim.Validate(), "");
  EXPECT_FALSE(CheckPoseJump(At(1.0, 0.0, 0.0), At(1.033, 0.02, 0.01), lim).jumped);
  const PoseJump j = CheckPoseJump(At(1.0, 0.0, 0.0), At(1.033, 0.30, 0.0), lim);
  EXPECT_TRUE(j.jumped);
  EXPECT_NEAR(j.translation_m, 0.30, 1e-12);
  EXPECT_NE(j.reason.find("jumped 0.3 m"), std::string::npos) << j.reason;
  EXPECT_TRUE(CheckPoseJump(At(1.0, 0.0, 0.0), At(1.033, 0.0, 0.5), lim).jumped);
  lim.max_linear_speed_mps = -1;
  EXPECT_NE(lim.Validate().find("max_linear_speed_mps = -1"), std::string::npos);
}

}  // namespace
}  // namespace footfall::mapping
