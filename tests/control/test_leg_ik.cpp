#include "footfall/control/leg_ik.hpp"

#include <gtest/gtest.h>

#include <random>

namespace footfall::control {
namespace {

TEST(LegIk, StandingPoseMatchesRobotModel) {
  const LegIk ik;
  const RobotModel m;
  const LegPoints p = ik.Forward(Side::kLeft, m.q_stand, Eigen::Vector3d(0, 0, 0.768),
                                 Eigen::Matrix3d::Identity());
  // robot_model.md: pelvis 0.768 m above the soles, hip-to-ankle 0.7177 m.
  EXPECT_NEAR(p.sole.z(), 0.0, 5e-4);
  EXPECT_NEAR((p.hip - p.ankle).norm(), 0.7177, 5e-4);
  EXPECT_NEAR(p.sole.x(), 0.0, 1e-9);
  EXPECT_NEAR(p.sole.y(), 0.1, 1e-12);
  EXPECT_TRUE(p.foot_rotation.isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  // Positive knee bends the knee: the knee is ahead of the hip-ankle line.
  EXPECT_GT(p.knee.x(), 0.0);
}

TEST(LegIk, RoundTripsWithForwardKinematics) {
  const LegIk ik;
  const RobotModel m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    LegJoints q;
    for (int j = 0; j < 6; ++j) q[j] = m.q_min[j] + (0.05 + 0.9 * u(rng)) * (m.q_max[j] - m.q_min[j]);
    q[3] = 0.1 + 2.0 * u(rng);  // a bent knee: the solution branch the IK returns
    const Side side = trial % 2 ? Side::kLeft : Side::kRight;
    const Eigen::Vector3d pelvis(0.1 * u(rng), 0.1 * u(rng), 0.7 + 0.1 * u(rng));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3 * (u(rng) - 0.5), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const LegPoints p = ik.Forward(side, q, pelvis, R);
    const IkResult r = ik.Solve(side, pelvis, R, p.sole, p.foot_rotation);
    ASSERT_TRUE(r.ok()) << "trial " << trial;
    const LegPoints back = ik.Forward(side, r.q, pelvis, R);
    EXPECT_LT((back.sole - p.sole).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((back.foot_rotation - p.foot_rotation).norm(), 1e-9) << "trial " << trial;
    EXPECT_LT((r.q - q).norm(), 1e-7) << "trial " << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 2000);
}

TEST(LegIk, ReportsUnreachableTargetsAndStretchesTowardsThem) {
  const LegIk ik;
  const Eigen::Vector3d pelvis(0, 0, 0.768);
  const IkResult r = ik.Solve(Side::kLeft, pelvis, Eigen::Matrix3d::Identity(),
                              Eigen::Vector3d(0.0, 0.1, -0.2), Eigen::Matrix3d::Identity());
  EXPECT_EQ(r.status, IkStatus::kUnreachable);
  EXPECT_NEAR(r.overreach, 0.918 - 0.8, 1e-3);
  EXPECT_NEAR(r.q[3], 0.0, 1e-12);  // stretched knee
}

TEST(LegIk, ClampsToJointLimits) {
  const LegIk ik;
  // A foot yawed 1.2 rad needs hip yaw beyond its 0.8 rad limit.
  const Eigen::Matrix3d foot = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const IkResult r = ik.Solve(Side::kLeft, Eigen::Vector3d(0, 0, 0.72), Eigen::Matrix3d::Identity(),
                              Eigen::Vector3d(0, 0.1, 0), foot);
  EXPECT_EQ(r.status, IkStatus::kJointLimit);
  EXPECT_EQ(r.limited_joint, 0);
  EXPECT_DOUBLE_EQ(r.q[0], 0.8);
}

}  // namespace
}  // namespace footfall::control
