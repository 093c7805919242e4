// SafetyScore: Eq. 2 per footstep, the paper's indicator and the edge-distance grading.
#include "footfall/planning/safety_score.hpp"

#include <gtest/gtest.h>

#include "stepping_stone_maps.hpp"

namespace footfall::planning {
namespace {

Footstep On(double x, double y, int region) {
  Footstep q;
  q.x = x;
  q.y = y;
  q.region = region;
  return q;
}

TEST(SafetyScore, CentredFootScoresHigherThanOneNearTheEdgeInBothModes) {
  testing::TestScene s;
  s.boxes.push_back(testing::Box("stone", 0.0, 0.0, 0.1, 0.32, 0.26));
  testing::Rasterize(&s);
  PlannerOptions o;
  const TestPoints points(o.foot, o.test_points);
  for (SafetyMode mode : {SafetyMode::kIndicator, SafetyMode::kEdgeDistance}) {
    SafetyOptions so;
    so.mode = mode;
    const SafetyScore score(so, points);
    const double centred = score.Score(On(0.0, 0.0, 0), s.map);
    const double near_edge = score.Score(On(0.04, 0.06, 0), s.map);
    EXPECT_GT(centred, near_edge) << static_cast<int>(mode);
    EXPECT_GE(near_edge, 0.0);
    EXPECT_LE(centred, 1.0 + 1e-12);
    EXPECT_EQ(score.Score(On(0.0, 0.0, 3), s.map), 0.0);  // another region: nothing onto G
  }
}

TEST(SafetyScore, AFootInTheMiddleOfAFieldScoresOne) {
  testing::TestScene s;
  s.boxes.push_back(testing::Box("field", 0.0, 0.0, 0.1, 2.0, 2.0));
  testing::Rasterize(&s);
  PlannerOptions o;
  const TestPoints points(o.foot, o.test_points);
  for (SafetyMode mode : {SafetyMode::kIndicator, SafetyMode::kEdgeDistance}) {
    SafetyOptions so;
    so.mode = mode;
    EXPECT_NEAR(SafetyScore(so, points).Score(On(0.1, -0.2, 0), s.map), 1.0, 1e-9);
  }
}

TEST(SafetyScore, EdgeDistanceModeGradesWhereTheIndicatorIsFlat) {
  // Two feet whose test points are all on the stone: the paper's indicator cannot tell them
  // apart, the edge-distance grading prefers the one farther from the edge.
  testing::TestScene s;
  s.boxes.push_back(testing::Box("stone", 0.0, 0.0, 0.1, 0.60, 0.50));
  testing::Rasterize(&s);
  PlannerOptions o;
  const TestPoints points(o.foot, o.test_points);
  SafetyOptions ind, edge;
  ind.mode = SafetyMode::kIndicator;
  edge.mode = SafetyMode::kEdgeDistance;
  const Footstep a = On(0.0, 0.0, 0), b = On(0.15, 0.0, 0);  // b: outline 2 cm from the edge
  EXPECT_NEAR(SafetyScore(ind, points).Score(a, s.map), SafetyScore(ind, points).Score(b, s.map), 1e-12);
  EXPECT_GT(SafetyScore(edge, points).Score(a, s.map), SafetyScore(edge, points).Score(b, s.map));
}

}  // namespace
}  // namespace footfall::planning
