#include "footfall/control/swing_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace footfall::control {
namespace {

FootPose Foot(double x, double y, double z = 0.0, double yaw = 0.0) {
  FootPose p;
  p.position = Eigen::Vector3d(x, y, z);
  p.yaw = yaw;
  return p;
}

TEST(SwingTrajectory, LiftsClearsAndLands) {
  SwingTrajectory s;
  s.Start(Foot(0, 0.1), Foot(0.4, 0.1, 0.1, 0.2), 1.0, 0.5, 0.05, std::nan(""));
  EXPECT_NEAR(s.Eval(1.0).position.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.Eval(1.04).position.x(), 0.0, 1e-12);  // vertical lift before 10%
  EXPECT_GT(s.Eval(1.04).position.z(), 0.0);
  EXPECT_NEAR(s.Eval(1.25).position.z(), 0.15, 1e-12);  // apex: higher foothold + 5 cm
  EXPECT_NEAR(s.Eval(1.45).position.x(), 0.4, 1e-12);   // above the landing at 90%
  const SwingState end = s.Eval(1.5);
  EXPECT_NEAR(end.position.z(), 0.1, 1e-12);
  EXPECT_NEAR(end.velocity.norm(), 0.0, 1e-9);
  EXPECT_NEAR(end.yaw, 0.2, 1e-12);
}

TEST(SwingTrajectory, ClearsTerrainBetweenFootholds) {
  SwingTrajectory s;
  s.Start(Foot(0, 0.1), Foot(0.4, 0.1), 0.0, 0.5, 0.05, 0.12);
  EXPECT_NEAR(s.apex_height(), 0.17, 1e-12);
}

// A landing moved 8 cm mid-swing: position, velocity and acceleration stay continuous.
TEST(SwingTrajectory, RetargetIsContinuousInPositionVelocityAcceleration) {
  SwingTrajectory s;
  s.Start(Foot(0, 0.1), Foot(0.4, 0.1), 0.0, 0.5, 0.05, std::nan(""));
  for (double t_change : {0.03, 0.15, 0.3}) {
    SwingTrajectory r = s;
    const SwingState before = r.Eval(t_change);
    r.Retarget(Foot(0.48, 0.14), 0.05, std::nan(""), t_change);
    const SwingState after = r.Eval(t_change);
    EXPECT_LT((after.position - before.position).norm(), 1e-12) << t_change;
    EXPECT_LT((after.velocity - before.velocity).norm(), 1e-9) << t_change;
    EXPECT_LT((after.acceleration - before.acceleration).norm(), 1e-6) << t_change;
    const SwingState end = r.Eval(0.5);
    EXPECT_NEAR(end.position.x(), 0.48, 1e-12);
    EXPECT_NEAR(end.position.y(), 0.14, 1e-12);
    EXPECT_NEAR(end.position.z(), 0.0, 1e-12);
    // No jump anywhere on the way either: sample densely.
    SwingState prev = r.Eval(t_change);
    for (double t = t_change + 1e-3; t <= 0.5; t += 1e-3) {
      const SwingState now = r.Eval(t);
      EXPECT_LT((now.position - prev.position).norm(), 0.01) << t;
      EXPECT_LT((now.velocity - prev.velocity).norm(), 0.2) << t;
      prev = now;
    }
  }
}

TEST(SwingTrajectory, RetargetAfterApexRegeneratesTheDescent) {
  SwingTrajectory s;
  s.Start(Foot(0, 0.1), Foot(0.4, 0.1), 0.0, 0.5, 0.05, std::nan(""));
  const SwingState before = s.Eval(0.32);
  s.Retarget(Foot(0.4, 0.1, 0.03), 0.05, std::nan(""), 0.32);
  EXPECT_LT((s.Eval(0.32).position - before.position).norm(), 1e-12);
  EXPECT_NEAR(s.Eval(0.5).position.z(), 0.03, 1e-12);
}

TEST(SwingOptions, ValidateNamesTheField) {
  SwingOptions o;
  o.apex_fraction = 1.5;
  EXPECT_NE(o.Validate().find("apex_fraction"), std::string::npos);
}

}  // namespace
}  // namespace footfall::control
