#include "footfall/control/com_model.hpp"

#include <gtest/gtest.h>

namespace footfall::control {
namespace {

TEST(CenterOfMassModel, TotalMassAndStandingHeight) {
  const RobotModel m;
  EXPECT_NEAR(m.TotalMass(), 35.2, 1e-9);
  const CenterOfMassModel c(m);
  const Eigen::Vector3d com = c.Com(Eigen::Vector3d(0, 0, 0.768), Eigen::Matrix3d::Identity(),
                                    m.q_stand, m.q_stand);
  EXPECT_NEAR(com.y(), 0.0, 1e-12);  // symmetric
  EXPECT_GT(com.z(), 0.68);
  EXPECT_LT(com.z(), 0.78);
}

TEST(CenterOfMassModel, PelvisFixPutsComOnItsReference) {
  const CenterOfMassModel c;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // Single support on the right foot with the left foot swung forward and up.
  const Eigen::Vector3d target(0.05, -0.07, 0.70);
  const PelvisSolution s = c.SolvePelvis(target, I, Eigen::Vector3d(0.25, 0.1, 0.06), I,
                                         Eigen::Vector3d(0.0, -0.1, 0.0), I,
                                         Eigen::Vector3d(0.05, -0.07, 0.70), 3);
  EXPECT_TRUE(s.ik_left.ok());
  EXPECT_TRUE(s.ik_right.ok());
  EXPECT_LT(s.residual, 1e-4);
  EXPECT_LT((c.Com(s.pelvis, I, s.q_left, s.q_right) - target).norm(), 1e-4);
  // The legs carry mass: the pelvis is not where the CoM is.
  EXPECT_GT((s.pelvis - target).norm(), 0.005);
}

}  // namespace
}  // namespace footfall::control
