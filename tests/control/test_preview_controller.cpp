#include "footfall/control/preview_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace footfall::control {
namespace {

TEST(PreviewController, GainsMatchSimNotesAt2ms) {
  PreviewOptions o;  // T = 2 ms, N = 800, Q = 1, R = 1e-6, z_c = 0.70
  const PreviewGains g = PreviewController::ComputeGains(o);
  EXPECT_NEAR(g.ks, 758.7, 0.1);
  EXPECT_NEAR(g.kx[0], 2.056e5, 0.001e5);
  EXPECT_NEAR(g.kx[1], 5.59e4, 0.01e4);
  EXPECT_NEAR(g.kx[2], 267.9, 0.1);
  EXPECT_EQ(static_cast<int>(g.gp.size()), 800);
  EXPECT_DOUBLE_EQ(g.gp[0], -g.ks);
  // The preview gains decay over the horizon: the far future hardly matters.
  EXPECT_LT(std::abs(g.gp.back()), 1e-2 * std::abs(g.gp[1]));
  // Their sum is -K_x[0] up to the horizon's truncated tail (steady state: u = 0 on the ZMP).
  double sum = 0.0;
  for (double v : g.gp) sum += v;
  EXPECT_NEAR(sum, -g.kx[0], 0.005 * g.kx[0]);
}

TEST(PreviewController, GainsMatchJrlWalkgenAt5ms) {
  PreviewOptions o;
  o.dt = 0.005;
  o.com_height = 0.814;
  const PreviewGains g = PreviewController::ComputeGains(o);
  EXPECT_NEAR(g.ks, 618.7, 0.1);
  EXPECT_NEAR(g.kx[0], 72719.0, 1.0);
  EXPECT_NEAR(g.kx[1], 21550.0, 1.0);
  EXPECT_NEAR(g.kx[2], 177.01, 0.01);
}

TEST(PreviewController, RejectsBadOptionsNamingTheField) {
  PreviewOptions o;
  o.com_height = -1.0;
  try {
    PreviewController c(o);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("com_height"), std::string::npos) << e.what();
  }
  o = PreviewOptions();
  o.r = 0.0;
  EXPECT_THROW(PreviewController c(o), std::invalid_argument);
}

// The cart-table model is its own plant here: the ZMP C x must follow a stepping reference
// (alternating +-0.1 m every 0.7 s, linear 0.2 s transitions) within 1 cm.
TEST(PreviewController, ZmpTracksSteppingReferenceWithin1cm) {
  PreviewOptions o;
  PreviewController pc(o);
  const int n = pc.preview_steps() + 1;
  auto ref = [](double t) {
    if (t < 1.0) return 0.0;
    const double period = 0.7, ds = 0.2;
    const int k = static_cast<int>((t - 1.0) / period);
    const double tau = (t - 1.0) - k * period;
    const double cur = (k % 2 == 0) ? 0.1 : -0.1;
    const double prev = k == 0 ? 0.0 : -cur;
    if (tau < ds) return prev + (cur - prev) * tau / ds;
    return cur;
  };
  std::vector<double> rx(n), ry(n);
  pc.Reset(Eigen::Vector2d::Zero());
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * o.dt;
    for (int j = 0; j < n; ++j) {
      rx[j] = 0.3 * std::max(0.0, t + j * o.dt - 1.0);  // 0.3 m/s forward from t = 1 s
      ry[j] = ref(t + j * o.dt);
    }
    pc.Update(rx.data(), ry.data());
    const double t1 = t + o.dt;  // the state is now at t + dt
    const Eigen::Vector2d p = pc.zmp();
    if (t > 0.5) {
      worst = std::max(worst, std::abs(p.y() - ref(t1)));
      worst = std::max(worst, std::abs(p.x() - 0.3 * std::max(0.0, t1 - 1.0)));
    }
  }
  EXPECT_LT(worst, 0.01);
}

// Nishiwaki-Kagami: changing the reference at any tick leaves the CoM continuous (the
// jerk changes smoothly too: Katayama's incremental law), and the new reference acts at once.
TEST(PreviewController, ReferenceChangeKeepsComAndZmpContinuous) {
  PreviewOptions o;
  PreviewController pc(o);
  const int n = pc.preview_steps() + 1;
  std::vector<double> rx(n, 0.0), ry(n, 0.0);
  pc.Reset(Eigen::Vector2d::Zero());
  for (int k = 0; k < 500; ++k) pc.Update(rx.data(), ry.data());
  // The future ZMP jumps 8 cm forward 0.3 s from now (a landing moved mid-swing).
  for (int j = 0; j < n; ++j) rx[j] = j * o.dt > 0.3 ? 0.08 : 0.0;
  Eigen::Vector2d c_prev = pc.com(), v_prev = pc.com_velocity(), p_prev = pc.zmp();
  double max_dv = 0.0, max_dp = 0.0, min_p = 0.0;
  for (int k = 0; k < 300; ++k) {
    pc.Update(rx.data(), ry.data());
    for (int j = 0; j + 1 < n; ++j) rx[j] = rx[j + 1];
    EXPECT_LT((pc.com() - c_prev).norm(), 1e-3);
    max_dv = std::max(max_dv, (pc.com_velocity() - v_prev).norm());
    if (k < 140) max_dp = std::max(max_dp, (pc.zmp() - p_prev).norm());  // before the step itself
    min_p = std::min(min_p, pc.zmp().x());
    c_prev = pc.com();
    v_prev = pc.com_velocity();
    p_prev = pc.zmp();
  }
  EXPECT_LT(max_dv, 0.005);   // < 2.5 m/s^2 equivalent: no velocity jump
  EXPECT_LT(max_dp, 0.01);    // the model ZMP moves < 1 cm a tick: no 8 cm jump
  EXPECT_GT(min_p, -0.06);    // a modest excursion inside the foot, not a lurch
  EXPECT_GT(pc.com_velocity().x(), 0.02);  // it acted: the CoM is under way
}

}  // namespace
}  // namespace footfall::control
