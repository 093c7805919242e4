#include "footfall/sim/judge.hpp"

#include <gtest/gtest.h>

#include "footfall/sim/sim_robot.hpp"
#include "sim_test_util.hpp"

namespace footfall::sim {
namespace {

GroundTruth Standing(double x, double support = 0.0) {
  GroundTruth t;
  t.pelvis.translation() = Eigen::Vector3d(x, 0, support + kStandingPelvisHeightM);
  t.left_sole.translation() = Eigen::Vector3d(x, 0.1, support);
  t.right_sole.translation() = Eigen::Vector3d(x, -0.1, support);
  return t;
}

ContactState BothFeetOn(int box) {
  ContactState c;
  c.foot_on_terrain = {true, true};
  c.foot_box = {box, box};
  return c;
}

TEST(Judge, SuccessNeedsThePelvisPastTheGoalWithBothFeetOnTerrain) {
  Scenario s = testing::FlatScenario();
  s.goal_x = 3.0;
  Judge judge(s);
  EXPECT_EQ(judge.Update(1.0, Standing(2.9), BothFeetOn(0)).outcome, Outcome::kRunning);
  ContactState one = BothFeetOn(0);
  one.foot_on_terrain[1] = false;  // right foot in the air
  EXPECT_EQ(judge.Update(1.1, Standing(3.1), one).outcome, Outcome::kRunning);
  const Verdict& v = judge.Update(1.2, Standing(3.1), BothFeetOn(0));
  EXPECT_EQ(v.outcome, Outcome::kSuccess);
  EXPECT_DOUBLE_EQ(v.time_s, 1.2);
  EXPECT_STREQ(OutcomeName(v.outcome), "success");
  // Sticky.
  EXPECT_EQ(judge.Update(1.3, Standing(0.0), ContactState{}).outcome, Outcome::kSuccess);
  EXPECT_NEAR(judge.max_pelvis_x(), 3.1, 1e-12);
}

// The pelvis at (x, y) standing, feet beside it.
GroundTruth StandingAt(double x, double y) {
  GroundTruth t = Standing(x);
  t.pelvis.translation().y() = y;
  t.left_sole.translation().y() = y + 0.1;
  t.right_sole.translation().y() = y - 0.1;
  return t;
}

TEST(Judge, PointGoalNeedsThePelvisWithinTheRadiusWithBothFeetOnTerrain) {
  Scenario s = testing::FlatScenario();
  s.goal_x = 3.0;
  s.goal_y = 0.5;
  s.goal_radius_m = 0.3;
  Judge judge(s);
  // Past x = 3 but 0.5 m to the side: a line goal would have succeeded, a point does not.
  EXPECT_EQ(judge.Update(1.0, StandingAt(3.1, 0.0), BothFeetOn(0)).outcome, Outcome::kRunning);
  // Just outside the radius ahead of the point (0.301 m).
  EXPECT_EQ(judge.Update(1.1, StandingAt(3.301, 0.5), BothFeetOn(0)).outcome, Outcome::kRunning);
  // Within it, but one foot in the air.
  ContactState one = BothFeetOn(0);
  one.foot_on_terrain[0] = false;
  EXPECT_EQ(judge.Update(1.2, StandingAt(2.8, 0.4), one).outcome, Outcome::kRunning);
  // Within it (0.2236 m) with both feet down: success, before reaching the point's x.
  const Verdict& v = judge.Update(1.3, StandingAt(2.8, 0.4), BothFeetOn(0));
  EXPECT_EQ(v.outcome, Outcome::kSuccess);
  EXPECT_EQ(v.reason, "pelvis within 0.3 m of the goal (3, 0.5) with both feet on terrain");
}

TEST(Judge, PointGoalRadiusIsTheScenarios) {
  Scenario s = testing::FlatScenario();
  s.goal_x = 2.0;
  s.goal_y = 0.0;
  s.goal_radius_m = 0.1;
  Judge judge(s);
  EXPECT_EQ(judge.Update(1.0, StandingAt(1.85, 0.0), BothFeetOn(0)).outcome, Outcome::kRunning);
  EXPECT_EQ(judge.Update(1.1, StandingAt(1.95, 0.05), BothFeetOn(0)).outcome, Outcome::kSuccess);
}

TEST(Judge, LineGoalIsUnchangedBySideways) {
  Scenario s = testing::FlatScenario();
  s.goal_x = 3.0;
  Judge judge(s);
  const Verdict& v = judge.Update(1.0, StandingAt(3.01, 1.5), BothFeetOn(0));
  EXPECT_EQ(v.outcome, Outcome::kSuccess);
  EXPECT_EQ(v.reason, "pelvis past goal x = 3 m with both feet on terrain");
}

TEST(Judge, LowPelvisIsAFall) {
  Judge judge(testing::FlatScenario());
  GroundTruth t = Standing(0.5);
  t.pelvis.translation().z() = 0.40;
  const Verdict& v = judge.Update(2.0, t, BothFeetOn(0));
  EXPECT_EQ(v.outcome, Outcome::kFall);
  EXPECT_NE(v.reason.find("pelvis at z = 0.4"), std::string::npos) << v.reason;
}

TEST(Judge, NonFootLinkOnTerrainIsAFall) {
  Judge judge(testing::FlatScenario());
  ContactState c = BothFeetOn(0);
  c.non_foot_on_terrain = true;
  c.non_foot_link = "left_shank";
  c.non_foot_box = 0;
  const std::vector<Box> boxes = {FloorBox(false)};
  const Verdict& v = judge.Update(2.0, Standing(0.5), c, &boxes);
  EXPECT_EQ(v.outcome, Outcome::kFall);
  EXPECT_EQ(v.reason, "left_shank touches terrain 'floor'");
}

TEST(Judge, FootOnForbiddenGroundIsAMisstepAfterTheGrace) {
  JudgeOptions o;
  o.grace_s = 0.01;
  Judge judge(testing::PlatformScenario(), o);
  ContactState c = BothFeetOn(1);
  c.foot_on_forbidden[1] = true;
  EXPECT_EQ(judge.Update(1.000, Standing(0.5, 0.1), c).outcome, Outcome::kRunning);
  EXPECT_EQ(judge.Update(1.002, Standing(0.5, 0.1), BothFeetOn(1)).outcome, Outcome::kRunning);
  EXPECT_EQ(judge.Update(1.004, Standing(0.5, 0.1), c).outcome, Outcome::kRunning);  // restarts
  const Verdict& v = judge.Update(1.014, Standing(0.5, 0.1), c);
  EXPECT_EQ(v.outcome, Outcome::kMisstep);
  EXPECT_EQ(v.reason, "right foot touches forbidden ground");
}

TEST(Judge, TimeLimitIsATimeout) {
  Scenario s = testing::FlatScenario();
  s.time_limit_s = 5;
  Judge judge(s);
  EXPECT_EQ(judge.Update(4.99, Standing(1), BothFeetOn(0)).outcome, Outcome::kRunning);
  EXPECT_EQ(judge.Update(5.0, Standing(1), BothFeetOn(0)).outcome, Outcome::kTimeout);
}

TEST(Judge, JudgesASimulatedCollapseAsAFall) {
  SimRobot robot(testing::PlatformScenario());
  Judge judge(robot.scenario());
  for (int i = 0; i < 250; ++i) {
    robot.Step();
    ASSERT_EQ(judge.Update(robot.time(), robot.truth(), robot.contacts(), &robot.boxes()).outcome,
              Outcome::kRunning);
  }
  JointTargets damp;
  damp.mode = CommandMode::kDamp;
  robot.SetCommand(damp);
  for (int i = 0; i < 2000 && judge.verdict().outcome == Outcome::kRunning; ++i) {
    robot.Step();
    judge.Update(robot.time(), robot.truth(), robot.contacts(), &robot.boxes());
  }
  EXPECT_EQ(judge.verdict().outcome, Outcome::kFall) << judge.verdict().reason;
}

}  // namespace
}  // namespace footfall::sim
