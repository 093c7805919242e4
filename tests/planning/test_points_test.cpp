// TestPoints: the test-point layout and RBF weights of Eq. 2 (Fig. 3c).
#include "footfall/planning/test_points.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace footfall::planning {
namespace {

TEST(TestPoints, ValidityPointsSpanTheSoleCornersFirst) {
  const TestPoints tp(FootGeometry{}, TestPointOptions{});
  ASSERT_EQ(tp.validity().size(), 9u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(std::abs(tp.validity()[i].x), 0.11, 1e-12);
    EXPECT_NEAR(std::abs(tp.validity()[i].y), 0.06, 1e-12);
  }
  for (const auto& p : tp.validity()) {
    EXPECT_LE(std::abs(p.x), 0.11 + 1e-12);
    EXPECT_LE(std::abs(p.y), 0.06 + 1e-12);
  }
}

TEST(TestPoints, ScoreWeightsAreRbfOfTheDistanceAndSumToOne) {
  TestPointOptions o;
  o.score_nx = 7;
  o.score_ny = 5;
  o.score_margin = 0.05;
  o.rbf_sigma = 0.08;
  const TestPoints tp(FootGeometry{}, o);
  ASSERT_EQ(tp.score().size(), 35u);
  double sum = 0.0, centre = 0.0, corner = 0.0, max_x = 0.0;
  for (const auto& p : tp.score()) {
    sum += p.weight;
    max_x = std::max(max_x, std::abs(p.x));
    if (p.x == 0.0 && p.y == 0.0) centre = p.weight;
    if (std::abs(p.x) > 0.159 && std::abs(p.y) > 0.109) corner = p.weight;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(max_x, 0.16, 1e-12);  // the sole's half length plus the margin
  const double r2 = 0.16 * 0.16 + 0.11 * 0.11;
  EXPECT_NEAR(corner / centre, std::exp(-r2 / (2 * 0.08 * 0.08)), 1e-9);
}

}  // namespace
}  // namespace footfall::planning
