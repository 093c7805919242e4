#include "footfall/control/state_estimator.hpp"

#include <gtest/gtest.h>

namespace footfall::control {
namespace {

SensorInput Standing() {
  SensorInput in;
  const RobotModel m;
  in.q << m.q_stand, m.q_stand;
  for (Wrench& w : in.wrench) w.force.z() = 0.5 * m.TotalMass() * 9.81;
  return in;
}

TEST(StateEstimator, StandingPelvisAndComFromLegKinematics) {
  const RobotModel m;
  StateEstimator est(m, StateEstimatorOptions());
  FootPose soles[2];
  soles[0].position = Eigen::Vector3d(1.0, 0.1, 0.0);
  soles[1].position = Eigen::Vector3d(1.0, -0.1, 0.0);
  const bool support[2] = {true, true};
  const EstimatedState& s = est.Update(Standing(), support, soles);
  EXPECT_NEAR(s.pelvis.x(), 1.0, 1e-9);
  EXPECT_NEAR(s.pelvis.z(), 0.768, 5e-4);
  EXPECT_NEAR(s.pelvis_height, 0.768, 5e-4);
  EXPECT_NEAR(s.com.y(), 0.0, 1e-9);
  ASSERT_TRUE(s.zmp_valid);
  EXPECT_NEAR(s.zmp.x(), 1.0, 1e-9);  // no ankle torque: CoP under the ankles
  EXPECT_NEAR(s.zmp.y(), 0.0, 1e-9);
  EXPECT_NEAR(s.tilt.norm(), 0.0, 1e-12);
}

TEST(StateEstimator, ZmpFromAnkleWrenchUsesSimNotesFormula) {
  const RobotModel m;
  StateEstimator est(m, StateEstimatorOptions());
  FootPose soles[2];
  soles[0].position = Eigen::Vector3d(0, 0.1, 0);
  soles[1].position = Eigen::Vector3d(0, -0.1, 0);
  SensorInput in = Standing();
  in.wrench[1] = Wrench();  // all weight on the left foot
  in.wrench[0].force = Eigen::Vector3d(10.0, -5.0, 345.0);
  in.wrench[0].torque = Eigen::Vector3d(3.0, -7.0, 0.0);
  const bool support[2] = {true, false};
  const EstimatedState& s = est.Update(in, support, soles);
  // px = sx - (tau_y + d fx) / fz, py = sy + (tau_x - d fy) / fz, d = 0.05.
  EXPECT_NEAR(s.zmp.x(), 0.0 - (-7.0 + 0.05 * 10.0) / 345.0, 1e-9);
  EXPECT_NEAR(s.zmp.y(), 0.1 + (3.0 - 0.05 * -5.0) / 345.0, 1e-9);
}

TEST(StateEstimator, TiltFromImuAndCheckRejectsNonFiniteInput) {
  const RobotModel m;
  StateEstimator est(m, StateEstimatorOptions());
  FootPose soles[2];
  soles[0].position = Eigen::Vector3d(0, 0.1, 0);
  soles[1].position = Eigen::Vector3d(0, -0.1, 0);
  SensorInput in = Standing();
  in.imu_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  const bool support[2] = {true, true};
  EXPECT_NEAR(est.Update(in, support, soles).tilt.y(), 0.2, 1e-12);
  EXPECT_STREQ(in.Check(), "");
  in.q[3] = std::nan("");
  EXPECT_STRNE(in.Check(), "");
}

}  // namespace
}  // namespace footfall::control
