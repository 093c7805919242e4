#include "footfall/sim/vio_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace footfall::sim {
namespace {

Eigen::Isometry3d Walk(double t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.3 * t, 0.02 * std::sin(3 * t), 0.77);
  T.linear() = Eigen::AngleAxisd(0.05 * std::sin(2 * t), Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T;
}

TEST(VioModel, WhiteNoiseHasTheConfiguredSpread) {
  VioOptions o;
  o.position_noise_m = 0.002;
  o.orientation_noise_rad = 0.003;
  o.position_random_walk = 0;
  o.yaw_random_walk = 0;
  VioModel vio(o);
  double sp = 0, sr = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double t = k / 200.0;
    const Eigen::Isometry3d truth = Walk(t);
    const Eigen::Isometry3d m = vio.Update(t, truth);
    sp += (m.translation() - truth.translation()).squaredNorm();
    sr += Eigen::AngleAxisd(truth.linear().transpose() * m.linear()).angle() *
          Eigen::AngleAxisd(truth.linear().transpose() * m.linear()).angle();
  }
  EXPECT_NEAR(std::sqrt(sp / (3 * n)), 0.002, 0.0001);
  EXPECT_NEAR(std::sqrt(sr / (3 * n)), 0.003, 0.00015);
}

TEST(VioModel, DriftGrowsLikeARandomWalk) {
  VioOptions o;
  o.position_noise_m = 0;
  o.orientation_noise_rad = 0;
  o.position_random_walk = 0.01;
  o.yaw_random_walk = 0.002;
  // Over many seeds, the drift after T seconds has sd = walk * sqrt(T) per axis.
  const double T = 20;
  double sx = 0, syaw = 0;
  const int seeds = 200;
  for (int s = 1; s <= seeds; ++s) {
    o.seed = s;
    VioModel vio(o);
    for (int k = 0; k <= 200 * T; ++k) vio.Update(k / 200.0, Walk(k / 200.0));
    sx += vio.drift_translation().x() * vio.drift_translation().x();
    syaw += vio.drift_yaw() * vio.drift_yaw();
  }
  EXPECT_NEAR(std::sqrt(sx / seeds), 0.01 * std::sqrt(T), 0.01 * std::sqrt(T) * 0.15);
  EXPECT_NEAR(std::sqrt(syaw / seeds), 0.002 * std::sqrt(T), 0.002 * std::sqrt(T) * 0.15);
}

TEST(VioModel, SeededAndZeroAtTheStart) {
  VioOptions o;
  VioModel a(o), b(o);
  o.seed = 7;
  VioModel c(o);
  Eigen::Isometry3d pa, pb, pc;
  for (int k = 0; k < 100; ++k) {
    pa = a.Update(k * 0.005, Walk(k * 0.005));
    pb = b.Update(k * 0.005, Walk(k * 0.005));
    pc = c.Update(k * 0.005, Walk(k * 0.005));
    ASSERT_TRUE(pa.matrix() == pb.matrix());
  }
  EXPECT_FALSE(pa.matrix() == pc.matrix());
  o.position_noise_m = o.orientation_noise_rad = 0;
  VioModel d(o);
  EXPECT_TRUE(d.Update(3.0, Walk(3.0)).isApprox(Walk(3.0), 1e-12));  // first sample: no drift
}

TEST(VioOptions, ValidateNamesTheField) {
  VioOptions o;
  o.yaw_random_walk = -1;
  try {
    VioModel v(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("VioOptions.yaw_random_walk = -1"), std::string::npos);
  }
}

}  // namespace
}  // namespace footfall::sim
