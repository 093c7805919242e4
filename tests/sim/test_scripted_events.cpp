#include "footfall/sim/scripted_events.hpp"

#include <gtest/gtest.h>

#include "footfall/sim/sim_robot.hpp"
#include "sim_test_util.hpp"

namespace footfall::sim {
namespace {

Scenario WithEvent(ScenarioEvent e) {
  Scenario s = testing::PlatformScenario();  // boxes: floor 0, start 1, s1 2
  e.stone = "s1";
  s.events = {e};
  return s;
}

// The stone's centre as MuJoCo has it (the geom the feet would touch).
Eigen::Vector3d GeomCentre(const SimRobot& r) {
  const int g = mj_name2id(r.model(), mjOBJ_GEOM, "terrain_s1");
  return Eigen::Map<const Eigen::Vector3d>(r.data()->geom_xpos + 3 * g);
}

TEST(ScriptedEvents, TimedEventMovesTheStoneByTheAmountAtTheMoment) {
  ScenarioEvent e;
  e.at_time_s = 0.5;
  e.by = {0.08, -0.02, 0.01};
  e.over_s = 0.1;
  SimRobot robot(WithEvent(e));
  const Eigen::Vector3d start = robot.boxes()[2].pose.translation();
  ASSERT_TRUE(start.isApprox(Eigen::Vector3d(0.8, 0.1, 0.05)));
  while (robot.time() < 0.5 - 1e-9) robot.Step();
  EXPECT_EQ(robot.events_fired(), 0);
  EXPECT_TRUE((robot.boxes()[2].pose.translation() - start).isZero(1e-12));
  robot.Step();  // the 2 ms period that contains t = 0.5 s
  EXPECT_EQ(robot.events_fired(), 1);
  EXPECT_NEAR(robot.events().fired_at(0), 0.5, 1e-9);
  // Halfway through the pull: half the displacement (linear in time).
  while (robot.time() < 0.55 - 1e-9) robot.Step();
  robot.StepPhysics();  // apply the offset at t = 0.55
  const Eigen::Vector3d half = robot.boxes()[2].pose.translation() - start;
  EXPECT_TRUE(half.isApprox(0.5 * e.by, 1e-6)) << half.transpose();
  while (robot.time() < 0.7) robot.Step();
  const Eigen::Vector3d moved = robot.boxes()[2].pose.translation() - start;
  EXPECT_TRUE(moved.isApprox(e.by, 1e-12)) << moved.transpose();
  EXPECT_TRUE((GeomCentre(robot) - start).isApprox(e.by, 1e-9)) << (GeomCentre(robot) - start).transpose();
  // Other boxes stay.
  EXPECT_TRUE(robot.boxes()[1].pose.translation().isApprox(Eigen::Vector3d(0, 0, 0.05)));
}

TEST(ScriptedEvents, GaitEventFiresAtTheReportedPhase) {
  ScenarioEvent e;
  GaitTrigger g;
  g.step = 4;
  g.phase = "swing";
  g.fraction = 0.3;
  e.at_gait = g;
  e.by = {0.08, 0, 0};
  e.over_s = 0;
  SimRobot robot(WithEvent(e));
  const Eigen::Vector3d start = GeomCentre(robot);
  GaitInfo gait;
  gait.step = 4;
  gait.phase = GaitPhase::kDoubleSupport;
  gait.fraction = 0.9;
  robot.SetGaitInfo(gait);
  robot.Step();
  EXPECT_EQ(robot.events_fired(), 0);  // right step, wrong phase
  gait.phase = GaitPhase::kSwing;
  gait.fraction = 0.29;
  robot.SetGaitInfo(gait);
  robot.Step();
  EXPECT_EQ(robot.events_fired(), 0);  // too early in the swing
  gait.fraction = 0.3;
  robot.SetGaitInfo(gait);
  const double t_fire = robot.time();
  robot.Step();
  EXPECT_EQ(robot.events_fired(), 1);
  EXPECT_NEAR(robot.events().fired_at(0), t_fire, 1e-12);
  robot.Step();
  EXPECT_TRUE((GeomCentre(robot) - start).isApprox(e.by, 1e-9));
}

TEST(ScriptedEvents, LateGaitReportStillFiresAndOffsetsAdd) {
  Scenario s = testing::PlatformScenario();
  ScenarioEvent a, b;
  a.stone = b.stone = "s1";
  GaitTrigger g;
  g.step = 2;
  a.at_gait = g;
  a.by = {0.05, 0, 0};
  b.at_time_s = 0.0;
  b.by = {0, 0.03, 0};
  s.events = {a, b};
  ScriptedEvents events(s);
  ASSERT_EQ(events.moving_boxes().size(), 1u);
  EXPECT_EQ(events.moving_boxes()[0], 2);
  GaitInfo gait;  // not walking
  events.Update(0.0, gait);
  EXPECT_EQ(events.fired(), 1);
  gait.step = 3;  // step 2 was never reported: the event fires late
  events.Update(1.0, gait);
  EXPECT_EQ(events.fired(), 2);
  EXPECT_TRUE(events.Offset(2, 1.0).isApprox(Eigen::Vector3d(0.05, 0.03, 0)));
  EXPECT_TRUE(events.Offset(1, 1.0).isZero());
  EXPECT_FALSE(events.pending(1.0));
}

TEST(ScriptedEvents, MovingStoneScenarioUsesAMocapStone) {
  const Scenario s = LoadScenario(testing::ScenarioPath("moving_stone"));
  SimScene scene(s);
  const int box = s.FindBox("s4") + 1;
  EXPECT_GE(scene.box_mocap(box), 0);
  EXPECT_EQ(scene.box_mocap(box - 1), -1);  // s3 is static
}

}  // namespace
}  // namespace footfall::sim
