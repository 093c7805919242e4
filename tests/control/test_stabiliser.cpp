#include "footfall/control/stabiliser.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace footfall::control {
namespace {

StabiliserInput DoubleSupportAtRest() {
  StabiliserInput in;
  in.feet[0].position = Eigen::Vector3d(0, 0.1, 0);
  in.feet[1].position = Eigen::Vector3d(0, -0.1, 0);
  in.com_ref = in.com = Eigen::Vector3d(0, 0, 0.7);
  for (Wrench& w : in.wrench) w.force.z() = 172.6;
  return in;
}

TEST(Stabiliser, DcmFeedbackPullsTheCommandedComBack) {
  StabiliserOptions o;
  o.dcm_com_gain = 0.5;  // SIM-NOTES' gain
  Stabiliser s(o);
  StabiliserInput in = DoubleSupportAtRest();
  s.Update(in, 0.002);                      // at rest: nothing to correct
  in.com_vel = Eigen::Vector3d(0.1, 0, 0);  // falling forward: xi ahead of its reference
  const StabiliserOutput out = s.Update(in, 0.002);
  const double omega = s.omega(), k = 0.5, kd = k / (omega * 0.002);
  EXPECT_NEAR(out.dcm.x() - out.dcm_ref.x(), 0.1 / omega, 1e-12);
  EXPECT_NEAR(out.dcm_deviation.x(), 0.1 / omega, 1e-12);
  EXPECT_NEAR(out.com_cmd.x(), -k * 0.1 / omega / (1 + k + kd), 1e-12);  // pulled back
  EXPECT_NEAR(out.zmp_compensated.x(), 2.0 * 0.1 / omega, 1e-12);        // p_c moves forward
}

// A perfect position-servoed robot (c_meas = last command) must not be disturbed, and a
// persistent deviation d must be met with SIM-NOTES' steady state -k/(1+k) d.
TEST(Stabiliser, DcmFeedbackOnAServoedPlantIsStableAndMatchesSimNotes) {
  for (double d : {0.0, 0.01}) {
    StabiliserOptions o;
    o.dcm_com_gain = 0.5;
    Stabiliser s(o);
    StabiliserInput in = DoubleSupportAtRest();
    Eigen::Vector3d last_cmd = in.com, last_meas = in.com, vel = Eigen::Vector3d::Zero();
    const double a = 1.0 - std::exp(-2.0 * M_PI * 20.0 * 0.002);
    StabiliserOutput out;
    double worst = 0.0;
    for (int k = 0; k < 1500; ++k) {
      in.com = last_cmd + Eigen::Vector3d(d, 0, 0);
      vel += a * ((in.com - last_meas) / 0.002 - vel);
      in.com_vel = vel;
      last_meas = in.com;
      out = s.Update(in, 0.002);
      if (k > 300) worst = std::max(worst, std::abs(out.com_cmd.x() - last_cmd.x()));
      last_cmd = out.com_cmd;
    }
    EXPECT_NEAR(out.com_cmd.x(), -0.5 / 1.5 * d, 1e-6) << d;
    EXPECT_LT(worst, 1e-6) << d;  // settled: no tick-to-tick oscillation
  }
}

TEST(Stabiliser, CompensatedZmpStaysInTheSupportFoot) {
  Stabiliser s;
  StabiliserInput in = DoubleSupportAtRest();
  in.support[0] = false;  // single support on the right foot
  in.zmp_ref = Eigen::Vector2d(0, -0.1);
  in.com_vel_ref = Eigen::Vector3d(-1.0, 0, 0);  // xi far ahead of its reference
  const StabiliserOutput out = s.Update(in, 0.002);
  EXPECT_NEAR(out.zmp_compensated.x(), 0.11, 1e-12);  // the toe
  EXPECT_NEAR(out.zmp_compensated.y(), -0.1, 1e-12);
}

TEST(Stabiliser, OutOfRangeGainsAreClampedWithAWarning) {
  StabiliserOptions o;
  o.dcm_com_gain = 7.0;
  o.ankle_admittance = -1.0;
  Stabiliser s(o);
  EXPECT_DOUBLE_EQ(s.options().dcm_com_gain, 2.0);
  EXPECT_DOUBLE_EQ(s.options().ankle_admittance, 0.0);
  ASSERT_EQ(s.warnings().size(), 2u);
  EXPECT_NE(s.warnings()[0].find("dcm_com_gain"), std::string::npos) << s.warnings()[0];
  EXPECT_NE(s.warnings()[1].find("ankle_admittance"), std::string::npos);
}

TEST(Stabiliser, ForceDistributionLengthensTheUnderloadedLeg) {
  StabiliserOptions o;
  o.force_admittance = 0.0005;
  Stabiliser s(o);
  StabiliserInput in = DoubleSupportAtRest();
  in.zmp_ref = Eigen::Vector2d(0, 0.05);  // 3/4 of the weight wanted on the left foot
  StabiliserOutput out;
  for (int k = 0; k < 100; ++k) out = s.Update(in, 0.002);  // but it is shared equally
  EXPECT_NEAR(out.force_ref[0], 0.75 * 35.2 * 9.81, 1e-9);
  EXPECT_LT(out.leg_dz[0], 0.0);  // left sole commanded lower: a longer leg pushes harder
  EXPECT_GT(out.leg_dz[1], 0.0);
}

TEST(Stabiliser, AnkleComplianceFollowsTheTorqueError) {
  Stabiliser s;  // ankle_admittance 0.01 rad/(N m s) by default
  StabiliserInput in = DoubleSupportAtRest();
  in.wrench[0].torque.y() = 5.0;  // CoP behind the sole centre on the left foot
  StabiliserOutput out;
  for (int k = 0; k < 10; ++k) out = s.Update(in, 0.002);
  EXPECT_GT(out.ankle_pitch[0], 0.0);  // toe down, moving the CoP forward
  EXPECT_DOUBLE_EQ(out.ankle_pitch[1], 0.0);
}

TEST(Stabiliser, VibrationDampingOpposesTheTiltRate) {
  StabiliserOptions o;
  o.damping_rate_gain = 0.1;
  Stabiliser s(o);
  StabiliserInput in = DoubleSupportAtRest();
  in.gyro = Eigen::Vector2d(0.0, 0.5);  // pitching forward
  const StabiliserOutput out = s.Update(in, 0.002);
  EXPECT_LT(out.damping_offset.x(), 0.0);
  EXPECT_NEAR(out.damping_offset.x(), -0.1 * 0.7 * 0.5, 1e-12);
}

}  // namespace
}  // namespace footfall::control
