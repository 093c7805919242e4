#include "footfall/sim/touchdown_recorder.hpp"

#include <gtest/gtest.h>

namespace footfall::sim {
namespace {

ContactState Feet(bool left, bool right, int box = 2) {
  ContactState c;
  c.foot_on_terrain = {left, right};
  c.foot_box = {left ? box : -1, right ? box : -1};
  return c;
}

TEST(TouchdownRecorder, CountsLandingsAfterASwingOnly) {
  TouchdownRecorder rec(0.05);
  GroundTruth t;
  rec.Update(0.0, t, Feet(true, true));
  rec.Update(0.1, t, Feet(true, false));   // right lifts
  rec.Update(0.12, t, Feet(true, true));   // 20 ms: chatter, not a step
  EXPECT_EQ(rec.steps(), 0);
  rec.Update(0.2, t, Feet(true, false));
  t.right_sole.translation() = Eigen::Vector3d(0.3, -0.1, 0.1);
  t.right_sole.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  rec.Update(0.6, t, Feet(true, true, 5));
  ASSERT_EQ(rec.steps(), 1);
  const Touchdown& d = rec.touchdowns()[0];
  EXPECT_EQ(d.side, 1);
  EXPECT_DOUBLE_EQ(d.time_s, 0.6);
  EXPECT_TRUE(d.sole.isApprox(Eigen::Vector3d(0.3, -0.1, 0.1)));
  EXPECT_NEAR(d.yaw, 0.2, 1e-12);
  EXPECT_EQ(d.box, 5);
  EXPECT_FALSE(d.forbidden);
  // A landing on forbidden ground is recorded as such.
  rec.Update(0.7, t, Feet(false, true));
  ContactState bad = Feet(false, true);
  bad.foot_on_forbidden[0] = true;
  rec.Update(1.0, t, bad);
  ASSERT_EQ(rec.steps(), 2);
  EXPECT_TRUE(rec.touchdowns()[1].forbidden);
  EXPECT_EQ(rec.touchdowns()[1].side, 0);
}

}  // namespace
}  // namespace footfall::sim
